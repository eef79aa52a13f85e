#!/usr/bin/env python3
"""Side-by-side solve times of Fibration-RRT builds/modes on the same seeds, interleaved run by run.

Each configuration is LABEL=BINARY[:extra flags]; e.g.
  scripts/tails-compare.py --seeds 1-10 --time-limit 10 --threads 1 \
      --config new=build/bin/fibtree --config main=/tmp/main/fibtree \
      --config paper=/tmp/main/fibtree:--paper-defaults reeds-shepp-decomposition
For every scenario and seed the configurations run one after another (so machine load hits them
alike). Prints per scenario and configuration: solved/runs, median, p90 and max wall time of the
solve, and
optionally writes every run as JSON lines (--out). Times are of the search (time_s less the
shortcutting's simplify_time_s, which on Reeds-Shepp cars can fill the rest of the limit) unless
--total; unsolved runs count as the limit.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile


def seeds_of(text):
    out = []
    for part in text.split(","):
        a, _, b = part.partition("-")
        out += list(range(int(a), int(b or a) + 1))
    return out


def quantile(values, q):
    v = sorted(values)
    if not v:
        return float("nan")
    k = (len(v) - 1) * q
    lo = int(k)
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (v[hi] - v[lo]) * (k - lo)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenarios", nargs="*", help="(with --summarize: default, those in the file)")
    ap.add_argument("--config", action="append", default=[],
                    help="LABEL=BINARY[:flags] (with --summarize only LABEL counts; default, those in the file)")
    ap.add_argument("--seeds", default="1-10")
    ap.add_argument("--time-limit", type=float, default=10.0)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--out", help="append every run as a JSON line here")
    ap.add_argument("--total", action="store_true", help="time_s as reported (shortcutting included)")
    ap.add_argument("--summarize", help="only print the table of this JSON-lines file (from --out)")
    args = ap.parse_args()
    if not args.summarize and (not args.scenarios or not args.config):
        ap.error("give the scenarios and at least one --config (or --summarize FILE)")
    configs = []
    for c in args.config:
        label, _, rest = c.partition("=")
        binary, _, flags = rest.partition(":")
        configs.append((label, binary, flags.split() if flags else []))
    runs = {}
    out = open(args.out, "a") if args.out else None
    if args.summarize:
        for line in open(args.summarize):
            row = json.loads(line)
            runs.setdefault((row["scenario"], row["config"]), []).append(row)
        if not args.scenarios:
            args.scenarios = list(dict.fromkeys(s for s, _ in runs))
        if not configs:
            configs = [(label, None, []) for label in dict.fromkeys(c for _, c in runs)]
    with tempfile.TemporaryDirectory() as tmp:
        for scenario in ([] if args.summarize else args.scenarios):
            for seed in seeds_of(args.seeds):
                for label, binary, flags in configs:
                    path = os.path.join(tmp, "r.json")
                    cmd = [binary, "solve", scenario, "--seed", str(seed), "--threads", str(args.threads),
                           "--time-limit", str(args.time_limit), "--quiet", "--output", path] + flags
                    proc = subprocess.run(cmd, capture_output=True, text=True)
                    try:
                        r = json.load(open(path))
                        os.remove(path)
                    except (OSError, ValueError):
                        print(f"{scenario} seed {seed} {label}: no result (exit {proc.returncode}) {proc.stderr[-300:]}",
                              file=sys.stderr)
                        continue
                    row = {"scenario": scenario, "seed": seed, "config": label, "solved": r["solved"],
                           "time_s": r["time_s"], "iterations": r["iterations"],
                           "simplify_time_s": r.get("simplify_time_s", 0.0),
                           "solved_by_fallback": r.get("solved_by_fallback", False)}
                    runs.setdefault((scenario, label), []).append(row)
                    if out:
                        out.write(json.dumps(row) + "\n")
                        out.flush()
                    print(f"  {scenario} seed {seed} {label}: {'solved' if r['solved'] else 'UNSOLVED'} "
                          f"{r['time_s']:.2f} s, {r['iterations']} it", file=sys.stderr, flush=True)
    print(f"{'scenario':38} {'config':10} {'solved':>7} {'median':>8} {'p90':>8} {'max':>8}")
    for scenario in args.scenarios:
        for label, _, _ in configs:
            rows = runs.get((scenario, label), [])
            times = [(r["time_s"] if args.total else r["time_s"] - r["simplify_time_s"]) if r["solved"] else args.time_limit
                     for r in rows]
            solved = sum(r["solved"] for r in rows)
            print(f"{scenario:38} {label:10} {solved:>3}/{len(rows):<3} {quantile(times, 0.5):8.2f} "
                  f"{quantile(times, 0.9):8.2f} {max(times) if times else float('nan'):8.2f}")


if __name__ == "__main__":
    main()
