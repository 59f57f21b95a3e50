#!/usr/bin/env bash
# The command line's contract: exit codes and the messages a user sees.
# usage: cli_test.sh path/to/trajbench
set -u
bin=$1
failures=0
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# expect CODE PATTERN -- ARGS...: runs trajbench ARGS, checks the exit code and that the
# combined output matches the extended regular expression PATTERN.
expect() {
  local code=$1 pattern=$2
  shift 3
  local out status
  out=$("$bin" "$@" 2>&1)
  status=$?
  if [[ $status -ne $code ]] || ! grep -Eq -- "$pattern" <<<"$out"; then
    echo "FAIL: trajbench $* -> exit $status (want $code), output:"
    echo "$out" | head -20
    failures=$((failures + 1))
  else
    echo "ok: trajbench $*"
  fi
}

expect 0 "Subcommands:" -- --help
expect 0 "list the registered" -- list --help
expect 0 "^random" -- list algorithms
expect 0 "batch \(int, default 100\)" -- list algorithms
expect 0 "^sphere" -- list problems
expect 2 "unknown command 'fly'; valid commands: compare, export-ioh, list, report, reproduce, run" -- fly
expect 2 "robots not in \{problems,algorithms\}" -- list robots
out=$scratch/out
expect 2 "unknown algorithm 'sa'; valid algorithms: random" -- run -p sphere -a sa -o "$out"
expect 2 "unknown problem 'moon'" -- run -p moon -a random -o "$out"
expect 2 "random.batch = 0: must be in \[1, 1000000\]" -- run -p sphere -a random:batch=0 -o "$out"
expect 2 "unknown option 'bach' for 'random'" -- run -p sphere -a random:bach=3 -o "$out"
expect 2 "budget = 0: must be >= 1" -- run -p sphere -a random --budget 0 -o "$out"
expect 2 "give a spec file, or both --problems and --algorithms" -- run -o "$out"
expect 2 "output is required" -- run -p sphere -a random
[[ ! -e "$out" ]] || { echo "FAIL: a refused run created $out"; failures=$((failures + 1)); }
expect 0 "sphere +random +2 " -- run -q -p sphere:dimension=2 -a random --trials 2 --budget 300 -o "$out"
expect 2 "already holds results; pass --resume" -- run -q -p sphere:dimension=2 -a random --trials 2 --budget 300 -o "$out"
expect 0 "2 trials in .* \(0 run now, 2 already there\)" -- run -q -p sphere:dimension=2 -a random --trials 2 --budget 300 -o "$out" --resume
expect 2 "was written by another spec" -- run -q -p sphere:dimension=3 -a random --trials 2 --budget 300 -o "$out" --resume
[[ $(wc -l <"$out/trials.jsonl") -eq 2 ]] || { echo "FAIL: trials.jsonl changed"; failures=$((failures + 1)); }

# A spec file, with errors that name the file and the field.
cat >"$scratch/spec.json" <<'JSON'
{"name": "cli", "trials": 2, "budget": 200, "problems": ["sphere"], "algorithms": ["random"]}
JSON
expect 0 "sphere +random +3 " -- run -q "$scratch/spec.json" --trials 3 -o "$scratch/spec-out"
echo '{"trials": 2, "problems": ["sphere"], "algorithms": [{"name": "random", "optoins": {}}]}' >"$scratch/typo.json"
expect 2 "typo.json: algorithms\[0\].optoins: unknown field" -- run "$scratch/typo.json" -o "$scratch/typo-out"
echo '{"trials": 2,' >"$scratch/broken.json"
expect 2 "broken.json: not valid JSON" -- run "$scratch/broken.json" -o "$scratch/broken-out"

# Ctrl-C: exit code 130, finished trials kept, --resume completes the run.
"$bin" run -q -p rastrigin -a random --trials 200 --budget 200000 -o "$scratch/int" >/dev/null 2>&1 &
pid=$!
sleep 1
kill -INT $pid
wait $pid
status=$?
if [[ $status -ne 130 ]]; then
  echo "FAIL: Ctrl-C gave exit $status (want 130)"; failures=$((failures + 1))
else
  echo "ok: Ctrl-C exits 130"
fi
expect 0 "200 trials in" -- run -q -p rastrigin -a random --trials 200 --budget 200000 -o "$scratch/int" --resume
expect 0 "## sphere" -- report "$scratch/spec-out"
for f in report.md summary.csv report.json convergence.csv; do
  [[ -s "$scratch/spec-out/$f" ]] || { echo "FAIL: report did not write $f"; failures=$((failures + 1)); }
