#!/usr/bin/env bash
# docs/adding-an-algorithm.md's walkthrough, as a user runs it: install trajbench into a
# scratch prefix, build examples/my-algorithm against it (plugin, own main, conformance
# test), run its spec through the installed CLI with the plugin and through the user's main,
# then check the two folders (trials, report, report.html, figures.html when matplotlib is there) and
# compare them exactly.
# usage: example_test.sh BUILD_DIR EXAMPLE_SOURCE_DIR CMAKE FIND_PYTHON
set -euo pipefail
build=$(realpath "$1") source=$(realpath "$2") cmake=$3 find_python=$(realpath "$4")
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
step() { echo "== $*"; }
start=$SECONDS

step install
"$cmake" --install "$build" --prefix "$scratch/prefix" >/dev/null
step "the installed headers: no internal ones (detail/), and together they compile"
if find "$scratch/prefix/include" -path '*/detail*' | grep .; then
  echo "FAIL: internal headers installed (above)"; exit 1
fi
(cd "$scratch/prefix/include" && find trajbench -name '*.h' | sort | sed 's/.*/#include "&"/') \
  >"$scratch/all_headers.cc"
[[ -s $scratch/all_headers.cc ]] || { echo "FAIL: no headers installed"; exit 1; }
"${CXX:-c++}" -std=c++20 -fsyntax-only -fopenmp -I"$scratch/prefix/include" -I/usr/include/eigen3 \
  "$scratch/all_headers.cc"
step "the package's targets need no MPI (only trajbench::mpi, on request, does)"
if grep -lE '\bMPI\b|libmpi' $(find "$scratch/prefix" -name 'trajbenchTargets*.cmake'); then
  echo "FAIL: the targets above name MPI"; exit 1
fi
step "configure and build the example against the install"
cp -r "$source" "$scratch/my-algorithm"
cd "$scratch/my-algorithm"
# Through the tree's own compiler launcher (ccache; TRAJBENCH_EXAMPLE_LAUNCHER, set by ctest),
# with paths taken relative to the scratch folder, so that CI's next run finds the example's
# objects in the cache although the folder's name changes: the same build and checks, with
# the example's six compilations taken from the cache when nothing in them changed.
launcher=()
if [[ -n ${TRAJBENCH_EXAMPLE_LAUNCHER:-} ]]; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER="$TRAJBENCH_EXAMPLE_LAUNCHER")
  export CCACHE_BASEDIR=$scratch CCACHE_NOHASHDIR=1
fi
# With MPI hidden from CMake: the consumer's instructions name no MPI, so none may be needed.
"$cmake" -S . -B build -DCMAKE_PREFIX_PATH="$scratch/prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_DISABLE_FIND_PACKAGE_MPI=ON "${launcher[@]}" >/dev/null
"$cmake" --build build -j 2 >/dev/null
if ldd build/my-trajbench | grep -i libmpi; then
  echo "FAIL: the user's main links MPI"; exit 1
fi
step "conformance"
build/es11_test --gtest_brief=1 | tail -3

step "the installed trajbench with the plugin"
trajbench=$scratch/prefix/bin/trajbench
"$trajbench" --plugin build/es11_plugin.so list algorithms | grep '^es11$' >/dev/null
"$trajbench" --plugin build/es11_plugin.so run spec.json -o out/plugin --quiet | tail -2
step "the user's own main"
build/my-trajbench run spec.json -o out/main --quiet | tail -1

step "the user's main, without trajbench::mpi, refuses a launch of several ranks"
set +e
refusal=$(OMPI_COMM_WORLD_SIZE=3 build/my-trajbench run spec.json -o out/ranks --quiet 2>&1)
status=$?
set -e
[[ $status -eq 2 && $refusal == *"started as one of 3 MPI ranks"* && ! -e out/ranks ]] ||
  { echo "FAIL: exit $status, want 2 and the refusal, no folder: $refusal"; exit 1; }

