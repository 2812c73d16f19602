// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_IO_TETRAHEDRAL_MESH_FILE_H
#define ARAP_IO_TETRAHEDRAL_MESH_FILE_H

/// \file Tetrahedral_mesh_file.h
/// \brief Reading and writing a `Tetrahedral_mesh_3` as ASCII MEDIT `.mesh`, TetGen `.node` + `.ele`,
/// legacy VTK `.vtk` or VTK XML `.vtu` (unstructured grids), with the checks a mesh to deform needs.
///
/// CGAL's `CGAL::IO::read_MEDIT` reads into a `Mesh_complex_3_in_triangulation_3`, which rebuilds a
/// Delaunay-like triangulation and its infinite cells; a deformation only needs the points and the
/// four indices of each tetrahedron, in the file's order (a per-vertex selection refers to it), so these
/// readers fill a `Tetrahedral_mesh_3` directly.

#include <ARAP/IO/Botsch08.h>
#include <ARAP/Tetrahedral_mesh_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include <cmath>
#include <cstddef>
#include <fstream>
#include <iomanip>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace ARAP {
namespace IO {

/// \brief The tetrahedral mesh formats of this header.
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

namespace internal {

// The whitespace-separated tokens of a stream with their line numbers ('#' comment lines skipped),
// read in order; running out names what was expected.
class Token_reader
{
public:
  Token_reader(std::istream& in, const std::string& name) : m_name(name)
  {
    for_each_token(in, name, [&](const std::string& t, std::size_t line) { m_tokens.emplace_back(t, line); });
  }
  bool done() const { return m_next == m_tokens.size(); }
  const std::string& peek() const { return m_tokens[m_next].first; }
  std::string next(const char* what)
  {
    if(done())
      throw Format_error(m_name + ": truncated: the file ends where " + what + " should be");
    return m_tokens[m_next++].first;
  }
  double number(const char* what)
  {
    const std::size_t line = done() ? 0 : m_tokens[m_next].second;
    const double v = parse_number(next(what), m_name, line);
    if(!std::isfinite(v))
      throw Format_error(where(m_name, line) + what + " is not finite");
    return v;
  }
  long long integer(const char* what)
  {
    const std::size_t line = done() ? 0 : m_tokens[m_next].second;
    const std::string t = next(what);
    std::size_t used = 0;
    long long v = 0;
    try
    {
      v = std::stoll(t, &used);
    }
    catch(const std::exception&)
    {
      used = 0;
    }
    if(used != t.size())
      throw Format_error(where(m_name, line) + what + " '" + t.substr(0, 32) + "' is not an integer");
    return v;
  }
  // A count, at most `limit` (what the rest of the file could hold, so that a corrupt count does not
  // allocate).
  std::size_t count(const char* what)
  {
    const long long v = integer(what);
    if(v < 0 || static_cast<unsigned long long>(v) > m_tokens.size())
      throw Format_error(m_name + ": " + what + " " + std::to_string(v) + " is negative or more than the file holds");
    return static_cast<std::size_t>(v);
  }
  const std::string& name() const { return m_name; }

private:
  std::string m_name;
  std::vector<std::pair<std::string, std::size_t>> m_tokens;
  std::size_t m_next = 0;
};

// Vertex index `raw` of tetrahedron `t` from `first`, checked against the vertex count.
inline std::size_t vertex_index(long long raw, long long first, std::size_t vertices, std::size_t t, const std::string& name)
{
  const long long v = raw - first;
  if(v < 0 || static_cast<unsigned long long>(v) >= vertices)
    throw Format_error(name + ": tetrahedron " + std::to_string(t) + " has vertex index " + std::to_string(raw) +
                       ", out of range " + std::to_string(first) + ".." + std::to_string(first + static_cast<long long>(vertices) - 1));
  return static_cast<std::size_t>(v);
}

} // namespace internal

/// \brief Checks a tetrahedral mesh read from a file: at least one tetrahedron, four distinct vertices
/// each, none degenerate (its four vertices coplanar, by CGAL's exact orientation predicate), all of one
/// orientation (a tetrahedron of the other orientation is inverted: the mesh folds over itself).
/// \tparam Point the mesh's point type.
/// \param mesh the mesh.
/// \param name the file name messages give.
/// \throws Format_error naming the first offending tetrahedron (from 0) and what to do.
template <class Point>
void check_tetrahedral_mesh(const Tetrahedral_mesh_3<Point>& mesh, const std::string& name)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 P;
  if(mesh.number_of_cells() == 0)
    throw Format_error(name + ": no tetrahedron; a tetrahedral mesh to deform needs at least one");
  auto p = [&](std::size_t v) {
    const Point& q = mesh.point(v);
    return P(CGAL::to_double(q[0]), CGAL::to_double(q[1]), CGAL::to_double(q[2]));
  };
  std::size_t positive = 0, negative = 0, first_positive = 0, first_negative = 0;
  for(std::size_t t = 0; t < mesh.number_of_cells(); ++t)
  {
    const auto& c = mesh.cells()[t];
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j)
        if(c[std::size_t(i)] == c[std::size_t(j)])
          throw Format_error(name + ": tetrahedron " + std::to_string(t) + " repeats vertex " + std::to_string(c[std::size_t(i)]));
    const CGAL::Orientation o = CGAL::orientation(p(c[0]), p(c[1]), p(c[2]), p(c[3]));
    if(o == CGAL::COPLANAR)
      throw Format_error(name + ": tetrahedron " + std::to_string(t) + " is degenerate (its vertices " +
                         std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) + ", " +
                         std::to_string(c[3]) + " are coplanar); remove it or remesh");
    if(o == CGAL::POSITIVE && positive++ == 0)
      first_positive = t;
    if(o == CGAL::NEGATIVE && negative++ == 0)
      first_negative = t;
  }
  if(positive > 0 && negative > 0)
  {
    const bool minority_negative = negative <= positive;
    throw Format_error(name + ": tetrahedron " + std::to_string(minority_negative ? first_negative : first_positive) +
                       " is inverted (" + std::to_string(minority_negative ? negative : positive) + " of " +
                       std::to_string(mesh.number_of_cells()) +
                       " tetrahedra have the other orientation): the mesh folds over itself; untangle or remesh it");
  }
}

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
  std::size_t used = 0;
  long long v = 0;
  try
  {
    v = std::stoll(t, &used);
  }
  catch(const std::exception&)
  {
    used = 0;
  }
  if(used != t.size() || t.empty())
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

/// \brief The path of the TetGen file that goes with `path`: the `.ele` of a `.node` and the other way round.
/// \param path a `.node` or `.ele` file name.
/// \return the other file's name.
inline std::string tetgen_companion(const std::string& path)
{
  const std::string stem = path.substr(0, path.size() - (path.size() >= 5 && path.compare(path.size() - 5, 5, ".node") == 0 ? 5 : 4));
  return stem + (path.compare(path.size() - 4, 4, ".ele") == 0 ? ".node" : ".ele");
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
