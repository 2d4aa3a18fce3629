#!/bin/bash
# One shard of a `dta bench` study per task of a Slurm job array (docs/reliability.md#slurm).
# Submit with submit-array.sh, which also queues the merge; or by hand:
#   sbatch --array=0-7 bench-array.sbatch
# Settings (environment, passed on by sbatch): DTA the program (default: dta on the PATH),
# DTA_BENCH the suite and flags (default: comparison), DTA_OUT the study's folder (default:
# bench-study); shard i of N goes to DTA_OUT/shard-i-of-N, which a rerun of the task resumes.
#SBATCH --job-name=dta-bench
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=2
#SBATCH --output=dta-bench-%A_%a.out
set -euo pipefail

dta="${DTA:-dta}"
out="${DTA_OUT:-bench-study}"
read -r -a bench <<<"${DTA_BENCH:-comparison}"
: "${SLURM_ARRAY_TASK_ID:?bench-array.sbatch: not a task of a job array (submit with sbatch --array=0-N)}"
# the shard count: DTA_SHARDS (what submit-array.sh sets, so that one task resubmitted alone,
# sbatch --array=5 ..., is still shard 5 of them all), else the array's number of tasks, which
# is the shard count only for an array 0-(N-1) without gaps or steps
if [ -n "${DTA_SHARDS:-}" ]; then
  count="$DTA_SHARDS"
else
  count="${SLURM_ARRAY_TASK_COUNT:?bench-array.sbatch: SLURM_ARRAY_TASK_COUNT is not set}"
  if [ -n "${SLURM_ARRAY_TASK_MIN:-}" ] && [ -n "${SLURM_ARRAY_TASK_MAX:-}" ]; then
    if [ "$SLURM_ARRAY_TASK_MIN" -ne 0 ] || [ "$SLURM_ARRAY_TASK_MAX" -ne $((count - 1)) ]; then
      echo "bench-array.sbatch: the array must be 0-$((count - 1)) without gaps, got $SLURM_ARRAY_TASK_MIN-$SLURM_ARRAY_TASK_MAX for $count tasks (or set DTA_SHARDS)" >&2
      exit 2
    fi
  fi
fi
if [ "$SLURM_ARRAY_TASK_ID" -ge "$count" ]; then
  echo "bench-array.sbatch: task $SLURM_ARRAY_TASK_ID of a study of $count shards" >&2
  exit 2
fi
index="$SLURM_ARRAY_TASK_ID"
mkdir -p "$out"
exec "$dta" bench "${bench[@]}" --threads "${SLURM_CPUS_PER_TASK:-0}" --no-progress --quiet \
  --shard "$index/$count" --out "$out/shard-$index-of-$count"
