#!/usr/bin/env python3
"""Counts the folds of a deformed surface against its rest shape (doc/benchmarks.md, "Weights on a
CAD mesh").

Usage: benchmark/fold_count.py REST.off DEFORMED.off [OTHER.off]

Both files have the same faces (arap_deform writes the input's faces). An edge between two faces
folds when the faces' normals agree at rest (dot product above 0.5, a bend below 60 degrees) and
point apart after the deformation (dot product below 0): the surface turned over there. Prints the
faces, the edges checked, the folded edges and the faces next to one; with OTHER.off, also the largest
distance between DEFORMED and OTHER, relative to the rest shape's bounding-box diagonal.
"""
import math
import sys


def read_off(path):
    with open(path, "rb") as f:
        rows = [t for t in (line.split(b"#", 1)[0].split() for line in f) if t]
    counts = rows[0][1:] or rows[1]
    skip = 1 if rows[0][1:] else 2
    nv, nf = int(counts[0]), int(counts[1])
    points = [[float(x) for x in r[:3]] for r in rows[skip:skip + nv]]
    faces = [[int(x) for x in r[1:1 + int(r[0])]] for r in rows[skip + nv:skip + nv + nf]]
    return points, faces


def normal(points, face):
    # Newell's normal: the polygon's area vector, for triangles and polygons alike.
    n = [0.0, 0.0, 0.0]
    for a, b in zip(face, face[1:] + face[:1]):
        p, q = points[a], points[b]
        n[0] += (p[1] - q[1]) * (p[2] + q[2])
        n[1] += (p[2] - q[2]) * (p[0] + q[0])
        n[2] += (p[0] - q[0]) * (p[1] + q[1])
    length = math.sqrt(sum(x * x for x in n))
    return [x / length for x in n] if length > 0 else None


def main():
    rest, faces = read_off(sys.argv[1])
    deformed, faces_after = read_off(sys.argv[2])
    if faces != faces_after or len(rest) != len(deformed):
        sys.exit("fold_count.py: the two meshes do not have the same vertices and faces")
    edges = {}
    for f, face in enumerate(faces):
        for a, b in zip(face, face[1:] + face[:1]):
            edges.setdefault((min(a, b), max(a, b)), []).append(f)
    n0 = [normal(rest, face) for face in faces]
    n1 = [normal(deformed, face) for face in faces]
    checked = folded = 0
    folded_faces = set()
    for fs in edges.values():
        if len(fs) != 2 or None in (n0[fs[0]], n0[fs[1]], n1[fs[0]], n1[fs[1]]):
            continue
        if sum(x * y for x, y in zip(n0[fs[0]], n0[fs[1]])) <= 0.5:
            continue
        checked += 1
        if sum(x * y for x, y in zip(n1[fs[0]], n1[fs[1]])) < 0:
            folded += 1
            folded_faces.update(fs)
    print("faces %d edges_checked %d folded_edges %d faces_at_a_fold %d" % (len(faces), checked, folded,
                                                                          len(folded_faces)))
    if len(sys.argv) > 3:
        other, _ = read_off(sys.argv[3])
        diag = math.sqrt(sum((max(p[k] for p in rest) - min(p[k] for p in rest)) ** 2 for k in range(3)))
        print("max_distance_to_other %.3g" % (max(math.dist(p, q) for p, q in zip(deformed, other)) / diag))


if __name__ == "__main__":
    main()
