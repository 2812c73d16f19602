// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_IO_TETRAHEDRAL_MESH_READING_H
#define ARAP_IO_TETRAHEDRAL_MESH_READING_H

/// \file IO/Tetrahedral_mesh_reading.h
/// \brief What the tetrahedral mesh readers share: the check of the mesh they read
/// (`check_tetrahedral_mesh()`), and (internal) the token reader of the text formats, the parse of an
/// integer and the check of a tetrahedron's vertex index.

#include <ARAP/IO/Text_file.h>
#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <cstddef>
#include <exception>
#include <istream>
#include <string>
#include <utility>
#include <vector>

namespace ARAP {
namespace IO {

namespace internal {

// Whether the whole of `t` is an integer, as std::stoll reads it; `v` receives what it read, the
// integer when true.
inline bool parse_integer(const std::string& t, long long& v)
{
  std::size_t used = 0;
  try
  {
    v = std::stoll(t, &used);
  }
  catch(const std::exception&)
  {
    used = 0;
  }
  return !t.empty() && used == t.size();
}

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
    long long v = 0;
    if(!parse_integer(t, v))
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

} // namespace IO
} // namespace ARAP

#endif // ARAP_IO_TETRAHEDRAL_MESH_READING_H
