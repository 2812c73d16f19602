// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_IO_VTU_FILE_H
#define ARAP_IO_VTU_FILE_H

/// \file IO/VTU_file.h
/// \brief Reading and writing a `Tetrahedral_mesh_3` as a VTK XML `.vtu` unstructured grid, ASCII data arrays.

#include <ARAP/IO/Tetrahedral_mesh_reading.h>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include <cmath>
#include <cstddef>
#include <exception>
#include <iomanip>
#include <istream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace ARAP {
namespace IO {

namespace internal {

// The whitespace-separated tokens of a VTK XML DataArray's text.
inline std::vector<std::string> vtu_tokens(const std::string& text)
{
  std::vector<std::string> tokens;
  std::istringstream in(text);
  for(std::string t; in >> t;)
    tokens.push_back(t);
  return tokens;
}

inline long long vtu_integer(const std::string& t, const std::string& name, const std::string& what)
{
  long long v = 0;
  if(!parse_integer(t, v))
    throw Format_error(name + ": " + what + " '" + t.substr(0, 32) + "' is not an integer");
  return v;
}

// A DataArray element of a VTK XML file: its encoding must be ASCII; the others are named.
inline std::vector<std::string> vtu_array(const boost::property_tree::ptree& array, const std::string& name,
                                          const std::string& what)
{
  const std::string format = array.get<std::string>("<xmlattr>.format", "ascii");
  if(format != "ascii")
    throw Format_error(name + ": the " + what + " DataArray has format=\"" + format.substr(0, 32) +
                       "\" (" + (format == "binary" ? "base64 binary" : format == "appended" ? "appended raw or base64" : "unknown") +
                       " encoding), which is not read; save the file with ASCII data arrays (ParaView: Data Mode Ascii)");
  return vtu_tokens(array.data());
}

} // namespace internal

/// \brief Reads a VTK XML unstructured grid (`.vtu`) of tetrahedra (cell type 10) from `in`: one
/// `Piece`, its `Points` and its `Cells` (`connectivity`, `offsets`, `types`), every `DataArray`
/// ASCII. Point and cell data are ignored; binary, appended and compressed data, several pieces and
/// other cell types are refused.
/// \tparam Point constructible from three `double`s.
/// \param in the stream.
/// \param name the file name messages give.
/// \return the mesh, checked by `check_tetrahedral_mesh()`.
/// \throws Format_error naming the problem.
template <class Point>
Tetrahedral_mesh_3<Point> read_VTU(std::istream& in, const std::string& name)
{
  namespace pt = boost::property_tree;
  pt::ptree tree;
  try
  {
    pt::read_xml(in, tree, pt::xml_parser::no_comments);
  }
  catch(const pt::xml_parser_error& e)
  {
    throw Format_error(name + ":" + std::to_string(e.line()) + ": not well-formed XML (" + e.message() + ")");
  }
  const auto file = tree.get_child_optional("VTKFile");
  if(!file)
    throw Format_error(name + ": not a VTK XML file (no VTKFile element)");
  const std::string type = file->get<std::string>("<xmlattr>.type", "");
  if(type != "UnstructuredGrid")
    throw Format_error(name + ": a VTK XML file of type '" + type.substr(0, 32) +
                       "'; only UnstructuredGrid (.vtu) files of tetrahedra are read");
  if(const auto compressor = file->get_optional<std::string>("<xmlattr>.compressor"))
    throw Format_error(name + ": compressed data (" + compressor->substr(0, 32) +
                       ") is not read; save the file with ASCII data arrays (ParaView: Data Mode Ascii)");
  if(file->count("AppendedData") > 0)
    throw Format_error(name + ": AppendedData (appended raw or base64 encoding) is not read; save the file with ASCII "
                       "data arrays (ParaView: Data Mode Ascii)");
  const auto grid = file->get_child_optional("UnstructuredGrid");
  if(!grid)
    throw Format_error(name + ": no UnstructuredGrid element");
  if(grid->count("Piece") != 1)
    throw Format_error(name + ": " + std::to_string(grid->count("Piece")) +
                       " Piece elements; a tetrahedral mesh is read from exactly one");
  const pt::ptree& piece = grid->get_child("Piece");
  auto count = [&](const char* attribute) {
    const long long v = internal::vtu_integer(piece.get<std::string>(std::string("<xmlattr>.") + attribute, ""), name,
                                              std::string("Piece ") + attribute);
    if(v < 0)
      throw Format_error(name + ": Piece " + attribute + " " + std::to_string(v) + " is negative");
    return static_cast<unsigned long long>(v);
  };
  const unsigned long long n = count("NumberOfPoints"), m = count("NumberOfCells");

  Tetrahedral_mesh_3<Point> mesh;
  const auto points = piece.get_child_optional("Points");
  if(!points || points->count("DataArray") != 1)
    throw Format_error(name + ": the Piece needs a Points element with one DataArray");
  const pt::ptree& coordinates = points->get_child("DataArray");
  if(coordinates.get<std::string>("<xmlattr>.NumberOfComponents", "1") != "3")
    throw Format_error(name + ": the Points DataArray must have NumberOfComponents=\"3\"");
  const std::vector<std::string> xyz = internal::vtu_array(coordinates, name, "Points");
  if(xyz.size() / 3 != n || xyz.size() % 3 != 0)
    throw Format_error(name + ": the Points DataArray holds " + std::to_string(xyz.size()) + " numbers for " +
                       std::to_string(n) + " points (NumberOfPoints); truncated or corrupt");
  mesh.points().reserve(std::size_t(n));
  for(std::size_t i = 0; i < xyz.size(); i += 3)
  {
    double c[3];
    for(std::size_t k = 0; k < 3; ++k)
    {
      std::size_t used = 0;
      try
      {
        c[k] = std::stod(xyz[i + k], &used);
      }
      catch(const std::exception&)
      {
        used = 0;
      }
      if(used != xyz[i + k].size())
        throw Format_error(name + ": point " + std::to_string(i / 3) + ": '" + xyz[i + k].substr(0, 32) +
                           "' is not a number");
      if(!std::isfinite(c[k]))
        throw Format_error(name + ": point " + std::to_string(i / 3) + " has a coordinate that is not finite");
    }
    mesh.points().emplace_back(c[0], c[1], c[2]);
  }

  const auto cells = piece.get_child_optional("Cells");
  if(!cells)
    throw Format_error(name + ": the Piece has no Cells element");
  std::vector<std::string> connectivity, offsets, types;
  bool found[3] = {false, false, false};
  for(const auto& child : *cells)
  {
    if(child.first != "DataArray")
      continue;
    const std::string array = child.second.get<std::string>("<xmlattr>.Name", "");
    std::vector<std::string>* target = array == "connectivity" ? &connectivity : array == "offsets" ? &offsets
                                     : array == "types" ? &types : nullptr;
    if(!target)
      continue;
    const int k = target == &connectivity ? 0 : target == &offsets ? 1 : 2;
    if(found[k])
      throw Format_error(name + ": two Cells DataArrays named '" + array + "'");
    found[k] = true;
    *target = internal::vtu_array(child.second, name, "'" + array + "'");
  }
  if(!found[0] || !found[1] || !found[2])
    throw Format_error(name + ": the Cells element needs DataArrays named connectivity, offsets and types");
  if(offsets.size() != m || types.size() != m)
    throw Format_error(name + ": " + std::to_string(offsets.size()) + " offsets and " + std::to_string(types.size()) +
                       " types for " + std::to_string(m) + " cells (NumberOfCells); truncated or corrupt");
  mesh.cells().reserve(std::size_t(m));
  long long start = 0;
  for(std::size_t t = 0; t < m; ++t)
  {
    const long long type = internal::vtu_integer(types[t], name, "cell type");
    const long long end = internal::vtu_integer(offsets[t], name, "cell offset");
    if(end < start || static_cast<unsigned long long>(end) > connectivity.size())
      throw Format_error(name + ": cell " + std::to_string(t) + " has offset " + std::to_string(end) +
                         ", before the previous one or beyond the " + std::to_string(connectivity.size()) +
                         " connectivity entries");
    if(type != 10 || end - start != 4)
      throw Format_error(name + ": cell " + std::to_string(t) + " has type " + std::to_string(type) + " and " +
                         std::to_string(end - start) + " points; only tetrahedra (VTK_TETRA, 10) are read");
    typename Tetrahedral_mesh_3<Point>::Cell c;
    for(std::size_t k = 0; k < 4; ++k)
      c[k] = internal::vertex_index(internal::vtu_integer(connectivity[std::size_t(start) + k], name, "a point index"), 0,
                                    mesh.number_of_vertices(), t, name);
    mesh.cells().push_back(c);
    start = end;
  }
  if(static_cast<unsigned long long>(start) != connectivity.size())
    throw Format_error(name + ": the connectivity DataArray holds " + std::to_string(connectivity.size()) +
                       " entries, the cells use " + std::to_string(start));
  check_tetrahedral_mesh(mesh, name);
  return mesh;
}

/// \brief Writes `mesh` as a VTK XML unstructured grid (`.vtu`) of tetrahedra, ASCII data arrays.
/// \tparam Point the mesh's point type.
/// \param out the stream.
/// \param mesh the mesh.
/// \return `out`.
template <class Point>
std::ostream& write_VTU(std::ostream& out, const Tetrahedral_mesh_3<Point>& mesh)
{
  out << std::setprecision(17) << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << mesh.number_of_vertices() << "\" NumberOfCells=\"" << mesh.number_of_cells()
      << "\">\n      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for(const Point& p : mesh.points())
    out << CGAL::to_double(p[0]) << ' ' << CGAL::to_double(p[1]) << ' ' << CGAL::to_double(p[2]) << '\n';
  out << "        </DataArray>\n      </Points>\n      <Cells>\n"
      << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for(const auto& c : mesh.cells())
    out << c[0] << ' ' << c[1] << ' ' << c[2] << ' ' << c[3] << '\n';
  out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for(std::size_t t = 1; t <= mesh.number_of_cells(); ++t)
    out << 4 * t << '\n';
  out << "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for(std::size_t t = 0; t < mesh.number_of_cells(); ++t)
    out << "10\n";
  return out << "        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
}

} // namespace IO
} // namespace ARAP

#endif // ARAP_IO_VTU_FILE_H
