#!/bin/bash
# Determinism across builds: checks that a Release and a Debug build of the `dta` program both
# give the golden hashes of tests/golden/hashes.txt (metrics and event logs of a fixed scenario
# set for every allocator; a reduced bench on 1 and 2 threads; each repeated).
#   scripts/determinism.sh                  builds dta in build-release/ and build-debug/
#   scripts/determinism.sh RELEASE_BUILD    takes RELEASE_BUILD/app/dta as the Release program
#                                           (CI passes build/, which scripts/test.sh made), and
#                                           builds only the Debug one
# JOBS=N sets the build's parallel jobs (default: the number of cores).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
jobs="${JOBS:-$(nproc)}"
release_build="${1:-}"
status=0
for type in Release Debug; do
  if [ "$type" = Release ] && [ -n "$release_build" ]; then
    dir="$(cd "$release_build" && pwd)"
    grep -q "CMAKE_BUILD_TYPE:STRING=Release" "$dir/CMakeCache.txt" ||
      { echo "determinism: $dir is not a Release build" >&2; exit 1; }
    cmake --build "$dir" --target dta -j "$jobs"
  else
    dir="$root/build-$(echo "$type" | tr '[:upper:]' '[:lower:]')"
    echo "== $type build in $dir"
    cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE="$type" -DDTA_BUILD_BENCHMARKS=OFF > /dev/null
    cmake --build "$dir" --target dta -j "$jobs"
  fi
  if bash "$root/tests/golden/golden_hashes.sh" "$dir/app/dta" "$dir/golden-hashes"; then
    echo "determinism: the $type build ($dir) gives the golden hashes"
  else
    echo "FAIL: the $type build ($dir) does not give the golden hashes"
    status=1
  fi
done
[ $status -eq 0 ] && echo "PASS: Release and Debug builds give the golden hashes"
exit $status
