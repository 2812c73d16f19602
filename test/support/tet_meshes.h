// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// Tetrahedral meshes for the tests of the volume energies and of the volume front: Delaunay
// tetrahedralizations of random points in the unit cube, seen as Tetrahedral_mesh_3. Shared by
// test/builders/ and test/volume/; needs no TetGen.
#ifndef ARAP_TEST_TET_MESHES_H
#define ARAP_TEST_TET_MESHES_H

#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_3.h>
#include <ARAP/Tetrahedral_mesh/Triangulation_3_as_tetrahedral_mesh.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Core>

#include <random>
#include <vector>

namespace arap_tet_test {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef ARAP::Tetrahedral_mesh_3<Point> Tet_mesh;
typedef CGAL::Delaunay_triangulation_3<K> Delaunay;

inline Eigen::Vector3d vec(const Point& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }
inline Point pt(const Eigen::Vector3d& v) { return Point(v.x(), v.y(), v.z()); }

// The unit cube's corners and `n` random points inside: a Delaunay tetrahedralization of them has
// interior vertices and no co-spherical ambiguity.
inline std::vector<Point> cube_points(int n, unsigned seed)
{
  std::vector<Point> points;
  for(int c = 0; c < 8; ++c)
    points.emplace_back(c & 1, (c >> 1) & 1, (c >> 2) & 1);
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.02, 0.98);
  for(int i = 0; i < n; ++i)
    points.emplace_back(u(gen), u(gen), u(gen));
  return points;
}

// The finite cells of a triangulation as a Tetrahedral_mesh_3, vertices numbered by the
// triangulation's own index map.
template <class Triangulation>
Tet_mesh to_tet_mesh(const Triangulation& tr)
{
  Tet_mesh mesh;
  const auto index = get(ARAP::tet_vertex_index, tr);
  const auto points = get(ARAP::tet_vertex_point, tr);
  mesh.points().resize(ARAP::num_vertices(tr));
  for(auto v : ARAP::vertices(tr))
    mesh.points()[get(index, v)] = get(points, v);
  for(auto c : ARAP::cells(tr))
    mesh.add_cell(get(index, ARAP::vertex(c, 0, tr)), get(index, ARAP::vertex(c, 1, tr)),
                  get(index, ARAP::vertex(c, 2, tr)), get(index, ARAP::vertex(c, 3, tr)));
  return mesh;
}

} // namespace arap_tet_test

#endif
