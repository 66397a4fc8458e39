#!/bin/bash
# One shard of a seeksim dataset per Slurm array task: task I of N renders the frames i with
# i % N == I (seeksim generate --shard I/N). Submit with scenarios/datasets/slurm/submit_generate.sh, which
# also queues the merge; or by hand:
#   sbatch --array=0-3 --export=ALL,SEEKSIM=/path/to/seeksim,SCENARIO=st12_green_box,FRAMES=400,OUT=/shared/ds \
#       scenarios/datasets/slurm/generate_array.sbatch
# A task that dies (node lost, time limit) resumes where it stopped when resubmitted.
#SBATCH --job-name=seeksim-generate
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=seeksim-generate-%A_%a.log
set -euo pipefail
: "${SEEKSIM:?path to the seeksim program}" "${SCENARIO:?scenario name or file}" "${FRAMES:?frames}" "${OUT:?output directory}"
index=${SLURM_ARRAY_TASK_ID:?run as an array job}
count=${SLURM_ARRAY_TASK_COUNT:?run as an array job}
exec "$SEEKSIM" generate --scenario "$SCENARIO" --frames "$FRAMES" --out "$OUT.shards/$index" \
  --shard "$index/$count" ${EXTRA_ARGS:-} --quiet
