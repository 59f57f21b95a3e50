#!/usr/bin/env bash
# The command line's contract: exit codes and the messages a user sees.
# usage: cli_test.sh path/to/trajbench
set -u
bin=$1
failures=0
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

source "$(dirname "$0")/../support/expect.sh"  # expect CODE PATTERN -- ARGS...
expect_command=("$bin")

expect 0 "Subcommands:" -- --help
expect 0 "list the registered" -- list --help
expect 0 "^random" -- list algorithms
expect 0 "batch \(int, default 100\)" -- list algorithms
expect 0 "^sphere" -- list problems
expect 2 "unknown command 'fly'; valid commands: archive, compare, eval, export, export-ioh, list, merge, reference, report, reproduce, robot, run" -- fly
expect 2 "robots not in \{problems,algorithms,suites,spec-fields\}" -- list robots
# The machine-readable listings the reference pages are generated from (scripts/gen_reference.py).
expect 0 '"name": "alpha",' -- list algorithms --json
expect 0 '"default": 0.7,' -- list algorithms --json
expect 0 '"name": "delta2d",' -- list problems --json
expect 0 '"path": "algorithms\[i\]\.per_problem\.<label>"' -- list spec-fields --json
expect 0 '"name": "instances_hash",' -- list spec-fields --json
expect 0 "^    --  trials \(integer, default 1\): must be >= 1" -- list spec-fields
expect 2 "list suites --json: not available" -- list suites --json
for what in problems algorithms spec-fields; do
  if ! "$bin" list $what --json | /usr/bin/python3 -c 'import json, sys; json.load(sys.stdin)'; then
    echo "FAIL: list $what --json is not one JSON document"
    failures=$((failures + 1))
  fi
done
out=$scratch/out
# trajbench reference: bad input is refused with exit 2.
expect 2 "'sphere' is not a trajectory task" -- reference sphere --quiet
expect 2 "unknown problem 'moon'" -- reference moon --quiet
expect 2 "unknown option 'sed' for 'maze2d'" -- reference maze2d --set sed=3 --quiet
expect 0 "maze2d: LB = 235.2557.*certified" -- reference maze2d --quiet -o "$scratch/maze2d.json"
# A recomputed reference starts from the committed one's UB trajectory: cut at once, its UB is
# the committed UB.
committed_ub=$(/usr/bin/python3 -c 'import json, sys; print("%.6f" % json.load(open(sys.argv[1]))["ub"])' \
  "$(dirname "$0")/../../problems/references/maze3d.json")
expect 0 "maze3d: LB = .*, UB = $committed_ub, " -- reference maze3d --quiet --threads 1 --time-limit 0.05
expect 2 "unknown algorithm 'sa'; valid algorithms: random" -- run -p sphere -a sa -o "$out"
expect 2 "unknown problem 'moon'" -- run -p moon -a random -o "$out"
expect 2 "random.batch = 0: must be in \[1, 1000000\]" -- run -p sphere -a random:batch=0 -o "$out"
expect 2 "unknown option 'bach' for 'random'" -- run -p sphere -a random:bach=3 -o "$out"
expect 2 "budget = \"0\": must be an integer >= 1" -- run -p sphere -a random --budget 0 -o "$out"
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
# The registry's errors carry the file's name too.
echo '{"problems": ["sphere"], "algorithms": [{"name": "es11"}]}' >"$scratch/unknown.json"
expect 2 "unknown.json: algorithms\[0\] \(es11\): unknown algorithm 'es11'" -- run "$scratch/unknown.json" -o "$scratch/unknown-out"
echo '{"problems": ["sphere"], "algorithms": [{"name": "pso", "options": {"groups": 0}}]}' >"$scratch/option.json"
expect 2 "option.json: .*pso.groups = 0: must be >= 1" -- run "$scratch/option.json" -o "$scratch/option-out"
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
expect 0 "Targets: 51 relative deltas from 100 to 1e-08" -- report "$scratch/spec-out" --out "$scratch/bbob" --targets bbob
expect 2 "--targets 'coco': must start with 'rel:' .* or be 'bbob'" -- report "$scratch/spec-out" --targets coco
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
expect 1 "REGRESSION in 1 of 1 cells" -- compare "$cmp/base" "$cmp/worse" --json "$cmp/c.json" --junit "$cmp/c.xml"
grep -q '"verdict": "regression"' "$cmp/c.json" || { echo "FAIL: compare --json"; failures=$((failures + 1)); }
grep -q '<testcase classname="trajbench.compare.sphere" name="sphere / random">' "$cmp/c.xml" &&
  grep -q '<failure message="quality' "$cmp/c.xml" || { echo "FAIL: compare --junit"; failures=$((failures + 1)); }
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
expect 2 "--a12 = \"0.3\": must be a number in \[0.5, 1\]" -- compare "$cmp/base" "$cmp/same" --a12 0.3
expect 2 "--alpha = \"0\": must be a number in \(0, 1\]" -- compare "$cmp/base" "$cmp/same" --alpha 0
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

