#!/usr/bin/env bash
# Installs what is missing and configures the build in build/ (or $ARAP_BUILD_DIR). Sourced by the others.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ARAP_BUILD_DIR:-$root/build}"
jobs="${ARAP_JOBS:-$(nproc)}"
"$root/scripts/install_dependencies.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
