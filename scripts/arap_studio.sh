#!/usr/bin/env bash
# Quick start, the studio: installs what is missing, builds arap_studio and runs it (doc/studio.md).
#   scripts/arap_studio.sh [MESH] [--sel FILE --def FILE] [--energy E] [--port N] [--host H] [--no-browser]
# The first line on standard output is the page's address with its token; a browser opens on it when
# one is there and --no-browser is not given. Ctrl-C stops the server.
set -euo pipefail
here="$(pwd)"
browser=1
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --no-browser) browser=0 ;;
    *) args+=("$1") ;;
  esac
  shift
done
# Everything but the address goes to standard error, so that the address is the first line of stdout.
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/configure.sh" >&2
web="$root/examples/arap_studio/web"
if [ -f "$web/package-lock.json" ] && [ ! -d "$web/node_modules/three" ]; then
  (cd "$web" && npm ci --no-audit --no-fund >&2)
fi
cmake -S "$root" -B "$build" -DARAP_BUILD_STUDIO=ON >/dev/null
cmake --build "$build" --target arap_studio -j "$jobs" >&2
cd "$here"
exe="$build/examples/arap_studio"

open_browser() {
  [ "$browser" -eq 1 ] || return 0
  [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] || { echo "arap_studio.sh: no display; open the address above in a browser" >&2; return 0; }
  for b in xdg-open chromium firefox; do
    if command -v "$b" >/dev/null 2>&1; then
      "$b" "$1" >/dev/null 2>&1 &
      return 0
    fi
  done
  echo "arap_studio.sh: no browser found; open the address above" >&2
}

# The server's first line is the address: print it first, open it, then pass the rest through.
"$exe" "${args[@]+"${args[@]}"}" | {
  IFS= read -r url || exit 1
  printf '%s\n' "$url"
  open_browser "$url"
  cat
}
exit "${PIPESTATUS[0]}"
