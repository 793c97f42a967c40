#!/bin/bash
# A wearplace study split over a Slurm job array: each array task searches one shard of the candidates
# and writes a part folder; a dependent job (slurm-merge.sbatch) puts the parts together into the
# study's output folder, the same bytes a single run writes (docs/scale-out.md). No MPI needed.
#
#   parts=$(sbatch --parsable --array=0-15 slurm-shards.sbatch /shared/cell-a/study.yaml /shared/parts/cell-a)
#   sbatch --dependency=afterok:$parts slurm-merge.sbatch /shared/parts/cell-a /shared/reports/cell-a
#
# The array's indices must be 0 to N-1 (N shards); every task must see the study and its files at the
# same path, and the parts folder must be shared with the merge job.
#SBATCH --job-name=wearplace-shard
#SBATCH --cpus-per-task=8
#SBATCH --mem=4G
#SBATCH --time=02:00:00
set -euo pipefail
study=${1:?usage: slurm-shards.sbatch STUDY.yaml PARTS_DIR}
parts=${2:?usage: slurm-shards.sbatch STUDY.yaml PARTS_DIR}
i=${SLURM_ARRAY_TASK_ID:?submit as an array job: sbatch --array=0-N-1}
n=${SLURM_ARRAY_TASK_COUNT:?submit as an array job: sbatch --array=0-N-1}
mkdir -p "$parts"
exec "${WEARPLACE:-wearplace}" run "$study" --shard "$i/$n" --out "$parts/$i" --threads "${SLURM_CPUS_PER_TASK:-0}" --quiet
