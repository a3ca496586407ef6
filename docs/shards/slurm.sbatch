#!/bin/bash
# A Slurm job array rendering one scene in 8 shards, one per array task:
#
#   mkdir -p parts
#   job=$(sbatch --parsable docs/shards/slurm.sbatch)
#   sbatch --dependency=afterok:$job --wrap 'povrs merge -o scene.png parts/part-*.png'
#
# `--shard auto/8` takes the band from SLURM_ARRAY_TASK_ID (counted from the array's first
# index, SLURM_ARRAY_TASK_MIN), so the array may start at 0 or 1. The folder `parts` must be
# on a file system every node sees. Change the scene, size and options here; every task
# must use the same ones, or merge refuses the parts.
#SBATCH --job-name=povrs-shards
#SBATCH --array=1-8
#SBATCH --cpus-per-task=4
#SBATCH --output=parts/log-%a.txt
set -euo pipefail
povrs render scene.pov -W 1920 -H 1080 --antialias 0.3 \
    --threads "${SLURM_CPUS_PER_TASK:-1}" \
    --shard auto/8 -o "parts/part-${SLURM_ARRAY_TASK_ID}.png" -q
