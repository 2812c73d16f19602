// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_IO_WEIGHT_FILE_H
#define ARAP_IO_WEIGHT_FILE_H

/// \file IO/Weight_file.h
/// \brief Reading a weight per vertex (the command-line tool's `--rigidity` file), with the comment
/// and layout rules of the selection files (`Botsch08.h`).

#include <ARAP/IO/Text_file.h>

#include <cmath>
#include <cstddef>
#include <fstream>
#include <istream>
#include <string>
#include <vector>

namespace ARAP {
namespace IO {

/// \brief Reads one non-negative finite number per vertex from `in`, in the mesh's vertex order.
///
/// Comment lines (first non-blank character `#`) and blank lines are skipped, and the numbers may be
/// spread over lines in any way, as in a selection file (`read_selection()`).
/// \param in the stream to read to its end.
/// \param expected the number of vertices of the mesh (the count must match).
/// \param name the file name that messages give.
/// \return the weights, in file order.
/// \throws Format_error on a token that is not a number, a negative or non-finite number, a count
/// different from `expected`, or a read error.
inline std::vector<double> read_vertex_weights(std::istream& in, std::size_t expected, const std::string& name)
{
  std::vector<double> weights;
  internal::for_each_token(in, name, [&](const std::string& token, std::size_t line) {
    const double v = internal::parse_number(token, name, line);
    if(!std::isfinite(v) || v < 0)
      throw Format_error(internal::where(name, line) + "weight '" + token.substr(0, 32) +
                         "' is not a finite non-negative number");
    if(weights.size() == expected)
      throw Format_error(internal::where(name, line) + "more weights than the mesh's " + std::to_string(expected) +
                         " vertices");
    weights.push_back(v);
  });
  if(weights.size() != expected)
    throw Format_error(name + ": " + std::to_string(weights.size()) + " weights for a mesh of " +
                       std::to_string(expected) + " vertices");
  return weights;
}

/// \brief Reads the weight file at `path`, as the stream overload does.
/// \param path the file; messages name it.
/// \param expected the number of vertices of the mesh.
/// \return the weights, in file order.
/// \throws Format_error if the file cannot be opened, or as the stream overload.
inline std::vector<double> read_vertex_weights(const std::string& path, std::size_t expected)
{
  std::ifstream in = internal::open_input(path, "weight file");
  return read_vertex_weights(in, expected, path);
}

} // namespace IO
} // namespace ARAP

#endif // ARAP_IO_WEIGHT_FILE_H
