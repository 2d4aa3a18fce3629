#!/bin/bash
# Golden hashes of dta's metrics and event logs on a fixed scenario set, for every allocator
# (uf, rs, cnp, ks), without and with message loss, plus the metrics of a reduced `dta bench
# comparison` on 1 and 2 threads. Every hash is computed twice (repeat) and the bench on both
# thread counts; they must agree with each other and with tests/golden/hashes.txt.
#   golden_hashes.sh DTA_BINARY WORK_DIR           check against the golden file
#   golden_hashes.sh DTA_BINARY WORK_DIR --update  rewrite the golden file's hash lines
# The in-process counterpart is SimProperties.GoldenHashAcrossRepeatsAndThreads
# (sim/properties_test.cc), which pins the simulator alone; this one pins the whole program
# (scenario reader, generator, CSV writers) and is what scripts/determinism.sh runs on a
# Release and a Debug build.
set -u
dta="$1"
work="$2"
mode="${3:-check}"
here="$(cd "$(dirname "$0")" && pwd)"
# shellcheck source=../harness/run_lib.sh
source "$here/../harness/run_lib.sh"
golden="$here/hashes.txt"
data="$here/../../data"
dta="$(realpath "$dta")"
rm -rf "$work"
mkdir -p "$work/set"
work="$(realpath "$work")"
cd "$work/set" || exit 1
# the fixed set: the eight verification scenarios and eight generated ones (relative names, so
# the hashed text does not depend on the folder)
cp "$data"/verification/*.txt .
run_cmd gen-any "$dta" generate --family ANY --tasks 10,25 --robots 3 --count 2 --seed 11 --out any ||
  { fail "dta generate failed"; exit 1; }
run_cmd gen-multi "$dta" generate --family MULTI --tasks 10,25 --robots 3 --count 2 --seed 12 --out multi ||
  { fail "dta generate failed"; exit 1; }
set_files=(*.txt any/*.txt multi/*.txt)

status=0
actual="$work/actual.txt"
: > "$actual"
hash_of() { sha256sum "$@" | awk '{ print $1 }' | sha256sum | awk '{ print $1 }'; }
for alloc in uf rs cnp ks; do
  for loss in 0 0.1; do
    first=""
    for rep in 1 2; do
      run_cmd run "$dta" run "${set_files[@]}" --allocator "$alloc" --seed 7 --message-loss "$loss" \
        --out "$work/m.csv" --trace "$work/t.csv" || { fail "dta run $alloc failed"; exit 1; }
      h=$(hash_of "$work/m.csv" "$work/t.csv")
      if [ -z "$first" ]; then first="$h"; elif [ "$h" != "$first" ]; then
        fail "run $alloc loss $loss differs between repeats"
      fi
    done
    echo "run-$alloc-loss$loss $first" >> "$actual"
  done
done
# the bench's metrics (runs.csv, aggregates.json, tables.md) on 1 and 2 threads
first=""
for threads in 1 2; do
  rm -rf "$work/bench"
  run_cmd bench "$dta" bench comparison --count 1 --seed 3 --quiet --no-progress --threads "$threads" \
    --out "$work/bench" || { fail "dta bench failed"; exit 1; }
  h=$(hash_of "$work/bench/runs.csv" "$work/bench/aggregates.json" "$work/bench/tables.md")
  if [ -z "$first" ]; then first="$h"; elif [ "$h" != "$first" ]; then
    fail "bench differs between 1 and 2 threads"
  fi
done
echo "bench-comparison $first" >> "$actual"

if [ "$mode" = --update ]; then
  { grep '^#' "$golden"; cat "$actual"; } > "$golden.new" && mv "$golden.new" "$golden"
  echo "updated $golden"
  cat "$actual"
  exit $status
fi
if ! diff <(grep -v '^#' "$golden") "$actual"; then
  echo "FAIL: hashes differ from $golden (lines < golden, > this build)"
  status=1
fi
[ $status -eq 0 ] && echo "PASS: $(wc -l < "$actual") golden hashes equal across repeats, 1 and 2 threads, and the golden file"
exit $status
