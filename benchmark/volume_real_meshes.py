#!/usr/bin/env python3
# Copyright (c) 2026 The ARAP project.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""The volume energies on CGAL's demo meshes (doc/benchmarks.md, "Volume energies on real meshes").

usage: volume_real_meshes.py TOOL MESH_DIR [ENERGY...]   (default energies tet-elements tet-sr-arap)

For every .off in MESH_DIR: a generated selection (handle: the top 15% of the y extent; fixed: the
bottom 15%; the rest free; the handle rotated 45 degrees about z around its centroid and moved by a
tenth of the bounding box diagonal in x), 10 rounds of TOOL with each energy, at most $VOLUME_SWEEP_TIMEOUT seconds (120). Prints
one tab-separated row per run: mesh, energy, exit code, seconds, the solid (surface or wrap), tet
vertices, tets, wrap faces, wrap seconds, TetGen seconds, peak memory (MiB), the largest handle
error and fixed-vertex displacement (relative to the diagonal), finite, and the error line if any.
"""
import json, math, os, subprocess, sys, tempfile, time


def read_off(path):
    """The vertex positions of an OFF file (COFF and NOFF too: the first three numbers of each vertex line)."""
    lines = []
    with open(path, errors="replace") as f:
        for line in f:
            line = line.split("#")[0].split()
            if line:
                lines.append(line)
    k = 0
    if lines[0][0].endswith("OFF"):
        lines[0] = lines[0][1:]
        if not lines[0]:
            k = 1
    n = int(lines[k][0])
    return [tuple(float(t) for t in lines[k + 1 + i][:3]) for i in range(n)]


def selection(points):
    ys = [p[1] for p in points]
    lo, hi = min(ys), max(ys)
    e = hi - lo
    status = [2 if p[1] >= hi - 0.15 * e else 0 if p[1] <= lo + 0.15 * e else 1 for p in points]
    lows = [min(p[i] for p in points) for i in range(3)]
    highs = [max(p[i] for p in points) for i in range(3)]
    diagonal = math.dist(lows, highs)
    handle = [p for p, s in zip(points, status) if s == 2]
    c = [sum(p[i] for p in handle) / len(handle) for i in range(3)]
    a = math.pi / 4
    R = [[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]]
    t = [c[i] - sum(R[i][j] * c[j] for j in range(3)) for i in range(3)]
    t[0] += diagonal / 10
    return status, [R[i] + [t[i]] for i in range(3)] + [[0, 0, 0, 1]], diagonal


def main():
    tool, folder = sys.argv[1], sys.argv[2]
    energies = sys.argv[3:] or ["tet-elements", "tet-sr-arap"]
    work = tempfile.mkdtemp()
    for name in sorted(os.listdir(folder)):
        if not name.endswith(".off"):
            continue
        mesh = os.path.join(folder, name)
        try:
            rest = read_off(mesh)
            status, M, diagonal = selection(rest)
        except (ValueError, IndexError, ZeroDivisionError):
            print(f"{name[:-4]}\t-\tunreadable")
            continue
        sel, dfn, out, stats = (os.path.join(work, f) for f in ("s.sel", "s.def", "o.off", "o.json"))
        with open(sel, "w") as f:
            f.write("\n".join(map(str, status)) + "\n")
        with open(dfn, "w") as f:
            f.write("".join(" ".join("%.17g" % x for x in row) + "\n" for row in M))
        for energy in energies:
            for f in (out, stats):
                if os.path.exists(f):
                    os.remove(f)
            start = time.time()
            try:
                r = subprocess.run([tool, mesh, "--sel", sel, "--def", dfn, "--energy", energy, "--iterations", "10",
                                    "--out", out, "--stats", stats, "--quiet"], capture_output=True, text=True,
                                   timeout=float(os.environ.get("VOLUME_SWEEP_TIMEOUT", "120")))
                code, err = r.returncode, r.stderr
            except subprocess.TimeoutExpired:
                code, err = "timeout", ""
            seconds = time.time() - start
            row = [name[:-4], energy, str(code), "%.1f" % seconds]
            if code == 0:
                s = json.load(open(stats))
                moved = read_off(out)
                handle = fixed = 0.0
                for p, q, st in zip(rest, moved, status):
                    if st == 2:
                        target = [sum(M[i][j] * p[j] for j in range(3)) + M[i][3] for i in range(3)]
                        handle = max(handle, math.dist(target, q))
                    elif st == 0:
                        fixed = max(fixed, math.dist(p, q))
                finite = all(math.isfinite(c) for q in moved for c in q) and len(moved) == len(rest)
                row += [str(s.get(k)) for k in ("volume_path", "tet_vertices", "tets", "wrap_faces", "wrap_seconds",
                                                 "tetgen_seconds", "meshing_peak_memory_mb")]
                row += ["%.2g" % (handle / diagonal), "%.2g" % (fixed / diagonal), str(finite)]
            else:
                row += [next((l for l in err.splitlines() if "error" in l), "")[:240]]
            print("\t".join(row), flush=True)


if __name__ == "__main__":
    main()
