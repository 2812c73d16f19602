#!/usr/bin/env bash
# Regenerates the before/after pictures in doc/fig/ from arap_deform outputs.
#
#   doc/render_figures.sh [ARAP_DEFORM_BINARY [EX_VOLUME_TETGEN_BINARY]]
#
# Needs f3d and xvfb-run (Debian packages f3d, xvfb, xauth). For each Botsch08 model and energy it
# runs arap_deform, puts the rest shape (grey, left) and the deformed ones (orange, right of it) side
# by side in one legacy VTK file, and renders it with f3d under a virtual X server, with a camera
# looking at the plane of the bend (the models are z-up; the cactus bends in the yz plane, the other
# three in the xz plane).
#
# Pictures (doc/fig/):
#   MODEL_ENERGY.png           rest | deformed, for MODEL in bar cactus cylinder plane and ENERGY in
#                              spokes spokes-and-rims sr-arap
#   MODEL_sr-arap-vs-sar.png   rest | spokes-and-rims | sr-arap, for the cylinder and the bar
#   MODEL_surface-vs-volume.png  rest | spokes-and-rims | tet-elements, for the cylinder and the cactus
#                              (the volume result from `arap_deform --energy tet-elements` when the tool
#                              supports it, else from examples/ex_volume_tetgen MESH OUT.off)
#
#   bar_stiff-middle.png, cactus_soft-handles.png, plane_point-handle.png   the rigidity weights and
#                              handle energies of doc/rigidity_and_handles.md (the last sections)
#   cactus_volume-handles.png  the same through the volume (tet-elements)
#
#   fandisk_weights.png        rest | cotangent | intrinsic Delaunay weights, spokes-and-rims, on CGAL's
#                              demo mesh fandisk (doc/robustness.md; needs libcgal-demo)
#
# Environment: ARAP_FIGURE_SETS=handles makes only the four handle pictures, =volume only the last of
# them, =weights only the fandisk; ARAP_FIGURE_MODELS,
# ARAP_FIGURE_ENERGIES restrict the first set; ARAP_FIGURE_SIZE
# (default 900,560) is the picture size.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
tool="${1:-$root/build/examples/arap_deform}"
volume_tool="${2:-$(dirname "$tool")/ex_volume_tetgen}"
out="$root/doc/fig"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
size="${ARAP_FIGURE_SIZE:-900,560}"

# side_by_side AXIS RESULT.vtk SHAPE.off... : the shapes in a row along AXIS (1 x, 2 y), each shifted
# so that it starts a gap of 15% of the rest shape's extent after the previous one ends. Point scalar
# "part": 0 for the first (rest) shape, 1 for the others. Inputs: plain OFF, counts on line 2.
side_by_side() {
  local axis="$1" result="$2"
  shift 2
  awk -v axis="$axis" -v out="$result" '
    FNR == 1 { file++; next }
    FNR == 2 { nv[file] = $1; nf[file] = $2; next }
    /^#/ || NF == 0 { next }
    {
      k = ++n[file]
      line[file, k] = $0
      if (k <= nv[file]) {
        if (!(file in lo) || $axis < lo[file]) lo[file] = $axis
        if (!(file in hi) || $axis > hi[file]) hi[file] = $axis
      }
    }
    END {
      gap = 0.15 * (hi[1] - lo[1]); off[1] = 0; total_v = 0; total_f = 0; size = 0
      for (f = 2; f <= file; f++) off[f] = off[f - 1] + hi[f - 1] - lo[f] + gap
      for (f = 1; f <= file; f++) { total_v += nv[f]; total_f += nf[f] }
      for (f = 1; f <= file; f++) for (i = nv[f] + 1; i <= n[f]; i++) { split(line[f, i], q, " "); size += q[1] + 1 }
      print "# vtk DataFile Version 3.0\nARAP figure\nASCII\nDATASET POLYDATA" > out
      print "POINTS", total_v, "double" > out
      for (f = 1; f <= file; f++)
        for (i = 1; i <= nv[f]; i++) {
          split(line[f, i], p, " ")
          p[axis] += off[f]
          printf "%.9g %.9g %.9g\n", p[1], p[2], p[3] > out
        }
      print "POLYGONS", total_f, size > out
      base = 0
      for (f = 1; f <= file; f++) {
        for (i = nv[f] + 1; i <= n[f]; i++) {
          m = split(line[f, i], q, " ")
          s = q[1]
          for (j = 2; j <= q[1] + 1; j++) s = s " " (q[j] + base)
          print s > out
        }
        base += nv[f]
      }
      print "POINT_DATA", total_v, "\nSCALARS part double 1\nLOOKUP_TABLE default" > out
      for (f = 1; f <= file; f++) for (i = 1; i <= nv[f]; i++) print (f == 1 ? 0 : 1) > out
    }' "$@"
}

