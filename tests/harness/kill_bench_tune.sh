#!/bin/bash
# Crash safety of `dta bench` and `dta tune`: each is killed with SIGKILL (50 times by default),
# restarted with the same command each time, and must end with exactly the bytes of an
# uninterrupted run (no row lost, none duplicated, none torn). After every kill, every final
# output file that exists must already be complete (equal to the uninterrupted run's): final
# files are written to a temporary name and renamed.
#
# The kills are placed by progress, not by time, so that each lands where it was aimed however
# fast or loaded the machine is: the shim tests/harness/kill_at.cc, preloaded into dta, kills it
# at its (k+1)-th write to the append-only results log (runs.log, evaluations.csv), k drawn from
# the rows the restart still has to write, so after k more whole lines; half of these kills
# first write a part of that line, cut at a random byte inside it (a torn last line). One kill
# in five, and every kill once the log is complete, comes just before the rename of one of the
# final files instead; after such a kill on a complete log the next restart starts over from an
# empty folder. Every kill must land (the process must die of SIGKILL); the seed is fixed, so a
# failure replays.
#
#   kill_bench_tune.sh DTA_BINARY KILL_SHIM WORK_DIR [KILLS] [MODE]
# MODE check (default): the test above. MODE selftest: shows that the test can fail: its
# checker must see a duplicated row and a torn line in each compared file; faults planted in
# the log behind the program's back that a correct repair undoes (a duplicated row, a torn
# tail) must leave the test passing; and a planted faulty repair, one that keeps a torn row as
# if it were whole, must make it fail. KILLS kills per kill loop.
set -u
dta="$1"
shim="$2"
work="$3"
kills_wanted="${4:-50}"
mode="${5:-check}"
here="$(cd "$(dirname "$0")" && pwd)"
# shellcheck source=run_lib.sh
source "$here/run_lib.sh"
rm -rf "$work"
mkdir -p "$work"
RANDOM=2718  # fixed kill points, so a failure can be replayed
status=0
# AddressSanitizer insists on coming first among the loaded libraries; the shim comes first
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0"

bench_finals="runs.csv aggregates.json tables.md bench.json"
bench_args=(bench comparison --count 1 --seed 3 --quiet --no-progress)
tune_finals="result.json report.md"
tune_args=(tune --family ANY --tasks 10,25 --robots 2,5 --budget 24 --train 6 --validation 8 --test 60
  --candidates 2 --bootstrap 200 --seed 5)

