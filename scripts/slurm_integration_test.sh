#!/usr/bin/env bash
# Integration test of the Slurm path, for real: installs Debian's slurm-wlm
# and munge if missing, starts munged, slurmctld and slurmd as a one-node
# cluster from a generated slurm.conf in a temporary folder, submits
# the job array `tethersim sweep --check` prints (scripts/slurm_sweep.sh, four
# tasks, throttled) with sbatch, merges the shards, and
# checks that results.csv equals a local sweep's (wall-clock columns aside).
# Stops the daemons it started, by their process ids. Prints "1 passed, 0 failed"
# or "0 passed, 1 failed".
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
bin="$root/build/tethersim"
[ -x "$bin" ] || { echo "build tethersim first (scripts/setup.sh)"; exit 1; }
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge >/dev/null
fi

tmp=$(mktemp -d /tmp/tethersim-slurm.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "slurm integration: $*"; for f in "$tmp"/*.log; do echo "== $f"; tail -n 20 "$f"; done; echo "0 passed, 1 failed"; exit 1; }

host=$(hostname -s)
mkdir -p "$tmp"/{state,spool,munge}
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 711 "$tmp/munge"; chmod 400 "$tmp/munge/munge.key"
/usr/sbin/munged --force --foreground --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.socket" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/seed" --log-file="$tmp/munged.log" \
  >"$tmp/munged.out.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do [ -S "$tmp/munge/munge.socket" ] && break; sleep 0.1; done
[ -S "$tmp/munge/munge.socket" ] || fail "munged did not start"

cat > "$tmp/slurm.conf" <<CONF
ClusterName=tethersim
SlurmctldHost=$host
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
SlurmctldPort=16817
SlurmdPort=16818
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
/usr/sbin/slurmctld -D -f "$SLURM_CONF" >"$tmp/slurmctld.out.log" 2>&1 &
pids+=($!)
/usr/sbin/slurmd -D -f "$SLURM_CONF" >"$tmp/slurmd.out.log" 2>&1 &
pids+=($!)
for _ in $(seq 150); do
  sinfo -h -o %t 2>/dev/null | grep -qE '^(idle|mix|alloc)' && break
  sleep 0.2
done
sinfo -h -o %t 2>/dev/null | grep -qE '^(idle|mix|alloc)' || fail "the node did not come up"

sweep="$tmp/sweep.yaml"
cat > "$sweep" <<YAML
name: slurm_check
set: ["duration_s=0.5"]
parameters:
  - key: block.mass_kg
    values: [0.1, 0.2, 0.3, 0.4]
  - key: tether.links
    values: [8, 12]
YAML
out="$tmp/out"
# The array as `sweep --check` prints it (4 shards, throttled), run to the end.
"$bin" sweep "$sweep" --check --shards 4 --out "$out" >"$tmp/check.log" 2>&1 || fail "sweep --check failed"
line=$(sed -n 's/^  Slurm: *//p' "$tmp/check.log")
case "$line" in sbatch\ --array=1-4%*) ;; *) fail "sweep --check printed no Slurm line for 4 shards: $line" ;; esac
eval "sbatch --wait --chdir='$root' --output='$tmp/job-%A_%a.log' ${line#sbatch }" >"$tmp/sbatch.log" 2>&1 || fail "sbatch failed"
for k in 1 2 3 4; do [ -f "$out/shard_$k/results.csv" ] || fail "array task $k wrote no results.csv"; done
"$bin" sweep-merge "$out"/shard_* --out "$out/merged" 2>>"$tmp/sbatch.log" || fail "merge failed"
"$bin" sweep "$sweep" --out "$tmp/local" 2>>"$tmp/sbatch.log" || fail "local sweep failed"
strip() { python3 -c 'import csv,sys
rows=list(csv.reader(open(sys.argv[1])))
drop=[i for i,c in enumerate(rows[0]) if c in ("wall_s","real_time_factor")]
for r in rows: print(",".join(v for i,v in enumerate(r) if i not in drop))' "$1"; }
if [ "$(strip "$out/merged/results.csv")" != "$(strip "$tmp/local/results.csv")" ]; then
  diff <(strip "$out/merged/results.csv") <(strip "$tmp/local/results.csv") || true
  fail "the merged results.csv differs from the local sweep's"
fi
rows=$(($(wc -l <"$out/merged/results.csv") - 1))
[ "$rows" -eq 8 ] || fail "expected 8 rows, got $rows"
echo "slurm integration: 4 array tasks from sweep --check's line, $rows runs merged, identical to the local sweep"
echo "1 passed, 0 failed"
