#!/usr/bin/env bash
# The speed gate of CI: instructions, not seconds. Runs each section of the fixed workload
# (bench/instruction_workload.cc) under valgrind's callgrind, counting the instructions
# executed inside the section only (Ir, the `totals:` line; set-up runs uninstrumented), writes
# them as JSON and compares them with the committed baseline. Instruction counts do not change with the machine's load, so the gate
# does not flake; they change with the code, the compiler and the C library.
#
# usage: scripts/instruction_gate.sh [--refresh] [--workload PATH] [--baseline FILE]
#                                    [--out FILE] [--tolerance FRACTION]
#   --refresh      rewrite the baseline with this build's counts (commit it with the change)
#   --workload     the trajbench_workload program (default build/release/bench/trajbench_workload)
#   --baseline     default bench/baselines/instructions.json
#   --out          where this run's counts go (default build/instructions.json)
#   --tolerance    allowed growth per section (default 0.10: +10% fails); a fall of as much is
#                  reported as an improvement, with a reminder to refresh the baseline
#   --counts FILE  compare FILE (a JSON this script wrote) instead of measuring (for its tests)
# exit: 0 within tolerance, 1 a section grew beyond it (or is missing from the baseline),
#       2 cannot measure (no valgrind, no jq, no workload).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

# Defaults are in the source tree; paths given on the command line are the caller's.
refresh=0
workload=$root/build/release/bench/trajbench_workload
baseline=$root/bench/baselines/instructions.json
out=$root/build/instructions.json
tolerance=0.10
counts_file=
while [[ $# -gt 0 ]]; do
  case $1 in
    --refresh) refresh=1 ;;
    --workload) workload=$2; shift ;;
    --baseline) baseline=$2; shift ;;
    --out) out=$2; shift ;;
    --tolerance) tolerance=$2; shift ;;
    --counts) counts_file=$2; shift ;;
    *) echo "instruction_gate: unknown argument '$1' (see the header of $0)" >&2; exit 2 ;;
  esac
  shift
done

command -v jq >/dev/null ||
  { echo "instruction_gate: error: jq not found (scripts/setup.sh installs it)" >&2; exit 2; }
if [[ -n $counts_file ]]; then
  [[ -f $counts_file ]] || { echo "instruction_gate: error: $counts_file: no such file" >&2; exit 2; }
  out=$counts_file
else
  command -v valgrind >/dev/null ||
    { echo "instruction_gate: error: valgrind not found (scripts/setup.sh installs it)" >&2; exit 2; }
  [[ -x $workload ]] || {
    echo "instruction_gate: error: $workload not found; build it: cmake --build build/release --target trajbench_workload" >&2
    exit 2
  }

  scratch=$(mktemp -d)
  trap 'rm -rf "$scratch"' EXIT
  counts='{}'
  for section in $("$workload" --list); do
    file=$scratch/callgrind.out
    if ! valgrind --tool=callgrind --instr-atstart=no --toggle-collect=trajbench_measured_section \
        --callgrind-out-file="$file" "$workload" "$section" >"$scratch/stdout" 2>"$scratch/stderr"; then
      echo "instruction_gate: error: section $section failed under valgrind:" >&2
      tail -5 "$scratch/stderr" >&2
      exit 2
    fi
    ir=$(sed -n 's/^totals: \([0-9]*\).*/\1/p' "$file")
    [[ -n $ir && $ir -gt 0 ]] || { echo "instruction_gate: error: no instruction count for $section in $file (was the workload built without valgrind/callgrind.h?)" >&2; exit 2; }
    checksum=$(awk '{print $2}' "$scratch/stdout")
    counts=$(jq --arg s "$section" --argjson ir "$ir" --arg c "$checksum" \
      '. + {($s): {instructions: $ir, checksum: $c}}' <<<"$counts")
  done

  mkdir -p "$(dirname "$out")"
  jq -n --argjson sections "$counts" --arg compiler "$("$workload" --compiler)" \
    --arg valgrind "$(valgrind --version)" \
    '{tool: "callgrind Ir", compiler: $compiler, valgrind: $valgrind, sections: $sections}' >"$out"
fi

if [[ $refresh -eq 1 ]]; then
  mkdir -p "$(dirname "$baseline")"
  cp "$out" "$baseline"
  echo "instruction_gate: wrote the baseline $baseline:"
  jq -r '.sections | to_entries[] | "  \(.key) \(.value.instructions)"' "$baseline"
  exit 0
fi

[[ -f $baseline ]] || { echo "instruction_gate: error: no baseline $baseline; make one with --refresh" >&2; exit 2; }
if [[ $(jq -r .compiler "$baseline") != $(jq -r .compiler "$out") ]]; then
  echo "instruction_gate: note: the baseline was counted with $(jq -r .compiler "$baseline"), this build with $(jq -r .compiler "$out"); counts differ between compilers"
fi

status=0
printf '| section | baseline Ir | Ir | change | verdict |\n| --- | --- | --- | --- | --- |\n'
while read -r section ir; do
  base=$(jq -r --arg s "$section" '.sections[$s].instructions // empty' "$baseline")
  if [[ -z $base ]]; then
    printf '| %s | - | %s | - | **not in the baseline**: refresh it |\n' "$section" "$ir"
    status=1
    continue
  fi
  verdict=$(awk -v n="$ir" -v b="$base" -v t="$tolerance" 'BEGIN {
    r = n / b - 1
    v = r > t ? "**SLOWER**: beyond +" t * 100 "%" : (r < -t ? "faster: refresh the baseline to keep the gain" : "ok")
    printf "%+.2f%% | %s", 100 * r, v }')
  printf '| %s | %s | %s | %s |\n' "$section" "$base" "$ir" "$verdict"
  [[ $verdict == *SLOWER* ]] && status=1
done < <(jq -r '.sections | to_entries[] | "\(.key) \(.value.instructions)"' "$out")
for gone in $(jq -r --slurpfile n "$out" '.sections | keys[] | select(($n[0].sections[.]) == null)' "$baseline"); do
  echo "note: $gone is in the baseline but no longer in the workload"
done
if [[ $status -eq 0 ]]; then
  echo "instruction_gate: every section within +$(awk -v t="$tolerance" 'BEGIN{print t*100}')% of $baseline"
else
  echo "instruction_gate: FAILED; if the cost is intended, run scripts/instruction_gate.sh --refresh and commit $baseline"
fi
exit $status
