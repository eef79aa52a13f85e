#!/usr/bin/env bash
# One slice of a fibtree benchmark campaign per Slurm array task (array indices 1..N):
#
#   sbatch --array=1-64 --export=ALL,FIBTREE=$PWD/build/bin/fibtree,CAMPAIGN=bench.yaml,OUT=results \
#          scripts/slurm/bench-array.sbatch
#
# Task I runs `fibtree bench --campaign $CAMPAIGN --shard I/N` into $OUT/shard-I; scripts/slurm/merge.sh
# (or `fibtree graph $OUT/shard-* --out $OUT/merged`) joins the slices into one table and success graph.
# Every run of a slice is a child process of its bench, so a crash costs one run, never the task.
# BENCH_ARGS adds options (e.g. "--time-scale 0.1 --data-dir /data"); SHARDS overrides N.
#SBATCH --job-name=fibtree-bench
#SBATCH --cpus-per-task=1
#SBATCH --ntasks=1
#SBATCH --output=fibtree-bench-%A_%a.out
set -euo pipefail
: "${FIBTREE:?set FIBTREE to the fibtree binary}"
: "${CAMPAIGN:?set CAMPAIGN to a benchmark file}"
: "${OUT:?set OUT to the results folder}"
: "${SLURM_ARRAY_TASK_ID:?run this as an array job (sbatch --array=1-N)}"
shards="${SHARDS:-${SLURM_ARRAY_TASK_COUNT:?set SHARDS or submit with --array=1-N}}"
# shellcheck disable=SC2086  # BENCH_ARGS is a list of options
exec "$FIBTREE" bench --campaign "$CAMPAIGN" --shard "$SLURM_ARRAY_TASK_ID/$shards" --threads 1 \
  --out "$OUT/shard-$SLURM_ARRAY_TASK_ID" ${BENCH_ARGS:-}
