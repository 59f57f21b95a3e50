#!/usr/bin/env bash
# Scale-out: shards merged and mpirun runs repeat a single run's results trial for
# trial (compare --mode exact), a killed worker or rank 0 is finished by --resume on another
# rank count, and bad shard specs and merges are refused with exit 2.
# usage: scale_out_test.sh path/to/trajbench shards|mpi [path/to/mpirun]
set -euo pipefail
tb=$1
mode=$2
mpirun=${3:-}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# A tiny spec: 3 problems of different cost x 2 algorithms x 4 trials, a few seconds in all.
cat >"$scratch/spec.json" <<'JSON'
{"name": "scale-out", "seed": 11, "trials": 4, "budget": 4000,
 "problems": [{"name": "sphere", "options": {"dimension": 2}},
              {"name": "rastrigin", "label": "rastrigin8", "options": {"dimension": 8}},
              {"name": "rosenbrock", "options": {"dimension": 4}}],
 "algorithms": ["random", "pso"]}
JSON
"$tb" run -q "$scratch/spec.json" -o "$scratch/single" >/dev/null

exact() {  # exact BASE NEW: every trial must repeat bit for bit
  "$tb" compare "$1" "$2" --mode exact >"$scratch/compare.log" 2>&1 ||
    { cat "$scratch/compare.log"; fail "compare $1 $2 --mode exact"; }
}
expect_exit() {  # expect_exit CODE PATTERN -- ARGS...: the exit code and a line of stderr
  local code=$1 pattern=$2
  shift 3
  local got=0
  "$tb" "$@" >"$scratch/out.log" 2>"$scratch/err.log" || got=$?
  [[ $got -eq $code ]] || { cat "$scratch/err.log"; fail "trajbench $* exited $got, not $code"; }
  grep -q -- "$pattern" "$scratch/err.log" || { cat "$scratch/err.log"; fail "trajbench $*: no '$pattern'"; }
}

if [[ $mode == shards ]]; then
  for k in 0 1 2 3; do
    "$tb" run -q "$scratch/spec.json" --shard "$k/4" -o "$scratch/shard$k" >/dev/null
  done
  expect_exit 1 "missing" -- merge "$scratch/merged" "$scratch"/shard{0,1,3}
  [[ ! -e $scratch/merged ]] || fail "an incomplete merge wrote its folder"
  "$tb" merge "$scratch/merged" "$scratch"/shard{0,1,2,3} >/dev/null
  exact "$scratch/single" "$scratch/merged"
  "$tb" report "$scratch/merged" >/dev/null
  "$tb" export-ioh "$scratch/merged" "$scratch/ioh" >/dev/null
  # --shard auto, as in a Slurm array task.
  SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_COUNT=4 \
    "$tb" run -q "$scratch/spec.json" --shard auto -o "$scratch/auto2" >/dev/null
  cmp <(jq -c '.shard' "$scratch/auto2/manifest.json") <(echo '{"count":4,"index":2}') ||
    fail "--shard auto did not record shard 2/4"
  exact "$scratch/shard2" "$scratch/auto2"

  # Bad input: exit 2, a clear message, nothing written.
  for bad in 3/2 0/0 x 1/ -1/2; do
    expect_exit 2 "--shard '$bad'" -- run -q "$scratch/spec.json" --shard "$bad" -o "$scratch/bad"
  done
  [[ ! -e $scratch/bad ]] || fail "a bad --shard created the folder"
  expect_exit 2 "SLURM_ARRAY_TASK_ID is not set" -- run -q "$scratch/spec.json" --shard auto -o "$scratch/bad"
  "$tb" run -q "$scratch/spec.json" --seed 12 --shard 0/4 -o "$scratch/other" >/dev/null
  expect_exit 2 "$scratch/other was written by another spec" -- merge "$scratch/bad" "$scratch/shard0" "$scratch/other"
  cp -r "$scratch/shard1" "$scratch/conflict"
  # The first record with another best value (sed, not jq: jq rounds the 64-bit seeds).
  sed -E '1s/"best_value":[^,]*/"best_value":12345/' "$scratch/shard1/trials.jsonl" >"$scratch/conflict/trials.jsonl"
  cmp -s "$scratch/shard1/trials.jsonl" "$scratch/conflict/trials.jsonl" && fail "the conflict was not written"
  expect_exit 2 "with different results" -- merge "$scratch/bad" "$scratch"/shard{0,1,2,3} "$scratch/conflict"
  [[ ! -e $scratch/bad ]] || fail "a refused merge created its output"
  printf '{"problem": "sphe' >>"$scratch/shard3/trials.jsonl"  # a killed shard's last line
  expect_exit 0 "skipped the cut-short last line" -- merge "$scratch/merged2" "$scratch"/shard{0,1,2,3}
  exact "$scratch/single" "$scratch/merged2"
  expect_exit 2 "already holds results" -- merge "$scratch/merged" "$scratch"/shard{0,1,2,3}
  echo "scale_out shards: ok"
  exit 0
fi

