#!/usr/bin/env bash
# Runs deploy/slurm/ as written against a running Slurm and checks what it promises, in a
# scratch directory (default: a new temporary one):
#   1. submit.sh runs the shards and a merge that waits for them (logs/ made, method in the name);
#   2. a shard cancelled while running lets the merge run (afterany) and fail naming the shard;
#   3. resubmitting that shard alone (--array=I) finishes it and merges again;
#   4. the merged samples are byte for byte one process's, and the merged timing counts every
#      shard's runs.
# Needs sbatch, squeue, scancel and a `preshape` binary (PRESHAPE=path, default target/release).
#   deploy/slurm/check-local.sh [SCRATCH_DIR]
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
export PRESHAPE=${PRESHAPE:-$repo/target/release/preshape}
scratch=${1:-$(mktemp -d)}
mkdir -p "$scratch" && cd "$scratch"
export MAP=approach SEED=7 PRESET=fast SAMPLES=${SAMPLES:-300} SHARDS=2 CPUS=1
data=$PWD/datasets/$MAP-grid-$PRESET-$SAMPLES
fail() { echo "FAIL: $*" >&2; exit 1; }
wait_for() { while squeue -h -j "$1" 2>/dev/null | grep -q .; do sleep 2; done; }

out=$("$repo/deploy/slurm/submit.sh")
echo "$out"
shards=$(echo "$out" | sed -n 's/^shards: job \([0-9]*\).*/\1/p')
merge=$(echo "$out" | sed -n 's/.*merge: job \([0-9]*\).*/\1/p')
# Cancel shard 1 once it has written a few samples.
until [ -s "$data/shards/1/samples.jsonl" ]; do sleep 1; done
sleep 3
scancel "${shards}_1"
wait_for "$shards"; wait_for "$merge"
grep -q "shards/1: the dataset is incomplete" "logs/preshape-merge-$merge.out" \
  || fail "the merge after a cancelled shard did not name it: $(cat "logs/preshape-merge-$merge.out")"
echo "ok: the merge ran after the cancelled shard and named it"

out=$("$repo/deploy/slurm/submit.sh" --array=1)
echo "$out"
shards=$(echo "$out" | sed -n 's/^shards: job \([0-9]*\).*/\1/p')
merge=$(echo "$out" | sed -n 's/.*merge: job \([0-9]*\).*/\1/p')
wait_for "$shards"; wait_for "$merge"
grep -q "merged 2 shards: $SAMPLES samples" "logs/preshape-merge-$merge.out" \
  || fail "the merge after the resubmitted shard: $(cat "logs/preshape-merge-$merge.out")"
echo "ok: shard 1 resumed and the dataset merged"

"$PRESHAPE" generate --map $MAP --samples $SAMPLES --seed $SEED --method grid --preset $PRESET \
  --out one-process > /dev/null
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