# camera MESH.vtk VIEW_AXIS ELEVATION: prints f3d camera options looking at the mesh along VIEW_AXIS
# (the camera sits on the +x side for "x", on the -y side for "y"), raised by ELEVATION degrees
# towards +z, far enough for the whole row to fit in a 30 degree view angle.
camera() {
  awk -v view="$2" -v elev="$3" -v size="$size" '
    /^POINTS/ { n = $2; reading = 1; next }
    reading && n-- > 0 {
      for (k = 1; k <= 3; k++) { if (!(k in lo) || $k < lo[k]) lo[k] = $k; if (!(k in hi) || $k > hi[k]) hi[k] = $k }
      next
    }
    reading { exit }
    END {
      pi = atan2(0, -1); e = elev * pi / 180
      for (k = 1; k <= 3; k++) c[k] = (lo[k] + hi[k]) / 2
      split(size, wh, ",")
      aspect = wh[1] / wh[2]
      if (view == "x") { dx = cos(e); dy = 0; width = hi[2] - lo[2]; depth = hi[1] - lo[1] }
      else { dx = 0; dy = -cos(e); width = hi[1] - lo[1]; depth = hi[2] - lo[2] }
      dz = sin(e)
      height = hi[3] - lo[3]
      # Distance for the larger of the width (over the aspect ratio) and the height to fill 85%.
      extent = width / aspect > height ? width / aspect : height
      dist = 0.5 * extent / 0.85 / (sin(15 * pi / 180) / cos(15 * pi / 180)) + depth / 2
      printf "--camera-focal-point=%g,%g,%g --camera-position=%g,%g,%g --camera-view-up=0,0,1\n",
        c[1], c[2], c[3], c[1] + dist * dx, c[2] + dist * dy, c[3] + dist * dz
    }' "$1"
}

# render MESH.vtk PICTURE.png VIEW_AXIS ELEVATION
render() {
  # shellcheck disable=SC2046
  xvfb-run -a -s "-screen 0 1600x1200x24" f3d --geometry-only --up=+Z --resolution="$size" \
    --camera-view-angle=30 $(camera "$1" "$3" "$4") --scalars=part --range=0,1 \
    --colormap=0,0.72,0.72,0.72,1,0.93,0.52,0.22 -a -t --output="$2" "$1" >/dev/null 2>&1
}

# The axis the shapes are lined up along and the view axis, per model.
row_axis() { case "$1" in cactus) echo 2 ;; *) echo 1 ;; esac; }
view_axis() { case "$1" in cactus) echo x ;; *) echo y ;; esac; }
elevation() { case "$1" in plane) echo 25 ;; bar) echo 12 ;; *) echo 8 ;; esac; }

deform() { # deform MODEL ENERGY OUT.off
  "$tool" "$root/data/botsch08/$1.off" --energy "$2" --iterations 300 --tolerance 1e-6 --quiet --out "$3"
}

figure() { # figure MODEL NAME SHAPE.off...
  local model="$1" name="$2"
  shift 2
  side_by_side "$(row_axis "$model")" "$work/row.vtk" "$root/data/botsch08/$model.off" "$@"
  render "$work/row.vtk" "$out/${model}_${name}.png" "$(view_axis "$model")" "$(elevation "$model")"
  echo "doc/fig/${model}_${name}.png"
}

if [ "${ARAP_FIGURE_SETS:-all}" = all ]; then
for model in ${ARAP_FIGURE_MODELS:-cactus cylinder bar plane}; do
  for energy in ${ARAP_FIGURE_ENERGIES:-spokes spokes-and-rims sr-arap}; do
    deform "$model" "$energy" "$work/$model-$energy.off"
    figure "$model" "$energy" "$work/$model-$energy.off"
  done
