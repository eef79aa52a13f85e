#!/usr/bin/python3
"""Markdown tables for docs/REPRODUCTION.md from the runs.csv of `fibtree bench --campaign` runs.

Usage: reproduction-tables.py [--wide] RUNS.csv|FOLDER [...]

Several inputs (e.g. two passes with different --seed) are pooled by scenario group and planner.
Per planner: solved/runs with a 95 % Wilson interval, and the median time to the first solution
(the run's time minus its shortcutting time) over all runs, failures counted as +inf ("-" when the
median is a failure). --wide: one table, a row per scenario group and a column per planner (the
benchmark file's name for it). Solved means what bench counts: status exact and a path the re-check accepts.
"""
import csv
import math
import os
import sys
from collections import OrderedDict


def wilson(k, n, z=1.959963984540054):
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def median(values):
    v = sorted(values)
    n = len(v)
    if n == 0:
        return math.inf
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def cell(rows):
    k = sum(1 for r in rows if r["solved"] == "1")
    n = len(rows)
    lo, hi = wilson(k, n)
    times = [float(r["time_s"]) - float(r["simplify_time_s"] or 0) if r["solved"] == "1" else math.inf for r in rows]
    m = median(times)
    return k, n, lo, hi, ("-" if math.isinf(m) else f"{m:.3g}")


def wide(groups):
    planners = []
    for g in groups.values():
        for p in g:
            short = p.split(" -> ")[0]
            if short not in planners:
                planners.append(short)
    print("| scenario (limit) | " + " | ".join(planners) + " |")
    print("|---" * (len(planners) + 1) + "|")
    for name, g in groups.items():
        limit = max(float(r["time_limit_s"]) for rows in g.values() for r in rows)
        by_short = {p.split(" -> ")[0]: rows for p, rows in g.items()}
        cells = []
        for p in planners:
            if p not in by_short:
                cells.append("")
                continue
            k, n, lo, hi, med = cell(by_short[p])
            cells.append(f"{k}/{n} [{lo:.2f}, {hi:.2f}] {med}")
        print(f"| {name.split(' / ')[-1]} ({limit:g} s) | " + " | ".join(cells) + " |")
    print()


def main(paths):
    want_wide = "--wide" in paths
    paths = [p for p in paths if p != "--wide"]
    groups = OrderedDict()
    for p in paths:
        f = os.path.join(p, "runs.csv") if os.path.isdir(p) else p
        with open(f, newline="") as fh:
            for row in csv.DictReader(fh):
                g = groups.setdefault(row["group"], OrderedDict())
                g.setdefault(row["planner"], []).append(row)
    if want_wide:
        wide(groups)
        return
    for name, planners in groups.items():
        limit = max(float(r["time_limit_s"]) for rows in planners.values() for r in rows)
        print(f"**{name}** (limit {limit:g} s)\n")
        print("| planner | solved | 95 % Wilson | median first solution (s) | failures |")
        print("|---|---|---|---|---|")
        for planner, rows in planners.items():
            k = sum(1 for r in rows if r["solved"] == "1")
            n = len(rows)
            lo, hi = wilson(k, n)
            times = [float(r["time_s"]) - float(r["simplify_time_s"] or 0) if r["solved"] == "1" else math.inf for r in rows]
            m = median(times)
            fails = OrderedDict()
            for r in rows:
                if r["solved"] != "1":
                    fails[r["outcome"]] = fails.get(r["outcome"], 0) + 1
            fail_text = ", ".join(f"{o} {c}" for o, c in fails.items()) or "-"
            med = "-" if math.isinf(m) else f"{m:.3g}"
            print(f"| {planner} | {k}/{n} | [{lo:.2f}, {hi:.2f}] | {med} | {fail_text} |")
        print()


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
