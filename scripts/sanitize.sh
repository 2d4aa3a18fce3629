#!/usr/bin/env bash
# Runs the test suite under the sanitizers, zero reports being the gate:
#   build-asan/  address + undefined behaviour (-fno-sanitize-recover=all): the whole suite
#   build-tsan/  thread sanitizer: only what the threaded tests need, then ctest -L threaded
# Usage: scripts/sanitize.sh [asan|tsan|all (default)]
# The whole ctest output (every test's, passing or not) goes to build-*/sanitizer.log; each
# sanitizer report found in it fails the run. A report inside a `dta` process that an
# end-to-end test runs ends that process (halt_on_error, abort_on_error), so the test fails too.
set -euo pipefail
cd "$(dirname "$0")/.."
which=${1:-all}
bash scripts/install-deps.sh
jobs=$(nproc)
# -O1 with line tables only: a cold sanitizer build of -O2 -g took 1,370 s of CPU on this
# machine, most of CI's budget; reports keep file:line
opt="-O1 -g1"
status=0
t0=$SECONDS
elapsed() { echo "sanitize: $1 took $((SECONDS - t0)) s"; t0=$SECONDS; }

# check_reports LOG: counts the sanitizer reports in LOG, fails when there is one
check_reports() {
  local pattern='runtime error:|ERROR: AddressSanitizer|ERROR: LeakSanitizer|WARNING: ThreadSanitizer'
  local n
  n=$(grep -cE "$pattern" "$1" || true)
  echo "sanitize: $n sanitizer reports in $1"
  if [ "$n" -gt 0 ]; then
    grep -E "$pattern" "$1" | sort | uniq -c | sort -rn | head -20
    status=1
  fi
}

if [ "$which" = asan ] || [ "$which" = all ]; then
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=$opt" \
    -DDTA_SANITIZE=ON -DDTA_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-asan -j "$jobs"
  elapsed "the asan build"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure --output-log build-asan/sanitizer.log -j "$jobs" || status=1
  elapsed "the asan tests"
  check_reports build-asan/sanitizer.log
fi

if [ "$which" = tsan ] || [ "$which" = all ]; then
  cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=$opt" \
    -DDTA_SANITIZE_THREAD=ON -DDTA_BUILD_BENCHMARKS=OFF >/dev/null
  # the programs of the tests labelled `threaded` (see the LABELS of tests/, sim/, tuning/)
  cmake --build build-tsan -j "$jobs" --target dta robot_api_example e2e_test sim_test harness_test tuning_test
  elapsed "the tsan build"
  TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
    ctest --test-dir build-tsan --output-on-failure --output-log build-tsan/sanitizer.log -j "$jobs" -L threaded || status=1
  elapsed "the tsan tests"
  check_reports build-tsan/sanitizer.log
fi
exit $status
