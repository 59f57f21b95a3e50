#!/usr/bin/env bash
# The programs of bench/ on the command line: --help prints the usage and exits 0, a bad or
# missing argument gets a message naming it and exit 2, never an uncaught exception (exit 134)
# or a run on garbage (atoi's 0).
# usage: bench_args_test.sh BENCH_DIR RESULT_FOLDER
set -u
dir=$1
folder=$2
failures=0

# expect CODE PATTERN PROGRAM ARGS...: runs PROGRAM ARGS (stdin closed), checks the exit code
# and that the combined output matches the extended regular expression PATTERN.
expect() {
  local code=$1 pattern=$2 program=$3
  shift 3
  local out status
  out=$("$dir/$program" "$@" 2>&1 </dev/null)
  status=$?
  if [[ $status -ne $code ]] || ! grep -Eq -- "$pattern" <<<"$out"; then
    echo "FAIL: $program $* -> exit $status (want $code), output:"
    echo "$out" | head -20
    failures=$((failures + 1))
  else
    echo "ok: $program $*"
  fi
}

sim=trajbench_schedule_sim
expect 0 "^usage: trajbench_schedule_sim RESULT_FOLDER" $sim --help
expect 0 "^usage: trajbench_schedule_sim" $sim "$folder" -h
expect 2 "^usage: trajbench_schedule_sim" $sim
expect 2 "is not a result folder" $sim /nonexistent
expect 2 '--repeat = "x": must be an integer in \[1, 1000000\]' $sim "$folder" --repeat x
expect 2 '--repeat = "0": must be an integer' $sim "$folder" --repeat 0
expect 2 "--repeat needs a value" $sim "$folder" --repeat
expect 2 'rank count = "1": must be an integer in \[2, 1000000\]' $sim "$folder" 1
expect 2 'rank count = "8x"' $sim "$folder" 8x
expect 2 "unknown option '--ranks'" $sim "$folder" --ranks 8
expect 0 "^ +8 .*%" $sim "$folder" 8

ref=trajbench_reference3d
expect 0 "^usage: trajbench_reference3d" $ref --help
expect 2 '--threads = "two": must be an integer in \[1, 1024\]' $ref --threads two
expect 2 '--threads = "0"' $ref --threads 0
expect 2 "--threads: needs a value" $ref --threads
expect 2 'TIME_LIMIT_S = "soon": must be a finite number' $ref soon
expect 2 'TIME_LIMIT_S = "-5": must be > 0' $ref -5
expect 2 'TIME_LIMIT_S = "nan"' $ref nan
expect 2 '--x = "a": must be a finite number' $ref --x 1,a
expect 2 "unknown option '--time'" $ref --time 5
expect 2 "--options" $ref --options '{"resolution": '

work=trajbench_workload
expect 0 "^usage: trajbench_workload" $work --help
expect 2 "^usage: trajbench_workload" $work
expect 2 "unknown section 'nope'" $work nope

client=trajbench_external_client
expect 0 "^usage: trajbench_external_client" $client --help
expect 2 'BATCH = "0": must be an integer in \[1, 1000000\]' $client 0
expect 2 'BATCH = "ten"' $client ten
expect 2 "one argument at most" $client 1 2

bench=trajbench_bench
expect 0 "benchmark_filter" $bench --help
expect 2 "unrecognized command-line flag: --no-such-flag" $bench --no-such-flag

if [[ $failures -gt 0 ]]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "all passed"
