#!/bin/bash
# The 0-1 knapsack against a reference program, class by class (docs/performance.md#knapsack-
# against-a-reference). Builds the grid with `dta instance generate` (classes unc wcor scor
# iscor ascor ss, n = 10,000 and 100,000, seeds 1-3, R = 1000, capacity half the weight sum),
# solves every file with `dta solve kp` and, when given, with the reference command, checks that
# both report the same optimum and prints per class and n the median of dta's solve time, the
# reference's, and their ratio (dta / reference; the median of the per-instance ratios).
#
#   kp_reference.sh DTA WORK_DIR [REFERENCE_COMMAND] [--repeat K]
#
# REFERENCE_COMMAND is run as `REFERENCE_COMMAND FILE` and must print lines "value V" and
# "time S" (seconds of its solve). Each instance is solved K times (default 3) by each program,
# interleaved (dta, reference, dta, ...), and the median time is kept, so that a load spike on
# a shared machine hits both. Environment: CLASSES, SIZES, SEEDS, RANGE override the grid.
# Exit status: 0 when every optimum matched, 1 on a mismatch or a failed run, 2 on bad usage.
set -u
usage() { echo "usage: kp_reference.sh DTA WORK_DIR [REFERENCE_COMMAND] [--repeat K]" >&2; exit 2; }
[ $# -ge 2 ] || usage
dta="$1"
work="$2"
shift 2
reference=""
repeat=3
while [ $# -gt 0 ]; do
  case "$1" in
    --repeat) [ $# -ge 2 ] || usage; repeat="$2"; shift 2 ;;
    *) [ -z "$reference" ] || usage; reference="$1"; shift ;;
  esac
done
case "$repeat" in ''|*[!0-9]*|0) echo "kp_reference.sh: --repeat must be an integer >= 1, got '$repeat'" >&2; exit 2 ;; esac
[ -x "$dta" ] || { echo "kp_reference.sh: $dta: not an executable" >&2; exit 2; }
classes="${CLASSES:-unc wcor scor iscor ascor ss}"
sizes="${SIZES:-10000 100000}"
seeds="${SEEDS:-1 2 3}"
range="${RANGE:-1000}"
mkdir -p "$work" || exit 1

# median of the numbers on standard input
median() { sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print "nan"; else if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

status=0
printf '%-6s %7s %5s %12s %12s %8s\n' class n files dta_s ref_s ratio
for class in $classes; do
  for n in $sizes; do
    dta_times=()
    ref_times=()
    ratios=()
    for seed in $seeds; do
      file="$work/kp_${class}_${n}_${seed}.txt"
      if [ ! -s "$file" ]; then
        "$dta" instance generate --problem kp --class "$class" --n "$n" --range "$range" --seed "$seed" --out "$file" ||
          { echo "kp_reference.sh: generating $file failed" >&2; exit 1; }
      fi
      d_runs=()
      r_runs=()
      d_value=""
      r_value=""
      for ((k = 0; k < repeat; ++k)); do
        out="$("$dta" solve kp "$file")" || { echo "kp_reference.sh: dta failed on $file" >&2; status=1; continue 2; }
        d_value="$(awk '$1 == "value:" { print $2 }' <<<"$out")"
        [ "$(awk '$1 == "status:" { print $2 }' <<<"$out")" = optimal ] ||
          { echo "kp_reference.sh: dta did not prove $file optimal" >&2; status=1; }
        d_runs+=("$(awk '$1 == "time:" { print $2 }' <<<"$out")")
        if [ -n "$reference" ]; then
          out="$($reference "$file")" || { echo "kp_reference.sh: the reference failed on $file" >&2; status=1; continue 2; }
          r_value="$(awk '$1 == "value" { print $2 }' <<<"$out")"
          r_runs+=("$(awk '$1 == "time" { print $2 }' <<<"$out")")
        fi
      done
      d="$(printf '%s\n' "${d_runs[@]}" | median)"
      dta_times+=("$d")
      if [ -n "$reference" ]; then
        if [ "$d_value" != "$r_value" ]; then
          echo "kp_reference.sh: $file: dta's optimum $d_value, the reference's $r_value" >&2
          status=1
        fi
        r="$(printf '%s\n' "${r_runs[@]}" | median)"
        ref_times+=("$r")
        ratios+=("$(awk -v a="$d" -v b="$r" 'BEGIN { printf "%.4f", (b > 0 ? a / b : 0) }')")
      fi
    done
    dm="$(printf '%s\n' "${dta_times[@]}" | median)"
    if [ -n "$reference" ]; then
      rm_="$(printf '%s\n' "${ref_times[@]}" | median)"
      ratio="$(printf '%s\n' "${ratios[@]}" | median)"
      printf '%-6s %7s %5s %12.6f %12.6f %8.2f\n' "$class" "$n" "${#dta_times[@]}" "$dm" "$rm_" "$ratio"
    else
      printf '%-6s %7s %5s %12.6f %12s %8s\n' "$class" "$n" "${#dta_times[@]}" "$dm" - -
    fi
  done
done
exit $status