# The delta robot (mm, degrees); "no solution" is an answer, exit 1.
expect 0 "^theta = \(32.782342, -39.779344, 14.587570\) deg" -- robot ik 250 250 -500
expect 0 "^theta = \(-20.547278, -20.547278, -20.547278\) deg" -- robot ik 0 0 -900 --geometry 567,76,524,1244
expect 0 "^P = \(108.135408, -180.348352, -1243.541253\) mm" -- robot fk 10 20 30 --geometry 567,76,524,1244
expect 0 "knees out" -- robot fk 0 0 0
expect 1 "^unreachable" -- robot ik 0 0 -200
expect 2 "position: At least 3 required" -- robot ik 1 2
expect 2 "--geometry = \"1,2\": needs 4 lengths" -- robot fk 0 0 0 --geometry 1,2
expect 2 "geometry.forearm = -7: must be > 0" -- robot fk 0 0 0 --geometry 400,100,300,-7
expect 2 "A subcommand is required" -- robot

# Evaluating one decision vector (a coarse delta2d keeps the suite fast).
d2=(--set resolution=2,cell_mm=20)
expect 0 "^delta2d: F' = 2745.525799, F = 132.265212, infeasible \(0 of 4 segments inside\)" -- eval delta2d --x -40,10,0,10,20,5 "${d2[@]}"
expect 0 "  4  \(20.00, 5.00\) +\(50.00, 0.00\) +30.0000 +30.4138 +[0-9]+  no" -- eval delta2d --x -40,10,0,10,20,5 "${d2[@]}"
expect 0 "\"penalised_cost\": 2745.5257" -- eval delta2d --x -40,10,0,10,20,5 --json "${d2[@]}"
expect 0 "duration t = sum rho / omega_max = 120 / 60 = 2 s" -- eval delta2d --x -40,10,0,10,20,5 --omega-max 60 "${d2[@]}"
expect 0 "^sphere: f = 5, feasible" -- eval sphere --x 1,2 --set dimension=2
expect 0 "^maze2d: F' = [0-9.]+, F = [0-9.]+, infeasible" -- eval maze2d --x 0,0,1,1,2,2,3,3,4,4,5,5,6,6
expect 2 "--x has 2 values; delta2d needs 6" -- eval delta2d --x 1,2 "${d2[@]}"
expect 2 "--x = \"1,a\": 'a' is not a finite number" -- eval sphere --x 1,a
expect 2 "delta2d.n = 0: must be in \[1, 100\]" -- eval delta2d --x 1 --set n=0
expect 2 "delta3d.start = \(0, 0, -600\) mm: inside the obstacle C" -- eval delta3d --x 1 --set start=0,0,-600,cell_mm=20
expect 2 "delta3d.end = \(0, 0, -50\) mm: outside the modelled output box" -- eval delta3d --x 1 --set end=0,0,-50,cell_mm=20
expect 2 "maze2d.start = \(-120, 0\) mm: outside the domain" -- eval maze2d --x 1 --set start=-120,0

# Exports: JSON for every cell set, STL for the 3D ones, one JSON per trajectory.
out=$(mktemp -d)
expect 0 "A_P.stl  A_P: boundary, [0-9]+ triangles \(mm\)" -- export delta2d -o "$out/d2" "${d2[@]}" --x -40,10,0,10,20,5
for f in task.json A_theta.json A_P.json A_P.stl A_P_free.json A_P_free.stl trajectory_0.json; do
  if [[ ! -s "$out/d2/$f" ]]; then echo "FAIL: export did not write $f"; failures=$((failures + 1)); fi
