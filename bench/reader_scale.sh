#!/usr/bin/env bash
# The readers' scale: wall time and peak memory of `trajbench report` (with the anytime
# analysis) on two large result folders, made once by `trajbench run` and kept in WORK:
#   one-cell    100 000 trials of one problem x algorithm (sphere, random search, 10 evaluations)
#   many-cells  1 000 000 trials: 10 problems x 10 algorithms x 10 000 (bench/reader_scale/many-cells.json)
#
# Usage: bench/reader_scale.sh [one-cell|many-cells|all] (default all)
# Environment: TRAJBENCH (default build/release/apps/trajbench), WORK (default
# /tmp/trajbench-reader-scale; the folders take 50 MB and 470 MB).
# Prints one line a measurement: what, the trials, wall seconds, peak resident memory (MB), as
# /usr/bin/time -v measures them; the run that makes a folder is measured too (its end-of-run
# summary reads the folder as report does).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
trajbench="${TRAJBENCH:-$here/../build/release/apps/trajbench}"
work="${WORK:-/tmp/trajbench-reader-scale}"
which="${1:-all}"
case "$which" in one-cell | many-cells | all) ;; *)
  echo "usage: $0 [one-cell|many-cells|all]" >&2
  exit 2
  ;;
esac
[[ -x "$trajbench" ]] || { echo "error: $trajbench is not built (make build)" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "error: /usr/bin/time is needed (apt-get install time)" >&2; exit 2; }
mkdir -p "$work"

# measure WHAT TRIALS COMMAND...: runs COMMAND under /usr/bin/time -v, prints the figures.
measure() {
  local what="$1" trials="$2"
  shift 2
  local log="$work/time.log"
  /usr/bin/time -v "$@" > "$work/out.log" 2> "$log" || { cat "$log" >&2; exit 1; }
  local wall rss
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {n = split($2, t, ":"); s = 0;
         for (i = 1; i <= n; ++i) s = s * 60 + t[i]; printf "%.2f", s}' "$log")
  rss=$(awk -F': ' '/Maximum resident set size/ {printf "%.0f", $2 / 1024}' "$log")
  printf '%-34s %9s trials  %8s s  %6s MB\n' "$what" "$trials" "$wall" "$rss"
}

# folder NAME TRIALS RUN-ARGS...: makes WORK/NAME with `trajbench run` unless it is complete.
folder() {
  local name="$1" trials="$2"
  shift 2
  local dir="$work/$name"
  if [[ -f "$dir/trials.jsonl" ]] && [[ "$(wc -l < "$dir/trials.jsonl")" -eq "$trials" ]]; then
    return
  fi
  rm -rf "$dir"
  measure "run (trials + summary), $name" "$trials" "$trajbench" run "$@" -o "$dir" --quiet
}

if [[ "$which" == one-cell || "$which" == all ]]; then
  folder one-cell 100000 -p sphere -a random --trials 100000 --budget 10
  measure "report, one-cell" 100000 "$trajbench" report "$work/one-cell" --out "$work/one-cell-report"
  measure "report --no-anytime, one-cell" 100000 \
    "$trajbench" report "$work/one-cell" --no-anytime --out "$work/one-cell-report-na"
fi
if [[ "$which" == many-cells || "$which" == all ]]; then
  folder many-cells 1000000 "$here/reader_scale/many-cells.json"
  measure "report, many-cells" 1000000 "$trajbench" report "$work/many-cells" --out "$work/many-cells-report"
  measure "report --no-anytime, many-cells" 1000000 \
    "$trajbench" report "$work/many-cells" --no-anytime --out "$work/many-cells-report-na"
fi
