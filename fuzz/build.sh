#!/usr/bin/env bash
# Builds the libFuzzer targets with clang into build-fuzz (or $1), instrumented with ASan+UBSan;
# the binaries land in <build>/bin/*_fuzz. Usage: fuzz/build.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build-fuzz}"
# Release keeps executions per second high; -g (added by CSGRAY_FUZZ) keeps stack traces readable.
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCSGRAY_FUZZ=ON -DCSGRAY_BUILD_TESTS=OFF >/dev/null
ninja -C "$build" -j"${JOBS:-2}" fuzz_targets ${TARGETS:-}