done
if [[ -e "$out/d2/A_theta.stl" ]]; then echo "FAIL: a 2D set exported as STL"; failures=$((failures + 1)); fi
expect 0 "free.json  free: [0-9]+ cells" -- export maze2d -o "$out/maze"
expect 2 "export: 'sphere' is not a trajectory problem" -- export sphere -o "$out/s"
expect 2 "export: trajectory 0 has 2 values; maze2d needs 14" -- export maze2d -o "$out/maze" --x 1,2

# Strict numbers: refused with the value as given, exit 2, nothing written.
strict=$scratch/strict
run_small=(run -q -p sphere:dimension=2 -a random -o "$strict")
expect 2 "trials = \"0x10\": must be an integer >= 1" -- "${run_small[@]}" --trials 0x10
expect 2 "trials = \"2147483648\": must be an integer >= 1" -- "${run_small[@]}" --trials 2147483648
expect 2 "trials = \"4294967297\": must be an integer >= 1" -- "${run_small[@]}" --trials 4294967297
expect 2 "budget = \"2\^63\": must be an integer >= 1" -- "${run_small[@]}" --budget '2^63'
expect 2 "budget = \"9223372036854775808\": must be an integer >= 1" -- "${run_small[@]}" --budget 9223372036854775808
expect 2 "budget = \"18446744073709551615\": must be an integer >= 1" -- "${run_small[@]}" --budget 18446744073709551615
expect 2 "seed = \"-1\": must be an integer in \[0, 2\^64 - 1\]" -- "${run_small[@]}" --seed -1
expect 2 "seed = \"18446744073709551616\": must be an integer in \[0, 2\^64 - 1\]" -- "${run_small[@]}" --seed 18446744073709551616
expect 2 "threads = \"100000\": must be an integer in \[1, 1024\]" -- "${run_small[@]}" --threads 100000
expect 2 "threads = \"0\": must be an integer in \[1, 1024\]" -- reproduce --quick -o "$strict" --threads 0
expect 2 "random.batch = \"1.5\": must be an integer" -- run -q -p sphere -a random:batch=1.5 -o "$strict"
expect 2 "maze2d.epsilon = \"inf\": must be a finite number" -- run -q -p maze2d:epsilon=inf -a random -o "$strict"
expect 2 "crs2.population = 1: must be 0 \(NLopt's default\) or >= dimension \+ 1 = 7" -- "${run_small[@]/sphere:dimension=2/sphere}" -a crs2:population=1
[[ ! -e "$strict" ]] || { echo "FAIL: a refused run created $strict"; failures=$((failures + 1)); }
expect 2 "--x = \"nan,0,0,0,0,0\": 'nan' is not a finite number" -- eval delta2d --x nan,0,0,0,0,0
expect 2 "omega-max = \"nan\": must be a finite number > 0" -- eval delta2d --x 0,0,0,0,0,0 --omega-max nan
expect 2 "omega-max = \"inf\": must be a finite number > 0" -- eval delta2d --x 0,0,0,0,0,0 --omega-max inf
expect 2 "must be a finite number" -- robot ik 0 0 nan
cat >"$scratch/deep.json" <<JSON
{"problems": ["sphere"], "algorithms": [{"name": "ga", "options": {"alpha": $(printf '%.0s[' {1..60000})1$(printf '%.0s]' {1..60000})}}]}
JSON
expect 2 "deep.json: nested deeper than 64 levels" -- run "$scratch/deep.json" -o "$strict"
echo '{"problems": ["sphere"], "algorithms": [{"name": "ga", "options": {"mutation": 1e400}}]}' >"$scratch/huge.json"
expect 2 "huge.json: not valid JSON: number overflow" -- run "$scratch/huge.json" -o "$strict"
echo '{"trials": 4294967297, "problems": ["sphere"], "algorithms": ["random"]}' >"$scratch/wrap.json"
expect 2 "wrap.json.trials: 4294967297 must be an integer >= 1" -- run "$scratch/wrap.json" -o "$strict"
echo '{"threads": 4294967297, "problems": ["sphere"], "algorithms": ["random"]}' >"$scratch/threads.json"
expect 2 "threads.json.threads: 4294967297 must be an integer in \[1, 1024\]" -- run "$scratch/threads.json" -o "$strict"
[[ ! -e "$strict" ]] || { echo "FAIL: a refused run created $strict"; failures=$((failures + 1)); }
expect 0 "sphere +random +1 " -- run -q -p sphere:dimension=2 -a random --trials 1 --budget 100 --threads 1024 -o "$strict"
expect 2 "tolerance = \"nan\": must be a finite number >= 0" -- report "$strict" --tolerance nan
expect 2 "a12 = \"nan\": must be a number in \[0.5, 1\]" -- compare "$strict" "$strict" --a12 nan
sed -i 's/"trial":0/"trial":4294967296/' "$strict/trials.jsonl"
expect 2 "trials.jsonl line 1: trial record field 'trial' = 4294967296: must be an integer" -- report "$strict"
rm -rf "$out"

