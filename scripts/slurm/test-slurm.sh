#!/usr/bin/env bash
# `make test-slurm`: a real one-node Slurm cluster (Debian's slurm-wlm) on loopback runs a tiny campaign
# as a 4-task array; the merged result must have the same runs and counts as one unsharded bench.
# Starts slurmctld and slurmd itself (as root, auth/none, state under a temporary folder) and stops
# exactly those two processes afterwards. Usage: scripts/slurm/test-slurm.sh [path/to/fibtree]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
fibtree="$(realpath "${1:-$root/build/bin/fibtree}")"
campaign="$root/tests/data/campaigns/tiny.yaml"
scale=0.5
[ "$(id -u)" -eq 0 ] || { echo "test-slurm: needs root (slurmd starts jobs as their user)" >&2; exit 2; }
[ -x "$fibtree" ] || { echo "test-slurm: no fibtree binary at $fibtree (build first)" >&2; exit 2; }
for tool in slurmctld slurmd sbatch sinfo; do
  command -v "$tool" > /dev/null || { echo "test-slurm: $tool missing: bash scripts/install-deps.sh --slurm" >&2; exit 2; }
done

work="$(mktemp -d /tmp/fibtree-slurm.XXXXXX)"
pids=()
stop() {
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2> /dev/null || true; done
  [ "${KEEP:-0}" = 1 ] || rm -rf "$work"
}
trap stop EXIT
host="$(hostname -s)"
mkdir -p "$work/state" "$work/spool" "$work/out"
cat > "$work/slurm.conf" << CONF
ClusterName=fibtree-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/none
CredType=cred/none
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
t0=$(date +%s)
slurmctld -D -f "$SLURM_CONF" > "$work/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" > "$work/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 1 60); do
  state="$(sinfo -h -n "$host" -o %t 2> /dev/null || true)"
  case "$state" in idle*|mix*|alloc*) break ;; esac
  sleep 1
done
case "$state" in idle*|mix*|alloc*) ;; *)
  echo "test-slurm: the node did not come up (state '$state')" >&2
  tail -n 20 "$work"/slurmctld.log "$work"/slurmd.log >&2 || true
  exit 1 ;;
esac
echo "test-slurm: one-node cluster up on 127.0.0.1 after $(( $(date +%s) - t0 )) s"

out="$work/out"
job=$(sbatch --parsable --wait --array=1-4 --chdir="$out" \
  --export="ALL,FIBTREE=$fibtree,CAMPAIGN=$campaign,OUT=$out,BENCH_ARGS=--time-scale $scale" \
  "$here/bench-array.sbatch") || { echo "test-slurm: the array job failed" >&2; cat "$out"/fibtree-bench-*.out >&2 || true; exit 1; }
echo "test-slurm: array job $job finished after $(( $(date +%s) - t0 )) s"
FIBTREE="$fibtree" OUT="$out" "$here/merge.sh" > "$work/merge.out"
"$fibtree" bench --campaign "$campaign" --time-scale "$scale" --threads 1 --out "$work/whole" > "$work/whole.out" 2>&1

# Same runs (job, planner, run, seed) with the same outcome kinds, and the same solved counts.
/usr/bin/python3 - "$out/merged/runs.csv" "$work/whole/runs.csv" << 'PY'
import csv, sys
def load(path):
    with open(path, newline="") as f:
        return {r["job"]: (r["planner"], r["run"], r["seed"], r["solved"]) for r in csv.DictReader(f)}
merged, whole = load(sys.argv[1]), load(sys.argv[2])
if merged != whole:
    for job in sorted(set(merged) | set(whole), key=int):
        if merged.get(job) != whole.get(job):
            print(f"test-slurm: run {job}: merged {merged.get(job)} vs unsharded {whole.get(job)}", file=sys.stderr)
    sys.exit(1)
counts = {}
for planner, _, _, solved in whole.values():
    counts.setdefault(planner, [0, 0])
    counts[planner][0] += int(solved)
    counts[planner][1] += 1
for planner, (s, n) in counts.items():
    print(f"test-slurm: {planner}: {s}/{n} solved in both")
PY
shards=$(ls -d "$out"/shard-* | wc -l)
[ "$shards" -eq 4 ] || { echo "test-slurm: $shards shard folders, expected 4" >&2; exit 1; }
echo "test-slurm: passed in $(( $(date +%s) - t0 )) s (4 array tasks merged = one unsharded run)"
