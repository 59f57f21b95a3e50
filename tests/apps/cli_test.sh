#!/usr/bin/env bash
# The command line's contract: exit codes and the messages a user sees.
# usage: cli_test.sh path/to/trajbench
set -u
bin=$1
failures=0

# expect CODE PATTERN -- ARGS...: runs trajbench ARGS, checks the exit code and that the
# combined output matches the extended regular expression PATTERN.
expect() {
  local code=$1 pattern=$2
  shift 3
  local out status
  out=$("$bin" "$@" 2>&1)
  status=$?
  if [[ $status -ne $code ]] || ! grep -Eq -- "$pattern" <<<"$out"; then
    echo "FAIL: trajbench $* -> exit $status (want $code), output:"
    echo "$out" | head -20
    failures=$((failures + 1))
  else
    echo "ok: trajbench $*"
  fi
}

expect 0 "Subcommands:" -- --help
expect 0 "list the registered" -- list --help
expect 0 "^random" -- list algorithms
expect 0 "batch \(int, default 100\)" -- list algorithms
expect 0 "^sphere" -- list problems
expect 2 "unknown command 'fly'; valid commands: demo, list, run" -- fly
expect 2 "robots not in \{problems,algorithms\}" -- list robots
expect 2 "unknown algorithm 'sa'; valid algorithms: random" -- run -p sphere -a sa
expect 2 "unknown problem 'moon'" -- run -p moon -a random
expect 2 "random.batch = 0: must be in \[1, 1000000\]" -- run -p sphere -a random:batch=0
expect 2 "unknown option 'bach' for 'random'" -- run -p sphere -a random:bach=3
expect 2 "budget = 0: must be >= 1" -- run -p sphere -a random --budget 0
expect 0 "sphere +random +2 " -- run -p sphere:dimension=2 -a random --trials 2 --budget 300

if [[ $failures -ne 0 ]]; then
  echo "$failures CLI check(s) failed"
  exit 1
fi
echo "all CLI checks passed"
