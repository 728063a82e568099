#!/usr/bin/env bash
# Configures and builds claydem (Release, tests and benchmarks on) into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${CLAYDEM_BUILD_DIR:-build}"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE="${CLAYDEM_BUILD_TYPE:-Release}" \
  -DCLAYDEM_BUILD_TESTS=ON -DCLAYDEM_BUILD_BENCH=ON "$@" >/dev/null
cmake --build "$build_dir" -j "$(nproc)"
