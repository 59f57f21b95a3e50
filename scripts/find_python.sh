#!/usr/bin/env bash
# Prints the path of a Python 3 interpreter that has the modules named as arguments
# (default: scipy matplotlib). The python3 first on PATH may be a private build without them;
# Debian's /usr/bin/python3 is where python3-scipy and python3-matplotlib install.
# $TRAJBENCH_PYTHON, when set, is the only candidate (as for `trajbench report --figures`):
# an explicit choice is not replaced by another interpreter.
# Exits 1, printing nothing, when no interpreter has them.
modules=("${@:-scipy matplotlib}")
imports=$(printf 'import %s;' ${modules[*]})
if [[ -n "${TRAJBENCH_PYTHON:-}" ]]; then
  candidates=("$TRAJBENCH_PYTHON")
else
  candidates=(/usr/bin/python3 "$(command -v python3 2>/dev/null)")
fi
for candidate in "${candidates[@]}"; do
  [[ -n "$candidate" && -x "$candidate" ]] || continue
  if "$candidate" -c "$imports" 2>/dev/null; then
    echo "$candidate"
    exit 0
  fi
done
exit 1
