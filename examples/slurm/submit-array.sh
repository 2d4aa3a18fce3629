#!/bin/bash
# Queues a `dta bench` study as a Slurm job array of SHARDS tasks and its merge as a job that
# waits for all of them (docs/reliability.md#slurm):
#   DTA_BENCH="comparison --count 50" DTA_OUT=$SCRATCH/study examples/slurm/submit-array.sh 16
# Prints the two job ids. The merged folder is DTA_OUT/merged.
set -euo pipefail

shards="${1:?usage: submit-array.sh SHARDS (the number of array tasks)}"
if ! [[ "$shards" =~ ^[1-9][0-9]*$ ]]; then
  echo "submit-array.sh: SHARDS must be a whole number >= 1, got '$shards'" >&2
  exit 2
fi
here="$(cd "$(dirname "$0")" && pwd)"
export DTA_SHARDS="$shards"
array=$(sbatch --parsable --export=ALL --array="0-$((shards - 1))" "$here/bench-array.sbatch")
array="${array%%;*}"  # --parsable: JOBID or JOBID;CLUSTER
merge=$(sbatch --parsable --export=ALL --dependency="afterok:$array" "$here/bench-merge.sbatch")
echo "array job $array ($shards shards), merge job ${merge%%;*}"
