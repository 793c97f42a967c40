#!/bin/bash
# A wearplace study over the nodes of one Slurm allocation with Open MPI: one rank per node, each with
# its node's cores as threads; rank 0 hands out the candidates and alone writes the output folder
# (docs/scale-out.md).
#
#   sbatch slurm-mpi.sbatch /shared/cell-a/study.yaml /shared/reports/cell-a
#SBATCH --job-name=wearplace-mpi
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --mem=8G
#SBATCH --time=01:00:00
set -euo pipefail
study=${1:?usage: slurm-mpi.sbatch STUDY.yaml OUT_DIR}
out=${2:?usage: slurm-mpi.sbatch STUDY.yaml OUT_DIR}
# Open MPI's mpirun takes the nodes and tasks from the allocation
exec mpirun --map-by ppr:1:node --bind-to none "${WEARPLACE:-wearplace}" run "$study" --out "$out" --threads "${SLURM_CPUS_PER_TASK:-0}" --quiet
