#!/bin/bash
# One task of an mmmsim batch as a Slurm array: task I of N runs shard I/N of the items.
#   sbatch --array=0-$((N-1)) [--cpus-per-task=K] batch_array.sbatch check --dir DB --out OUT [check options]
# Every task appends to its own OUT/results-I-of-N.jsonl and writes its items' reports; a rerun
# of the array (after a failure, a preemption, a time limit) skips what is done.
# MMMSIM: the mmmsim binary (default: mmmsim on PATH).
#SBATCH --job-name=mmmsim-batch
#SBATCH --output=mmmsim-batch-%A_%a.out
set -euo pipefail
: "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=0-(N-1)}"
: "${SLURM_ARRAY_TASK_COUNT:?submit with sbatch --array=0-(N-1)}"
exec "${MMMSIM:-mmmsim}" batch "$@" --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --progress none
