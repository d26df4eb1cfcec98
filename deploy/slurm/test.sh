#!/usr/bin/env bash
# Runs deploy/slurm/ as written on a real Slurm and checks what it promises, in a scratch
# directory (default: a new temporary one):
#   1. submit.sh runs the shards and a merge that waits for them (logs/ made, method in the name);
#   2. a running shard requeued (scontrol requeue) resumes, and the merge waits for it;
#   3. a running shard cancelled lets the merge run (afterany) and fail naming the shard, and
#      resubmitting that shard alone (--array=I) finishes it and merges again;
#   4. the merged samples are byte for byte one process's, and the merged timing sums the shards'.
# Without a responding Slurm it installs Debian's slurm-wlm and munge when missing, starts a
# single-node cluster on this machine (munged, slurmctld, slurmd started by hand, with a
# throw-away configuration) and stops those daemons by their process ids at the end.
# Needs root for that, and a `preshape` binary (PRESHAPE=path, default target/release/preshape).
#   deploy/slurm/test.sh [SCRATCH_DIR]
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
export PRESHAPE=${PRESHAPE:-$repo/target/release/preshape}
scratch=${1:-$(mktemp -d)}
mkdir -p "$scratch" && cd "$scratch"
[ -x "$PRESHAPE" ] || { echo "no preshape binary at $PRESHAPE (cargo build --release)" >&2; exit 2; }

started=()
stop_daemons() {
  for pid in "${started[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${started[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
  done
  [ ${#started[@]} -eq 0 ] || echo "stopped the daemons this script started (${started[*]})"
}
trap stop_daemons EXIT
if ! sinfo -h >/dev/null 2>&1; then
  if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
    echo "installing Debian's slurm-wlm and munge"
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q slurm-wlm munge >/dev/null \
      || { apt-get update -q >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y -q slurm-wlm munge >/dev/null; }
  fi
  host=$(hostname -s)
  cpus=$(nproc)
  conf=$scratch/slurm-conf
  mkdir -p "$conf" "$scratch/spool/d" "$scratch/spool/ctld" /run/munge
  cat > "$conf/slurm.conf" <<CONF
ClusterName=preshape-test
SlurmctldHost=$host
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
ReturnToService=2
SlurmctldPidFile=$scratch/spool/slurmctld.pid
SlurmdPidFile=$scratch/spool/slurmd.pid
SlurmdSpoolDir=$scratch/spool/d
StateSaveLocation=$scratch/spool/ctld
SlurmUser=root
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmctldLogFile=$scratch/spool/slurmctld.log
SlurmdLogFile=$scratch/spool/slurmd.log
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$conf/slurm.conf
  [ -f /etc/munge/munge.key ] || /usr/sbin/mungekey --create 2>/dev/null || true
  # Each daemon forks into the background; its process id is the one its pid file names.
  started_from() {
    for _ in $(seq 50); do [ -s "$1" ] && break; sleep 0.2; done
    [ -s "$1" ] || { echo "no pid file $1" >&2; exit 1; }
    started+=("$(cat "$1")")
  }
  if ! pgrep -x munged >/dev/null; then
    /usr/sbin/munged --force --pid-file="$scratch/spool/munged.pid"
    started_from "$scratch/spool/munged.pid"
  fi
  /usr/sbin/slurmctld; started_from "$scratch/spool/slurmctld.pid"
  /usr/sbin/slurmd; started_from "$scratch/spool/slurmd.pid"
  for _ in $(seq 30); do sinfo -h -o %T 2>/dev/null | grep -q idle && break; sleep 1; done
  sinfo -h -o %T | grep -q idle || { echo "the single-node cluster did not come up" >&2; exit 1; }
  echo "started a single-node Slurm ($(sinfo -V)) on $host, $cpus CPUs"
fi
export MAP=approach PRESET=fast SAMPLES=${SAMPLES:-300} SHARDS=2 CPUS=1
fail() { echo "FAIL: $*" >&2; exit 1; }
wait_for() { while squeue -h -j "$1" 2>/dev/null | grep -q .; do sleep 2; done; }
# submit.sh with these arguments; sets $shards and $merge to the two job ids.
submit() {
  local out
  out=$("$repo/deploy/slurm/submit.sh" "$@")
  echo "$out"
  shards=$(echo "$out" | sed -n 's/^shards: job \([0-9]*\).*/\1/p')
  merge=$(echo "$out" | sed -n 's/.*merge: job \([0-9]*\).*/\1/p')
}
# Stops shard 1 with `$1` (scontrol requeue, scancel) once it has written a few samples.
stop_shard_1() {
  until [ -s "$DATA/shards/1/samples.jsonl" ]; do sleep 1; done
  sleep 3
  $1 "${shards}_1"
  wait_for "$shards"; wait_for "$merge"
}

# 2. Requeue shard 1 while it runs: it resumes, the merge waits for it and succeeds.
export SEED=8
data=$PWD/datasets/$MAP-grid-$PRESET-$SAMPLES-requeue
export DATA=$data
submit
stop_shard_1 "scontrol requeue"
grep -q "merged 2 shards: $SAMPLES samples" "logs/preshape-merge-$merge.out" \
  || fail "the merge after a requeued shard: $(cat "logs/preshape-merge-$merge.out")"
echo "ok: a requeued shard resumed and the merge waited for it"

# 3. Cancel shard 1 while it runs: the merge runs, fails naming it; resubmitted, it merges.
export SEED=7
data=$PWD/datasets/$MAP-grid-$PRESET-$SAMPLES
export DATA=$data
submit
stop_shard_1 scancel
grep -q "shards/1: the dataset is incomplete" "logs/preshape-merge-$merge.out" \
  || fail "the merge after a cancelled shard did not name it: $(cat "logs/preshape-merge-$merge.out")"
echo "ok: the merge ran after the cancelled shard and named it"

submit --array=1
wait_for "$shards"; wait_for "$merge"
grep -q "merged 2 shards: $SAMPLES samples" "logs/preshape-merge-$merge.out" \
  || fail "the merge after the resubmitted shard: $(cat "logs/preshape-merge-$merge.out")"
echo "ok: shard 1 resumed and the dataset merged"

# 4. One process, the same design: the merged file is byte for byte its file.
"$PRESHAPE" generate --map $MAP --samples $SAMPLES --seed $SEED --method grid --preset $PRESET \
  --out one-process > /dev/null 2>&1
cmp -s one-process/samples.jsonl "$data/samples.jsonl" || fail "merged samples differ from one process's"
echo "ok: the merged samples are byte for byte one process's"
python3 - "$data" <<'PY' || fail "merged timing"
import json, sys
d = sys.argv[1]
m = json.load(open(f"{d}/manifest.json"))
parts = [json.load(open(f"{d}/shards/{i}/manifest.json"))["timing"] for i in (0, 1)]
wall = sum(p["wall_time_s"] for p in parts)
assert abs(m["timing"]["wall_time_s"] - wall) <= 1e-9 * wall, (m["timing"], parts)
assert m["timing"]["simulated"] == sum(p["simulated"] for p in parts) > parts[0]["simulated"], m
print("ok: merged timing", m["timing"])
PY
echo "all checks passed in $scratch"
