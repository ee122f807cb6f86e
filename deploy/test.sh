#!/usr/bin/env bash
# The whole test suite from a fresh Debian 12 checkout: install dependencies, build, run ctest.
# Benchmarks are only smoke-run here (label bench-smoke); see README for real numbers. Then the
# fuzzers (docs/hardening.md).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${FOOTHOLD_BUILD_DIR:-$root/build}
jobs=${FOOTHOLD_JOBS:-2}

"$root/deploy/install-deps.sh"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo ${FOOTHOLD_CMAKE_ARGS:-}
cmake --build "$build" -j"$jobs"
ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 600 "$@"

# The libFuzzer targets (tests/fuzz) in their own clang-14 build (the `fuzz` preset, ASan and
# UBSan): each smoke-runs FOOTHOLD_FUZZ_SECONDS (20) from its seed corpus, and every kept
# regression input is replayed. FOOTHOLD_FUZZ=0 skips them.
if [ "${FOOTHOLD_FUZZ:-1}" != 0 ]; then
  fuzz_build=${FOOTHOLD_FUZZ_BUILD_DIR:-$root/build-fuzz}
  cmake --preset fuzz -S "$root" -B "$fuzz_build"
  cmake --build "$fuzz_build" -j"$jobs" --target fuzzers
  ctest --test-dir "$fuzz_build" --output-on-failure -j"$jobs" -L fuzz
fi
