#!/usr/bin/env bash
# Rebuilds the suite's archive (harness/archive.h, docs/where-it-stands.md): every algorithm of
# trajbench-v1 at each scale, run into build/archive-runs/trajbench-v1@SCALE (resumable: an
# interrupted run continues where it stopped), then packed into
# experiments/archive/trajbench-v1@SCALE (manifest.json, trials.jsonl.gz, archive.json).
#
#   scripts/make_archive.sh [BUILD]          both scales, BUILD defaults to build/release
#   SCALES=quick scripts/make_archive.sh     one scale
#   RANKS=3 scripts/make_archive.sh          under mpirun with 3 ranks (README, Scale-out)
#   FRESH=1 scripts/make_archive.sh          discard the runs of an earlier call first
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
trajbench=$build/apps/trajbench
suite=trajbench-v1
for scale in ${SCALES:-quick full}; do
  run=build/archive-runs/$suite@$scale
  [[ -n ${FRESH:-} ]] && rm -rf "$run"
  resume=()
  [[ -f $run/manifest.json ]] && resume=(--resume)
  start=$SECONDS
  if [[ ${RANKS:-0} -gt 1 ]]; then
    # One trial per rank at a time (each with one thread): rank 0 schedules and writes.
    mpirun --allow-run-as-root --oversubscribe -np "$RANKS" \
      "$trajbench" run --suite "$suite" --scale "$scale" --threads 1 -o "$run" --quiet "${resume[@]}" \
      >/dev/null
  else
    "$trajbench" run --suite "$suite" --scale "$scale" -o "$run" --quiet "${resume[@]}" >/dev/null
  fi
  echo "archive: $suite@$scale run in $((SECONDS - start)) s"
  "$trajbench" archive pack "$run" -o "experiments/archive/$suite@$scale"
done
du -sh experiments/archive
