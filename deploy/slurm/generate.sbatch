#!/usr/bin/env bash
# One dataset in N shards as a Slurm array, then a merge that waits for all of them:
#
#   sbatch --array=0-15 deploy/slurm/generate.sbatch          # the shards
#   sbatch --dependency=afterok:<array job id> deploy/slurm/merge.sbatch
#
# Every shard computes the samples k with k mod N = I of the same seeded design, so the merge
# is byte for byte what one machine would have written. A shard killed by the scheduler
# resumes where it stopped when resubmitted (same command, same --out).
#SBATCH --job-name=preshape-generate
#SBATCH --cpus-per-task=8
#SBATCH --time=04:00:00
#SBATCH --output=logs/generate-%A_%a.out
set -euo pipefail

MAP=${MAP:-preshape}
SAMPLES=${SAMPLES:-20000}
SEED=${SEED:-2026}
PRESET=${PRESET:-fast}
SHARDS=${SLURM_ARRAY_TASK_COUNT:?run as an array job}
DATA=${DATA:-$PWD/datasets/$MAP-$PRESET-$SAMPLES}

export RAYON_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
preshape generate --map "$MAP" --samples "$SAMPLES" --seed "$SEED" --preset "$PRESET" \
  --shard "$SLURM_ARRAY_TASK_ID/$SHARDS" --out "$DATA/shards/$SLURM_ARRAY_TASK_ID"
