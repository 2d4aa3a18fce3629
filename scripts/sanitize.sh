#!/usr/bin/env bash
# Runs the test suite under the sanitizers, zero reports being the gate:
#   build-asan/  address + undefined behaviour (-fno-sanitize-recover=all): the whole suite
#   build-tsan/  thread sanitizer: only what the threaded tests need, then ctest -L threaded
# Usage: scripts/sanitize.sh [asan|tsan|all (default)]
# Every report (also one from a `dta` process that an end-to-end test runs and whose exit code
# the test might accept) is written to build-*/sanitizer-reports/ and fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
which=${1:-all}
bash scripts/install-deps.sh
jobs=$(nproc)
status=0
t0=$SECONDS
elapsed() { echo "sanitize: $1 took $((SECONDS - t0)) s"; t0=$SECONDS; }

# check_reports DIR: prints the reports left in DIR, fails when there is one
check_reports() {
  local n
  n=$(find "$1" -type f | wc -l)
  echo "sanitize: $n sanitizer reports in $1"
  if [ "$n" -gt 0 ]; then
    find "$1" -type f | head -5 | while read -r f; do echo "== $f"; head -60 "$f"; done
    status=1
  fi
}

if [ "$which" = asan ] || [ "$which" = all ]; then
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDTA_SANITIZE=ON \
    -DDTA_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-asan -j "$jobs"
  elapsed "the asan build"
  reports=$PWD/build-asan/sanitizer-reports
  rm -rf "$reports" && mkdir -p "$reports"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:log_path=$reports/asan \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:log_path=$reports/ubsan \
    ctest --test-dir build-asan --output-on-failure -j "$jobs" || status=1
  elapsed "the asan tests"
  check_reports "$reports"
fi

if [ "$which" = tsan ] || [ "$which" = all ]; then
  cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDTA_SANITIZE_THREAD=ON \
    -DDTA_BUILD_BENCHMARKS=OFF >/dev/null
  # the programs of the tests labelled `threaded` (see the LABELS of tests/, sim/, tuning/)
  cmake --build build-tsan -j "$jobs" --target dta robot_api_example e2e_test sim_test harness_test tuning_test
  elapsed "the tsan build"
  reports=$PWD/build-tsan/sanitizer-reports
  rm -rf "$reports" && mkdir -p "$reports"
  TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:log_path=$reports/tsan \
    ctest --test-dir build-tsan --output-on-failure -j "$jobs" -L threaded || status=1
  elapsed "the tsan tests"
  check_reports "$reports"
fi
exit $status
