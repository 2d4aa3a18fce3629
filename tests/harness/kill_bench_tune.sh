#!/bin/bash
# Crash safety of `dta bench` and `dta tune`: each is killed with SIGKILL at random moments
# (50 times by default), restarted with the same command each time, and must end with exactly
# the bytes of an uninterrupted run (no row lost, none duplicated, none torn). After every kill,
# every final output file that exists must already be complete (equal to the uninterrupted
# run's): final files are written to a temporary name and renamed.
#   kill_bench_tune.sh DTA_BINARY WORK_DIR [KILLS]
set -u
dta="$1"
work="$2"
kills_wanted="${3:-50}"
rm -rf "$work"
mkdir -p "$work"
RANDOM=2718  # fixed kill times, so a failure can be replayed
status=0
now() { date +%s%N; }
secs() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.3f", (b - a) / 1e9 }'; }

# the tune log without its two clock columns (seconds, check): the only fields that differ
strip_times() { awk -F, -v OFS=, '{ NF -= 2; print }' "$1"; }

# kill_loop NAME LOG FINAL_FILES THREAD_CHOICES -- ARGS...
#   runs `dta ARGS --out DIR` uninterrupted into WORK/NAME-ref, then KILLS times into
#   WORK/NAME-killed with a SIGKILL after a random delay, then once more to the end; compares
#   the final files. LOG is the resumable log whose rows count progress; the threads flag is
#   taken in turn from THREAD_CHOICES (comma separated).
kill_loop() {
  local name="$1" log="$2" finals="$3" thread_choices="$4"
  shift 5
  local args=("$@")
  local ref="$work/$name-ref" dir="$work/$name-killed"
  IFS=, read -r -a threads <<< "$thread_choices"
  local t0
  t0=$(now)
  "$dta" "${args[@]}" --threads "${threads[0]}" --out "$ref" > "$work/$name-ref.out" 2>&1 ||
    { echo "FAIL: $name reference run failed"; cat "$work/$name-ref.out"; status=1; return; }
  local ref_secs
  ref_secs=$(secs "$t0")
  local total=$(($(wc -l < "$ref/$log") - 1))
  echo "$name: reference $total log rows in $ref_secs s"
  local landed=0 partial=0 torn=0 i=0
  t0=$(now)
  # until KILLS kills have hit a live process (a restart that finishes before its kill does
  # not count), at most 3 * KILLS tries
  while [ "$landed" -lt "$kills_wanted" ] && [ "$i" -lt $((3 * kills_wanted)) ]; do
    i=$((i + 1))
    local th=${threads[$((i % ${#threads[@]}))]}
    # a delay in [0.005, ref_secs) seconds: some kills land at start-up, some near the end
    local delay
    delay=$(awk -v r="$RANDOM" -v t="$ref_secs" 'BEGIN { printf "%.3f", 0.005 + r / 32768 * t }')
    "$dta" "${args[@]}" --threads "$th" --out "$dir" > /dev/null 2>&1 &
    local pid=$!
    sleep "$delay"
    if kill -9 "$pid" 2>/dev/null; then landed=$((landed + 1)); fi
    wait "$pid" 2>/dev/null
    local rows=0
    if [ -f "$dir/$log" ]; then rows=$(($(wc -l < "$dir/$log") - 1)); fi
    if [ "$rows" -gt 0 ] && [ "$rows" -lt "$total" ]; then partial=$((partial + 1)); fi
    # a final file, once visible, is whole
    local f
    for f in $finals; do
      if [ -f "$dir/$f" ] && ! cmp -s "$ref/$f" "$dir/$f"; then
        echo "FAIL: $name kill $i left a torn or wrong $f"
        torn=$((torn + 1))
      fi
    done
    # start over once finished, so that early kill points meet an empty folder again
    if [ -f "$dir/${finals%% *}" ]; then rm -rf "$dir"; fi
  done
  # the last restart runs to the end; its files must equal the uninterrupted run's
  "$dta" "${args[@]}" --threads "${threads[0]}" --out "$dir" > "$work/$name-final.out" 2>&1 ||
    { echo "FAIL: $name final run failed"; cat "$work/$name-final.out"; status=1; return; }
  local f
  for f in $finals; do
    if ! cmp "$ref/$f" "$dir/$f"; then echo "FAIL: $name: $f differs after the kills"; status=1; fi
  done
  # no temporary file of a killed writer is left (model/file_io's atomic write)
  local leftovers
  leftovers=$(find "$dir" -name '*.tmp[0-9]*' | head -5)
  if [ -n "$leftovers" ]; then echo "FAIL: $name: temporary files left after the kills: $leftovers"; status=1; fi
  # the tune log's rows, apart from their clock columns, are part of the result too (the bench
  # log's row order depends on the threads; its rows are runs.csv's)
  if [ "$name" = tune ] && ! cmp <(strip_times "$ref/$log") <(strip_times "$dir/$log"); then
    echo "FAIL: tune: $log differs after the kills"
    status=1
  fi
  [ "$torn" -eq 0 ] || status=1
  if [ "$landed" -lt "$kills_wanted" ] || [ "$partial" -lt $((kills_wanted / 5)) ]; then
    echo "FAIL: $name: too few kills landed mid-run ($landed of $kills_wanted in $i tries, $partial left a partial log)"
    status=1
  fi
  echo "$name: $landed kills of a live process in $i tries, $(secs "$t0") s ($partial left a partial log)"
}

start=$(now)
# a reduced comparison suite (4 allocators x 4 families x 7 task counts x 4 robot counts x 1),
# alternating 1 and 2 threads between restarts
kill_loop bench runs.log "runs.csv aggregates.json tables.md bench.json" 2,1 -- \
  bench comparison --scenarios-per-set 1 --seed 3 --quiet --no-progress
# a tiny tuning run (the command of tests/e2e/tune_cli_test.cc, a larger test pool)
kill_loop tune evaluations.csv "result.json report.md" 1 -- \
  tune --family ANY --tasks 10,25 --robots 2,5 --budget 24 --train 6 --validation 8 --test 60 \
  --candidates 2 --bootstrap 200 --seed 5
echo "total $(secs "$start") s"
[ $status -eq 0 ] && echo "PASS: bench and tune resumed after $kills_wanted kills each to the bytes of an uninterrupted run"
exit $status