step "the folders"
for dir in out/plugin out/main; do
  trials=$(wc -l <"$dir/trials.jsonl")
  [[ $trials -eq 30 ]] || { echo "FAIL: $dir holds $trials trials, want 2 x 3 x 5 = 30"; exit 1; }
  [[ $(grep -c '"algorithm":"es11"' "$dir/trials.jsonl") -eq 10 ]] ||
    { echo "FAIL: $dir: not 10 es11 trials"; exit 1; }
done
grep -q '"sha256"' out/plugin/manifest.json || { echo "FAIL: the manifest names no plugin"; exit 1; }
sum=$(sha256sum build/es11_plugin.so | cut -d' ' -f1)
grep -q "$sum" out/plugin/manifest.json || { echo "FAIL: the manifest's hash is not the file's"; exit 1; }
"$trajbench" --plugin build/es11_plugin.so run spec.json -o out/plugin --resume --quiet |
  grep "(0 run now, 30 already there)"
if python=$(bash "$find_python" matplotlib numpy); then
  TRAJBENCH_PYTHON=$python "$trajbench" --plugin build/es11_plugin.so report out/plugin --figures >/dev/null
  [[ -s out/plugin/figures.html ]] || { echo "FAIL: no figures.html"; exit 1; }
  grep -q es11 out/plugin/figures.html || { echo "FAIL: figures.html does not name es11"; exit 1; }
else
  echo "(no matplotlib: figures.html not checked)"
  "$trajbench" --plugin build/es11_plugin.so report out/plugin >/dev/null
fi
[[ -s out/plugin/report.html ]] || { echo "FAIL: no report.html"; exit 1; }
grep -q es11 out/plugin/report.html || { echo "FAIL: report.html does not name es11"; exit 1; }
grep -q "es11" out/plugin/report.md || { echo "FAIL: report.md does not name es11"; exit 1; }
if mpirun=$(command -v mpirun); then
  step "a program of your own with trajbench::mpi (find_package(trajbench COMPONENTS mpi))"
  mkdir -p "$scratch/mpi-main"
  cat >"$scratch/mpi-main/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(mpi_main LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(trajbench 0.2 REQUIRED COMPONENTS mpi)
add_executable(mpi-trajbench main.cc)
target_link_libraries(mpi-trajbench PRIVATE trajbench::cli trajbench::mpi)
CMAKE
  cat >"$scratch/mpi-main/main.cc" <<'CC'
#include "trajbench/cli/cli.h"
#include "trajbench/harness/mpi.h"

int main(int argc, char** argv) {
  trajbench::EnableMpi();
  return trajbench::RunCli(argc, argv, trajbench::Registries::Builtin());
}
CC
  "$cmake" -S "$scratch/mpi-main" -B "$scratch/mpi-main/build" -DCMAKE_PREFIX_PATH="$scratch/prefix" \
    -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
  "$cmake" --build "$scratch/mpi-main/build" >/dev/null
  small=(run -p sphere -a random --trials 4 --budget 200)
  "$mpirun" --allow-run-as-root --oversubscribe -np 3 "$scratch/mpi-main/build/mpi-trajbench" \
    "${small[@]}" -o out/mpi 2>"$scratch/mpi.err" >/dev/null ||
    { cat "$scratch/mpi.err"; echo "FAIL: mpirun -np 3 of the user's MPI main"; exit 1; }
  grep "mpi: 3 ranks (2 workers)" "$scratch/mpi.err" ||
    { cat "$scratch/mpi.err"; echo "FAIL: the trials did not go across the ranks"; exit 1; }
  "$trajbench" "${small[@]}" -o out/single --quiet >/dev/null
  "$trajbench" compare out/single out/mpi --mode exact | grep "no behaviour change"
fi

step "compare the two ways"
"$trajbench" compare out/plugin out/main --mode exact | grep "no behaviour change"
echo "install_example: passed in $((SECONDS - start)) s"