done

for model in cylinder bar; do
  [ -f "$work/$model-spokes-and-rims.off" ] || deform "$model" spokes-and-rims "$work/$model-spokes-and-rims.off"
  [ -f "$work/$model-sr-arap.off" ] || deform "$model" sr-arap "$work/$model-sr-arap.off"
  figure "$model" sr-arap-vs-sar "$work/$model-spokes-and-rims.off" "$work/$model-sr-arap.off"
done

for model in cylinder cactus; do
  [ -f "$work/$model-spokes-and-rims.off" ] || deform "$model" spokes-and-rims "$work/$model-spokes-and-rims.off"
  if deform "$model" tet-elements "$work/$model-tet-elements.off" 2>/dev/null; then
    :
  elif [ -x "$volume_tool" ]; then
    "$volume_tool" "$root/data/botsch08/$model.off" "$work/$model-tet-elements.off" >/dev/null
  else
    echo "skipping doc/fig/${model}_surface-vs-volume.png: no tet-elements in $tool and no $volume_tool" >&2
    continue
  fi
  figure "$model" surface-vs-volume "$work/$model-spokes-and-rims.off" "$work/$model-tet-elements.off"
done
fi

# Rigidity weights and handle energies (doc/rigidity_and_handles.md).
data="$root/data/botsch08"
handles() { # handles MODEL OUT.off extra arguments...
  local model="$1" result="$2"
  shift 2
  "$tool" "$data/$model.off" --iterations 300 --tolerance 1e-6 --quiet --out "$result" "$@"
}
# stiff_middle DATA/MODEL: a --rigidity file, 100 for the ROI vertices in the middle third of the
# ROI's extent along its longest axis, 1 elsewhere.
stiff_middle() {
  awk 'NR == FNR { if ($0 !~ /^#/ && NF) s[++n] = $1; next }
       FNR == 1 { next } FNR == 2 { nv = $1; next }
       v < nv { v++; for (k = 1; k <= 3; k++) { p[v, k] = $k
                  if (s[v] != 0) { if (!seen[k] || $k < lo[k]) lo[k] = $k; if (!seen[k] || $k > hi[k]) hi[k] = $k; seen[k] = 1 } } }
       END { a = 1; for (k = 2; k <= 3; k++) if (hi[k] - lo[k] > hi[a] - lo[a]) a = k
             from = lo[a] + (hi[a] - lo[a]) / 3; to = hi[a] - (hi[a] - lo[a]) / 3
             for (i = 1; i <= n; i++) print (s[i] != 0 && p[i, a] > from && p[i, a] < to ? 100 : 1) }' \
    "$1.sel" "$1.off"
}

if [ "${ARAP_FIGURE_SETS:-all}" = all ] || [ "${ARAP_FIGURE_SETS:-all}" = handles ]; then
#   bar_stiff-middle.png       rest | uniform rigidity | the middle third of the ROI along the bar's
#                              long axis at rigidity 100 (the handle twists the bar about it)
stiff_middle "$data/bar" >"$work/bar.rigidity"
handles bar "$work/bar-uniform.off"
handles bar "$work/bar-stiff.off" --rigidity "$work/bar.rigidity"
figure bar stiff-middle "$work/bar-uniform.off" "$work/bar-stiff.off"
#   cactus_soft-handles.png    rest | soft handles of weight 1e-4, 1e-3, 1e-2 | hard handles (the
#                              handle is hundreds of vertices, which pull together)
for w in 1e-4 1e-3 1e-2; do handles cactus "$work/cactus-soft-$w.off" --soft-handles "$w"; done
handles cactus "$work/cactus-hard.off"
figure cactus soft-handles "$work/cactus-soft-1e-4.off" "$work/cactus-soft-1e-3.off" "$work/cactus-soft-1e-2.off" \
  "$work/cactus-hard.off"
