#!/usr/bin/env bash
# Times the suite as a new contributor meets it: a fresh build directory, no compiler cache, then
# CTest. Prints the build and test times and the ten slowest translation units and tests, as
# Markdown tables (doc/benchmarks.md, "Building and testing", quotes them).
#
#   scripts/suite_times.sh [BUILD_DIR]          # default build-times/, removed first
#
# ARAP_CMAKE_ARGS adds CMake options (e.g. the sanitizer flags of scripts/test_sanitizers.sh);
# ARAP_CTEST_ARGS adds CTest options (e.g. -E to leave tests out).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build-times}"
jobs="${ARAP_JOBS:-$(nproc)}"
"$root/scripts/install_dependencies.sh"
rm -rf "$build"
mkdir -p "$build"
export ARAP_TU_TIMES="$build/tu_times.txt"
export CCACHE_DISABLE=1
: > "$ARAP_TU_TIMES"
t0=$EPOCHREALTIME
# shellcheck disable=SC2086
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER="$root/scripts/time_compile.sh" \
      ${ARAP_CMAKE_ARGS:-} >/dev/null
t1=$EPOCHREALTIME
cmake --build "$build" -j "$jobs" >/dev/null
t2=$EPOCHREALTIME
# shellcheck disable=SC2086
ctest --test-dir "$build" -j "$jobs" ${ARAP_CTEST_ARGS:-} >"$build/ctest.txt" 2>&1 || true
t3=$EPOCHREALTIME
secs() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.0f", b - a }'; }
echo "## $(git -C "$root" rev-parse --short HEAD) on $(nproc) cores, $(date -u +%Y-%m-%d)"
echo
echo "| step | seconds |"
echo "|---|---|"
echo "| configure | $(secs "$t0" "$t1") |"
echo "| build | $(secs "$t1" "$t2") |"
echo "| tests | $(secs "$t2" "$t3") |"
echo "| in all | $(secs "$t0" "$t3") |"
echo
echo "$(grep -c . "$ARAP_TU_TIMES") translation units, $(awk '{ s += $2 } END { printf "%.0f", s }' "$ARAP_TU_TIMES") s of compiler CPU time in all."
echo
echo "| the ten slowest translation units | CPU seconds | wall seconds |"
echo "|---|---|---|"
sort -k2,2 -rn "$ARAP_TU_TIMES" | { head -10; cat >/dev/null; } | while read -r wall cpu o; do
  echo "| \`${o#CMakeFiles/}\` | $cpu | $wall |"
done
echo
grep -E "tests passed|tests failed" "$build/ctest.txt" || true
echo
echo "| the ten slowest tests | seconds |"
echo "|---|---|"
grep -E "^ *[0-9]+/[0-9]+ Test +#" "$build/ctest.txt" |
  sed -E 's/^ *[0-9]+\/[0-9]+ Test +#[0-9]+: ([^ ]+) .* ([0-9.]+) sec$/\2 \1/' | sort -rn | { head -10; cat >/dev/null; } |
  while read -r s n; do echo "| \`$n\` | $s |"; done
