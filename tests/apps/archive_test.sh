#!/usr/bin/env bash
# A user's algorithms on the suite, reported among the archived ones (harness/archive.h): the
# es11 plugin of examples/my-algorithm and two external clients at the quick scale, then each
# refusal (exit 2, the difference named, nothing written).
# usage: archive_test.sh path/to/trajbench ES11_PLUGIN EXTERNAL_CLIENT SOURCE_DIR
set -u
bin=$1 es11=$2 client=$3 source=$4
failures=0
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
archive=$source/experiments/archive/trajbench-v1@quick
if [[ ! -f $archive/archive.json ]]; then
  echo "archive_test: skipped: no archive at $archive"
  exit 77
fi
export TRAJBENCH_ARCHIVE_DIR=$source/experiments/archive

source "$(dirname "$0")/../support/expect.sh"  # expect CODE PATTERN -- ARGS...
expect_command=("$bin")
check() {  # check DESCRIPTION COMMAND...: a condition on the files
  if "${@:2}"; then echo "ok: $1"; else echo "FAIL: $1"; failures=$((failures + 1)); fi
}
labels_of() { grep -c "^| $1 |" "$2"; }

# es11 alone: only its 240 trials, then one report among the nine archived algorithms.
expect 0 "240 trials in" -- --plugin "$es11" run -q --suite trajbench-v1 -a es11 -o "$scratch/es11"
before=$(cd "$scratch/es11" && sha256sum manifest.json trials.jsonl)
expect 0 "vs-trajbench-v1@quick/suite.md" -- report "$scratch/es11" --archive trajbench-v1@quick
suite_md=$scratch/es11/vs-trajbench-v1@quick/suite.md
check "es11 is marked as the user's" grep -q "^| es11 (yours) |" "$suite_md"
for label in GA PSO GWO CRS2 ISRES ESCH CMA-ES DE SaDE; do
  check "$label in the overall table and each family's" test "$(labels_of "$label" "$suite_md")" -ge 5
done
check "the folder's own files are unchanged" \
  test "$(cd "$scratch/es11" && sha256sum manifest.json trials.jsonl)" = "$before"
check "no report files in the folder itself" test ! -e "$scratch/es11/suite.md"

# Two external clients, labelled apart on the command line.
expect 0 "480 trials in" -- run -q --suite trajbench-v1 -a "mine=external:command=$client 100" \
  -a "mine50=external:command=$client 50" -o "$scratch/ext"
expect 0 "wrote" -- report "$scratch/ext" --archive trajbench-v1@quick --out "$scratch/ext-report"
check "both clients in the suite table" grep -q "^| mine50 (yours) |" "$scratch/ext-report/suite.md"
check "both clients in the suite table" grep -q "^| mine (yours) |" "$scratch/ext-report/suite.md"

# Refusals before any trial: a label twice, an unknown algorithm, an archived label.
expect 2 "the label 'x' is used twice" -- run -q --suite trajbench-v1 -a "x=external:command=a" \
  -a "x=external:command=b" -o "$scratch/twice"
check "nothing written for a label twice" test ! -e "$scratch/twice"
expect 2 "-a compass: neither an algorithm of trajbench-v1@quick" -- run -q --suite trajbench-v1 \
  -a compass -o "$scratch/unknown"
check "nothing written for an unknown algorithm" test ! -e "$scratch/unknown"
expect 2 "'CRS2' is the label of trajbench-v1@quick's own algorithm" -- run -q --suite \
  trajbench-v1 -a CRS2=crs2:population=50 -o "$scratch/taken"
expect 2 "unknown algorithm 'nosuch'" -- run -q --suite trajbench-v1 -a mine=nosuch -o "$scratch/nosuch"

# Folders that differ from the archive: refused with the difference named, nothing written.
expect 0 "48 trials in" -- run -q --suite trajbench-v1 -a random --trials 2 --budget 500 \
  -o "$scratch/small"
expect 2 "2 trials per cell, the archive has 10; the budget on d2-paper is 500, the archive's 20000" \
  -- report "$scratch/small" --archive trajbench-v1@quick
check "nothing written for a refused report" test ! -e "$scratch/small/vs-trajbench-v1@quick"
expect 0 "24 trials in" -- run -q --suite trajbench-v1 --scale full -a random --trials 1 \
  --budget 100 -o "$scratch/full"
expect 2 "the suite and scale are trajbench-v1@full, the archive's trajbench-v1@quick" -- \
  report "$scratch/full" --archive trajbench-v1@quick
expect 2 "the label 'CRS2' is an archived algorithm's" -- report "$archive" --archive trajbench-v1@quick
# --figures with --archive writes the combined folder the figures script reads (the script
# itself is left out here: TRAJBENCH_PYTHON names no interpreter with matplotlib).
TRAJBENCH_PYTHON=/bin/false expect 0 "combined \(your trials and the archive's" -- \
  report "$scratch/es11" --archive trajbench-v1@quick --figures --out "$scratch/es11-figures"
expect 0 "2400 trials" -- report "$scratch/es11-figures/combined" --out "$scratch/combined-report"
check "the combined folder holds es11 and the nine" \
  test "$(grep -c '^| es11 |' "$scratch/combined-report/suite.md")" -ge 5
expect 2 "--archive trajbench-v1@huge: no such archive" -- report "$scratch/es11" --archive trajbench-v1@huge
# An archive whose pins no longer match the installed suite or references.
cp -r "$archive" "$scratch/stale"
sed -i 's/"instances_hash": "[0-9a-f]*"/"instances_hash": "0000000000000000"/' "$scratch/stale/archive.json"
expect 2 "made on trajbench-v1's instances hash 0000000000000000" -- report "$scratch/es11" --archive "$scratch/stale"
cp -r "$archive" "$scratch/stale-ref"
python3 - "$scratch/stale-ref/archive.json" <<'PY'
import json, sys
pins = json.load(open(sys.argv[1]))
pins["references"]["d2-paper"] = "0123456789abcdef"
json.dump(pins, open(sys.argv[1], "w"))
PY
expect 2 "the reference of d2-paper is 0123456789abcdef in the archive" -- report "$scratch/es11" \
  --archive "$scratch/stale-ref"

exit $((failures > 0))