#   plane_point-handle.png     rest | dragged by one point of the face nearest the handle's centre, to
#                              the handle's .def translation of it, the handle vertices left free
awk '!/^#/ && NF { print ($1 == 2 ? 1 : $1) }' "$data/plane.sel" >"$work/plane-free.sel"
awk 'NR == FNR { if ($0 !~ /^#/ && NF) s[++n] = $1; next }
     FNR == 1 { next } FNR == 2 { nv = $1; next }
     v < nv { v++; x[v] = $1; y[v] = $2; z[v] = $3; if (s[v] == 2) { cx += $1; cy += $2; cz += $3; ch++ } next }
     { f++; a = $2 + 1; b = $3 + 1; c = $4 + 1
       if (s[a] == 2 && s[b] == 2 && s[c] == 2) {
         px = (x[a] + x[b] + 2 * x[c]) / 4; py = (y[a] + y[b] + 2 * y[c]) / 4; pz = (z[a] + z[b] + 2 * z[c]) / 4
         d = (px - cx / ch) ^ 2 + (py - cy / ch) ^ 2 + (pz - cz / ch) ^ 2
         if (!found || d < best) { found = 1; best = d; face = f - 1; bx = px; by = py; bz = pz } } }
     END { printf "# face b0 b1 b2 x y z weight\n%d 0.25 0.25 0.5 %.9g %.9g %.9g 100\n", face, bx - 32.299956, by, bz + 56.703263 }' \
  "$data/plane.sel" "$data/plane.off" >"$work/plane.points"
handles plane "$work/plane-point.off" --sel "$work/plane-free.sel" --point-handles "$work/plane.points"
figure plane point-handle "$work/plane-point.off"
fi

# The same energies through the volume (doc/rigidity_and_handles.md, section Through the volume).
#   cactus_volume-handles.png  rest | tet-elements through the volume | with the middle third of the
#                              ROI 100 times stiffer | with soft handles of weight 1e-3
if [ "${ARAP_FIGURE_SETS:-all}" = all ] || [ "${ARAP_FIGURE_SETS:-all}" = handles ] ||
   [ "${ARAP_FIGURE_SETS:-all}" = volume ]; then
stiff_middle "$data/cactus" >"$work/cactus.rigidity"
handles cactus "$work/cactus-volume.off" --energy tet-elements
handles cactus "$work/cactus-volume-stiff.off" --energy tet-elements --rigidity "$work/cactus.rigidity"
handles cactus "$work/cactus-volume-soft.off" --energy tet-elements --soft-handles 1e-3
figure cactus volume-handles "$work/cactus-volume.off" "$work/cactus-volume-stiff.off" "$work/cactus-volume-soft.off"
fi

# Weights on a CAD mesh (doc/robustness.md): fandisk of CGAL's demo data (not bundled: the Debian
# package libcgal-demo has it), with the selection of the real-meshes sweep, spokes-and-rims with
# cotangent and with intrinsic Delaunay weights.
#   fandisk_weights.png        rest | cotangent | intrinsic Delaunay
if [ "${ARAP_FIGURE_SETS:-all}" = all ] || [ "${ARAP_FIGURE_SETS:-all}" = weights ]; then
  archive="$(dpkg -L libcgal-demo 2>/dev/null | grep 'data.tar.gz$' | head -n 1 || true)"
  if [ -z "$archive" ] || [ ! -f "$archive" ]; then
    echo "skipping doc/fig/fandisk_weights.png: CGAL's demo data not found (apt-get install libcgal-demo)" >&2
  else
    mkdir -p "$work/cad"
    tar -xzf "$archive" -C "$work/cad" data/meshes/fandisk.off
    for w in cotangent intrinsic-delaunay; do
      ARAP_SWEEP_KEEP="$work/cad-$w" "$root/benchmark/real_meshes.sh" "$tool" spokes-and-rims "$work/cad/data/meshes" \
        -- --weights "$w" --iterations 300 --tolerance 1e-6 >/dev/null
    done
    side_by_side 1 "$work/row.vtk" "$work/cad/data/meshes/fandisk.off" \
      "$work/cad-cotangent/fandisk_spokes-and-rims.off" "$work/cad-intrinsic-delaunay/fandisk_spokes-and-rims.off"
    render "$work/row.vtk" "$out/fandisk_weights.png" y 60
    echo "doc/fig/fandisk_weights.png"
  fi
fi
