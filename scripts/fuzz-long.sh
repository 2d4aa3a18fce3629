#!/usr/bin/env bash
# A long fuzzing run of one target, to a number of executions, on a machine shared with other
# work: scripts/fuzz-long.sh TARGET [RUNS (default 10000000)]
# Runs build-fuzz/tests/fuzz/TARGET (build it with scripts/fuzz.sh 0 TARGET first) under
# nice -n 10 from its corpus (build-fuzz/corpus/TARGET, the seeds and the regressions) with its
# dictionary and -timeout=2. libFuzzer's timeout is wall-clock time, so a niced process
# descheduled for 2 s by other work stops on an input that takes a millisecond: such a timeout
# input is replayed alone, and when it runs in under a second it is set aside in
# build-fuzz/artifacts/false-timeouts/ and fuzzing resumes from the grown corpus, until the
# segments add up to RUNS executions. A crash, a leak, a broken round trip or an input that is
# slow on its own stops the run (exit 1) with its input in build-fuzz/artifacts/.
# Logs: build-fuzz/long-TARGET.segN.log; the last line printed is the total.
set -uo pipefail
cd "$(dirname "$0")/../build-fuzz" || { echo "fuzz-long: no build-fuzz/ (run scripts/fuzz.sh 0 first)" >&2; exit 1; }
t="$1"
want="${2:-10000000}"
bin="tests/fuzz/$t"
[ -x "$bin" ] || { echo "fuzz-long: $bin is not built (scripts/fuzz.sh 0 $t)" >&2; exit 1; }
seeds=(../tests/solvers)
case "$t" in
  scenario_fuzz) seeds=(../data/verification ../tests/scenarios) ;;
  config_fuzz) seeds=(../data/configs ../tests/configs) ;;
esac
mkdir -p "corpus/$t" artifacts/false-timeouts
total=0
seg=0
start=$SECONDS
while [ "$total" -lt "$want" ]; do
  seg=$((seg + 1))
  log="long-$t.seg$seg.log"
  nice -n 10 "$bin" "corpus/$t" "${seeds[@]}" "../tests/fuzz/regressions/$t" -dict="../tests/fuzz/${t%_fuzz}.dict" \
    -timeout=2 -rss_limit_mb=2048 -runs=$((want - total)) -print_final_stats=1 \
    -artifact_prefix="artifacts/$t-" > "$log" 2>&1
  rc=$?
  n=$(awk '/stat::number_of_executed_units/ { print $2 }' "$log")
  total=$((total + ${n:-0}))
  rate=$(awk '/stat::average_exec_per_sec/ { print $2 }' "$log")
  echo "fuzz-long: $t segment $seg: ${n:-0} executions at ${rate:-?}/s (exit $rc), total $total"
  [ "$rc" -eq 0 ] && break
  if grep -q "ERROR: libFuzzer: timeout" "$log"; then
    unit=$(grep -o "Test unit written to artifacts/$t-timeout-[0-9a-f]*" "$log" | awk '{ print $NF }')
    ms=$("$bin" "$unit" 2>&1 | awk '/^Executed/ { print $(NF - 1) }')
    if [ -n "$ms" ] && [ "$ms" -lt 1000 ]; then
      echo "fuzz-long: $unit runs in $ms ms alone: a stall of the machine, not a hang; resuming"
      mv "$unit" artifacts/false-timeouts/
      continue
    fi
    echo "fuzz-long: $unit is slow on its own (${ms:-?} ms): a finding" >&2
  fi
  echo "fuzz-long: $t stopped (see $log)" >&2
  exit 1
done
echo "fuzz-long: $t: $total executions in $seg segments, $((SECONDS - start)) s"
