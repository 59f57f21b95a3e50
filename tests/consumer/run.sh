#!/usr/bin/env bash
# Installs the build tree into a scratch prefix, then builds and runs tests/consumer against it.
# usage: run.sh BUILD_DIR CONSUMER_SOURCE_DIR CMAKE
set -euo pipefail
build=$1 source=$2 cmake=$3
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
"$cmake" --install "$build" --prefix "$scratch/prefix" >/dev/null
# Internal headers (detail/ folders, the algorithms' classes in algorithms/src/) stay out.
if find "$scratch/prefix/include" -path '*/detail*' | grep .; then
  echo "installed internal headers (above)" >&2
  exit 1
fi
"$cmake" -S "$source" -B "$scratch/build" -DCMAKE_PREFIX_PATH="$scratch/prefix" \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
"$cmake" --build "$scratch/build" -j 2 >/dev/null
"$scratch/build/consumer" | tee /dev/stderr | grep -q "best 8.000 after 1 evaluations"
