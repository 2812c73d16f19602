// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_IO_TETGEN_FILES_H
#define ARAP_IO_TETGEN_FILES_H

/// \file IO/TetGen_files.h
/// \brief Reading and writing a `Tetrahedral_mesh_3` as TetGen's `.node` and `.ele` files (the
/// formats only: TetGen itself is not needed).

#include <ARAP/IO/Tetrahedral_mesh_reading.h>

#include <cstddef>
#include <iomanip>
#include <istream>
#include <ostream>
#include <string>

namespace ARAP {
namespace IO {

/// \brief Reads TetGen's `.node` and `.ele` files: points (attributes and boundary markers ignored),
/// then tetrahedra of 4 nodes (the first 4 of 10-node tetrahedra); indices start at the `.node`
/// file's first index.
/// \tparam Point constructible from three `double`s.
/// \param node the `.node` stream.
/// \param ele the `.ele` stream.
/// \param node_name the `.node` file's name, for messages.
/// \param ele_name the `.ele` file's name, for messages.
/// \return the mesh, checked by `check_tetrahedral_mesh()`.
/// \throws Format_error naming the problem.
template <class Point>
Tetrahedral_mesh_3<Point> read_TetGen(std::istream& node, std::istream& ele, const std::string& node_name,
                                      const std::string& ele_name)
{
  Tetrahedral_mesh_3<Point> mesh;
  internal::Token_reader rn(node, node_name);
  const std::size_t n = rn.count("the point count");
  if(rn.integer("the dimension") != 3)
    throw Format_error(node_name + ": the dimension is not 3");
  const long long attributes = rn.integer("the attribute count");
  const long long markers = rn.integer("the boundary marker flag");
  if(attributes < 0 || markers < 0 || markers > 1)
    throw Format_error(node_name + ": invalid attribute count or boundary marker flag");
  long long first = 0;
  mesh.points().reserve(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    const long long index = rn.integer("a point index");
    if(i == 0)
    {
      first = index;
      if(first != 0 && first != 1)
        throw Format_error(node_name + ": the first point index is " + std::to_string(first) + ", not 0 or 1");
    }
    else if(index != first + static_cast<long long>(i))
      throw Format_error(node_name + ": point " + std::to_string(i) + " has index " + std::to_string(index) +
                         " instead of " + std::to_string(first + static_cast<long long>(i)));
    const double x = rn.number("a point coordinate"), y = rn.number("a point coordinate"), z = rn.number("a point coordinate");
    for(long long a = 0; a < attributes + markers; ++a)
      rn.number("a point attribute or marker");
    mesh.points().emplace_back(x, y, z);
  }
  internal::Token_reader re(ele, ele_name);
  const std::size_t m = re.count("the tetrahedron count");
  const long long corners = re.integer("the nodes per tetrahedron");
  const long long regions = re.integer("the region attribute flag");
  if((corners != 4 && corners != 10) || regions < 0 || regions > 1)
    throw Format_error(ele_name + ": nodes per tetrahedron must be 4 or 10 and the region flag 0 or 1");
  mesh.cells().reserve(m);
  for(std::size_t t = 0; t < m; ++t)
  {
    re.integer("a tetrahedron index");
    typename Tetrahedral_mesh_3<Point>::Cell c;
    for(long long k = 0; k < corners; ++k)
    {
      const long long raw = re.integer("a tetrahedron's vertex index");
      if(k < 4)
        c[std::size_t(k)] = internal::vertex_index(raw, first, n, t, ele_name);
    }
    if(regions)
      re.number("a region attribute");
    mesh.cells().push_back(c);
  }
  check_tetrahedral_mesh(mesh, ele_name);
  return mesh;
}

/// \brief Writes `mesh` as TetGen's `.node` and `.ele` (indices from 0).
/// \tparam Point the mesh's point type.
/// \param node the `.node` stream.
/// \param ele the `.ele` stream.
/// \param mesh the mesh.
template <class Point>
void write_TetGen(std::ostream& node, std::ostream& ele, const Tetrahedral_mesh_3<Point>& mesh)
{
  node << std::setprecision(17) << mesh.number_of_vertices() << " 3 0 0\n";
  for(std::size_t i = 0; i < mesh.number_of_vertices(); ++i)
  {
    const Point& p = mesh.point(i);
    node << i << ' ' << CGAL::to_double(p[0]) << ' ' << CGAL::to_double(p[1]) << ' ' << CGAL::to_double(p[2]) << '\n';
  }
  ele << mesh.number_of_cells() << " 4 0\n";
  for(std::size_t t = 0; t < mesh.number_of_cells(); ++t)
  {
    const auto& c = mesh.cells()[t];
    ele << t << ' ' << c[0] << ' ' << c[1] << ' ' << c[2] << ' ' << c[3] << '\n';
  }
}

/// \brief The path of the TetGen file that goes with `path`: the `.ele` of a `.node` and the other way round.
/// \param path a `.node` or `.ele` file name.
/// \return the other file's name.
inline std::string tetgen_companion(const std::string& path)
{
  const std::string stem = path.substr(0, path.size() - (path.size() >= 5 && path.compare(path.size() - 5, 5, ".node") == 0 ? 5 : 4));
  return stem + (path.compare(path.size() - 4, 4, ".ele") == 0 ? ".node" : ".ele");
}

} // namespace IO
} // namespace ARAP

#endif // ARAP_IO_TETGEN_FILES_H
