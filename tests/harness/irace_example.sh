#!/bin/bash
# The irace example (examples/irace/) end to end, with the irace the machine has (Debian 12:
# r-cran-irace 3.5).
#
# 1. The target runner on its own: a good call prints one number, dta eval's cost, and nothing
#    on standard error, also when dta notes that the objective is undefined; a call that dta
#    refuses (a missing scenario file, s = 0) exits with dta's own exit status, prints no number
#    and passes dta's message on to standard error. The same checks must reject a planted
#    runner that pipes dta into `tail -n 1` (the set-up docs/tuning.md once gave), so they can
#    fail.
# 2. irace on the shipped scenario.txt as it is, with only the execution directory moved into
#    WORK_DIR: irace exits 0, prints its best configurations as command lines of the
#    parameters.txt switches, and the best one replays through the target runner.
# 3. irace with a target runner whose dta calls all fail (an unknown allocator): irace exits
#    non-zero and shows dta's message and the runner's exit status.
# 4. Nothing under the example folder changed (files, modes, bytes): the runs wrote only to
#    WORK_DIR.
#
#   irace_example.sh DTA_BINARY IRACE EXAMPLE_DIR WORK_DIR
set -u
dta="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"  # absolute: the runner runs in the exec dir
irace="$2"
example="$(cd "$3" && pwd)"
work="$4"
rm -rf "$work"
mkdir -p "$work"
work="$(cd "$work" && pwd)"
runner="$example/target-runner"
instance="$(find "$example/instances" -type f | sort | head -n 1)"
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
pass() { echo "ok: $*"; }

# every file and folder under a folder, with its mode, and every file's bytes
fingerprint() {
  (cd "$1" && find . -printf '%M %p\n' | LC_ALL=C sort && find . -type f -print0 | LC_ALL=C sort -z | xargs -0 sha256sum)
}
before="$(fingerprint "$example")"

# runs a command with its standard output and error in $work/out and $work/err; sets $rc
run() {
  "$@" >"$work/out" 2>"$work/err"
  rc=$?
}

# one robot and one task beyond its D_max (500): no task is ever completed
unreachable="$work/unreachable.txt"
cat >"$unreachable" <<'EOF'
0: UAV<0> enters at pt<1, 1> heading<0> with speed<1.0> and capability<INFRA_RED> and rank<0>.
10: T<0> appears at pt<799, 599> with priority<2> requiring capability<INFRA_RED>.
EOF

# check_runner RUNNER: the target runner checks of step 1; the names of those that fail go to
# $failed_checks
check_runner() {
  local r="$1" want wantrc
  failed_checks=""
  local setting=(--set w_d=0.4 --set w_p=0.3 --set w_s=0.2 --set w_r=0.1 --set m=120 --set s=50)

  want="$("$dta" eval --scenario "$instance" --run-seed 7 --normalize-weights "${setting[@]}" | tail -n 1)"
  DTA="$dta" run "$r" 3 1 7 "$instance" "${setting[@]}"
  if [ "$rc" -eq 0 ] && [ "$(cat "$work/out")" = "$want" ] && [ ! -s "$work/err" ]; then
    pass "$r: a good call prints the cost $want alone"
  else
    fail "$r: a good call: exit $rc, stdout '$(cat "$work/out")' (want '$want'), stderr '$(cat "$work/err")'"
    failed_checks+=" good"
  fi

  # a run that completes no task: distance_per_task is undefined, dta eval notes it on standard
  # error and gives the cost 1e12; irace must see the number alone
  "$dta" eval --scenario "$unreachable" --objective distance_per_task >/dev/null 2>"$work/dta-err"
  DTA="$dta" DTA_EVAL_ARGS="--objective distance_per_task" run "$r" 7 1 7 "$unreachable"
  if [ -s "$work/dta-err" ] && [ "$rc" -eq 0 ] && [ "$(cat "$work/out")" = 1000000000000 ] && [ ! -s "$work/err" ]; then
    pass "$r: an undefined objective prints the cost 1e12 alone, dta's note dropped"
  else
    fail "$r: an undefined objective: dta's note '$(cat "$work/dta-err")'; exit $rc, stdout '$(cat "$work/out")', stderr '$(cat "$work/err")'"
    failed_checks+=" undefined"
  fi

  # what dta itself does with each bad call, then the runner
  local missing="$work/no-such-scenario.txt"
  "$dta" eval --scenario "$missing" --run-seed 7 --normalize-weights >/dev/null 2>&1
  wantrc=$?
  DTA="$dta" run "$r" 4 2 7 "$missing"
  if [ "$wantrc" -ne 0 ] && [ "$rc" -eq "$wantrc" ] && [ ! -s "$work/out" ] &&
     grep -q "File does not exist: $missing" "$work/err"; then
    pass "$r: a missing scenario exits $rc as dta does, its message on stderr"
  else
    fail "$r: a missing scenario: exit $rc (dta: $wantrc), stdout '$(cat "$work/out")', stderr '$(cat "$work/err")'"
    failed_checks+=" missing"
  fi

  "$dta" eval --scenario "$instance" --run-seed 7 --normalize-weights --set s=0 >/dev/null 2>&1
  wantrc=$?
  DTA="$dta" run "$r" 5 1 7 "$instance" --set s=0
  if [ "$wantrc" -ne 0 ] && [ "$rc" -eq "$wantrc" ] && [ ! -s "$work/out" ] &&
     grep -q "sigmoid_s = 0 must be a positive number" "$work/err"; then
    pass "$r: s = 0 exits $rc as dta does, its message on stderr"
  else
    fail "$r: s = 0: exit $rc (dta: $wantrc), stdout '$(cat "$work/out")', stderr '$(cat "$work/err")'"
    failed_checks+=" s0"
  fi

  DTA="$dta" run "$r" 6 1 7
  if [ "$rc" -ne 0 ] && [ ! -s "$work/out" ] && [ -s "$work/err" ]; then
    pass "$r: too few arguments exits $rc with a message"
  else
    fail "$r: too few arguments: exit $rc, stdout '$(cat "$work/out")', stderr '$(cat "$work/err")'"
    failed_checks+=" usage"
  fi
}

