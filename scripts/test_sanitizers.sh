#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer and UndefinedBehaviorSanitizer (g++), in
# build-sanitize/ (or $ARAP_SANITIZE_BUILD_DIR). Any sanitizer report fails the test that caused it.
# Arguments go to CTest. The manual and the install test build no project code, and valgrind cannot
# run instrumented binaries: those are left out.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ARAP_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
jobs="${ARAP_JOBS:-$(nproc)}"
"$root/scripts/install_dependencies.sh"
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
# -O1 keeps the stack traces readable and the suite fast enough; NDEBUG as in the release build, so
# that the same code is checked.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
      -DARAP_BUILD_BENCHMARKS=OFF -DARAP_BUILD_DOC=OFF >/dev/null
cmake --build "$build" -j "$jobs"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$root/test/sanitizers/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
ctest --test-dir "$build" -j "$jobs" --output-on-failure -E "^(install_and_consume|manual)$" -LE memcheck "$@"
