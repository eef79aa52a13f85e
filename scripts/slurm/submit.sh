#!/usr/bin/env bash
# Submits a campaign as an N-task array plus the merge step that waits for it:
#   scripts/slurm/submit.sh CAMPAIGN N OUT [bench options...]
# Prints the two job ids. FIBTREE defaults to build/bin/fibtree of this checkout.
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 CAMPAIGN N OUT [bench options...]" >&2; exit 2; }
here="$(cd "$(dirname "$0")" && pwd)"
campaign="$(realpath "$1")"; shards="$2"; out="$(realpath -m "$3")"; shift 3
fibtree="$(realpath "${FIBTREE:-$here/../../build/bin/fibtree}")"
mkdir -p "$out"
array=$(sbatch --parsable --array="1-$shards" --chdir="$out" \
  --export="ALL,FIBTREE=$fibtree,CAMPAIGN=$campaign,OUT=$out,SHARDS=$shards,BENCH_ARGS=$*" "$here/bench-array.sbatch")
merge=$(sbatch --parsable --dependency="afterok:$array" --chdir="$out" \
  --export="ALL,FIBTREE=$fibtree,OUT=$out" "$here/merge.sh")
echo "array $array, merge $merge: results in $out/merged"
