#!/usr/bin/env bash
# The anytime analysis against an independent numpy computation (anytime_check.py, which reads
# trials.jsonl alone), on the crafted folder and on the committed quick baseline; then bad
# input: exit 2, a message naming folder, trial and field, and the folder left unchanged.
# Usage: anytime_check.sh TRAJBENCH FIND_PYTHON SOURCE_DIR. Exit 77 (skipped) without numpy.
set -u
bin=$1
find_python=$2
source_dir=$3
python=$(bash "$find_python" numpy) || { echo "skipped: no Python interpreter with numpy"; exit 77; }
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failures=0

for folder in "$source_dir/tests/results/anytime_data/crafted" "$source_dir/experiments/baselines/paper-quick"; do
  out=$scratch/$(basename "$folder")
  if ! "$bin" report "$folder" --out "$out" >"$scratch/log" 2>&1; then
    echo "FAIL: report $folder:"; cat "$scratch/log"; failures=$((failures + 1)); continue
  fi
  if ! "$python" "$source_dir/tests/results/anytime_check.py" "$folder/trials.jsonl" "$out/report.json"; then
    echo "FAIL: numpy disagrees on $folder"; failures=$((failures + 1))
  fi
done

# Bad input: a copy of the crafted folder, broken one way at a time.
expect_refused() {  # what, pattern, report args...
  local what=$1 pattern=$2
  shift 2
  local before after
  before=$(cd "$scratch/bad" && find . -type f -exec md5sum {} + | sort)
  "$bin" report "$@" >"$scratch/log" 2>&1
  local status=$?
  after=$(cd "$scratch/bad" && find . -type f -exec md5sum {} + | sort)
  if [[ $status -ne 2 ]]; then
    echo "FAIL: $what: exit $status (want 2)"; cat "$scratch/log"; failures=$((failures + 1))
  elif ! grep -Eq -- "$pattern" "$scratch/log"; then
    echo "FAIL: $what: message lacks /$pattern/:"; cat "$scratch/log"; failures=$((failures + 1))
  elif [[ "$before" != "$after" ]]; then
    echo "FAIL: $what: the folder changed"; failures=$((failures + 1))
  else
    echo "ok: $what refused"
  fi
}
crafted=$source_dir/tests/results/anytime_data/crafted
fresh() { rm -rf "$scratch/bad"; cp -r "$crafted" "$scratch/bad"; }
fresh
sed -i '3s/\[\[1,8\],\[100,2\]\]/[[1,8],[100,9]]/' "$scratch/bad/trials.jsonl"
expect_refused "a rising trace" "bad/trials.jsonl line 3 \(trial 1 of p / A\): field trace\[1\]: best value 9 not below" "$scratch/bad"
fresh
sed -i '5s/\[\[1,9\]\]/[[1,9],[61,8]]/' "$scratch/bad/trials.jsonl"
expect_refused "a trace beyond the evaluations" "bad/trials.jsonl line 5 \(trial 2 of p / A\): field trace\[1\]: evaluations 61 exceed the trial's evaluations 60" "$scratch/bad"
fresh
sed -i 's/"trace":\[[^]]*\(\],\[[^]]*\)*\]\]/"trace":[]/' "$scratch/bad/trials.jsonl"
if "$bin" report "$scratch/bad" --out "$scratch/untraced" >"$scratch/log" 2>&1 &&
   grep -q "No anytime analysis: no trial has a trace" "$scratch/untraced/report.md"; then
  echo "ok: a folder without traces reported without the anytime analysis"
else
  cat "$scratch/log"; echo "FAIL: a folder without traces"; failures=$((failures + 1))
fi
fresh
expect_refused "an empty target list" "targets: the list is empty" "$scratch/bad" --targets abs:
expect_refused "a non-finite target" "targets: inf is not finite" "$scratch/bad" --targets rel:1,inf
expect_refused "an unknown target syntax" "must start with 'rel:'" "$scratch/bad" --targets 1,2
if "$bin" report "$scratch/bad" --targets abs:5,2,1,0.5 --out "$scratch/abs" >"$scratch/log" 2>&1 &&
   grep -q "| 1 | A | 2 | 0.3452 |" "$scratch/log"; then
  echo "ok: --targets abs: list"
else
  echo "FAIL: --targets abs:5,2,1,0.5"; cat "$scratch/log"; failures=$((failures + 1))
fi

[[ $failures -eq 0 ]] && echo "anytime: all ok" || echo "anytime: $failures failures"
exit $((failures > 0))
