#!/bin/bash
# Submits an mmmsim batch to Slurm as an array of N shards and the merge job after it.
#   scripts/slurm/submit.sh [--wait] N OUT COMMAND (--list L | --dir D) [command options] [-- sbatch options]
# e.g. scripts/slurm/submit.sh 16 out/kit check --dir /data/kit-ml --from mmm -- --cpus-per-task=2 --time=1:00:00
# Prints the array and merge job ids; with --wait returns when the merge is done (its exit code).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
wait_flag=()
if [[ "${1:-}" == --wait ]]; then wait_flag=(--wait); shift; fi
n="${1:?usage: submit.sh [--wait] N OUT COMMAND (--list L | --dir D) [options] [-- sbatch options]}"
out="$2"; command="$3"; shift 3
batch_args=() sbatch_args=()
while (($#)); do
  if [[ "$1" == -- ]]; then shift; sbatch_args=("$@"); break; fi
  batch_args+=("$1"); shift
done
mkdir -p "$out"
# Tasks run in this folder (relative paths stay valid); their logs go to OUT/slurm-*.out.
array_id=$(sbatch --parsable --array="0-$((n - 1))" --output="$out/slurm-%A_%a.out" "${sbatch_args[@]}" \
  "$here/batch_array.sbatch" "$command" "${batch_args[@]}" --out "$out")
array_id="${array_id%%;*}"
echo "array job $array_id ($n tasks)"
merge_id=$(sbatch --parsable "${wait_flag[@]}" --dependency="afterany:$array_id" --output="$out/slurm-merge-%j.out" \
  "$here/merge.sbatch" "$out")
echo "merge job ${merge_id%%;*}"
