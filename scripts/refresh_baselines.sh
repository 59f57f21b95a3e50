#!/usr/bin/env bash
# Rewrites the committed baselines from this checkout. Run it, look at the diff, and commit the
# baselines in the same commit as the change that moved them (CI compares against them).
#
# usage: scripts/refresh_baselines.sh [results] [instructions]   (default: both)
#   results       experiments/baselines/paper-quick/: the result folder of
#                 `trajbench reproduce --quick` (manifest.json and trials.jsonl only)
#   instructions  bench/baselines/instructions.json: scripts/instruction_gate.sh --refresh
set -euo pipefail
cd "$(dirname "$0")/.."
what=("${@:-results instructions}")
what=(${what[*]})
build=${BUILD:-build/release}

cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "${JOBS:-2}" --target trajbench trajbench_workload

for item in "${what[@]}"; do
  case $item in
    results)
      scratch=$(mktemp -d)
      trap 'rm -rf "$scratch"' EXIT
      "$build/apps/trajbench" reproduce --quick -o "$scratch/paper-quick" --quiet >"$scratch/log" ||
        { cat "$scratch/log"; exit 1; }
      # Only the results; reports and figures are derived from them.
      rm -rf experiments/baselines/paper-quick
      mkdir -p experiments/baselines/paper-quick
      cp "$scratch/paper-quick/manifest.json" "$scratch/paper-quick/trials.jsonl" \
        experiments/baselines/paper-quick/
      echo "refresh: experiments/baselines/paper-quick ($(wc -l <experiments/baselines/paper-quick/trials.jsonl) trials)"
      ;;
    instructions)
      scripts/instruction_gate.sh --refresh --workload "$build/bench/trajbench_workload"
      ;;
    *)
      echo "refresh_baselines: unknown baseline '$item'; valid: results, instructions" >&2
      exit 2
      ;;
  esac
done
