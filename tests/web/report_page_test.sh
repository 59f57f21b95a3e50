#!/usr/bin/env bash
# The report page in headless Chromium (report_page_test.mjs) on four folders: the suite's quick
# archive (the ranking, 2D and 3D workspaces), the quick baseline (a single experiment), the
# baseline without traces and a partial copy of it (the views that cannot show them say so).
# usage: report_page_test.sh TRAJBENCH SOURCE_DIR
set -euo pipefail
bin=$1
source_dir=$2
test_js=$source_dir/tests/web/report_page_test.mjs
if [[ ! -d $source_dir/web/node_modules/playwright-core ]]; then
  echo "FAIL: $source_dir/web/node_modules/playwright-core is missing: run bash scripts/setup.sh"
  exit 1
fi
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failures=0
run() {  # NAME FOLDER [report options] -- [page test options]
  local name=$1 folder=$2
  shift 2
  local report_args=() page_args=()
  while [[ $# -gt 0 && $1 != -- ]]; do report_args+=("$1"); shift; done
  [[ $# -gt 0 ]] && shift
  page_args=("$@")
  if ! "$bin" report "$folder" --out "$scratch/$name" "${report_args[@]}" >"$scratch/$name.log" 2>&1; then
    echo "FAIL: report $name:"; cat "$scratch/$name.log"; failures=$((failures + 1)); return
  fi
  if ! node "$test_js" "$scratch/$name" "${page_args[@]}"; then failures=$((failures + 1)); fi
}

run suite "$source_dir/experiments/archive/trajbench-v1@quick"
run paper "$source_dir/experiments/baselines/paper-quick"
run paper-no-anytime "$source_dir/experiments/baselines/paper-quick" --no-anytime -- \
  --expect-notes aggregated,ecdf,ert,fixed-budget

# Without traces: the report is written, the anytime views and the convergence say why they
# are empty.
mkdir -p "$scratch/untraced"
cp "$source_dir/experiments/baselines/paper-quick/manifest.json" "$scratch/untraced/"
sed 's/"trace":\[\[[^]]*\]\(,\[[^]]*\]\)*\]/"trace":[]/' \
  "$source_dir/experiments/baselines/paper-quick/trials.jsonl" >"$scratch/untraced/trials.jsonl"
run untraced "$scratch/untraced" -- --expect-notes aggregated,ecdf,ert,fixed-budget,convergence

# Partial: the first 100 trials of the baseline; the page says so above its views.
mkdir -p "$scratch/partial"
cp "$source_dir/experiments/baselines/paper-quick/manifest.json" "$scratch/partial/"
head -n 100 "$source_dir/experiments/baselines/paper-quick/trials.jsonl" >"$scratch/partial/trials.jsonl"
run partial "$scratch/partial" -- --expect-partial

if [[ $failures -gt 0 ]]; then
  echo "report page: $failures folders failed"
  exit 1
fi
echo "report page: all folders passed"
