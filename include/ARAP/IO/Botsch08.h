// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_IO_BOTSCH08_H
#define ARAP_IO_BOTSCH08_H

/// \file IO/Botsch08.h
/// \brief Readers for the selection (`.sel`) and handle transform (`.def`) files of the Botsch & Sorkine 2008
/// deformation benchmark.
///
/// - `.sel`: lines starting with `#` are comments; then one status per vertex, in vertex order:
///   0 outside the region of interest (fixed), 1 in the region (free), 2 handle (control, in the region).
/// - `.def`: lines starting with `#` are comments; then 16 numbers, the 4x4 affine handle transform row
///   by row, mapping each handle vertex's rest position to its target. The last row must be 0 0 0 1.

#include <ARAP/IO/Text_file.h>

#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <istream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace ARAP {
namespace IO {

/// Vertex status of a selection file.
enum class Selection_status : std::uint8_t
{
  fixed = 0,  ///< 0: outside the region of interest; stays where it is
  roi = 1,    ///< 1: in the region of interest, free
  control = 2 ///< 2: a handle, in the region of interest and moved to its target
};


/// \brief Reads a selection from `in`: one status per vertex, in the mesh's vertex order.
///
/// Comment lines (first non-blank character `#`) and blank lines are skipped; every other token must be
/// `0`, `1` or `2`, and tokens may be spread over lines in any way.
/// \param in the stream to read to its end.
/// \param expected_vertices the number of vertices of the mesh the selection goes with (the count
/// must match), or 0 (default) to accept any count.
/// \param name the file name that messages give (default `"selection"`).
/// \return the statuses, in file order.
/// \throws Format_error on a token that is not a status, on a count different from
/// `expected_vertices` (when it is not 0), or on a read error.
inline std::vector<Selection_status> read_selection(std::istream& in, std::size_t expected_vertices = 0,
                                                    const std::string& name = "selection")
{
  std::vector<Selection_status> status;
  internal::for_each_token(in, name, [&](const std::string& token, std::size_t line) {
    if(token.size() != 1 || token[0] < '0' || token[0] > '2')
      throw Format_error(internal::where(name, line) + "vertex status '" + token.substr(0, 32) +
                         "' is not 0 (fixed), 1 (region of interest) or 2 (handle)");
    if(expected_vertices != 0 && status.size() == expected_vertices)
      throw Format_error(internal::where(name, line) + "more statuses than the mesh's " +
                         std::to_string(expected_vertices) + " vertices");
    status.push_back(static_cast<Selection_status>(token[0] - '0'));
  });
  if(expected_vertices != 0 && status.size() != expected_vertices)
    throw Format_error(name + ": " + std::to_string(status.size()) + " vertex statuses for a mesh of " +
                       std::to_string(expected_vertices) + " vertices");
  return status;
}

/// \brief Reads a 4x4 affine handle transform from `in`, the matrix applied to the rest position of
/// every handle vertex to give its target.
///
/// Comment lines (first non-blank character `#`) and blank lines are skipped; the other tokens are the
/// 16 entries, row by row, in any layout over lines.
/// \param in the stream to read to its end.
/// \param name the file name that messages give (default `"transform"`).
/// \return the matrix.
/// \throws Format_error unless there are exactly 16 tokens, each a finite number, the last row is
/// `0 0 0 1`, and the linear (upper left 3x3) part is invertible (its determinant, after scaling the
/// part by its largest entry, is above 1e-12 in magnitude); or on a read error.
inline Eigen::Matrix4d read_transform(std::istream& in, const std::string& name = "transform")
{
  Eigen::Matrix4d m;
  std::size_t count = 0;
  internal::for_each_token(in, name, [&](const std::string& token, std::size_t line) {
    if(count == 16)
      throw Format_error(internal::where(name, line) + "more than the 16 numbers of a 4x4 matrix");
    const double v = internal::parse_number(token, name, line);
    if(!std::isfinite(v))
      throw Format_error(internal::where(name, line) + "'" + token.substr(0, 32) + "' is not finite");
    m(Eigen::Index(count / 4), Eigen::Index(count % 4)) = v;
    ++count;
  });
  if(count != 16)
    throw Format_error(name + ": " + std::to_string(count) + " numbers where a 4x4 matrix needs 16");
  if(m(3, 0) != 0 || m(3, 1) != 0 || m(3, 2) != 0 || m(3, 3) != 1)
    throw Format_error(name + ": the last row must be 0 0 0 1 (an affine transform)");
  // Relative to the entries' size: a uniform scale by 1e-5 is a valid (if odd) handle transform.
  const Eigen::Matrix3d linear = m.topLeftCorner<3, 3>();
  const double size = linear.cwiseAbs().maxCoeff();
  if(!(std::abs((linear / size).determinant()) > 1e-12))
    throw Format_error(name + ": the linear part of the transform is singular");
  return m;
}

/// \brief Reads the selection file at `path`, as
/// `read_selection(std::istream&, std::size_t, const std::string&)` does.
/// \param path the file; messages name it.
/// \param expected_vertices the number of vertices of the mesh the selection goes with, or 0
/// (default) to accept any count.
/// \return the statuses, in file order.
/// \throws Format_error if the file cannot be opened, or as the stream overload.
inline std::vector<Selection_status> read_selection(const std::string& path, std::size_t expected_vertices = 0)
{
  std::ifstream in = internal::open_input(path, "selection file");
  return read_selection(in, expected_vertices, path);
}

/// \brief Reads the handle transform file at `path`, as
/// `read_transform(std::istream&, const std::string&)` does.
/// \param path the file; messages name it.
/// \return the matrix.
/// \throws Format_error if the file cannot be opened, or as the stream overload.
inline Eigen::Matrix4d read_transform(const std::string& path)
{
  std::ifstream in = internal::open_input(path, "transform file");
  return read_transform(in, path);
}

} // namespace IO
} // namespace ARAP

#endif // ARAP_IO_BOTSCH08_H
