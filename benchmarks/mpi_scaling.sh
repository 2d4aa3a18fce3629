#!/bin/bash
# Runs per second of `dta bench` over MPI ranks, and rank 0's cost per chunk handed out
# (docs/performance.md#mpi-scaling). Prints a table; times are wall times of this machine, so
# compare the rows of one run with each other, not with another machine's.
#
#   benchmarks/mpi_scaling.sh [DTA_BINARY] [WORK_DIR]
# 1. the comparison suite at --count 10 (4,480 runs): one process on 1 and 2 threads, and jobs of
#    1 and 2 ranks;
# 2. tiny runs (1 task, 1 robot, 8,000 runs of a few microseconds each) on one process and on
#    jobs of 2 and 16 oversubscribed ranks: nearly all their time is start-up and handing out
#    chunks. Each job is timed twice: running, then again on its finished folder (start-up, the
#    plan and the outputs only); the difference over the chunks handed out is the cost of a
#    chunk, runs included, so an upper bound on rank 0's overhead per chunk.
set -euo pipefail
dta="${1:-build/app/dta}"
work="${2:-/tmp/dta-mpi-scaling}"
mpirun="$(command -v mpirun || true)"
[ -n "$mpirun" ] || { echo "mpi_scaling: mpirun not found (Debian: openmpi-bin)" >&2; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
rm -rf "$work"
mkdir -p "$work"

now() { date +%s.%N; }
# run NAME RANKS(0: no mpirun) ARGS...: prints "seconds chunks" of the command's wall time
run() {
  local name="$1" ranks="$2" t0 t1 chunks
  shift 2
  t0=$(now)
  if [ "$ranks" -eq 0 ]; then
    "$dta" bench "$@" --quiet --no-progress --out "$work/$name" >"$work/$name.out" 2>&1
  else
    "$mpirun" --allow-run-as-root --oversubscribe -n "$ranks" "$dta" bench "$@" --quiet --no-progress \
      --out "$work/$name" >"$work/$name.out" 2>&1
  fi
  t1=$(now)
  chunks=$(sed -n 's/.*(\([0-9]*\) chunks handed out).*/\1/p' "$work/$name.out")
  echo "$(echo "$t1 - $t0" | bc -l) ${chunks:-0}"
}
row() { printf "| %-34s | %6s | %8.2f | %8.0f | %6s |\n" "$1" "$2" "$3" "$(echo "$2 / $3" | bc -l)" "$4"; }

echo "| job | runs | wall s | runs/s | chunks |"
echo "|---|---:|---:|---:|---:|"
suite=(comparison --count 10)
runs=4480
read -r s c < <(run one-t1 0 "${suite[@]}" --threads 1); row "comparison, 1 process, 1 thread" $runs "$s" "$c"
read -r s c < <(run one-t2 0 "${suite[@]}" --threads 2); row "comparison, 1 process, 2 threads" $runs "$s" "$c"
read -r s c < <(run mpi-1 1 "${suite[@]}"); row "comparison, mpirun -n 1" $runs "$s" "$c"
read -r s c < <(run mpi-2 2 "${suite[@]}"); row "comparison, mpirun -n 2" $runs "$s" "$c"
for f in runs.csv aggregates.json tables.md; do
  cmp -s "$work/one-t1/$f" "$work/mpi-2/$f" || { echo "mpi_scaling: $f of 2 ranks differs" >&2; exit 1; }
done

tiny=(comparison --tasks 1 --robots 1 --count 500)
runs=8000
for ranks in 0 2 16; do
  name="tiny-$ranks"
  read -r s c < <(run "$name" "$ranks" "${tiny[@]}")
  read -r again _ < <(run "$name" "$ranks" "${tiny[@]}")  # everything resumed
  label="tiny, $([ "$ranks" -eq 0 ] && echo "1 process" || echo "$ranks ranks")"
  row "$label" $runs "$s" "$c"
  per_chunk=""
  if [ "$c" -gt 0 ]; then per_chunk=$(echo "($s - $again) * 1000 / $c" | bc -l); fi
  printf "|   %-32s |        | %8.2f |          | %s |\n" "same again, all resumed" "$again" \
    "${per_chunk:+$(printf '%.2f ms per chunk' "$per_chunk")}"
done
