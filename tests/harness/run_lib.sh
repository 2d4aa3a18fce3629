# Sourced by the shell-script tests: runs a command with its output kept, so that every failure
# can show what ran and what it said (a bare "FAIL" with nothing to go on cannot be diagnosed
# from a log of a run that passes the next time).
#   run_cmd LABEL CMD...   runs CMD, stdout and stderr in $work/LABEL.stdout and .stderr; sets
#                          last_cmd, last_rc, last_out, last_err; returns CMD's exit code
#   describe_last          prints the command line, its exit code and the first 20 lines of its
#                          stdout and stderr
#   fail MESSAGE...        prints "FAIL: MESSAGE" and describe_last, and sets status=1
last_cmd=""
last_rc=0
last_out=/dev/null
last_err=/dev/null

run_cmd() {
  local label="$1"
  shift
  last_cmd=$(printf '%q ' "$@")
  last_out="$work/$label.stdout"
  last_err="$work/$label.stderr"
  # (the outer redirection silences bash's own "Killed" notice of a child the test killed)
  { "$@" > "$last_out" 2> "$last_err"; } 2> /dev/null
  last_rc=$?
  return $last_rc
}

describe_last() {
  echo "  command: $last_cmd"
  echo "  exit code: $last_rc"
  echo "  stdout (first 20 lines):"
  head -n 20 "$last_out" | sed 's/^/    /'
  echo "  stderr (first 20 lines):"
  head -n 20 "$last_err" | sed 's/^/    /'
}

fail() {
  echo "FAIL: $*"
  describe_last
  status=1
}
