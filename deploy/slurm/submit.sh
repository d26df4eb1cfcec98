#!/usr/bin/env bash
# Submits one dataset as a Slurm array of SHARDS shards and a merge that runs when they have all
# ended, from the directory the data goes under (DATA defaults to ./datasets/NAME):
#
#   deploy/slurm/submit.sh                                # the preshape map, grid standard, 4400
#   MAP=approach SEED=2027 deploy/slurm/submit.sh         # the approach map's design
#   deploy/slurm/submit.sh --array=3                      # shard 3 again (and the merge again)
#   DIMENSION=3 PRESET=fast SAMPLES=1800 SEED=2027 deploy/slurm/submit.sh   # the 3D preshape map
#
# Settings (environment): MAP (preshape), METHOD (grid), PRESET (standard), SAMPLES (4400), SEED
# (2026), SHARDS (8), CPUS per shard (2), DIMENSION (2; 3 for a 3D design) and HAND (five_finger
# or pinch, 3D only), DATA, PRESHAPE (the binary, `preshape` on PATH), and
# any sbatch options after the script's name (--partition=..., --array=...). Logs go to ./logs.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
export MAP=${MAP:-preshape} METHOD=${METHOD:-grid} PRESET=${PRESET:-standard}
export SAMPLES=${SAMPLES:-4400} SEED=${SEED:-2026} SHARDS=${SHARDS:-8}
export DIMENSION=${DIMENSION:-2} HAND=${HAND:-five_finger}
if [ "$DIMENSION" = 3 ]; then
  export DATA=${DATA:-$PWD/datasets/${MAP}3d-${HAND//_/-}-$PRESET-$SAMPLES}
else
  export DATA=${DATA:-$PWD/datasets/$MAP-$METHOD-$PRESET-$SAMPLES}
fi
CPUS=${CPUS:-2}
array="--array=0-$((SHARDS - 1))"
extra=()
for a in "$@"; do
  case "$a" in
    --array=*) array=$a ;;
    *) extra+=("$a") ;;
  esac
done
# A shard asking for more CPUs than any node has would stay pending for ever, with no message
# beyond (PartitionConfig): refuse it here instead.
largest=$(sinfo -h -o %c 2>/dev/null | tr -d '+' | sort -n | tail -1 || true)
if [ -n "$largest" ] && [ "$CPUS" -gt "$largest" ]; then
  echo "CPUS=$CPUS, but the largest node has $largest CPUs: set CPUS=$largest or less" >&2
  exit 2
fi
mkdir -p logs
shards=$(sbatch --parsable --cpus-per-task="$CPUS" "$array" --export=ALL \
  --output="logs/%x-%A_%a.out" "${extra[@]}" "$here/generate.sbatch")
merge=$(sbatch --parsable --dependency="afterany:${shards%%;*}" --export=ALL \
  --output="logs/%x-%j.out" "${extra[@]}" "$here/merge.sbatch")
echo "shards: job ${shards%%;*} ($array of $SHARDS), merge: job ${merge%%;*} -> $DATA"
