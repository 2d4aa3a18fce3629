#!/bin/bash
# The merge of a job array's shards (bench-array.sbatch) into DTA_OUT/merged, queued by
# submit-array.sh to start once every task has ended well (--dependency=afterok:ARRAY_JOB).
# Needs DTA_SHARDS, the array's number of tasks; the same DTA and DTA_OUT as the array.
#SBATCH --job-name=dta-merge
#SBATCH --ntasks=1
#SBATCH --output=dta-merge-%j.out
set -euo pipefail

dta="${DTA:-dta}"
out="${DTA_OUT:-bench-study}"
count="${DTA_SHARDS:?bench-merge.sbatch: set DTA_SHARDS to the number of shards}"
shards=()
for ((i = 0; i < count; ++i)); do
  dir="$out/shard-$i-of-$count"
  if ! [ -f "$dir/runs.csv" ]; then
    echo "bench-merge.sbatch: $dir/runs.csv is missing: shard $i of $count has not finished (rerun its task)" >&2
    exit 1
  fi
  shards+=("$dir")
done
exec "$dta" merge "${shards[@]}" --out "$out/merged" --quiet
