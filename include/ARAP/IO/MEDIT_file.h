// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_IO_MEDIT_FILE_H
#define ARAP_IO_MEDIT_FILE_H

/// \file IO/MEDIT_file.h
/// \brief Reading and writing a `Tetrahedral_mesh_3` as ASCII MEDIT `.mesh`.

#include <ARAP/IO/Tetrahedral_mesh_reading.h>

#include <cstddef>
#include <iomanip>
#include <istream>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace ARAP {
namespace IO {

/// \brief Reads a MEDIT `.mesh` (ASCII) from `in`: its `Vertices` and `Tetrahedra`; other sections
/// (`Triangles`, `Edges`, `Corners`, ...) are skipped. References (the last number of each entry) are ignored.
/// \tparam Point constructible from three `double`s.
/// \param in the stream.
/// \param name the file name messages give.
/// \return the mesh, checked by `check_tetrahedral_mesh()`.
/// \throws Format_error on anything else, naming the problem.
template <class Point>
Tetrahedral_mesh_3<Point> read_MEDIT(std::istream& in, const std::string& name)
{
  internal::Token_reader r(in, name);
  Tetrahedral_mesh_3<Point> mesh;
  bool vertices = false, tets = false;
  // Entry sizes of the sections skipped: the numbers per entry, reference included.
  const std::vector<std::pair<std::string, std::size_t>> skipped = {
    {"Edges", 3}, {"Triangles", 4}, {"Quadrilaterals", 5}, {"Hexahedra", 9}, {"Corners", 1},
    {"RequiredVertices", 1}, {"Ridges", 1}, {"RequiredEdges", 1}, {"Prisms", 7}};
  if(r.next("MeshVersionFormatted") != "MeshVersionFormatted")
    throw Format_error(name + ": not a MEDIT .mesh file (it must start with MeshVersionFormatted; binary .meshb is not read)");
  r.integer("the format version");
  while(!r.done())
  {
    const std::string key = r.next("a keyword");
    if(key == "End")
      break;
    if(key == "Dimension")
    {
      if(r.integer("the dimension") != 3)
        throw Format_error(name + ": Dimension is not 3");
    }
    else if(key == "Vertices")
    {
      const std::size_t n = r.count("the vertex count");
      mesh.points().reserve(n);
      for(std::size_t i = 0; i < n; ++i)
      {
        const double x = r.number("a vertex coordinate"), y = r.number("a vertex coordinate"), z = r.number("a vertex coordinate");
        r.number("a vertex reference");
        mesh.points().emplace_back(x, y, z);
      }
      vertices = true;
    }
    else if(key == "Tetrahedra")
    {
      if(!vertices)
        throw Format_error(name + ": Tetrahedra before Vertices");
      const std::size_t m = r.count("the tetrahedron count");
      mesh.cells().reserve(m);
      for(std::size_t t = 0; t < m; ++t)
      {
        typename Tetrahedral_mesh_3<Point>::Cell c;
        for(std::size_t k = 0; k < 4; ++k)
          c[k] = internal::vertex_index(r.integer("a tetrahedron's vertex index"), 1, mesh.number_of_vertices(), t, name);
        r.number("a tetrahedron reference");
        mesh.cells().push_back(c);
      }
      tets = true;
    }
    else
    {
      std::size_t per_entry = 0;
      for(const auto& s : skipped)
        if(s.first == key)
          per_entry = s.second;
      if(per_entry == 0)
        throw Format_error(name + ": unknown MEDIT keyword '" + key.substr(0, 32) + "'");
      const std::size_t n = r.count("an entry count");
      for(std::size_t i = 0; i < n * per_entry; ++i)
        r.next("an entry");
    }
  }
  if(!tets)
    throw Format_error(name + ": no Tetrahedra section");
  check_tetrahedral_mesh(mesh, name);
  return mesh;
}

/// \brief Writes `mesh` as MEDIT `.mesh` (ASCII, references 0, coordinates with 17 digits).
/// \tparam Point the mesh's point type.
/// \param out the stream.
/// \param mesh the mesh.
/// \return `out`.
template <class Point>
std::ostream& write_MEDIT(std::ostream& out, const Tetrahedral_mesh_3<Point>& mesh)
{
  out << std::setprecision(17) << "MeshVersionFormatted 1\nDimension 3\nVertices\n" << mesh.number_of_vertices() << '\n';
  for(const Point& p : mesh.points())
    out << CGAL::to_double(p[0]) << ' ' << CGAL::to_double(p[1]) << ' ' << CGAL::to_double(p[2]) << " 0\n";
  out << "Tetrahedra\n" << mesh.number_of_cells() << '\n';
  for(const auto& c : mesh.cells())
    out << c[0] + 1 << ' ' << c[1] + 1 << ' ' << c[2] + 1 << ' ' << c[3] + 1 << " 0\n";
  return out << "End\n";
}

} // namespace IO
} // namespace ARAP

#endif // ARAP_IO_MEDIT_FILE_H