# the tune log without its two clock columns (seconds, check): the only fields that differ
strip_times() { awk -F, -v OFS=, '{ NF -= 2; print }' "$1"; }
# the bench log: its header, then its rows sorted (their order depends on the threads)
sorted_rows() { head -n 1 "$1"; tail -n +2 "$1" | LC_ALL=C sort; }
# the log lines' checksum (sim/bench_results.cc fnv1a, hex64)
fnv() {
  local LC_ALL=C s="$1" h=$((0xcbf29ce484222325)) i c
  for ((i = 0; i < ${#s}; i++)); do
    printf -v c '%d' "'${s:i:1}"
    h=$(((h ^ c) * 0x100000001b3))
  done
  printf '%016x' "$h"
}

# compare_results NAME REF DIR LOG FINALS: whether DIR holds what the uninterrupted run left in
# REF: the same final files, the same log rows (each once, none torn) and no temporary file;
# prints each difference
compare_results() {
  local name="$1" ref="$2" dir="$3" log="$4" finals="$5" same=0 f
  for f in $finals; do
    if ! cmp -s "$ref/$f" "$dir/$f"; then
      echo "  $name: $f differs from the uninterrupted run's"
      same=1
    fi
  done
  if [ "$name" = tune ]; then
    # the tune log's rows, apart from their clock columns, are part of the result too
    if ! cmp -s <(strip_times "$ref/$log") <(strip_times "$dir/$log"); then
      echo "  tune: $log differs from the uninterrupted run's (clock columns aside)"
      same=1
    fi
  elif ! cmp -s <(sorted_rows "$ref/$log") <(sorted_rows "$dir/$log"); then
    echo "  $name: $log holds other rows than the uninterrupted run's"
    same=1
  fi
  # no temporary file of a killed writer is left (model/file_io's atomic write)
  local leftovers
  leftovers=$(find "$dir" -name '*.tmp[0-9]*' | head -5)
  if [ -n "$leftovers" ]; then
    echo "  $name: temporary files left after the kills: $leftovers"
    same=1
  fi
  return $same
}

# the self-test's step between a kill and the restart (LOG NAME), and whether a finished pass
# starts over from an empty folder
after_kill=:
start_over=1

# kill_loop NAME LOG FINAL_FILES THREAD_CHOICES -- ARGS...
#   runs `dta ARGS --out DIR` uninterrupted into WORK/NAME-ref (once), then KILLS times into
#   WORK/NAME-killed, each killed at a progress point, then once more to the end; compares the
#   results. LOG is the resumable log whose rows count progress; the threads flag is taken in
#   turn from THREAD_CHOICES (comma separated). Sets loop_failed to 1 on any failure.
kill_loop() {
  local name="$1" log="$2" finals="$3" thread_choices="$4"
  shift 5
  local args=("$@")
  local ref="$work/$name-ref" dir="$work/$name-killed"
  local threads
  IFS=, read -r -a threads <<< "$thread_choices"
  loop_failed=0
  rm -rf "$dir"
  if [ ! -d "$ref" ]; then
    if ! run_cmd "$name-ref" "$dta" "${args[@]}" --threads "${threads[0]}" --out "$ref"; then
      fail "$name: the reference run failed"
      loop_failed=1
      return
    fi
  fi
  local total=$(($(wc -l < "$ref/$log") - 1))
  local nfinals
  nfinals=$(wc -w <<< "$finals")
  local i=0 at_line=0 torn=0 at_rename=0 passes=0 kmin=-1 kmax=0
  while [ "$i" -lt "$kills_wanted" ]; do
    i=$((i + 1))
    local th=${threads[$((i % ${#threads[@]}))]}
    # the log writes the restart still makes: one per row it lacks (a torn tail is no row) and,
    # for tune, the header if there is none (bench writes its header with the rows it keeps)
    local lines=0
    if [ -f "$dir/$log" ]; then lines=$(wc -l < "$dir/$log"); fi
    local left=$((total - (lines > 0 ? lines - 1 : 0)))
    if [ "$name" = tune ] && [ "$lines" -eq 0 ]; then left=$((left + 1)); fi
    # one kill in five (and every kill once the log is complete) comes before a rename of a
    # final file instead, after the restart has written all the rows still missing: a kill
    # after k < left lines can never complete the log
    local point=()
    if [ "$left" -gt 0 ] && [ $((RANDOM % 5)) -ne 0 ]; then
      local k=$((RANDOM % left))
      point=(KILL_AT_WRITE="$log" KILL_AT_WRITE_AFTER="$k")
      if [ $((RANDOM % 2)) -eq 1 ]; then
        point+=(KILL_AT_TORN="$RANDOM")
        torn=$((torn + 1))
      fi
      at_line=$((at_line + 1))
      if [ "$kmin" -lt 0 ] || [ "$k" -lt "$kmin" ]; then kmin=$k; fi
      if [ "$k" -gt "$kmax" ]; then kmax=$k; fi
    else
      point=(KILL_AT_RENAME="${finals// /:}" KILL_AT_RENAME_AFTER="$((RANDOM % nfinals))")
      at_rename=$((at_rename + 1))
    fi
    run_cmd "$name-kill" env LD_PRELOAD="$shim" "${point[@]}" "$dta" "${args[@]}" --threads "$th" --out "$dir"
    if [ "$last_rc" -ne 137 ]; then
      fail "$name kill $i: dta was to die of SIGKILL at ${point[*]} (exit code 137)"
      loop_failed=1
      break
    fi
    # a final file, once visible, is whole
    local f
    for f in $finals; do
      if [ -f "$dir/$f" ] && ! cmp -s "$ref/$f" "$dir/$f"; then
        fail "$name kill $i left a torn or wrong $f"
        loop_failed=1
      fi
    done
    "$after_kill" "$dir/$log" "$name"
    # a pass through to the final files is over: start over, so that early kill points meet
    # an empty folder again
    if [ "$left" -eq 0 ] && [ "$start_over" -eq 1 ]; then
      rm -rf "$dir"
      passes=$((passes + 1))
    fi
  done
  # the last restart runs to the end; its results must equal the uninterrupted run's
  if ! run_cmd "$name-final" "$dta" "${args[@]}" --threads "${threads[0]}" --out "$dir"; then
    fail "$name: the final run failed"
    loop_failed=1
    return
  fi
  if ! compare_results "$name" "$ref" "$dir" "$log" "$finals"; then
    echo "FAIL: $name: the results after the kills differ from an uninterrupted run's"
    loop_failed=1
  fi
  echo "$name: $i kills: $at_line after k of the $total log rows (k in $kmin..$kmax, $torn with a torn line)," \
    "$at_rename before a final file's rename; $passes passes through to the final files"
}

# ---- the self-test's plants ----

# a copy of the first row (line 2) right after it; half of the first non-empty row at the end
plant_duplicate() { sed -i '2p' "$1"; }
plant_torn() {
  local row
  row=$(awk 'NR > 1 && length > 1 { print; exit }' "$1")
  printf '%s' "${row:0:$((${#row} / 2))}" >> "$1"
}

# what a correct repair undoes: a duplicated row and a torn tail, planted behind the program's
# back after a kill
plant_handled() {
  local log="$1"
  [ -f "$log" ] && [ "$(wc -l < "$log")" -ge 2 ] || return 0
  if [ -n "$(tail -c 1 "$log")" ]; then return 0; fi  # a torn tail is there already
  plant_duplicate "$log"
  plant_torn "$log"
}

# a faulty repair: the last whole row replaced by a torn copy (one digit short in a value:
# bench, its first metric of two or more digits, after the ten key columns of
# docs/model.md#result-schema; tune, its objective) that is kept as if it were
# whole, with a checksum that fits, so the program trusts it
plant_accept_torn() {
  local log="$1" name="$2"
  [ -f "$log" ] || return 0
  local n
  n=$(wc -l < "$log")
  [ "$n" -ge 2 ] || return 0
  local row
  row=$(sed -n "${n}p" "$log" | awk -F, -v OFS=, -v tune="$([ "$name" = tune ] && echo 1 || echo 0)" '{
    NF -= 1
    if (tune) { i = NF - 2; $i = substr($i, 1, length($i) - 1) }
    else for (i = 11; i <= NF; i++) if ($i ~ /[0-9][0-9]$/) { $i = substr($i, 1, length($i) - 1); break }
    print }')
  { head -n $((n - 1)) "$log"; printf '%s,%s\n' "$row" "$(fnv "$row")"; tail -n +$((n + 1)) "$log"; } > "$log.planted"
  mv "$log.planted" "$log"
}

# expect_detected WHAT NAME LOG FINALS FILE PLANT: the checker must report a copy of the
# reference results with PLANT applied to FILE
expect_detected() {
  local what="$1" name="$2" log="$3" finals="$4" file="$5" plant="$6"
  local copy="$work/$name-planted"
  rm -rf "$copy"
  cp -r "$work/$name-ref" "$copy"
  "$plant" "$copy/$file"
  if compare_results "$name" "$work/$name-ref" "$copy" "$log" "$finals" > "$work/planted.txt"; then
    echo "FAIL: self-test: the checker misses $what in $name's $file"
    status=1
  else
    echo "self-test: the checker sees $what in $name's $file: $(head -n 1 "$work/planted.txt" | sed 's/^ *//')"
  fi
}

start=$(date +%s)
if [ "$mode" = selftest ]; then
  # 1. faults a correct repair undoes: the test still passes
  after_kill=plant_handled
  kill_loop bench runs.log "$bench_finals" 2,1 -- "${bench_args[@]}"
  [ "$loop_failed" -eq 0 ] || { echo "FAIL: self-test: bench failed with a duplicated row and a torn tail planted"; status=1; }
  kill_loop tune evaluations.csv "$tune_finals" 1 -- "${tune_args[@]}"
  [ "$loop_failed" -eq 0 ] || { echo "FAIL: self-test: tune failed with a duplicated row and a torn tail planted"; status=1; }
  # 2. the checker sees a duplicated row and a torn line in every file it compares
  for f in runs.csv runs.log tables.md; do
    expect_detected "a duplicated row" bench runs.log "$bench_finals" "$f" plant_duplicate
    expect_detected "a torn last line" bench runs.log "$bench_finals" "$f" plant_torn
  done
  for f in evaluations.csv report.md result.json; do
    expect_detected "a duplicated row" tune evaluations.csv "$tune_finals" "$f" plant_duplicate
    expect_detected "a torn last line" tune evaluations.csv "$tune_finals" "$f" plant_torn
  done
  # 3. a faulty repair that keeps a torn row: the test must fail (kept to one pass, so that the
  # planted rows are not wiped by a fresh start)
  after_kill=plant_accept_torn
  start_over=0
  kept_status=$status
  echo "self-test: a repair that keeps a torn row; the FAIL lines of these two loops are expected"
  for name in bench tune; do
    if [ "$name" = bench ]; then
      kill_loop bench runs.log "$bench_finals" 2,1 -- "${bench_args[@]}"
    else
      kill_loop tune evaluations.csv "$tune_finals" 1 -- "${tune_args[@]}"
    fi
    if [ "$loop_failed" -eq 1 ]; then
      echo "self-test: $name fails, as it must, against a repair that keeps a torn row"
    else
      echo "FAIL: self-test: $name passes against a repair that keeps a torn row"
      kept_status=1
    fi
  done
  # the failures just reported were the expected ones
  status=$kept_status
  status_text="the kill test's checks catch duplicated and torn rows and a faulty repair"
else
  # a reduced comparison suite (4 allocators x 4 families x 7 task counts x 4 robot counts x 1),
  # alternating 1 and 2 threads between restarts
  kill_loop bench runs.log "$bench_finals" 2,1 -- "${bench_args[@]}"
  [ "$loop_failed" -eq 0 ] || status=1
  # a tiny tuning run (the command of tests/e2e/tune_cli_test.cc, a larger test pool)
  kill_loop tune evaluations.csv "$tune_finals" 1 -- "${tune_args[@]}"
  [ "$loop_failed" -eq 0 ] || status=1
  status_text="bench and tune resumed after $kills_wanted kills each to the bytes of an uninterrupted run"
fi
echo "total $(($(date +%s) - start)) s"
[ $status -eq 0 ] && echo "PASS: $status_text"
exit $status
