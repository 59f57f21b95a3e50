#!/usr/bin/env bash
# scripts/compare_benchmarks.py on two small synthetic Google Benchmark JSON files.
# usage: compare_benchmarks_test.sh path/to/compare_benchmarks.py
set -u
script=$1
failures=0
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

entries() {  # entries NAME UNIT TIME...: one iteration entry per repetition
  local name=$1 unit=$2 i=0
  shift 2
  for t in "$@"; do
    printf '{"name": "%s", "run_name": "%s", "run_type": "iteration", "repetitions": %d, "repetition_index": %d, "real_time": %s, "time_unit": "%s"},\n' \
      "$name" "$name" $# $i "$t" "$unit"
    i=$((i + 1))
  done
}
median() {  # median NAME UNIT TIME: an aggregate alone
  printf '{"name": "%s_median", "run_name": "%s", "run_type": "aggregate", "aggregate_name": "median", "real_time": %s, "time_unit": "%s"},\n' \
    "$1" "$1" "$3" "$2"
}
{
  echo '{"context": {}, "benchmarks": ['
  entries BM_A ns 10 11 12 10.5 11.5
  median BM_A ns 11
  entries BM_Same ms 1 2 3 4
  median BM_B ns 100
  echo '{"name": "BM_C", "run_type": "iteration", "real_time": 5, "time_unit": "ns"}]}'
} >"$scratch/base.json"
{
  echo '{"context": {}, "benchmarks": ['
  entries BM_A us 0.020 0.022 0.024 0.021 0.023  # twice as slow, written in microseconds
  entries BM_Same ms 4 3 2 1
  median BM_B ns 90
  echo '{"name": "BM_D", "run_type": "iteration", "real_time": 5, "time_unit": "ns"}]}'
} >"$scratch/new.json"

source "$(dirname "$0")/../support/expect.sh"  # expect CODE PATTERN -- COMMAND...

# 5 against 5, every new time above every base time: exact two-sided p = 2 / C(10, 5).
expect 0 "\| BM_A \| 5/5 \| 11 ns \| 22 ns \| 2.000 \| 0.0079 \| slower \|" -- "$script" "$scratch/base.json" "$scratch/new.json"
expect 0 "\| BM_Same \| 4/4 \| 2.5 ms \| 2.5 ms \| 1.000 \| 1.0000 \| no clear difference \|" -- "$script" "$scratch/base.json" "$scratch/new.json"
expect 0 "\| BM_B \| 0/0 \| 100 ns \| 90 ns \| 0.900 \| - \| no repetitions" -- "$script" "$scratch/base.json" "$scratch/new.json"
expect 0 "only in base: BM_C" -- "$script" "$scratch/base.json" "$scratch/new.json"
expect 0 "only in new: BM_D" -- "$script" "$scratch/base.json" "$scratch/new.json"
expect 0 "\| BM_A \| .* \| 0.500 \| 0.0079 \| faster \|" -- "$script" "$scratch/new.json" "$scratch/base.json"
expect 2 "nowhere.json: not a Google Benchmark JSON file" -- "$script" "$scratch/base.json" "$scratch/nowhere.json"
echo '{"benchmarks": [{"real_time": 3}]}' >"$scratch/broken.json"
expect 2 "broken.json: benchmarks\[0\]: KeyError\('name'\)" -- "$script" "$scratch/base.json" "$scratch/broken.json"
# No interpreter with scipy: say so. (-S keeps scipy out of this one; the finder finds none.)
printf '#!/usr/bin/env bash\nexit 1\n' >"$scratch/no_python.sh"
expect 2 "no Python 3 interpreter with scipy found .* install python3-scipy" -- \
  env TRAJBENCH_FIND_PYTHON="$scratch/no_python.sh" python3 -S "$script" "$scratch/base.json" "$scratch/new.json"

if [[ $failures -ne 0 ]]; then
  echo "$failures compare_benchmarks check(s) failed"
  exit 1
fi
echo "all compare_benchmarks checks passed"
