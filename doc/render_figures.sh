#!/usr/bin/env bash
# Regenerates the before/after pictures in doc/fig/ from arap_deform outputs.
#
#   doc/render_figures.sh [ARAP_DEFORM_BINARY]
#
# Needs f3d and xvfb-run (Debian packages f3d, xvfb, xauth). For each model and energy it runs
# arap_deform, puts the rest shape (grey, left) and the deformed one (right) side by side in one OFF,
# and renders it with f3d under a virtual X server.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
tool="${1:-$root/build/examples/arap_deform}"
out="$root/doc/fig"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"

# side_by_side REST.off DEFORMED.off RESULT.off: the deformed copy shifted along x by 1.3 times the
# width of the rest shape. Both inputs are plain OFF files with the counts on the second line.
side_by_side() {
  awk -v out="$3" '
    FNR == 1 { file++; next }
    FNR == 2 { nv[file] = $1; nf[file] = $2; next }
    /^#/ || NF == 0 { next }
    {
      line[file, ++n[file]] = $0
      if (file == 1 && n[1] <= nv[1]) { if (min == "" || $1 < min) min = $1; if (max == "" || $1 > max) max = $1 }
    }
    END {
      shift = 1.3 * (max - min)
      print "OFF" > out
      print nv[1] + nv[2], nf[1] + nf[2], 0 > out
      for (f = 1; f <= 2; f++)
        for (i = 1; i <= nv[f]; i++) {
          split(line[f, i], p, " ")
          printf "%.17g %.17g %.17g\n", p[1] + (f == 2 ? shift : 0), p[2], p[3] > out
        }
      for (f = 1; f <= 2; f++)
        for (i = nv[f] + 1; i <= n[f]; i++) {
          k = split(line[f, i], q, " ")
          s = q[1]
          for (j = 2; j <= q[1] + 1; j++) s = s " " (q[j] + (f == 2 ? nv[1] : 0))
          print s > out
        }
    }' "$1" "$2"
}

render() { # render MESH.off PICTURE.png UP
  xvfb-run -a -s "-screen 0 1600x1000x24" f3d --geometry-only --up="$3" --resolution=1200,700 \
    --camera-azimuth-angle=0 --camera-elevation-angle=15 --output="$2" "$1" >/dev/null 2>&1
}

for model in cactus cylinder bar plane; do
  case "$model" in
    plane) up=+Z ;;
    *) up=+Z ;;
  esac
  for energy in ${ARAP_FIGURE_ENERGIES:-spokes spokes-and-rims sr-arap}; do
    "$tool" "$root/data/botsch08/$model.off" --energy "$energy" --iterations 200 --tolerance 1e-6 --quiet \
      --out "$work/$model-$energy.off"
    side_by_side "$root/data/botsch08/$model.off" "$work/$model-$energy.off" "$work/pair.off"
    render "$work/pair.off" "$out/${model}_${energy}.png" "$up"
    echo "doc/fig/${model}_${energy}.png"
  done
done
