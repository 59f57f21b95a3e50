#!/usr/bin/env bash
# `cmake --install BUILD --component python --prefix P` as a user runs it: every file goes
# under P, at P/PACKAGE_DIR/trajbench, and the interpreter imports the package from there
# (not from the build tree or a system site-packages).
# usage: python_install_test.sh BUILD_DIR CMAKE PYTHON PACKAGE_DIR
set -euo pipefail
build=$(realpath "$1") cmake=$2 python=$3 package_dir=$4
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
prefix=$scratch/prefix

[[ $package_dir != /* ]] ||
  { echo "FAIL: TRAJBENCH_PYTHON_INSTALL_DIR = $package_dir: must be relative to the prefix"; exit 1; }
"$cmake" --install "$build" --component python --prefix "$prefix" >"$scratch/install.log"
cat "$scratch/install.log"
# Every file cmake reports, installed or up to date, must lie under the prefix.
grep -E '^-- (Installing|Up-to-date): ' "$scratch/install.log" | sed -E 's/^-- [A-Za-z-]+: //' \
  >"$scratch/files"
[[ -s $scratch/files ]] || { echo "FAIL: cmake --install reported no file"; exit 1; }
if grep -v "^$prefix/" "$scratch/files"; then
  echo "FAIL: the files above were written outside the prefix $prefix"; exit 1
fi
for file in __init__.py; do
  [[ -f $prefix/$package_dir/trajbench/$file ]] ||
    { echo "FAIL: no $prefix/$package_dir/trajbench/$file"; exit 1; }
done
ls "$prefix/$package_dir"/trajbench/_trajbench*.so >/dev/null ||
  { echo "FAIL: no extension module in $prefix/$package_dir/trajbench"; exit 1; }
# Nothing else under the prefix: the package alone.
extra=$(cd "$prefix" && find . -type f | grep -v "^./$package_dir/trajbench/" || true)
[[ -z $extra ]] || { echo "FAIL: files outside the package: $extra"; exit 1; }

cd "$scratch"  # not the source or build tree, so that only PYTHONPATH can provide the package
where=$(PYTHONPATH=$prefix/$package_dir "$python" -c \
  'import trajbench; print(trajbench.__file__); print(trajbench.algorithms()["pso"]["options"]["alpha"]["default"])')
echo "$where"
[[ $(head -1 <<<"$where") == "$prefix/$package_dir/trajbench/__init__.py" ]] ||
  { echo "FAIL: trajbench was imported from elsewhere than the prefix"; exit 1; }
[[ $(tail -1 <<<"$where") == 0.7 ]] || { echo "FAIL: pso.alpha's default is not 0.7"; exit 1; }
echo "install_python: passed"
