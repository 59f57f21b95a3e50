#!/usr/bin/env bash
# Contained trials (docs/contained-trials.md): an algorithm that crashes, aborts, throws an odd
# thing, exits, overflows its stack, loops for ever or evaluates a point outside the contract,
# run next to a healthy one. Each time: exit 1; the healthy algorithm's trials all written and
# identical to a run without the bad one; the bad one's trials failed with the reason; no
# process left behind. Then: isolation changes no result; an interrupted isolated trial is not
# recorded and --resume reruns it; a killed run leaves no worker.
# usage: contain_test.sh path/to/trajbench DIR_OF_TEST_PLUGINS [sanitized]
set -u
bin=$1 plugins=$2 tree=${3:-}
failures=0
scratch=$(mktemp -d)
trap 'pkill -KILL -f -- "$scratch/" 2>/dev/null; rm -rf "$scratch"' EXIT
unset TRAJBENCH_PLUGINS

source "$(dirname "$0")/../support/expect.sh"  # expect CODE PATTERN -- ARGS...
check() {  # check DESCRIPTION COMMAND...
  if "${@:2}"; then echo "ok: $1"; else echo "FAIL: $1"; failures=$((failures + 1)); fi
}
# Every worker's command line holds the plugin's path, and this copy is in the scratch folder
# alone: a process whose command line names it is one of this test's.
cp "$plugins/test_plugin_misbehave.so" "$scratch/misbehave.so"
plugin=$scratch/misbehave.so
expect_command=("$bin" --plugin "$plugin")
no_process_left() {  # none of this test's processes runs, after a moment to be reaped
  sleep 0.3
  ! pgrep -f -- "$scratch/" >/dev/null
}

# records DIR ALGORITHM: the algorithm's records, sorted, without wall_seconds (a timing).
records() {
  /usr/bin/python3 - "$1" "$2" <<'EOF'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1] + "/trials.jsonl")]
rows = [r for r in rows if r["algorithm"] == sys.argv[2]]
for r in rows:
    r.pop("wall_seconds")
print(json.dumps(sorted(rows, key=lambda r: (r["problem"], r["trial"])), sort_keys=True))
EOF
}
# failed_with DIR ALGORITHM COUNT PATTERN: COUNT records, every one failed, its message matching.
failed_with() {
  /usr/bin/python3 - "$@" <<'EOF'
import json, re, sys
folder, algorithm, count, pattern = sys.argv[1:5]
rows = [json.loads(l) for l in open(folder + "/trials.jsonl")]
rows = [r for r in rows if r["algorithm"] == algorithm]
bad = [r for r in rows if r["termination"] != "failed" or not re.search(pattern, r["message"])]
if len(rows) != int(count) or bad:
    print(len(rows), "records;", [(r["termination"], r["message"]) for r in bad][:2])
    sys.exit(1)
EOF
}

common=(run -q -p sphere:dimension=3 --trials 3 --budget 200 --trial-timeout 1)
expect 0 "3 trials in" -- "${common[@]}" -a random -o "$scratch/healthy"
healthy=$(records "$scratch/healthy" random)
# Under AddressSanitizer its own handler takes a SIGSEGV (a stack overflow too): the worker
# then exits with status 1 or aborts, which is still that trial's failure, by another reason.
crash="killed by signal 11 \(SIGSEGV"
if [[ $tree == sanitized ]]; then
  crash="isolated trial: its process (was killed by signal|exited with status) .*before the trial ended"
