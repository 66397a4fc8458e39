#!/bin/bash
# Submits a seeksim dataset as a Slurm job array of TASKS shards plus a merge job that runs after
# all of them succeed. Prints the two job ids. With --wait, returns when the merge has finished
# (non-zero if any job failed).
#   scenarios/datasets/slurm/submit_generate.sh [--wait] SEEKSIM SCENARIO FRAMES OUT TASKS [generate options...]
set -euo pipefail
wait_flag=()
if [[ "${1:-}" == "--wait" ]]; then wait_flag=(--wait); shift; fi
if (($# < 5)); then
  echo "usage: $0 [--wait] SEEKSIM SCENARIO FRAMES OUT TASKS [generate options...]" >&2
  exit 2
fi
seeksim=$(readlink -f "$1") scenario=$2 frames=$3 out=$4 tasks=$5
shift 5
here=$(dirname "$(readlink -f "$0")")
export SEEKSIM="$seeksim" SCENARIO="$scenario" FRAMES="$frames" OUT="$out" TASKS="$tasks" EXTRA_ARGS="$*"
array=$(sbatch --parsable --array=0-$((tasks - 1)) --export=ALL "$here/generate_array.sbatch")
echo "array job $array: $tasks shards of $frames frames of $scenario into $out.shards/"
merge=$(sbatch --parsable "${wait_flag[@]}" --dependency=afterok:"$array" --kill-on-invalid-dep=yes --export=ALL \
  "$here/merge.sbatch")
echo "merge job $merge: into $out"
