#!/usr/bin/env bash
# Runs each fuzz target for SECONDS from the seeds (make_seeds.py) and the committed
# regressions; fails if any target finds a crash, which libFuzzer writes to BUILD/crashes/.
# usage: fuzz/run.sh BUILD SECONDS TARGET...
set -euo pipefail
build=$1 seconds=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
python=$(bash "$here/../scripts/find_python.sh" json 2>/dev/null || echo /usr/bin/python3)
"$python" "$here/make_seeds.py" "$here/.." "$build/corpus"
mkdir -p "$build/crashes"
failed=0
for target in "$@"; do
  log="$build/fuzz_$target.log"
  start=$SECONDS
  # -timeout: an input slower than 10 s is a finding too; -rss_limit_mb: so is a 2 GB input.
  if ! "$build/fuzz/fuzz_$target" -max_total_time="$seconds" -max_len=65536 -timeout=10 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$build/crashes/$target-" \
      "$build/corpus/$target" "$here/regressions/$target" >"$log" 2>&1; then
    echo "fuzz: $target FAILED; the input is in $build/crashes/, the log in $log"
    tail -n 40 "$log"
    failed=1
    continue
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  speed=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  echo "fuzz: $target: $runs inputs in $((SECONDS - start)) s ($speed per second), no crash"
done
exit $failed
