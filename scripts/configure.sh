#!/usr/bin/env bash
# Installs what is missing and configures the build in build/ (or $ARAP_BUILD_DIR). Sourced by the
# others, so it must not read "$@" (their arguments are the tool's or CTest's): extra CMake options
# come from $ARAP_CMAKE_ARGS.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ARAP_BUILD_DIR:-$root/build}"
jobs="${ARAP_JOBS:-$(nproc)}"
"$root/scripts/install_dependencies.sh"
# shellcheck disable=SC2086
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release ${ARAP_CMAKE_ARGS:-} >/dev/null
