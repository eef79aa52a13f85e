#!/bin/sh
# The search-tail campaign of docs/BENCHMARKS.md ("Search tails"): the eight structural scenarios
# with their own decomposition and prioritization trees, the paper's search (:paper) and the
# default search interleaved run by run, seeds 1..RUNS, LIMIT seconds each, THREADS workers (1:
# bit-reproducible per seed; the campaign is 20 runs, 60 s, 2 threads). TREES:
# decomposition, prioritization or both (two bench runs one after the other; at one thread run
# them as two processes side by side with OUT differing to halve the wall time).
#   scripts/tail-campaign.sh [FIBTREE] [RUNS] [LIMIT] [OUT] [TREES] [THREADS]
set -eu
FIBTREE=${1:-build/bin/fibtree}
RUNS=${2:-10}
LIMIT=${3:-10}
OUT=${4:-bench-tails}
TREES=${5:-both}
THREADS=${6:-1}
SCENARIOS="multi-disks airship-coordination mobile-navigation reeds-shepp cube-robots drones-in-pipe forest warehouse"
run() {
  files=""
  for s in $SCENARIOS; do files="$files $s-$1"; done
  # shellcheck disable=SC2086
  "$FIBTREE" bench $files --planners fibration-rrt:scenario:paper,fibration-rrt:scenario --threads "$THREADS" \
    --runs "$RUNS" --time-limit "$LIMIT" --seed 1 --out "$2"
}
case "$TREES" in
  both) run decomposition "$OUT/decomposition" && run prioritization "$OUT/prioritization" ;;
  decomposition | prioritization) run "$TREES" "$OUT" ;;
  *) echo "tail-campaign.sh: TREES must be decomposition, prioritization or both, not '$TREES'" >&2; exit 2 ;;
esac
