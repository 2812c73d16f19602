// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_IO_VTK_FILE_H
#define ARAP_IO_VTK_FILE_H

/// \file IO/VTK_file.h
/// \brief Reading and writing a `Tetrahedral_mesh_3` as a legacy VTK `.vtk` (ASCII) unstructured grid.

#include <ARAP/IO/Tetrahedral_mesh_reading.h>

#include <cstddef>
#include <iomanip>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

namespace ARAP {
namespace IO {

/// \brief Reads a legacy VTK file (ASCII) holding an `UNSTRUCTURED_GRID` of tetrahedra (cell type 10);
/// point and cell data are ignored; any other cell type is refused.
/// \tparam Point constructible from three `double`s.
/// \param in the stream.
/// \param name the file name messages give.
/// \return the mesh, checked by `check_tetrahedral_mesh()`.
/// \throws Format_error naming the problem.
template <class Point>
Tetrahedral_mesh_3<Point> read_VTK(std::istream& in, const std::string& name)
{
  std::string header, title;
  std::getline(in, header);
  std::getline(in, title);
  if(!in || header.compare(0, 22, "# vtk DataFile Version") != 0)
    throw Format_error(name + ": not a legacy VTK file (it must start with '# vtk DataFile Version')");
  internal::Token_reader r(in, name);
  if(r.next("ASCII") != "ASCII")
    throw Format_error(name + ": only ASCII legacy VTK files are read");
  if(r.next("DATASET") != "DATASET" || r.next("UNSTRUCTURED_GRID") != "UNSTRUCTURED_GRID")
    throw Format_error(name + ": the dataset must be DATASET UNSTRUCTURED_GRID");
  Tetrahedral_mesh_3<Point> mesh;
  std::vector<std::size_t> sizes;
  std::vector<std::size_t> indices;
  bool types = false;
  while(!r.done())
  {
    const std::string key = r.next("a keyword");
    if(key == "POINTS")
    {
      const std::size_t n = r.count("the point count");
      r.next("the point type");
      mesh.points().reserve(n);
      for(std::size_t i = 0; i < n; ++i)
      {
        const double x = r.number("a point coordinate"), y = r.number("a point coordinate"), z = r.number("a point coordinate");
        mesh.points().emplace_back(x, y, z);
      }
    }
    else if(key == "CELLS")
    {
      const std::size_t m = r.count("the cell count");
      r.count("the cell list size");
      for(std::size_t t = 0; t < m; ++t)
      {
        const std::size_t k = r.count("a cell's point count");
        sizes.push_back(k);
        for(std::size_t j = 0; j < k; ++j)
        {
          const long long raw = r.integer("a cell's point index");
          indices.push_back(internal::vertex_index(raw, 0, mesh.number_of_vertices(), t, name));
        }
      }
    }
    else if(key == "CELL_TYPES")
    {
      const std::size_t m = r.count("the cell type count");
      if(m != sizes.size())
        throw Format_error(name + ": CELL_TYPES has " + std::to_string(m) + " entries for " + std::to_string(sizes.size()) + " cells");
      std::size_t at = 0;
      for(std::size_t t = 0; t < m; ++t)
      {
        const long long type = r.integer("a cell type");
        if(type != 10 || sizes[t] != 4)
          throw Format_error(name + ": cell " + std::to_string(t) + " has type " + std::to_string(type) +
                             "; only tetrahedra (VTK_TETRA, 10) are read");
        mesh.cells().push_back({indices[at], indices[at + 1], indices[at + 2], indices[at + 3]});
        at += 4;
      }
      types = true;
    }
    else if(key == "POINT_DATA" || key == "CELL_DATA")
      break; // the data sections come last: the mesh is read
    else
      throw Format_error(name + ": unexpected keyword '" + key.substr(0, 32) + "'");
  }
  if(!types)
    throw Format_error(name + ": no CELL_TYPES section");
  check_tetrahedral_mesh(mesh, name);
  return mesh;
}

/// \brief Writes `mesh` as a legacy VTK ASCII unstructured grid of tetrahedra.
/// \tparam Point the mesh's point type.
/// \param out the stream.
/// \param mesh the mesh.
/// \return `out`.
template <class Point>
std::ostream& write_VTK(std::ostream& out, const Tetrahedral_mesh_3<Point>& mesh)
{
  out << std::setprecision(17) << "# vtk DataFile Version 3.0\nARAP tetrahedral mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  out << "POINTS " << mesh.number_of_vertices() << " double\n";
  for(const Point& p : mesh.points())
    out << CGAL::to_double(p[0]) << ' ' << CGAL::to_double(p[1]) << ' ' << CGAL::to_double(p[2]) << '\n';
  out << "CELLS " << mesh.number_of_cells() << ' ' << 5 * mesh.number_of_cells() << '\n';
  for(const auto& c : mesh.cells())
    out << "4 " << c[0] << ' ' << c[1] << ' ' << c[2] << ' ' << c[3] << '\n';
  out << "CELL_TYPES " << mesh.number_of_cells() << '\n';
  for(std::size_t t = 0; t < mesh.number_of_cells(); ++t)
    out << "10\n";
  return out;
}

} // namespace IO
} // namespace ARAP

#endif // ARAP_IO_VTK_FILE_H
