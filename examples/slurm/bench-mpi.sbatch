#!/bin/bash
# One `dta bench` study over the ranks of one MPI job: srun starts a dta per task, rank 0 hands
# out the work and writes DTA_OUT as one process would (docs/model.md#distributed-runs).
#   DTA_BENCH="comparison --count 50" DTA_OUT=$SCRATCH/study sbatch --ntasks=64 bench-mpi.sbatch
# Resubmitting the same job (any --ntasks) resumes the folder. dta must be built with MPI
# (libdta_mpi.so next to it), and srun's MPI plugin must match Open MPI's (--mpi=pmix here).
#SBATCH --job-name=dta-bench-mpi
#SBATCH --ntasks=8
#SBATCH --cpus-per-task=1
#SBATCH --output=dta-bench-mpi-%j.out
set -euo pipefail

dta="${DTA:-dta}"
out="${DTA_OUT:-bench-study}"
read -r -a bench <<<"${DTA_BENCH:-comparison}"
exec srun --mpi="${DTA_SRUN_MPI:-pmix}" "$dta" bench "${bench[@]}" --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --no-progress --out "$out"
