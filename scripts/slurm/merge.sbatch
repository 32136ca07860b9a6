#!/bin/bash
# The merge after an mmmsim batch array: OUT/summary.json and OUT/summary.html from every shard.
#   sbatch --dependency=afterany:ARRAY_JOB_ID merge.sbatch OUT
# afterany, not afterok: an array task that failed leaves its finished items in OUT, and the
# summary should show them (rerun the array to fill the rest; it skips what is done).
#SBATCH --job-name=mmmsim-merge
#SBATCH --output=mmmsim-merge-%j.out
set -euo pipefail
exec "${MMMSIM:-mmmsim}" batch merge "${1:?usage: merge.sbatch OUT}"