[[ -n $mpirun ]] || fail "mode mpi needs mpirun"
mpi=("$mpirun" --allow-run-as-root --oversubscribe)
for np in 3 5; do
  "${mpi[@]}" -np $np "$tb" run "$scratch/spec.json" -o "$scratch/np$np" >"$scratch/np$np.out" 2>"$scratch/np$np.err" ||
    { cat "$scratch/np$np.err"; fail "mpirun -np $np"; }
  exact "$scratch/single" "$scratch/np$np"
  grep -q "ranks busy" "$scratch/np$np.err" || { cat "$scratch/np$np.err"; fail "no 'ranks busy' progress"; }
  overhead=$(grep -o "median [0-9.]* ms, mean [0-9.]* ms" "$scratch/np$np.err") || fail "no MPI overhead line"
  echo "mpirun -np $np: $overhead per trial"
  # Rank 0 alone prints: one summary table.
  [[ $(grep -c "trials in $scratch/np$np" "$scratch/np$np.out") -eq 1 ]] || fail "more than one rank printed"
done

# A bad spec under mpirun: exit 2 and one message, not one per rank.
jq '.algorithms = ["random", {"name": "pso", "options": {"population": 0}}]' "$scratch/spec.json" >"$scratch/bad.json"
got=0
"${mpi[@]}" -np 3 "$tb" run "$scratch/bad.json" -o "$scratch/bad" >"$scratch/bad.out" 2>"$scratch/bad.err" || got=$?
[[ $got -eq 2 ]] || { cat "$scratch/bad.err"; fail "mpirun with --budget 0 exited $got, not 2"; }
[[ $(grep -c "error:" "$scratch/bad.err") -eq 1 ]] || { cat "$scratch/bad.err"; fail "not exactly one error line"; }
[[ ! -e $scratch/bad/trials.jsonl ]] || fail "a refused spec wrote trials"

# Faults: kill -9 a worker, then rank 0, mid-run; --resume on another rank count completes the
# folder to the single run's results. Slower trials (about 0.1 s each), so that the kill lands
# mid-run: 12 of them. (At 250 000 evaluations they took 0.04 s each and a kill once came too
# late: a run under ctest -j2 failed so.)
jq '.problems = [.problems[1]] | .budget = 1000000 | .trials = 6' "$scratch/spec.json" >"$scratch/slow.json"
"$tb" run -q "$scratch/slow.json" -o "$scratch/slow-single" >/dev/null
rank_pid() {  # rank_pid MPIRUN_PID RANK: the pid of that rank's process
  local pid
  for pid in $(pgrep -P "$1"); do
    if tr '\0' '\n' <"/proc/$pid/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$2"; then
      echo "$pid"
      return 0
    fi
  done
  return 1
}
for victim in 1 0; do
  out=$scratch/kill$victim
  "${mpi[@]}" -np 3 "$tb" run -q "$scratch/slow.json" -o "$out" >/dev/null 2>"$out.err" &
  job=$!
  for _ in $(seq 600); do  # wait for a few trials, at most 30 s
    [[ -f $out/trials.jsonl && $(wc -l <"$out/trials.jsonl") -ge 3 ]] && break
    sleep 0.05
  done
  pid=$(rank_pid "$job" "$victim") || fail "no process of rank $victim under mpirun $job"
  kill -9 "$pid"
  got=0
  wait "$job" || got=$?
  [[ $got -ne 0 ]] || fail "mpirun exited 0 after rank $victim was killed"
  done_lines=$(wc -l <"$out/trials.jsonl")
  [[ $done_lines -lt 12 ]] || fail "the kill of rank $victim came after the last trial"
  "${mpi[@]}" -np 4 "$tb" run -q "$scratch/slow.json" --resume -o "$out" >/dev/null 2>"$out.err" ||
    { cat "$out.err"; fail "--resume on 4 ranks after killing rank $victim"; }
  exact "$scratch/slow-single" "$out"
  echo "killed rank $victim after $done_lines of 12 trials; --resume on 4 ranks: identical"
done
# SIGTERM to one worker rank (as when one node's task is cancelled): that rank stops its trial,
# rank 0 tells the other worker to stop its own at once, no interrupted trial is recorded, and
# the run exits 143. Each trial takes about 10 s of CPU, so a worker that ran its trial to the
# end would have written a line.
out=$scratch/term
"${mpi[@]}" -np 3 "$tb" run -q -p sphere -a random --trials 4 --budget 200000000 --threads 1 \
  -o "$out" >/dev/null 2>"$out.err" &
job=$!
for _ in $(seq 600); do  # both workers in their first trial
  [[ -f $out/manifest.json ]] && break
  sleep 0.05
done
sleep 1
pid=$(rank_pid "$job" 1) || fail "no process of rank 1 under mpirun $job"
kill -TERM "$pid"
got=0
wait "$job" || got=$?
[[ $got -eq 143 ]] || { cat "$out.err"; fail "SIGTERM to a worker rank: mpirun exited $got, not 143"; }
[[ ! -s $out/trials.jsonl ]] || fail "a trial was recorded after the stop: $(cat "$out/trials.jsonl")"
grep -q "of 4 trials are in" "$out.err" || { cat "$out.err"; fail "rank 0 did not say what was kept"; }
echo "SIGTERM to worker rank 1: every rank stopped its trial, exit 143, nothing recorded"
echo "scale_out mpi: ok"
