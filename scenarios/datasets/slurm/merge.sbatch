#!/bin/bash
# Joins the shard outputs of generate_array.sbatch into $OUT (queued after the array by
# submit_generate.sh with --dependency=afterok). The merged dataset is byte for byte the one a single
# `seeksim generate` process writes.
#SBATCH --job-name=seeksim-merge
#SBATCH --ntasks=1
#SBATCH --output=seeksim-merge-%j.log
set -euo pipefail
: "${SEEKSIM:?}" "${OUT:?}" "${TASKS:?number of array tasks}"
shards=()
for ((i = 0; i < TASKS; i++)); do shards+=("$OUT.shards/$i"); done
"$SEEKSIM" merge --out "$OUT" "${shards[@]}"
