#!/bin/bash
# A rank of an MPI `dta bench` job killed with SIGKILL (docs/model.md#distributed-runs): the job
# fails with a clear message and writes no output file, and the same command run again, with
# another number of ranks and then with none, resumes from runs.log and ends with the bytes of
# an uninterrupted one-process run.
#
#   mpi_kill_resume.sh DTA_BINARY MPIRUN WORK_DIR
# The kills are placed by progress (after so many rows in runs.log), not by time. Without
# mpirun the test is skipped (exit code 77, which CTest reports as skipped).
set -u
dta="$1"
mpirun="$2"
work="$3"
if [ -z "$mpirun" ] || ! [ -x "$mpirun" ]; then
  echo "mpi_kill_resume: SKIPPED: mpirun not found (Debian: openmpi-bin)"
  exit 77
fi
if ! [ -e "$(dirname "$dta")/libdta_mpi.so" ]; then
  echo "mpi_kill_resume: SKIPPED: dta was built without MPI (Debian: libopenmpi-dev)"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# big enough that a job on an idle machine is still running when the poll below sees its target
# (the log grows in chunks of up to 256 rows, and the victim search takes a while)
grid=(bench comparison --count 12 --quiet --no-progress)
finals="runs.csv aggregates.json tables.md bench.json"

fail() {
  echo "mpi_kill_resume: FAIL: $*" >&2
  exit 1
}
rows_of() { echo $(($(wc -l <"$1") - 1)); }

"$dta" "${grid[@]}" --threads 2 --out "$work/ref" >"$work/ref.out" 2>&1 || fail "the reference run failed"
total=$(rows_of "$work/ref/runs.log")

# kill_a_rank OUT RANKS VICTIM ROWS: a job of RANKS ranks on OUT; once its log holds ROWS rows,
# rank VICTIM is killed with SIGKILL; the job must fail and write no output file
kill_a_rank() {
  local out="$1" ranks="$2" victim="$3" rows="$4" job pid victim_pid="" rc
  "$mpirun" --allow-run-as-root --oversubscribe -n "$ranks" "$dta" "${grid[@]}" --out "$out" \
    >"$out.stdout" 2>"$out.stderr" &
  job=$!
  for _ in $(seq 1 1200); do
    if [ -f "$out/runs.log" ] && [ "$(rows_of "$out/runs.log")" -ge "$rows" ]; then break; fi
    kill -0 "$job" 2>/dev/null || break
    sleep 0.05
  done
  for pid in $(pgrep -P "$job"); do
    if tr '\0' '\n' <"/proc/$pid/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$victim"; then victim_pid=$pid; fi
  done
  [ -n "$victim_pid" ] || fail "no rank $victim to kill in the job of $ranks ranks (it ended before $rows rows?)"
  kill -9 "$victim_pid"
  wait "$job"
  rc=$?
  [ "$rc" -ne 0 ] || fail "the job of $ranks ranks whose rank $victim was killed exited 0"
  grep -q "process rank $victim with PID .* exited on signal 9" "$out.stderr" ||
    fail "the launcher did not name the killed rank $victim: $(head -c 2000 "$out.stderr")"
  # rank 0 says how to resume when the launcher's SIGTERM reaches it before its SIGKILL; that
  # race is the launcher's, so the line is reported, not required
  if [ "$victim" -ne 0 ]; then
    if grep -q "dta: error: bench comparison: stopped by the MPI launcher (did a rank die?); the runs finished so far are in $out/runs.log" "$out.stderr"; then
      echo "mpi_kill_resume: rank 0 said how to resume"
    else
      echo "mpi_kill_resume: note: the launcher stopped rank 0 before it could say how to resume"
    fi
  fi
  for f in $finals; do
    [ ! -e "$out/$f" ] || fail "the failed job of $ranks ranks wrote $f"
  done
  echo "mpi_kill_resume: $ranks ranks, rank $victim killed after $(rows_of "$out/runs.log") of $total rows; exit $rc"
}

out="$work/job"
# the targets are fractions of what is left, so a fast machine's overshoot leaves room
kill_a_rank "$out" 3 1 $((total / 10))
# resumed by a job of another size, itself killed (rank 0 this time)
done_rows=$(rows_of "$out/runs.log")
kill_a_rank "$out" 2 0 $((done_rows + (total - done_rows) / 5))
# resumed by one process
"$dta" "${grid[@]}" --threads 2 --out "$out" >"$out.resume" 2>&1 || fail "the resume failed: $(cat "$out.resume")"
grep -q "resumed" "$out.resume" || fail "no summary line: $(cat "$out.resume")"
if grep -q "torn log lines" "$out.resume"; then fail "the killed jobs left torn lines: $(cat "$out.resume")"; fi
grep -q ", 0 resumed" "$out.resume" && fail "the resume found nothing done: $(cat "$out.resume")"
for f in $finals; do
  cmp -s "$work/ref/$f" "$out/$f" || fail "$f differs from the one-process run"
done
cmp -s <(sort "$work/ref/runs.log") <(sort "$out/runs.log") || fail "runs.log holds other rows than the one-process run's"
echo "mpi_kill_resume: resumed: $(cat "$out.resume")"
echo "mpi_kill_resume: PASS"
