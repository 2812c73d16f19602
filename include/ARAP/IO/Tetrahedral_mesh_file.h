// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_IO_TETRAHEDRAL_MESH_FILE_H
#define ARAP_IO_TETRAHEDRAL_MESH_FILE_H

/// \file IO/Tetrahedral_mesh_file.h
/// \brief Reading and writing a `Tetrahedral_mesh_3` as ASCII MEDIT `.mesh`, TetGen `.node` + `.ele`,
/// legacy VTK `.vtk` or VTK XML `.vtu` (unstructured grids), with the checks a mesh to deform needs.
///
/// CGAL's `CGAL::IO::read_MEDIT` reads into a `Mesh_complex_3_in_triangulation_3`, which rebuilds a
/// Delaunay-like triangulation and its infinite cells; a deformation only needs the points and the
/// four indices of each tetrahedron, in the file's order (a per-vertex selection refers to it), so these
/// readers fill a `Tetrahedral_mesh_3` directly.
///
/// This header includes one header per format (`IO/MEDIT_file.h`, `IO/TetGen_files.h`, `IO/VTK_file.h`,
/// `IO/VTU_file.h`, which share `IO/Tetrahedral_mesh_reading.h`) and chooses a format by a file's extension.

#include <ARAP/IO/Botsch08.h>
#include <ARAP/IO/MEDIT_file.h>
#include <ARAP/IO/TetGen_files.h>
#include <ARAP/IO/Tetrahedral_mesh_reading.h>
#include <ARAP/IO/VTK_file.h>
#include <ARAP/IO/VTU_file.h>
#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_3.h>

#include <fstream>
#include <string>

namespace ARAP {
namespace IO {

/// \brief The tetrahedral mesh formats of this header (one header each, which it includes).
enum class Tetrahedral_mesh_format
{
  medit, ///< MEDIT `.mesh` (ASCII): `Vertices` and `Tetrahedra` sections, indices from 1
  tetgen, ///< TetGen `.node` and `.ele`, indices from the `.node` file's first index (0 or 1)
  vtk,    ///< legacy VTK `.vtk` (ASCII) `UNSTRUCTURED_GRID` of tetrahedra (cell type 10)
  vtu     ///< VTK XML `.vtu` `UnstructuredGrid` of tetrahedra, ASCII data arrays
};

/// \brief The format of a file name by its extension (`.mesh`, `.node` or `.ele`, `.vtk`, `.vtu`).
/// \param path a file name.
/// \param format receives the format when the extension is one of them.
/// \return true if the extension names a tetrahedral mesh format.
inline bool tetrahedral_mesh_format_of(const std::string& path, Tetrahedral_mesh_format& format)
{
  auto ends = [&](const std::string& e) {
    return path.size() > e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if(ends(".mesh"))
    format = Tetrahedral_mesh_format::medit;
  else if(ends(".node") || ends(".ele"))
    format = Tetrahedral_mesh_format::tetgen;
  else if(ends(".vtk"))
    format = Tetrahedral_mesh_format::vtk;
  else if(ends(".vtu"))
    format = Tetrahedral_mesh_format::vtu;
  else
    return false;
  return true;
}

/// \brief Reads the tetrahedral mesh at `path`, its format from its extension (for TetGen, `path`
/// is the `.node` or the `.ele` and the other is beside it).
/// \tparam Point constructible from three `double`s.
/// \param path the file.
/// \return the mesh, checked by `check_tetrahedral_mesh()`.
/// \throws Format_error if the extension is not one of the formats, a file cannot be opened, or as the readers.
template <class Point>
Tetrahedral_mesh_3<Point> read_tetrahedral_mesh(const std::string& path)
{
  Tetrahedral_mesh_format format;
  if(!tetrahedral_mesh_format_of(path, format))
    throw Format_error(path + ": not a tetrahedral mesh file (.mesh, .node/.ele, .vtk, .vtu)");
  auto open = [](const std::string& p) {
    std::ifstream in(p);
    if(!in)
      throw Format_error(p + ": cannot open the file");
    return in;
  };
  if(format == Tetrahedral_mesh_format::tetgen)
  {
    const bool is_node = path.compare(path.size() - 5, 5, ".node") == 0;
    const std::string node = is_node ? path : tetgen_companion(path), ele = is_node ? tetgen_companion(path) : path;
    std::ifstream n = open(node), e = open(ele);
    return read_TetGen<Point>(n, e, node, ele);
  }
  std::ifstream in = open(path);
  if(format == Tetrahedral_mesh_format::vtu)
    return read_VTU<Point>(in, path);
  return format == Tetrahedral_mesh_format::medit ? read_MEDIT<Point>(in, path) : read_VTK<Point>(in, path);
}

} // namespace IO
} // namespace ARAP

#endif // ARAP_IO_TETRAHEDRAL_MESH_FILE_H
