// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_IO_VERTEX_TARGET_FILE_H
#define ARAP_IO_VERTEX_TARGET_FILE_H

/// \file IO/Vertex_target_file.h
/// \brief Reading a target per control vertex (the command-line tool's `--targets` file): what one
/// `.def` cannot say, several groups of controls moved differently, or controls whose targets are no
/// one affine image of their rest positions (the studio's saved sessions).

#include <ARAP/IO/Text_file.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <istream>
#include <string>
#include <vector>

namespace ARAP {
namespace IO {

/// A control vertex and its target.
struct Vertex_target
{
  std::size_t vertex;           ///< the vertex's index, in the mesh's vertex order
  std::array<double, 3> target; ///< where the vertex goes
};

/// \brief Reads vertex targets from `in`, one per line: `vertex x y z`.
///
/// Comment lines (first non-blank character `#`) and blank lines are skipped. `vertex` is an index
/// below `num_vertices`, listed at most once; `x y z` are finite.
/// \param in the stream to read to its end.
/// \param num_vertices the number of vertices of the mesh.
/// \param name the file name that messages give.
/// \return the targets, in file order.
/// \throws Format_error on a line of the wrong form, a value out of range, a vertex listed twice, or
/// a read error.
inline std::vector<Vertex_target> read_vertex_targets(std::istream& in, std::size_t num_vertices,
                                                      const std::string& name)
{
  std::vector<Vertex_target> targets;
  std::vector<std::size_t> line_of(num_vertices, 0); // the line that listed each vertex, 0: none yet
  internal::for_each_line(in, name, [&](const std::vector<std::string>& tokens, std::size_t number) {
    const std::string at = internal::where(name, number);
    if(tokens.size() != 4)
      throw Format_error(at + std::to_string(tokens.size()) + " numbers where 'vertex x y z' needs 4");
    const double v = internal::parse_number(tokens[0], name, number);
    if(!(v >= 0) || v != std::floor(v) || !(v < double(num_vertices)))
      throw Format_error(at + "vertex " + tokens[0].substr(0, 32) + " is not a vertex index below the mesh's " +
                         std::to_string(num_vertices) + " vertices");
    const std::size_t vertex = std::size_t(v);
    if(line_of[vertex] != 0)
      throw Format_error(at + "vertex " + std::to_string(vertex) + " has a target already, on line " +
                         std::to_string(line_of[vertex]));
    line_of[vertex] = number;
    Vertex_target t{vertex, {}};
    for(std::size_t k = 0; k < 3; ++k)
    {
      t.target[k] = internal::parse_number(tokens[k + 1], name, number);
      if(!std::isfinite(t.target[k]))
        throw Format_error(at + "'" + tokens[k + 1].substr(0, 32) + "' is not finite");
    }
    targets.push_back(t);
  });
  return targets;
}

/// \brief Reads the vertex target file at `path`, as the stream overload does.
/// \param path the file; messages name it.
/// \param num_vertices the number of vertices of the mesh.
/// \return the targets, in file order.
/// \throws Format_error if the file cannot be opened, or as the stream overload.
inline std::vector<Vertex_target> read_vertex_targets(const std::string& path, std::size_t num_vertices)
{
  std::ifstream in = internal::open_input(path, "target file");
  return read_vertex_targets(in, num_vertices, path);
}

} // namespace IO
} // namespace ARAP

#endif // ARAP_IO_VERTEX_TARGET_FILE_H
