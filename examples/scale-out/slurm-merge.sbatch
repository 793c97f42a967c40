#!/bin/bash
# The merge after slurm-shards.sbatch: every part folder into the study's output folder and its report
# (exit code 2 when a part is missing, duplicate, from another study or damaged; docs/scale-out.md).
#
#   sbatch --dependency=afterok:$parts slurm-merge.sbatch /shared/parts/cell-a /shared/reports/cell-a
#SBATCH --job-name=wearplace-merge
#SBATCH --cpus-per-task=8
#SBATCH --mem=4G
#SBATCH --time=00:30:00
set -euo pipefail
parts=${1:?usage: slurm-merge.sbatch PARTS_DIR OUT_DIR}
out=${2:?usage: slurm-merge.sbatch PARTS_DIR OUT_DIR}
exec "${WEARPLACE:-wearplace}" merge "$parts"/* --out "$out" --threads "${SLURM_CPUS_PER_TASK:-0}" --quiet
