#!/usr/bin/env bash
# Quick start, test suite: builds the tests (and what they run: the tool, the Python module, the
# examples) and runs every test with CTest. The benchmarks are not tests and are left out of this
# build (CI builds them after the suite; -DARAP_BUILD_BENCHMARKS=ON in ARAP_CMAKE_ARGS builds them here).
set -euo pipefail
export ARAP_CMAKE_ARGS="-DARAP_BUILD_BENCHMARKS=OFF ${ARAP_CMAKE_ARGS:-}"
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/configure.sh"
cmake --build "$build" -j "$jobs"
ctest --test-dir "$build" -j "$jobs" --output-on-failure "$@"