fi
for case in "segfault:$crash" \
            "abort:killed by signal 6 \(SIGABRT" \
            "throw42:threw an exception that is not a std::exception" \
            "exit0:its process exited with status 0 before the trial ended" \
            "stack:$crash" \
            "loop:the time limit of 1 s was exceeded; its process was killed" \
            "dimension:evaluation 6: the point has 1 coordinate, the problem has 3" \
            "outside:evaluation 6: the point coordinate 0 = 1000000000 is outside the bounds \[-5.12, 5.12\]" \
            "nan:evaluation 6: the point coordinate 0 = nan is not a finite number"; do
  how=${case%%:*} reason=${case#*:}
  out=$scratch/$how
  expect 1 "6 trials in .*3 failed" -- "${common[@]}" -a misbehave:how=$how -a random -o "$out"
  check "$how: the healthy trials as without it" test "$(records "$out" random)" = "$healthy"
  check "$how: its trials failed with the reason" failed_with "$out" misbehave 3 "$reason"
  check "$how: no process left behind" no_process_left
done
# Only the plugin's trials ran in workers (auto), one worker each after each crash: the count
# is printed with the cost.
expect 1 "isolation: 3 trials in worker processes \(3 started\)" -- \
  run -p sphere:dimension=3 --trials 3 --budget 200 -a misbehave:how=abort -a random \
  -o "$scratch/counted"

# A client that cannot start: its trials fail naming the command, and the folder reports.
expect 1 'could not find the command "no_such_client"' -- run -q -p sphere:dimension=2 \
  -a external:command=no_such_client --trials 2 --budget 50 -o "$scratch/no-client"
expect 0 "Failed trials: 2 of 2 of external" -- report "$scratch/no-client" --out "$scratch/no-client/r"
check "report.md marks the failed cell" grep -q "external ⚠ 2 failed" "$scratch/no-client/r/report.md"
check "summary.csv counts them" grep -q "^sphere,external,failed,2$" "$scratch/no-client/r/summary.csv"

# Edges: a spec that never ends is refused at its limit; more shards than trials leave an
# empty shard, a valid folder that merges; a budget that cuts a schedule short is warned of.
expect 2 "/dev/zero: more than 16 MiB: not a spec file" -- run /dev/zero -o "$scratch/zero"
check "/dev/zero: no folder" test ! -e "$scratch/zero"
shards=()
for k in 0 1 2; do
  expect 0 "trials in" -- run -q -p sphere -a random --trials 2 --budget 50 --shard $k/3 \
    -o "$scratch/shard$k"
  shards+=("$scratch/shard$k")
done
empty_shards=0
for shard in "${shards[@]}"; do [[ -s $shard/trials.jsonl ]] || empty_shards=$((empty_shards + 1)); done
check "one of the three shards is empty" test $empty_shards -eq 1
expect 0 "" -- merge "$scratch/merged" "${shards[@]}"
check "merged: both trials" test "$(wc -l <"$scratch/merged/trials.jsonl")" -eq 2
mkdir "$scratch/not-empty" && touch "$scratch/not-empty/notes.txt"
expect 2 "is not an empty folder" -- merge "$scratch/not-empty" "${shards[@]}"
expect 0 "warning: gwo on sphere: its schedule takes [0-9]+ evaluations, the budget of 500" -- \
  run -q -p sphere -a gwo --budget 500 -o "$scratch/gwo"
expect 2 "option 'population' given twice" -- run -q -p sphere -a pso:population=5,population=6 \
  -o "$scratch/twice"

# Plugins from TRAJBENCH_PLUGINS reach the workers too (on their command line, not twice).
expect_command=("$bin")
TRAJBENCH_PLUGINS=$plugin expect 0 "2 trials in" -- run -q -p sphere -a misbehave --isolate always \
  --trials 2 --budget 50 -o "$scratch/env"
expect_command=("$bin" --plugin "$plugin")

# Isolation changes no result: the same records with and without it, every trial isolated.
for mode in always never; do
  expect 0 "6 trials in" -- run -q -p rastrigin:dimension=4 -a misbehave -a pso --trials 3 \
    --budget 500 --isolate $mode -o "$scratch/iso-$mode"
done
for algorithm in misbehave pso; do
  check "isolate always = never ($algorithm)" \
    test "$(records "$scratch/iso-always" $algorithm)" = "$(records "$scratch/iso-never" $algorithm)"
done
expect 0 "no behaviour change" -- compare "$scratch/iso-never" "$scratch/iso-always" --mode exact
expect 2 "a time limit needs isolated trials" -- run -q -p sphere -a random --isolate never \
  --trial-timeout 5 -o "$scratch/refused"
expect 2 "isolate.*must be one of auto, always, never" -- run -q -p sphere -a random \
  --isolate sometimes -o "$scratch/refused"

# An interrupt ends an isolated trial at once, unrecorded; --resume runs it again.
for signal in TERM INT; do
  out=$scratch/stopped-$signal
  "$bin" --plugin "$plugin" run -q -p sphere:dimension=3 -a misbehave:how=loop -a random \
    --trials 2 --budget 200 -o "$out" >/dev/null 2>&1 &
  pid=$!
  for _ in $(seq 100); do [[ -s $out/trials.jsonl ]] && break; sleep 0.05; done
  sleep 0.3
  start=$(date +%s%N)
  kill -$signal $pid
  wait $pid
  rc=$?
  took_ms=$(( ($(date +%s%N) - start) / 1000000 ))
  want=$([[ $signal == TERM ]] && echo 143 || echo 130)
  check "SIG$signal: exit $want (got $rc)" test $rc -eq $want
  check "SIG$signal: stopped within 2 s (took $took_ms ms)" test $took_ms -lt 2000
  check "SIG$signal: the interrupted trials are not recorded" \
    test "$(grep -c '"misbehave"' "$out/trials.jsonl")" -eq 0
  check "SIG$signal: no process left behind" no_process_left
done
expect 1 "4 trials in .* \([0-9] run now, [0-9] already there, 2 failed\)" -- run -q \
  -p sphere:dimension=3 -a misbehave:how=loop -a random --trials 2 --budget 200 \
  --trial-timeout 0.5 -o "$scratch/stopped-TERM" --resume
check "resumed: the loop's trials failed by the limit" \
  failed_with "$scratch/stopped-TERM" misbehave 2 "time limit of 0.5 s"

# An external client is stopped at once by an interrupt, in a worker or in-process, and its
# trial is not recorded (it would otherwise wait out the client's timeout and fail).
for mode in auto never; do
  out=$scratch/client-$mode
  "$bin" run -q -p sphere -a "external:command=sleep 60 # $scratch/,timeout=30" --isolate $mode \
    --budget 50 -o "$out" >/dev/null 2>&1 &
  pid=$!
  for _ in $(seq 100); do [[ -s $out/manifest.json ]] && break; sleep 0.05; done
  sleep 0.5
  start=$(date +%s%N)
  kill -TERM $pid
  wait $pid
  rc=$?
  took_ms=$(( ($(date +%s%N) - start) / 1000000 ))
  check "external, isolate $mode: SIGTERM exits 143 (got $rc)" test $rc -eq 143
  check "external, isolate $mode: stopped within 2 s (took $took_ms ms)" test $took_ms -lt 2000
  check "external, isolate $mode: nothing recorded" test ! -s "$out/trials.jsonl"
  check "external, isolate $mode: no client left behind" no_process_left
done

# A folder another run is writing: "in use" (exit 3, naming the holder) before anything about
# its contents, with or without --resume.
busy=(run -q -p sphere:dimension=3 -a misbehave:how=loop --trials 1 --budget 200 -o "$scratch/busy")
"$bin" --plugin "$plugin" "${busy[@]}" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 100); do [[ -s $scratch/busy/manifest.json ]] && break; sleep 0.05; done
expect 3 "busy is in use by another trajbench run \(pid $pid on host" -- "${busy[@]}"
expect 3 "busy is in use by another trajbench run \(pid $pid on host" -- "${busy[@]}" --resume
kill -TERM $pid
wait $pid

# A plugin whose start-up hangs in the worker: the run ends after --startup-timeout with exit 2
# naming the worker, and leaves no process behind.
MISBEHAVE_HANG_IN_WORKER=1 expect 2 "did not start: it was not ready within 1 s and was killed" \
  -- run -q -p sphere:dimension=3 -a misbehave --trials 1 --budget 200 --startup-timeout 1 \
  -o "$scratch/hang-at-start"
check "a worker that hangs at start-up: no process left behind" no_process_left

# A runner killed outright (SIGKILL) takes its workers with it.
"$bin" --plugin "$plugin" run -q -p sphere:dimension=3 -a misbehave:how=loop --trials 2 \
  --budget 200 -o "$scratch/killed" >/dev/null 2>&1 &
pid=$!
sleep 1
kill -KILL $pid
wait $pid 2>/dev/null
check "SIGKILL of the runner: no worker left behind" no_process_left

echo "$failures failure(s)"
[[ $failures -eq 0 ]]
