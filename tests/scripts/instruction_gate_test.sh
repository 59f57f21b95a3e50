#!/usr/bin/env bash
# scripts/instruction_gate.sh's verdicts on synthetic counts (no valgrind needed), and the
# workload's determinism: every section runs and gives the same checksum twice.
# usage: instruction_gate_test.sh path/to/instruction_gate.sh path/to/trajbench_workload
set -u
gate=$1
workload=$2
failures=0
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

counts() {  # counts FILE SECTION=IR...
  local file=$1 json='{}'
  shift
  for pair in "$@"; do
    json=$(jq --arg s "${pair%%=*}" --argjson ir "${pair#*=}" '. + {($s): {instructions: $ir, checksum: "0"}}' <<<"$json")
  done
  jq -n --argjson s "$json" '{tool: "callgrind Ir", compiler: "gcc test", sections: $s}' >"$file"
}

source "$(dirname "$0")/../support/expect.sh"  # expect CODE PATTERN -- ARGS...
expect_command=(bash "$gate")

counts "$scratch/base.json" a=1000000 b=2000000 c=500000
counts "$scratch/same.json" a=1000000 b=2000000 c=500000
counts "$scratch/within.json" a=1099999 b=2000000 c=500000
counts "$scratch/slower.json" a=1100001 b=2000000 c=500000
counts "$scratch/faster.json" a=1000000 b=1700000 c=500000
counts "$scratch/added.json" a=1000000 b=2000000 c=500000 d=10

expect 0 "\| a \| 1000000 \| 1000000 \| \+0.00% \| ok \|" -- --counts "$scratch/same.json" --baseline "$scratch/base.json"
expect 0 "\| a \| 1000000 \| 1099999 \| \+10.00% \| ok \|" -- --counts "$scratch/within.json" --baseline "$scratch/base.json"
expect 1 "\| a \| 1000000 \| 1100001 \| \+10.00% \| \*\*SLOWER\*\*: beyond \+10%" -- --counts "$scratch/slower.json" --baseline "$scratch/base.json"
expect 0 "\| a \| 1000000 \| 1100001 \| \+10.00% \| ok \|" -- --counts "$scratch/slower.json" --baseline "$scratch/base.json" --tolerance 0.2
expect 0 "\| b \| 2000000 \| 1700000 \| -15.00% \| faster: refresh the baseline" -- --counts "$scratch/faster.json" --baseline "$scratch/base.json"
expect 1 "\| d \| - \| 10 \| - \| \*\*not in the baseline\*\*" -- --counts "$scratch/added.json" --baseline "$scratch/base.json"
expect 0 "note: d is in the baseline but no longer in the workload" -- --counts "$scratch/base.json" --baseline "$scratch/added.json"
expect 2 "no baseline .*nowhere.json; make one with --refresh" -- --counts "$scratch/same.json" --baseline "$scratch/nowhere.json"
expect 0 "wrote the baseline .*fresh.json" -- --counts "$scratch/slower.json" --baseline "$scratch/fresh.json" --refresh
expect 0 "every section within \+10%" -- --counts "$scratch/slower.json" --baseline "$scratch/fresh.json"
expect 2 "unknown argument '--fast'" -- --fast

# The workload: the sections run, and a section repeats itself exactly.
sections=$("$workload" --list)
[[ $(wc -l <<<"$sections") -ge 5 ]] || { echo "FAIL: workload lists: $sections"; failures=$((failures + 1)); }
for section in $sections; do
  first=$("$workload" "$section") && second=$("$workload" "$section")
  if [[ $? -ne 0 || "$first" != "$second" || "$first" != "$section "* ]]; then
    echo "FAIL: workload section $section: '$first' then '$second'"
    failures=$((failures + 1))
  else
    echo "ok: $first"
  fi
done
"$workload" nosuch >/dev/null 2>&1 && { echo "FAIL: an unknown section ran"; failures=$((failures + 1)); }

if [[ $failures -ne 0 ]]; then
  echo "$failures instruction gate check(s) failed"
  exit 1
fi
echo "all instruction gate checks passed"
