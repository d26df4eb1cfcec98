#!/usr/bin/env bash
# One share of one dataset's design; run as an array whose task ids are the shard indices, with
# the design's shard count in SHARDS (the same for every submission of the dataset):
#
#   deploy/slurm/submit.sh                          # all shards, then the merge (see there)
#   SHARDS=8 sbatch --array=0-7 deploy/slurm/generate.sbatch
#   SHARDS=8 sbatch --array=3 deploy/slurm/generate.sbatch   # shard 3 again: it resumes
#
# Every shard computes the samples k with k mod SHARDS = I of the same seeded design, so the
# merge is byte for byte what one machine would have written. A shard that was killed, cancelled
# or requeued resumes where it stopped when it runs again (same SHARDS, same --out); a complete
# one simulates nothing and keeps its samples and timing.
#SBATCH --job-name=preshape-generate
#SBATCH --cpus-per-task=2
#SBATCH --time=04:00:00
#SBATCH --output=preshape-generate-%A_%a.out
set -euo pipefail

MAP=${MAP:-preshape}
METHOD=${METHOD:-grid}
PRESET=${PRESET:-standard}
SAMPLES=${SAMPLES:-4400}
SEED=${SEED:-2026}
# DIMENSION=3 makes a 3D design (a cube and a built-in HAND above it: five_finger or pinch).
DIMENSION=${DIMENSION:-2}
HAND=${HAND:-five_finger}
SHARDS=${SHARDS:?set SHARDS to the number of shards of the design (the array task ids are the shard indices)}
if [ "$DIMENSION" = 3 ]; then
  DATA=${DATA:-$PWD/datasets/${MAP}3d-${HAND//_/-}-$PRESET-$SAMPLES}
  volumetric=(--dimension 3 --hand "$HAND")
else
  DATA=${DATA:-$PWD/datasets/$MAP-$METHOD-$PRESET-$SAMPLES}
  volumetric=()
fi
SHARD=${SLURM_ARRAY_TASK_ID:?run as an array job: sbatch --array=I or I-J}
PRESHAPE=${PRESHAPE:-preshape}

if [ "$SHARD" -ge "$SHARDS" ]; then
  echo "array task $SHARD is not a shard of $SHARDS (ids 0-$((SHARDS - 1)))" >&2
  exit 2
fi
export RAYON_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
"$PRESHAPE" generate --map "$MAP" --samples "$SAMPLES" --seed "$SEED" --method "$METHOD" \
  --preset "$PRESET" --shard "$SHARD/$SHARDS" --out "$DATA/shards/$SHARD" "${volumetric[@]}"
