#!/bin/sh
# The reduced search-tail campaign of docs/BENCHMARKS.md ("Search tails"): the four scenarios whose
# decomposition trees stalled, the paper's search (:paper) and the default search interleaved run
# by run, one thread (bit-reproducible per seed), seeds 1..RUNS, LIMIT seconds each.
#   scripts/tail-campaign.sh [FIBTREE] [RUNS] [LIMIT] [OUT]
set -eu
FIBTREE=${1:-build/bin/fibtree}
RUNS=${2:-10}
LIMIT=${3:-10}
OUT=${4:-bench-tails}
exec "$FIBTREE" bench airship-coordination-decomposition drones-in-pipe-decomposition forest-decomposition \
  cube-robots-decomposition --planners fibration-rrt:scenario:paper,fibration-rrt:scenario --threads 1 \
  --runs "$RUNS" --time-limit "$LIMIT" --seed 1 --out "$OUT"