done
expect 2 "alpha: 0.2 not in" -- report "$scratch/spec-out" --alpha 0.2
expect 0 "wrote 3 runs to" -- export-ioh "$scratch/spec-out" "$scratch/ioh"
[[ -f "$scratch/ioh/random/IOHprofiler_f1_sphere.json" ]] || { echo "FAIL: no IOH meta-data"; failures=$((failures + 1)); }
expect 2 "is not a result folder: it has no manifest.json" -- export-ioh "$scratch" "$scratch/ioh2"

# compare: 0 no regression, 1 regression or behaviour changed, 2 unusable input.
cmp=$scratch/cmp
small=(run -q -p sphere:dimension=2 -a random --trials 8)
"$bin" "${small[@]}" --budget 2000 -o "$cmp/base" >/dev/null
"$bin" "${small[@]}" --budget 2000 --threads 2 -o "$cmp/same" >/dev/null
"$bin" "${small[@]}" --budget 50 -o "$cmp/worse" >/dev/null
expect 0 "no behaviour change.*|8 identical, 0 changed" -- compare "$cmp/base" "$cmp/same" --out "$cmp/summary.md"
grep -q "8 identical, 0 changed, 0 only in base, 0 only in new" "$cmp/summary.md" ||
  { echo "FAIL: compare --out did not write the summary"; failures=$((failures + 1)); }
expect 1 "REGRESSION in 1 of 1 cells" -- compare "$cmp/base" "$cmp/worse"
expect 1 "\| sphere \| random \| 8/8 \| .*\*\*REGRESSION\*\*: quality" -- compare "$cmp/base" "$cmp/worse"
expect 0 "no regression" -- compare "$cmp/worse" "$cmp/base"
expect 0 "no regression" -- compare "$cmp/base" "$cmp/worse" --alpha 1e-6
expect 0 "Mode: statistical \(asked for, on the same spec\)" -- compare "$cmp/base" "$cmp/same" --mode statistical
# One trial's evaluation count edited, the last trial dropped: both listed.
cp -r "$cmp/same" "$cmp/edited"
sed -i '1s/"evaluations":2000/"evaluations":1999/' "$cmp/edited/trials.jsonl"
sed -i '$d' "$cmp/edited/trials.jsonl"
expect 1 "BEHAVIOUR CHANGED" -- compare "$cmp/base" "$cmp/edited" --mode exact
expect 1 "\| sphere \| random \| [0-9]+ \| changed \| evaluations \|" -- compare "$cmp/base" "$cmp/edited"
expect 1 "6 identical, 1 changed, 1 only in base, 0 only in new" -- compare "$cmp/base" "$cmp/edited"
expect 2 "exact mode needs both folders to have run the same spec: .*base/manifest.json has spec_hash" -- compare "$cmp/base" "$cmp/worse" --mode exact
expect 2 "nothing to compare: .*base/trials.jsonl has sphere / random; .* has rastrigin / random" -- compare "$cmp/base" "$scratch/int"
expect 2 "nowhere: no such folder" -- compare "$cmp/base" "$cmp/nowhere"
mkdir -p "$cmp/manifest-only" && cp "$cmp/base/manifest.json" "$cmp/manifest-only/"
expect 2 "manifest-only/trials.jsonl: missing" -- compare "$cmp/base" "$cmp/manifest-only"
expect 2 "a12: Value 0.3 not in range" -- compare "$cmp/base" "$cmp/same" --a12 0.3
expect 2 "compare.alpha = 0: must be in \(0, 1\)" -- compare "$cmp/base" "$cmp/same" --alpha 0
expect 2 "mode: fuzzy not in" -- compare "$cmp/base" "$cmp/same" --mode fuzzy

# kill -9 at an arbitrary moment: every line left is whole or skipped, and --resume finishes.
"$bin" run -q -p rastrigin -a random --trials 200 --budget 200000 -o "$scratch/kill" >/dev/null 2>&1 &
pid=$!
sleep 0.7
kill -KILL $pid
wait $pid 2>/dev/null
expect 0 "200 trials in" -- run -q -p rastrigin -a random --trials 200 --budget 200000 -o "$scratch/kill" --resume
lines=$(wc -l <"$scratch/kill/trials.jsonl")
[[ $lines -eq 200 ]] || { echo "FAIL: after kill -9 and resume, $lines lines (want 200)"; failures=$((failures + 1)); }

if [[ $failures -ne 0 ]]; then
  echo "$failures CLI check(s) failed"
  exit 1
fi
echo "all CLI checks passed"
