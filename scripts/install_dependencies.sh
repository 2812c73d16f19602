#!/usr/bin/env bash
# Installs the Debian 12 packages the build and the tests need, if any is missing.
set -euo pipefail
# libcgal-demo: CGAL's example sources, which test/cgal_examples.cmake ports to the drop-in.
packages=(build-essential cmake libcgal-dev libcgal-demo libeigen3-dev libboost-dev libgmp-dev libmpfr-dev libtbb-dev
          libtet1.5-dev libsuitesparse-dev libopenblas0-pthread libopenmesh-dev libcli11-dev nlohmann-json3-dev libgtest-dev doxygen valgrind
          pybind11-dev python3-dev python3-numpy python3-pytest
          # arap_studio: Node for the page's npm packages, Chromium for its browser tests
          nodejs chromium)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Debian's npm is a package of its own; a Node from elsewhere (NodeSource) brings its npm with it.
command -v npm >/dev/null 2>&1 || missing+=(npm)
[ ${#missing[@]} -eq 0 ] && exit 0
echo "installing: ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
