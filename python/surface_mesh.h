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

namespace arap_python {

typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;

// The mesh of V (n, 3) and F (m, k >= 3), both checked: V points, F indices below n. ValueError if
// the faces do not make a surface (a face repeating a vertex, a non-manifold edge or vertex, an
// orientation that disagrees with a neighbour's).
Mesh make_surface_mesh(const Checked_array& V, const Checked_array& F);

} // namespace arap_python

#endif // ARAP_PYTHON_SURFACE_MESH_H
