#!/usr/bin/python3
"""Side-by-side runs of `fibtree solve` configurations, interleaved seed by seed (issue 13,
shortcut budgets). Each config is NAME=BINARY[:extra args]; prints per scenario and config the
solved count, median time, median iterations, median leaf nodes solved, median path length
before/after shortcutting and the median share of the run spent shortcutting.

  perf/shortcut_budgets.py --scenarios drones-in-pipe-decomposition --seeds 1-10 --time-limit 10 \\
      --config default=build/bin/fibtree --config no-child=build/bin/fibtree:--no-child-shortcuts
"""
import argparse, json, os, statistics, subprocess, sys, tempfile


def median(xs):
    return statistics.median(xs) if xs else float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenarios", required=True, help="comma-separated")
    ap.add_argument("--seeds", default="1-10")
    ap.add_argument("--time-limit", default="10")
    ap.add_argument("--config", action="append", required=True)
    ap.add_argument("--jsonl", help="append every run here")
    a = ap.parse_args()
    lo, hi = (int(x) for x in a.seeds.split("-"))
    configs = []
    for c in a.config:
        name, rest = c.split("=", 1)
        binary, _, extra = rest.partition(":")
        configs.append((name, binary, extra.split() if extra else []))
    rows = []
    out = tempfile.mktemp(suffix=".json")
    for scenario in a.scenarios.split(","):
        for seed in range(lo, hi + 1):
            for name, binary, extra in configs:
                cmd = [binary, "solve", scenario, "--seed", str(seed), "--threads", "1", "--time-limit",
                       a.time_limit, "--quiet", "--output", out] + extra
                subprocess.run(cmd, check=False)
                j = json.load(open(out))
                leaves = [n for n in j["nodes"][1:]]
                row = {"scenario": scenario, "config": name, "seed": seed, "solved": j["solved"],
                       "time_s": j["time_s"], "iterations": j["iterations"],
                       "simplify_time_s": j["simplify_time_s"], "raw_path_length": j["raw_path_length"],
                       "path_length": j["path_length"],
                       "nodes_solved": sum(1 for n in leaves if n["first_solution_s"] >= 0), "nodes": len(leaves)}
                rows.append(row)
                if a.jsonl:
                    with open(a.jsonl, "a") as f:
                        f.write(json.dumps(row) + "\n")
                print(json.dumps(row), file=sys.stderr, flush=True)
    os.path.exists(out) and os.remove(out)
    print("| scenario | config | solved | median time s (solved) | median iterations | median nodes solved "
          "| median length raw -> short (solved) | median shortcut share of run |")
    print("|---|---|---|---|---|---|---|---|")
    for scenario in a.scenarios.split(","):
        for name, _, _ in configs:
            rs = [r for r in rows if r["scenario"] == scenario and r["config"] == name]
            ok = [r for r in rs if r["solved"]]
            share = [r["simplify_time_s"] / r["time_s"] for r in ok if r["time_s"] > 0]
            print(f"| {scenario} | {name} | {len(ok)}/{len(rs)} | {median([r['time_s'] for r in ok]):.3f} "
                  f"| {median([r['iterations'] for r in rs]):.0f} | {median([r['nodes_solved'] for r in rs]):.1f}/{rs[0]['nodes']} "
                  f"| {median([r['raw_path_length'] for r in ok]):.2f} -> {median([r['path_length'] for r in ok]):.2f} "
                  f"| {100 * median(share):.1f} % |")


if __name__ == "__main__":
    main()
