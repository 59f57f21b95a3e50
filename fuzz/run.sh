#!/usr/bin/env bash
# Runs each fuzz target for SECONDS from the seeds (make_seeds.py) and the committed
# regressions; fails if any target finds a crash, which libFuzzer writes to BUILD/crashes/.
# usage: fuzz/run.sh BUILD SECONDS TARGET...
# FUZZ_CLOCK=cpu counts SECONDS as CPU time of the target, not wall time: on a shared, loaded
# machine a 10-minute run then still does 10 minutes of fuzzing. It runs the target in pieces
# of at most 120 s wall until the CPU time is spent; the corpus folder carries over between
# pieces (libFuzzer adds each new input to it), so a piece starts where the last one stopped.
set -euo pipefail
build=$1 seconds=$2
shift 2
clock=${FUZZ_CLOCK:-wall}
[[ $seconds =~ ^[1-9][0-9]*$ ]] || { echo "fuzz: SECONDS must be a whole number >= 1, not '$seconds'" >&2; exit 2; }
[[ $clock == wall || $clock == cpu ]] || { echo "fuzz: FUZZ_CLOCK must be wall or cpu, not '$clock'" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
python=$(bash "$here/../scripts/find_python.sh" json 2>/dev/null || echo /usr/bin/python3)
"$python" "$here/make_seeds.py" "$here/.." "$build/corpus"
mkdir -p "$build/crashes"
TIMEFORMAT='%U %S'

# fuzz_piece TARGET WALL_SECONDS: one libFuzzer run, its output appended to $log; sets
# piece_cpu to the CPU seconds it used (as a whole number). Returns the fuzzer's status.
fuzz_piece() {
  local times status
  # -timeout: an input slower than 10 s is a finding too; -rss_limit_mb: so is a 2 GB input.
  { time "$build/fuzz/fuzz_$1" -max_total_time="$2" -max_len=65536 -timeout=10 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$build/crashes/$1-" \
      "$build/corpus/$1" "$here/regressions/$1" >>"$log" 2>&1; } 2>"$build/time_$1" && status=0 || status=$?
  read -r user system <"$build/time_$1" || true
  piece_cpu=$(awk -v u="${user:-0}" -v s="${system:-0}" 'BEGIN { printf "%d", u + s + 0.5 }')
  return "$status"
}

failed=0
for target in "$@"; do
  log="$build/fuzz_$target.log"
  : >"$log"
  start=$SECONDS cpu=0 runs=0 crashed=0
  while :; do
    wall=$seconds
    [[ $clock == cpu ]] && wall=$(( seconds - cpu < 120 ? seconds - cpu : 120 ))
    fuzz_piece "$target" "$wall" || crashed=1
    cpu=$((cpu + piece_cpu))
    piece_runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -n 1 | grep -o '[0-9]*$' || echo 0)
    runs=$((runs + piece_runs))
    # A target that gets less than a sixth of a core is given up on, said in its line.
    [[ $crashed == 1 || $clock == wall || $cpu -ge $seconds || $((SECONDS - start)) -ge $((6 * seconds)) ]] && break
  done
  if [[ $crashed == 1 ]]; then
    echo "fuzz: $target FAILED; the input is in $build/crashes/, the log in $log"
    tail -n 40 "$log"
    failed=1
    continue
  fi
  wall=$((SECONDS - start))
  per_cpu_second=$(( cpu > 0 ? runs / cpu : runs ))
  echo "fuzz: $target: $runs inputs in $wall s wall, $cpu s CPU ($per_cpu_second per CPU second), no crash"
done
exit $failed
