#!/usr/bin/env bash
# Merges the slices an array job wrote (OUT/shard-*) into OUT/merged: runs.csv, summary.txt and one
# success graph per group. Run it after the array (or submit it with --dependency=afterok:<array id>):
#   FIBTREE=build/bin/fibtree OUT=results scripts/slurm/merge.sh
#SBATCH --job-name=fibtree-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=fibtree-merge-%j.out
set -euo pipefail
: "${FIBTREE:?set FIBTREE to the fibtree binary}"
: "${OUT:?set OUT to the results folder}"
shopt -s nullglob
shards=("$OUT"/shard-*)
[ ${#shards[@]} -gt 0 ] || { echo "merge: no $OUT/shard-* folders" >&2; exit 2; }
exec "$FIBTREE" graph "${shards[@]}" --out "$OUT/merged"
