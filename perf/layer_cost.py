#!/usr/bin/python3
"""The cost of each embedding layer over the plain C++ call, side by side in one run.

Run k solves seed k three ways, in rotating order: engine::solve in C++ and the OMPL planner
wrapper (both timed inside build/bin/fibtree_layer_cost), and fibtree.solve from Python (timed
around the call). Deterministic mode: every layer does the same search; iteration counts are
compared.

    /usr/bin/python3 perf/layer_cost.py multi-disks-decomposition --build build --runs 20
"""
import argparse
import os
import statistics
import subprocess
import sys
import time


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario")
    parser.add_argument("--build", default="build")
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    sys.path.insert(0, os.path.join(args.build, "python"))
    import fibtree

    program = os.path.join(args.build, "bin", "fibtree_layer_cost")
    problem = fibtree.load(args.scenario)
    # Warm-up, as the C++ program does: TBB's threads and the allocator's pages.
    fibtree.solve(problem, threads=args.threads, deterministic=True, time_limit=120, seed=1000003)
    times = {"c++": [], "ompl": [], "python": []}
    mismatches = 0
    for k in range(args.runs):
        seed = k + 1

        def python_solve():
            t0 = time.perf_counter()
            r = fibtree.solve(problem, threads=args.threads, deterministic=True, time_limit=120, seed=seed)
            elapsed = time.perf_counter() - t0
            times["python"].append(elapsed)
            print(f"python {seed} {elapsed:.6f} {r.iterations} {r.status}")
            return r.iterations

        def cpp_solves():
            out = subprocess.run([program, args.scenario, "--runs", "1", "--first-seed", str(seed),
                                  "--threads", str(args.threads), "--quiet-summary"],
                                 check=True, capture_output=True, text=True).stdout
            iterations = {}
            for line in out.splitlines():
                layer, _, seconds, its = line.split()[:4]
                times[layer].append(float(seconds))
                iterations[layer] = int(its)
                print(line)
            return iterations

        if k % 2 == 0:
            py = python_solve()
            cpp = cpp_solves()
        else:
            cpp = cpp_solves()
            py = python_solve()
        if not (py == cpp["c++"] == cpp["ompl"]):
            mismatches += 1
        sys.stdout.flush()

    # Paired by seed: the same search in every layer, so per-seed ratios and differences.
    base = times["c++"]
    print(f"\n{'layer':<8} {'median s':>10} {'median ratio':>13} {'median extra ms':>16}")
    for layer in ("c++", "ompl", "python"):
        ratios = [t / b for t, b in zip(times[layer], base)]
        extra = [1000 * (t - b) for t, b in zip(times[layer], base)]
        print(f"{layer:<8} {statistics.median(times[layer]):10.4f} {statistics.median(ratios):13.3f} "
              f"{statistics.median(extra):16.2f}")
    print(f"runs with differing iteration counts: {mismatches} of {args.runs}")
    return 0 if mismatches == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
