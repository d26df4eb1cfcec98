#!/usr/bin/env bash
# Joins the shards of deploy/slurm/generate.sbatch (same MAP, METHOD, PRESET, SAMPLES, DIMENSION,
# HAND, DATA).
# Submit it with --dependency=afterany on the array (deploy/slurm/submit.sh does): it runs once
# every shard has ended, however they ended, and the merge itself refuses shards that do not
# cover the design exactly once, naming the first missing sample. (afterok never fires after a
# shard was cancelled and requeued, even when the requeued run completed it.)
#SBATCH --job-name=preshape-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
#SBATCH --output=preshape-merge-%j.out
set -euo pipefail

MAP=${MAP:-preshape}
METHOD=${METHOD:-grid}
PRESET=${PRESET:-standard}
SAMPLES=${SAMPLES:-4400}
DIMENSION=${DIMENSION:-2}
HAND=${HAND:-five_finger}
if [ "$DIMENSION" = 3 ]; then
  DATA=${DATA:-$PWD/datasets/${MAP}3d-${HAND//_/-}-$PRESET-$SAMPLES}
else
  DATA=${DATA:-$PWD/datasets/$MAP-$METHOD-$PRESET-$SAMPLES}
fi
PRESHAPE=${PRESHAPE:-preshape}

"$PRESHAPE" dataset merge "$DATA"/shards/* --out "$DATA"
"$PRESHAPE" dataset info "$DATA" > "$DATA/info.json"
