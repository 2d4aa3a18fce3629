#!/bin/bash
# The Slurm scripts of examples/slurm/ without Slurm (docs/reliability.md#slurm): the array
# script run once per task with the SLURM_* variables Slurm would set, the merge script (refusing
# an unfinished shard, then merging), submit-array.sh against a stand-in sbatch that records
# what it is asked, and the MPI script against a stand-in srun that starts the ranks with
# mpirun (that part only when mpirun and the MPI plugin are there). The merged and the MPI
# folders must hold the bytes of one process.
#
#   slurm_examples.sh DTA_BINARY EXAMPLES_DIR WORK_DIR [MPIRUN]
set -u
dta="$1"
examples="$2"
work="$3"
mpirun="${4:-}"
rm -rf "$work"
mkdir -p "$work/bin"
fail() {
  echo "slurm_examples: FAIL: $*" >&2
  exit 1
}
grid="comparison --count 2 --tasks 1,5 --robots 1,2"
finals="runs.csv aggregates.json tables.md bench.json"
# shellcheck disable=SC2086
"$dta" bench $grid --threads 2 --quiet --out "$work/ref" >/dev/null || fail "the reference run failed"
same_as_ref() {
  for f in $finals; do
    cmp -s "$work/ref/$f" "$1/$f" || fail "$1/$f differs from the one-process run's"
  done
}
export DTA="$dta" DTA_BENCH="$grid" DTA_OUT="$work/study"

# the array's tasks, one after the other as Slurm might run them; the merge before the last
task() { env SLURM_ARRAY_TASK_ID="$1" SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_MAX=2 \
  SLURM_CPUS_PER_TASK=1 bash "$examples/bench-array.sbatch"; }
task 0 >/dev/null || fail "array task 0 failed"
task 1 >/dev/null || fail "array task 1 failed"
if DTA_SHARDS=3 bash "$examples/bench-merge.sbatch" >"$work/early.out" 2>&1; then fail "the merge ran with shard 2 missing"; fi
grep -q "shard-2-of-3/runs.csv is missing: shard 2 of 3 has not finished" "$work/early.out" ||
  fail "the early merge did not name the missing shard: $(cat "$work/early.out")"
[ ! -e "$work/study/merged" ] || fail "the early merge wrote a folder"
task 2 >/dev/null || fail "array task 2 failed"
DTA_SHARDS=3 bash "$examples/bench-merge.sbatch" >/dev/null || fail "the merge failed"
same_as_ref "$work/study/merged"
echo "slurm_examples: 3 array tasks merged: the bytes of one process"

# an array with a step cannot be the shards of one study
if env SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_MAX=4 \
  bash "$examples/bench-array.sbatch" >"$work/step.out" 2>&1; then fail "an array 0-4 of 3 tasks ran"; fi
grep -q "the array must be 0-2 without gaps, got 0-4 for 3 tasks" "$work/step.out" || fail "$(cat "$work/step.out")"
# one task resubmitted alone (an array of 1) is still its shard of DTA_SHARDS: it resumes it
env DTA_SHARDS=3 SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_COUNT=1 SLURM_ARRAY_TASK_MIN=2 SLURM_ARRAY_TASK_MAX=2 \
  bash "$examples/bench-array.sbatch" >"$work/again.out" 2>&1 || fail "task 2 alone failed: $(cat "$work/again.out")"
grep -q "(0 run now, 40 resumed) .*outputs in $work/study/shard-2-of-3" "$work/again.out" || fail "$(cat "$work/again.out")"
if env DTA_SHARDS=3 SLURM_ARRAY_TASK_ID=3 bash "$examples/bench-array.sbatch" >"$work/past.out" 2>&1; then
  fail "task 3 of 3 shards ran"
fi
grep -q "task 3 of a study of 3 shards" "$work/past.out" || fail "$(cat "$work/past.out")"
if bash "$examples/bench-array.sbatch" >"$work/noarray.out" 2>&1; then fail "the array script ran outside an array"; fi
grep -q "not a task of a job array" "$work/noarray.out" || fail "$(cat "$work/noarray.out")"

# submit-array.sh: the array, then the merge depending on it, with the shard count passed on
cat >"$work/bin/sbatch" <<'FAKE'
#!/bin/bash
n=$(($(cat "$FAKE_LOG" 2>/dev/null | wc -l) + 1))
echo "call $n: DTA_SHARDS=${DTA_SHARDS:-} $*" >>"$FAKE_LOG"
echo "$((1000 + n));cluster"
FAKE
chmod +x "$work/bin/sbatch"
said=$(PATH="$work/bin:$PATH" FAKE_LOG="$work/sbatch.log" bash "$examples/submit-array.sh" 3) || fail "submit-array.sh failed"
[ "$said" = "array job 1001 (3 shards), merge job 1002" ] || fail "submit-array.sh said: $said"
grep -q "^call 1: DTA_SHARDS=3 --parsable --export=ALL --array=0-2 $examples/bench-array.sbatch$" "$work/sbatch.log" ||
  fail "the array was submitted as: $(cat "$work/sbatch.log")"
grep -q "^call 2: DTA_SHARDS=3 --parsable --export=ALL --dependency=afterok:1001 $examples/bench-merge.sbatch$" "$work/sbatch.log" ||
  fail "the merge was submitted as: $(cat "$work/sbatch.log")"
if PATH="$work/bin:$PATH" FAKE_LOG="$work/sbatch2.log" bash "$examples/submit-array.sh" x >/dev/null 2>&1; then
  fail "submit-array.sh took x shards"
fi
[ ! -e "$work/sbatch2.log" ] || fail "submit-array.sh called sbatch with a bad shard count"
echo "slurm_examples: submit-array.sh queues the array and its dependent merge"

# the MPI job: srun starts the ranks (here mpirun does, as srun --mpi=pmix would)
if [ -z "$mpirun" ] || ! [ -x "$mpirun" ] || ! [ -e "$(dirname "$dta")/libdta_mpi.so" ]; then
  echo "slurm_examples: the MPI job is not run: no mpirun, or dta built without MPI"
  echo "slurm_examples: PASS"
  exit 0
fi
cat >"$work/bin/srun" <<FAKE
#!/bin/bash
echo "srun \$*" >"\$FAKE_LOG"
[ "\$1" = "--mpi=pmix" ] || { echo "srun stand-in: expected --mpi=pmix first, got \$1" >&2; exit 2; }
shift
OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 exec "$mpirun" --allow-run-as-root --oversubscribe -n "\$SLURM_NTASKS" "\$@"
FAKE
chmod +x "$work/bin/srun"
PATH="$work/bin:$PATH" FAKE_LOG="$work/srun.log" SLURM_NTASKS=3 SLURM_CPUS_PER_TASK=1 DTA_OUT="$work/mpi" \
  bash "$examples/bench-mpi.sbatch" >"$work/mpi.out" 2>&1 || fail "the MPI job failed: $(cat "$work/mpi.out")"
grep -q "on 3 MPI ranks x 1 threads" "$work/mpi.out" || fail "the MPI job did not run on 3 ranks: $(cat "$work/mpi.out")"
same_as_ref "$work/mpi"
echo "slurm_examples: the MPI job of 3 ranks: the bytes of one process"
echo "slurm_examples: PASS"
