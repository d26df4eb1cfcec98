#!/usr/bin/env bash
# Joins the shards of deploy/slurm/generate.sbatch (same MAP, SAMPLES, SEED, PRESET).
#SBATCH --job-name=preshape-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
#SBATCH --output=logs/merge-%j.out
set -euo pipefail

MAP=${MAP:-preshape}
SAMPLES=${SAMPLES:-20000}
PRESET=${PRESET:-fast}
DATA=${DATA:-$PWD/datasets/$MAP-$PRESET-$SAMPLES}

preshape dataset merge "$DATA"/shards/* --out "$DATA"
preshape dataset info "$DATA" > "$DATA/info.json"
