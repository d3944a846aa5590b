#!/bin/bash
# One shard of a mien experiment per Slurm array task. Submit with as many tasks as
# shards (any contiguous range works; mien counts from the array's minimum):
#
#     sbatch --array=1-8 --export=ALL,DESIGN=experiments/mouth-dampening.ron,OUT=/shared/run1 docs/experiment.sbatch
#
# mien reads SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT and
# runs the trials whose index i has i mod COUNT = ID - MIN. Every task writes into the
# same OUT on a shared filesystem; trials never collide. When all tasks are done, one
# plain run (the same command, no array) checks every trial and writes manifest.csv:
#
#     sbatch --dependency=afterok:<array job id> --export=ALL,DESIGN=…,OUT=… --wrap 'mien experiment "$DESIGN" --out "$OUT"'
#
# A task that failed or was pre-empted is simply resubmitted: complete trials are skipped.
#SBATCH --job-name=mien-experiment
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=mien-experiment-%A_%a.log
set -euo pipefail
: "${DESIGN:?set DESIGN to the design file}"
: "${OUT:?set OUT to the shared output folder}"
exec "${MIEN:-mien}" experiment "$DESIGN" --out "$OUT"
