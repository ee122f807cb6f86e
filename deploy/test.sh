#!/usr/bin/env bash
# The whole test suite from a fresh Debian 12 checkout: install dependencies, build, run ctest.
# Benchmarks are only smoke-run here (label bench-smoke); see README for real numbers.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${FOOTHOLD_BUILD_DIR:-$root/build}
jobs=${FOOTHOLD_JOBS:-2}

"$root/deploy/install-deps.sh"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo ${FOOTHOLD_CMAKE_ARGS:-}
cmake --build "$build" -j"$jobs"
ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 600 "$@"