# 1. the shipped target runner, and a planted one that hides dta's exit status behind a pipe
check_runner "$runner"
planted="$work/tail-runner"
cat >"$planted" <<'EOF'
#!/bin/sh
CONFIG_ID=$1; INSTANCE_ID=$2; SEED=$3; INSTANCE=$4; shift 4
exec "$DTA" eval --scenario "$INSTANCE" --run-seed "$SEED" --normalize-weights "$@" | tail -n 1
EOF
chmod +x "$planted"
saved=$failures
check_runner "$planted" >"$work/planted.log"
failures=$saved
if [ "$failed_checks" = " undefined missing s0" ]; then
  pass "the checks reject the planted tail runner (stderr and exit status)"
else
  fail "the planted tail runner: failed checks '$failed_checks', want ' undefined missing s0':"
  cat "$work/planted.log"
fi

# 2. irace on the shipped scenario
mkdir -p "$work/exec"
t0=$SECONDS
DTA="$dta" "$irace" --scenario "$example/scenario.txt" --exec-dir "$work/exec" >"$work/irace.out" 2>&1
rc=$?
echo "irace: exit $rc after $((SECONDS - t0)) s (output in $work/irace.out)"
best="$(grep -A 1 '^# Best configurations as commandlines' "$work/irace.out" | sed -n 2p)"
num='[-+0-9.eE]+'
line="^[0-9]+ +--set w_d=$num --set w_p=$num --set w_s=$num --set w_r=$num --set m=$num --set s=$num\$"
if [ "$rc" -eq 0 ] && [[ $best =~ $line ]]; then
  pass "irace exits 0 and prints its best configuration: $best"
else
  fail "irace: exit $rc, best configuration line '$best'; the end of its output:"
  tail -n 30 "$work/irace.out"
fi
if [ -s "$work/exec/irace.Rdata" ]; then
  pass "irace's log is in the execution directory"
else
  fail "no irace.Rdata in $work/exec"
fi
# the best configuration's switches, read back as words, on every instance
read -r -a switches <<<"${best#* }"
replayed=0
for f in "$example"/instances/*; do
  DTA="$dta" run "$runner" best 1 1 "$f" "${switches[@]}"
  if [ "$rc" -eq 0 ] && [[ $(cat "$work/out") =~ ^$num$ ]]; then replayed=$((replayed + 1)); fi
done
total=$(find "$example/instances" -type f | wc -l)
if [ "${#switches[@]}" -eq 12 ] && [ "$replayed" -eq "$total" ]; then
  pass "the best configuration replays on all $total instances"
else
  fail "the best configuration (${#switches[@]} words) replays on $replayed of $total instances"
fi

# 3. every dta call fails: irace must stop with dta's message and the runner's exit status
mkdir -p "$work/exec-fail"
DTA="$dta" DTA_EVAL_ARGS="--allocator no-such-allocator" \
  "$irace" --scenario "$example/scenario.txt" --exec-dir "$work/exec-fail" >"$work/irace-fail.out" 2>&1
rc=$?
if [ "$rc" -ne 0 ] && grep -q "unknown allocator 'no-such-allocator'" "$work/irace-fail.out" &&
   grep -q "dta eval exited with status 1" "$work/irace-fail.out"; then
  pass "irace stops (exit $rc) and shows dta's error when the runner fails"
else
  fail "irace with a failing runner: exit $rc; the end of its output:"
  tail -n 30 "$work/irace-fail.out"
fi

# 4. the example folder is as it was
if [ "$(fingerprint "$example")" = "$before" ]; then
  pass "nothing under $example changed"
else
  fail "the runs changed files under $example:"
  diff <(echo "$before") <(fingerprint "$example")
fi

if [ "$failures" -gt 0 ]; then
  echo "irace_example: $failures check(s) failed"
  exit 1
fi
echo "irace_example: all checks passed"
