#!/usr/bin/env bash
# `trajbench --plugin` and TRAJBENCH_PLUGINS: each refusal (exit 2, the plugin and the reason
# named, nothing run), then a run whose manifest records the plugin, --resume, report, compare.
# usage: plugin_test.sh path/to/trajbench DIR_OF_TEST_PLUGINS
set -u
bin=$1 plugins=$2
failures=0
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
unset TRAJBENCH_PLUGINS

source "$(dirname "$0")/../support/expect.sh"  # expect CODE PATTERN -- ARGS...
expect_command=("$bin")
check() {  # check DESCRIPTION COMMAND...: a condition on the files
  if "${@:2}"; then echo "ok: $1"; else echo "FAIL: $1"; failures=$((failures + 1)); fi
}

good=$(realpath "$plugins/test_plugin_good.so")
run_args=(run -q -p sphere:dimension=3 -a plugin-random -a random --trials 2 --budget 200)
# Refusals: exit 2, the plugin's path and the reason, no result folder.
for case in "missing:no such file" \
            "no_symbol:has no symbol trajbench_plugin_info" \
            "other_version:built against trajbench 0.0.1" \
            "other_abi:built for plugin ABI 2" \
            "throws:registration failed: licence file not found" \
            "duplicate:registers algorithm 'pso', which exists already"; do
  name=${case%%:*} reason=${case#*:}
  expect 2 "error: plugin $plugins/test_plugin_$name.so.*$reason" -- \
    --plugin "$plugins/test_plugin_$name.so" "${run_args[@]}" -o "$scratch/refused-$name"
  check "$name: nothing run" test ! -e "$scratch/refused-$name"
done
expect 2 "nothing was run" -- --plugin "$plugins/test_plugin_throws.so" list algorithms
expect 2 "--plugin needs the path of a shared library" -- list algorithms --plugin
expect 2 "unknown algorithm 'plugin-random'" -- "${run_args[@]}" -o "$scratch/without"
TRAJBENCH_PLUGINS=$plugins/test_plugin_missing.so expect 2 "plugin .*test_plugin_missing.so: no such file" -- list algorithms

# A run with the plugin; the manifest says which file ran it.
expect 0 "^plugin-random" -- --plugin "$good" list algorithms
expect 0 "4 trials in" -- --plugin "$good" "${run_args[@]}" -o "$scratch/a"
sum=$(sha256sum "$good" | cut -d' ' -f1)
check "manifest records the plugin" /usr/bin/python3 -c "
import json, sys
m = json.load(open('$scratch/a/manifest.json'))
sys.exit(m['plugins'] != [{'name': 'test-good', 'path': '$good', 'sha256': '$sum'}])"
check "a run without plugins writes no plugins key" bash -c \
  "'$bin' run -q -p sphere:dimension=2 -a random --budget 50 -o '$scratch/plain' >/dev/null &&
   ! grep -q plugins '$scratch/plain/manifest.json'"
# The environment variable, after --plugin's; --resume of a finished folder; report; compare.
TRAJBENCH_PLUGINS=$good expect 0 "4 trials in .* \(0 run now, 4 already there\)" -- "${run_args[@]}" -o "$scratch/a" --resume
head -n 2 "$scratch/a/trials.jsonl" >"$scratch/half" && cp -r "$scratch/a" "$scratch/b" &&
  cp "$scratch/half" "$scratch/b/trials.jsonl"
expect 0 "\(2 run now, 2 already there\)" -- --plugin "$good" "${run_args[@]}" -o "$scratch/b" --resume
expect 0 "plugin-random" -- --plugin "$good" report "$scratch/b" --out "$scratch/b/report"
check "report written" test -s "$scratch/b/report/report.md"
expect 0 "no behaviour change" -- --plugin "$good" compare "$scratch/a" "$scratch/b" --mode exact

echo "$failures failure(s)"
[[ $failures -eq 0 ]]
