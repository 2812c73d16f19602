// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// Surfaces and tetrahedral meshes for the tests of the volume front: the Botsch08 surfaces, the unit
// cube, and quality tetrahedralizations of it (TetGen).
#ifndef ARAP_TEST_VOLUME_SUPPORT_H
#define ARAP_TEST_VOLUME_SUPPORT_H

#include "support/tet_meshes.h"

#include <ARAP/IO/Botsch08.h>
#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_3.h>
#include <ARAP/Energies/Volume_energy_builders.h>
#include <ARAP/Meshing/tetrahedralize.h>

#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace arap_tet_test {

typedef CGAL::Surface_mesh<Point> Surface;

inline std::string data(const std::string& name) { return std::string(ARAP_DATA_DIR) + "/botsch08/" + name; }

inline Surface read_surface(const std::string& name)
{
  Surface sm;
  std::ifstream in(data(name + ".off"));
  if(!(in >> sm))
    throw std::runtime_error("cannot read " + data(name + ".off"));
  return sm;
}

inline Surface unit_cube()
{
  Surface cube;
  CGAL::make_hexahedron(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(0, 1, 1), Point(0, 0, 1),
                        Point(1, 0, 1), Point(1, 1, 1), cube);
  CGAL::Polygon_mesh_processing::triangulate_faces(cube);
  return cube;
}

struct Botsch_problem
{
  Surface surface;
  std::vector<Surface::Vertex_index> roi, controls, fixed;
  std::vector<Point> targets;
};

// The Botsch08 problem `name`: its surface, and its selection and handle transform as roles.
inline Botsch_problem botsch(const std::string& name)
{
  Botsch_problem b;
  b.surface = read_surface(name);
  const auto status = ARAP::IO::read_selection(data(name + ".sel"), num_vertices(b.surface));
  const Eigen::Matrix4d M = ARAP::IO::read_transform(data(name + ".def"));
  for(auto v : vertices(b.surface))
  {
    const auto s = status[std::size_t(v)];
    if(s == ARAP::IO::Selection_status::fixed)
      b.fixed.push_back(v);
    else
      b.roi.push_back(v);
    if(s == ARAP::IO::Selection_status::control)
    {
      b.controls.push_back(v);
      const Eigen::Vector4d p = M * vec(b.surface.point(v)).homogeneous();
      b.targets.push_back(pt(p.head<3>()));
    }
  }
  return b;
}

inline double tet_mesh_volume(const Tet_mesh& mesh)
{
  return ARAP::tetrahedral_mesh_volume(mesh, get(ARAP::tet_vertex_point, mesh));
}

// A quality tetrahedralization of the unit cube. Random Delaunay meshes are full of slivers, whose
// negative cotangent weights can make the Laplacian indefinite: then the global step is a saddle
// point, not a minimum, and neither monotone energy nor convergence to the rigid motion holds.
inline Tet_mesh quality_cube(double max_volume)
{
  Tet_mesh mesh;
  ARAP::tetrahedralize(unit_cube(), mesh,
                       ARAP::parameters::maximum_volume(max_volume, ARAP::parameters::preserve_surface(false)));
  return mesh;
}

} // namespace arap_tet_test

#endif