# Hardening: exit codes 2 (bad input), 3 (cannot read/write), 143 (SIGTERM).
h=$scratch/hard
mkdir -p "$h"
expect 2 "unknown command 'nosuchcommand'; valid commands" -- nosuchcommand --help
expect 2 "unknown option '--bogus' before the command" -- --bogus
expect 2 "unknown option '--bogus' before the command" -- --bogus list problems
expect 0 "[0-9]" -- --version
expect 2 "unknown command 'fly'" -- --help fly
out=$("$bin" report "$scratch/spec-out" --tolerance -1 2>&1)
if [[ $? -ne 2 ]] || ! grep -q -- '--tolerance = "-1": must be a finite number >= 0' <<<"$out" || [[ ${#out} -gt 300 ]]; then
  echo "FAIL: report --tolerance -1 gave: $out"; failures=$((failures + 1))
else
  echo "ok: CLI range errors print the bound as written"
fi
expect 2 'omega-max = "0": must be a finite number > 0' -- eval sphere --x 1,2 --set dimension=2 --omega-max 0
echo '{"problems": ["sphere"], "algorithms": [{"name": "ga", "options": {"alpha": 1e400}}]}' >"$h/huge.json"
expect 2 "huge.json: not valid JSON: .*number overflow" -- run "$h/huge.json" -o "$h/huge-out"
expect 2 "trials = 2147483647: must be <= 100000 per problem and algorithm" -- run -p sphere -a random --trials 2147483647 -o "$h/many"
[[ ! -e "$h/many" ]] || { echo "FAIL: a refused run created $h/many"; failures=$((failures + 1)); }
echo '{"problems": [{"name": "sphere", "label": "a,b"}], "algorithms": ["random"]}' >"$h/comma.json"
expect 2 "problems\[0\]: label \"a,b\": must not hold ','" -- run "$h/comma.json" -o "$h/comma-out"
: >"$h/a-file"
expect 3 "cannot create the result folder .*a-file" -- run -q -p sphere -a random --trials 1 --budget 10 -o "$h/a-file"
expect 3 "cannot create the result folder /dev/null" -- run -q -p sphere -a random --trials 1 --budget 10 -o /dev/null
if [[ $(id -u) -ne 0 ]]; then  # root writes anywhere
  mkdir -p "$h/read-only" && chmod 555 "$h/read-only"
  expect 3 "cannot write into .*read-only: Permission denied" -- run -q -p sphere -a random --trials 1 --budget 10 -o "$h/read-only"
  chmod 755 "$h/read-only"
fi
# A manifest whose spec.name is a number; trials with no manifest; a duplicate; a partial folder.
small=(run -q -p sphere:dimension=2 -a random --trials 3 --budget 100)
"$bin" "${small[@]}" -o "$h/ok" >/dev/null
cp -r "$h/ok" "$h/named"
sed -i 's/"name": "experiment"/"name": 5/' "$h/named/manifest.json"
expect 2 "manifest.json.spec.name: must be a string" -- report "$h/named"
cp -r "$h/ok" "$h/orphans" && rm "$h/orphans/manifest.json"
expect 2 "holds trials.jsonl but no manifest.json" -- "${small[@]}" -o "$h/orphans" --resume
[[ $(wc -l <"$h/orphans/trials.jsonl") -eq 3 ]] || { echo "FAIL: orphan trials.jsonl changed"; failures=$((failures + 1)); }
cp -r "$h/ok" "$h/dup" && head -1 "$h/ok/trials.jsonl" >>"$h/dup/trials.jsonl"
expect 2 "dup/trials.jsonl line 4 \(trial [0-9] of sphere / random\): field trial: appears twice \(first at line 1\)" -- report "$h/dup"
expect 2 "appears twice" -- "${small[@]}" -o "$h/dup" --resume
expect 2 "appears twice" -- export-ioh "$h/dup" "$h/dup-ioh"
cp -r "$h/ok" "$h/partial" && sed -i '$d' "$h/partial/trials.jsonl"
expect 0 "partial folder: 2 of 3 trials; missing: sphere / random trial [0-9]" -- report "$h/partial"
grep -q "Incomplete" "$h/partial/report.md" || { echo "FAIL: report.md does not say the folder is partial"; failures=$((failures + 1)); }
sed -i 's/"evaluations":100,/"evaluations":-5,/' "$h/partial/trials.jsonl"
expect 2 "field evaluations: -5 must be in \[0, 100\]" -- report "$h/partial"
# One reader: report, compare, merge and export-ioh refuse a broken folder with exit 2 and one
# message, and write nothing.
one_reader() {  # FOLDER PATTERN
  local folder=$1 pattern=$2 first="" message status
  local -a commands=("report $folder" "compare $h/ok $folder" "merge $h/one-out $h/ok $folder"
                     "export-ioh $folder $h/one-ioh")
  for command in "${commands[@]}"; do
    # shellcheck disable=SC2086  # the folders hold no spaces
    message=$("$bin" $command 2>&1 >/dev/null)
    status=$?
    if [[ $status -ne 2 ]] || ! grep -Eq -- "$pattern" <<<"$message"; then
      echo "FAIL: $command -> exit $status (want 2, /$pattern/): $message"; failures=$((failures + 1))
    elif [[ -n $first && $message != "$first" ]]; then
      echo "FAIL: $command says '$message', report said '$first'"; failures=$((failures + 1))
    else
      echo "ok: $command refused"
    fi
    [[ -n $first ]] || first=$message
  done
  if [[ -e $h/one-out || -e $h/one-ioh || -e $folder/report.md ]]; then
    echo "FAIL: a reader of $folder wrote before refusing"; failures=$((failures + 1))
  fi
  rm -rf "$h/one-out" "$h/one-ioh"
}
cp -r "$h/ok" "$h/rising"
sed -i '1s/"trace":\[[^]]*\(\],\[[^]]*\)*\]\]/"trace":[[1,1.0],[2,2.0]]/' "$h/rising/trials.jsonl"
one_reader "$h/rising" "rising/trials.jsonl line 1 \(trial [0-9] of sphere / random\): field trace\[1\]: best value 2 not below the previous point's 1"
cp -r "$h/ok" "$h/past"
sed -i '2s/"trace":\[[^]]*\(\],\[[^]]*\)*\]\]/"trace":[[101,1.0]]/' "$h/past/trials.jsonl"
one_reader "$h/past" "past/trials.jsonl line 2 \(trial [0-9] of sphere / random\): field trace\[0\]: evaluations 101 exceed the trial's evaluations 100"
cp -r "$h/ok" "$h/short"
sed -i '1s/"best_point":\[[^]]*\]/"best_point":[0.5]/' "$h/short/trials.jsonl"
one_reader "$h/short" "short/trials.jsonl line 1 \(trial [0-9] of sphere / random\): field best_point: 1 coordinates, but the manifest's problem_info.sphere.dimension is 2"
cp -r "$h/ok" "$h/slow"
sed -i '3s/"wall_seconds":[^,}]*/"wall_seconds":-5/' "$h/slow/trials.jsonl"
one_reader "$h/slow" "slow/trials.jsonl line 3 \(trial [0-9] of sphere / random\): field wall_seconds: -5 must be a finite number >= 0"
# A folder whose path is not UTF-8 (the result files are JSON, which holds UTF-8 only): every
# reader refuses it at the start, and merge leaves nothing behind, no manifest.json.tmp either.
cp -r "$h/ok" "$h/"$'\xff'
one_reader "$h/"$'\xff' "the result folder .*/hard/\\\\xFF has a path that is not valid UTF-8"
expect 2 "merge: the output folder .*/hard/\\\\xFE has a path that is not valid UTF-8" -- merge "$h/"$'\xfe' "$h/ok"
[[ ! -e "$h/"$'\xfe' ]] || { echo "FAIL: merge created its refused output folder"; failures=$((failures + 1)); }
expect 2 "-o: the result folder's path is not valid UTF-8" -- run -q -p sphere -a random --trials 1 --budget 10 -o "$h/"$'\xfd'
expect 2 "-o: the result folder's path is not valid UTF-8" -- reproduce --quick --quiet -o "$h/"$'\xfd'
[[ ! -e "$h/"$'\xfd' ]] || { echo "FAIL: a refused run created its folder"; failures=$((failures + 1)); }
# export-ioh into a non-empty folder, export over another task's export: refused unless --force.
expect 2 "is not an empty folder" -- export-ioh "$h/ok" "$h/ok"
expect 0 "wrote 3 runs" -- export-ioh "$h/ok" "$h/ioh"
expect 2 "is not an empty folder" -- export-ioh "$h/ok" "$h/ioh"
expect 0 "wrote 3 runs" -- export-ioh "$h/ok" "$h/ioh" --force
expect 0 "free.json" -- export maze2d -o "$h/export"
expect 0 "free.json" -- export maze2d -o "$h/export"
expect 2 "holds the export of another task" -- export maze2d --set seed=9 -o "$h/export"
expect 0 "free.json" -- export maze2d --set seed=9 -o "$h/export" --force

# SIGTERM: exit 143, "terminated", finished trials kept. Then two `run --resume` at once on one
# folder: the second is refused with the lock's message and the folder ends without duplicates.
long=(run -q -p rastrigin -a random --trials 200 --budget 200000 -o "$h/term")
"$bin" "${long[@]}" >/dev/null 2>"$h/term.err" &
pid=$!
sleep 1
kill -TERM $pid
wait $pid
status=$?
if [[ $status -ne 143 ]] || ! grep -q "^terminated: [0-9]* of 200 trials" "$h/term.err"; then
  echo "FAIL: SIGTERM gave exit $status (want 143): $(cat "$h/term.err")"; failures=$((failures + 1))
else
  echo "ok: SIGTERM exits 143 and says terminated"
fi
"$bin" "${long[@]}" --resume >/dev/null 2>&1 &
pid=$!
for _ in $(seq 50); do grep -q "\"pid\":$pid" "$h/term/trajbench.lock" 2>/dev/null && break; sleep 0.1; done
expect 3 "term is in use by another trajbench run \(pid $pid on host .* since .*; lock .*trajbench.lock\)" -- "${long[@]}" --resume
wait $pid
[[ $? -eq 0 ]] || { echo "FAIL: the first resume did not finish"; failures=$((failures + 1)); }
keys=$(grep -o '"trial":[0-9]*' "$h/term/trials.jsonl" | sort -u | wc -l)
lines=$(wc -l <"$h/term/trials.jsonl")
if [[ $keys -ne 200 || $lines -ne 200 ]]; then
  echo "FAIL: after two concurrent resumes, $lines lines, $keys distinct trials (want 200)"; failures=$((failures + 1))
else
  echo "ok: a second concurrent resume is refused; no duplicates"
fi

# Benchmark suites: listed, refused with a reason, run and reported across instances.
expect 0 "^trajbench-v1 \(version 1, 24 instances, hash [0-9a-f]{16}\)" -- list suites
expect 0 "m2-narrow = maze2d" -- list suites
expect 2 "no such suite; valid suites: trajbench-v1" -- run --suite trajbench-v9 -o "$scratch/s"
expect 2 "no scale 'huge'; valid scales: full, quick" -- run --suite trajbench-v1 --scale huge -o "$scratch/s"
expect 2 "-a nosuch: neither an algorithm of trajbench-v1@quick \(its labels: GA, PSO" -- run --suite trajbench-v1 -a nosuch -o "$scratch/s"
expect 2 "a suite's instances are fixed" -- run --suite trajbench-v1 -p sphere -o "$scratch/s"
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
expect 2 "trajbench-v1.json \(scale huge\)|no scale 'huge'" -- run "$source_dir/experiments/suites/trajbench-v1.json" --scale huge -o "$scratch/s"
expect 0 "48 trials in" -- run --suite trajbench-v1 -a CRS2 DE --trials 1 --budget 100 --quiet -o "$scratch/suite"
expect 0 "# Suite trajbench-v1@quick" -- report "$scratch/suite" --no-anytime
expect 0 "### maze3d \(2 instances: m3-s1, m3-dense\)" -- report "$scratch/suite" --no-anytime
[[ -s "$scratch/suite/suite.json" ]] || { echo "FAIL: no suite.json"; failures=$((failures + 1)); }

if [[ $failures -ne 0 ]]; then
  echo "$failures CLI check(s) failed"
  exit 1
fi
echo "all CLI checks passed"
