#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer and UndefinedBehaviorSanitizer (g++), in
# build-sanitize/ (or $ARAP_SANITIZE_BUILD_DIR). Any sanitizer report fails the test that caused it.
# Arguments go to CTest. The manual and the install test build no project code, and valgrind cannot
# run instrumented binaries: those are left out. So are, unless ARAP_SANITIZE_ALL=1, the
# CGAL-equality tests on the four Botsch08 models (Botsch08/...): they spend their time in CGAL's own
# deformation, which runs 10-20x slower instrumented (over an hour in all on 2 cores), and the code of
# ours they run is run here by the Session, Sr_arap, Invariants and tool tests on the same models.
# The Python module is left out too: an instrumented extension module only loads into an interpreter
# started with the ASan runtime preloaded (LD_PRELOAD=libasan.so), and then every leak report is
# the interpreter's own; the library code it runs is the one the C++ tests check here.
# CGAL's own deformation programs ported to the drop-in (test/cgal_examples.cmake, tests
# cgal_program.*) are not built here (ARAP_BUILD_CGAL_PROGRAMS=OFF) either: they mostly
# run CGAL's code (as the Botsch08 tests do), and the drop-in's own code is run here by the Drop_in tests.
# Accelerated.the_default_run_stops_within_its_bound_of_the_minimum is left out for the same reason as
# the Botsch08 tests (Newton to 1e-13 on the four models, a minute in the release build); the stopping
# rule's own tests (Stopping_rule.*, test/solver/stopping_rule.cpp) run here.
# Through_mesh_3.botsch_cactus<ARAP::Tet_SR_ARAP_tag> is left out too (the longest test instrumented): the
# Mesh_3 path's code runs here with the three other volume energies, and tet SR-ARAP's with TetGen's
# meshes (Through_volume.*).
# Nor are the manual's example programs (ARAP_BUILD_EXAMPLE_PROGRAMS=OFF): one CGAL-heavy translation
# unit each, for library paths the tests run here too. The tool is built: its tests run here.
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
      -DARAP_BUILD_BENCHMARKS=OFF -DARAP_BUILD_DOC=OFF -DARAP_BUILD_PYTHON=OFF -DARAP_BUILD_CGAL_PROGRAMS=OFF \
      -DARAP_BUILD_EXAMPLE_PROGRAMS=OFF >/dev/null
cmake --build "$build" -j "$jobs"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$root/test/sanitizers/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
exclude="^(install_and_consume|manual)$|^cgal_program\."
[ "${ARAP_SANITIZE_ALL:-0}" = 1 ] ||
  exclude="^(install_and_consume|manual)$|^cgal_program\.|^Botsch08/|^Accelerated\.the_default_run_stops|^Accelerated\.sr_arap_default_run|^Through_mesh_3\.botsch_cactus<ARAP::Tet_SR_ARAP_tag>$"
ctest --test-dir "$build" -j "$jobs" --output-on-failure -E "$exclude" -LE memcheck "$@"
