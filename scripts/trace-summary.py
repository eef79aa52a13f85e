#!/usr/bin/env python3
"""Summarise a `fibtree solve --trace FILE` trace: one row per sample (thinned to --rows).

Columns: time, the root's share of the interval's iterations, the root's acceptance (vertices
added per iteration), the root's vertices, the root's children's share and mean acceptance, the root's best
goal distance, the least and the mean progress of the root's tree along the children's paths,
and the solution paths published per child (mean). Section-search lines are printed as they come.
"""
import argparse
import json
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("trace")
    ap.add_argument("--rows", type=int, default=25)
    args = ap.parse_args()
    lines = [json.loads(l) for l in open(args.trace)]
    nodes = next(l for l in lines if l["event"] == "nodes")["nodes"]
    leaves = {n["id"] for n in nodes} - {n["parent"] for n in nodes}
    root_children = [n["id"] for n in nodes if n["parent"] == 0]
    samples = [l for l in lines if l["event"] == "sample"]
    step = max(1, len(samples) // args.rows)
    print(f"{'t s':>7} {'root it%':>8} {'root acc':>8} {'root V':>7} {'kids it%':>8} {'kids acc':>8} "
          f"{'goal d':>8} {'min prog':>8} {'mean prog':>9} {'paths':>5}  best vertex: children's goal distances")
    for l in lines:
        if l["event"] == "section":
            print(f"  section search of node {l['node']} at {l['t']:.3f} s: reached={l['reached']} "
                  f"added={l['added']} in {l['seconds']:.3f} s")
        elif l["event"] not in ("sample", "nodes"):
            print("  " + json.dumps(l))
    for i, s in enumerate(samples):
        if i % step and i != len(samples) - 1:
            continue
        ns = {n["id"]: n for n in s["nodes"]}
        r = ns[0]
        leaf_share = sum(ns[i]["iteration_share"] for i in root_children)
        leaf_acc = sum(ns[i]["acceptance"] for i in root_children) / max(1, len(root_children))
        prog = s["root"]["child_path_progress"] or [0]
        paths = sum(ns[c]["paths"] for c in root_children) / max(1, len(root_children))
        print(f"{s['t']:7.2f} {100 * r['iteration_share']:8.1f} {r['acceptance']:8.3f} {r['vertices']:7d} "
              f"{100 * leaf_share:8.1f} {leaf_acc:8.3f} {s['root']['goal_distance']:8.3f} {min(prog):8.3f} "
              f"{sum(prog) / len(prog):9.3f} {paths:5.1f}  "
              + " ".join(f"{d:.2f}" for d in s["root"].get("best_vertex_child_goal_distance", [])))
    end = [l for l in lines if l["event"] == "end"]
    if end:
        print(f"end at {end[-1]['t']:.3f} s: {end[-1]['status']}")


if __name__ == "__main__":
    sys.exit(main())
