# Sourced by the shell tests (tests/apps/*.sh, tests/scripts/*.sh).
#
# expect CODE PATTERN -- ARGS...: runs "${expect_command[@]}" ARGS, checks the exit code and
# that the combined output matches the extended regular expression PATTERN; a miss prints
# the output and adds one to $failures. Set expect_command first, e.g. expect_command=("$bin").
expect_command=()
failures=${failures:-0}

expect() {
  local code=$1 pattern=$2
  shift 3
  local out status
  out=$("${expect_command[@]}" "$@" 2>&1)
  status=$?
  if [[ $status -ne $code ]] || ! grep -Eq -- "$pattern" <<<"$out"; then
    echo "FAIL: ${expect_command[*]##*/} $* -> exit $status (want $code, /$pattern/), output:"
    echo "$out" | head -20
    failures=$((failures + 1))
  else
    echo "ok: ${expect_command[*]##*/} $*"
  fi
}
