#!/usr/bin/env bash
# The code where memory errors can live, built with AddressSanitizer and UndefinedBehaviorSanitizer
# (g++) in build-sanitize/ (or $ARAP_SANITIZE_BUILD_DIR), and its tests run; any sanitizer report
# fails the test that caused it. Arguments go to CTest.
#
# That code is the mesh-free solver and its arrays and the readers (test_solver and test_io, CTest
# label memory), the tool with its input, its output and its meshing child process (the tool's tests,
# label tool, which run the fronts, the builders and the volume paths on every kind of input), the
# fuzz targets' replays (label fuzz) and whatever else is labelled memory (the studio's message
# handling). The tests that spend their time in CGAL's own code or in the release build's numerics
# (test_fronts, test_builders, test_volume: their CGAL-heavy translation units take 3-5 minutes each
# instrumented, and the code of ours they run is run here through the tool) are not built here, nor
# are the Python module (an instrumented extension only loads into an interpreter started with the
# ASan runtime preloaded, whose own leaks then fill the reports), CGAL's ported programs, the manual's
# examples and the benchmarks. ARAP_SANITIZE_ALL=1 builds and runs everything (hours on 2 cores).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ARAP_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
jobs="${ARAP_JOBS:-$(nproc)}"
"$root/scripts/install_dependencies.sh"
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
# -O1 keeps the stack traces readable and the suite fast enough; NDEBUG as in the release build, so
# that the same code is checked. -g1 (line tables) is all a sanitizer's stack trace reads (function,
# file and line); full debug information costs a third of the compile and nothing a report shows.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
      -DARAP_BUILD_BENCHMARKS=OFF -DARAP_BUILD_DOC=OFF -DARAP_BUILD_PYTHON=OFF -DARAP_BUILD_CGAL_PROGRAMS=OFF \
      -DARAP_BUILD_EXAMPLE_PROGRAMS=OFF >/dev/null
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$root/test/sanitizers/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
if [ "${ARAP_SANITIZE_ALL:-0}" = 1 ]; then
  cmake --build "$build" -j "$jobs"
  ctest --test-dir "$build" -j "$jobs" --output-on-failure -E "^(install_and_consume|manual)$" -LE memcheck "$@"
  exit 0
fi
# The targets of those tests that this configuration has (TetGen, the studio and the fuzz targets
# are optional).
available="$(cmake --build "$build" --target help | sed -n 's/^\.\.\. \([A-Za-z0-9_]*\).*/\1/p')"
targets=()
for t in test_solver test_io arap_deform test_arap_deform_io test_child_meshing fuzz_selection_replay \
         fuzz_transform_replay fuzz_tet_mesh_file_replay fuzz_arap_deform_replay test_studio_protocol \
         fuzz_studio_messages_replay; do
  grep -qx "$t" <<<"$available" && targets+=("$t")
done
cmake --build "$build" -j "$jobs" --target "${targets[@]}"
ctest --test-dir "$build" -j "$jobs" --output-on-failure -L "^(memory|tool|fuzz)$" -LE memcheck "$@"
