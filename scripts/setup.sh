#!/usr/bin/env bash
# Installs the Debian 12 packages trajbench needs, and only those missing, then the report
# page's charting library from the npm registry into web/node_modules (npm ci: the versions of
# web/package-lock.json). Idempotent: with everything present it installs nothing and says so.
set -euo pipefail

packages=(
  cmake g++ make git
  libeigen3-dev libfmt-dev nlohmann-json3-dev libcli11-dev libnlopt-cxx-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libboost-math-dev  # Boost.Math distributions for results/statistics.cc
  libpagmo-dev  # pagmo2's algorithms as registry entries (algorithms/src/pagmo_*.cc)
  libompl-dev  # OMPL 1.5's sampling-based planners as registry entries (algorithms/src/ompl/)
  valgrind jq  # the instruction-count gate (scripts/instruction_gate.sh)
  ccache  # a compiler cache that rebuilds of other checkouts share (CMake uses it when found)
  python3-scipy python3-matplotlib  # statistics references and figures, for /usr/bin/python3
  clang-14 libfuzzer-14-dev libclang-rt-14-dev  # make fuzz: libFuzzer targets with ASan and UBSan
  libomp-14-dev  # make tsan: LLVM's OpenMP runtime and its ThreadSanitizer annotations (Archer)
  pybind11-dev python3-pybind11 python3-dev python3-numpy  # the Python package (python/)
  zlib1g-dev  # the archive's gzip'd trials.jsonl, read directly (results/src/trial_record.cc)
  libopenmpi-dev openmpi-bin  # mpirun -np N trajbench run (harness/src/mpi_runner.cc; TRAJBENCH_MPI)
  mkdocs  # make docs: the user guide (docs/, mkdocs.yml), its built-in theme
  chromium  # make docs-check, and the report page's test (tests/web/report_page_test.mjs)
  nodejs  # the report page's charting library (web/package.json, by npm) and its browser test
)

# web/node_modules as web/package-lock.json pins it; skipped when it is already that.
install_web() {
  local web
  web="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/web"
  if [[ -f "$web/node_modules/.package-lock.json" ]] &&
     cmp -s <(jq -S .packages "$web/package-lock.json" | jq -S 'del(.[""])') \
            <(jq -S .packages "$web/node_modules/.package-lock.json"); then
    echo "setup: web/node_modules is as web/package-lock.json pins it"
    return
  fi
  if ! command -v npm >/dev/null; then
    echo "setup: error: npm not found (Debian's nodejs comes without it: sudo apt-get install npm)" >&2
    exit 1
  fi
  echo "setup: npm ci in web/ (the report page's charting library)"
  if ! (cd "$web" && npm ci --no-audit --no-fund --loglevel=error); then
    echo "setup: error: npm ci in $web failed (is the npm registry reachable?)" >&2
    exit 1
  fi
}

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "setup: all ${#packages[@]} required packages are installed"
  install_web
  exit 0
fi

echo "setup: installing ${missing[*]}"
if ! command -v apt-get >/dev/null; then
  echo "setup: error: apt-get not found; trajbench's set-up expects Debian 12. Install by hand: ${missing[*]}" >&2
  exit 1
fi
sudo=()
if [[ $(id -u) -ne 0 ]]; then
  if ! command -v sudo >/dev/null; then
    echo "setup: error: not root and no sudo; run as root or install: ${missing[*]}" >&2
    exit 1
  fi
  sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
if ! "${sudo[@]}" apt-get update -qq || ! "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"; then
  echo "setup: error: apt-get could not install: ${missing[*]} (is the Debian archive reachable?)" >&2
  exit 1
fi
echo "setup: installed ${missing[*]}"
install_web
