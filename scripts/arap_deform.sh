#!/usr/bin/env bash
# Quick start, main job: builds the arap_deform tool and runs it with the given arguments. With none,
# it deforms the bundled Botsch08 cactus and writes cactus_deformed.off in the current directory.
set -euo pipefail
here="$(pwd)"
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/configure.sh"
cmake --build "$build" --target arap_deform -j "$jobs" >/dev/null
cd "$here"
exec "$build/examples/arap_deform" "$@"
