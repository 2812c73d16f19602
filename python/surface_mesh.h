// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_PYTHON_SURFACE_MESH_H
#define ARAP_PYTHON_SURFACE_MESH_H

// The surface the module deforms, as arap_deform reads one: a CGAL::Surface_mesh over
// Simple_cartesian<double>, vertices and faces in the arrays' order, so that results equal the
// tool's to the bit.

#include "arrays.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <vector>

namespace arap_python {

typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;

// The mesh of V (n, 3) and F (m, k >= 3), both checked: V points, F indices below n. Faces that are
// not a mesh as they are (a non-manifold edge or vertex, an orientation that disagrees with a
// neighbour's) are repaired as arap_deform repairs them when `repair` is true
// (ARAP::IO::repair_polygon_soup(): `original` then maps each mesh vertex, copies after the n
// input vertices, to the input vertex it copies; it stays empty when nothing needed a repair), and
// are a ValueError otherwise; so is a face repeating a vertex.
Mesh make_surface_mesh(const Checked_array& V, const Checked_array& F, bool repair = false,
                       std::vector<std::size_t>* original = nullptr);

} // namespace arap_python

#endif // ARAP_PYTHON_SURFACE_MESH_H
