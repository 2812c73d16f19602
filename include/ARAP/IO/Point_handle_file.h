// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_IO_POINT_HANDLE_FILE_H
#define ARAP_IO_POINT_HANDLE_FILE_H

/// \file IO/Point_handle_file.h
/// \brief Reading soft control points on faces and in tetrahedra (the command-line tool's
/// `--point-handles` file).

#include <ARAP/Solver/Energy_terms.h>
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

/// A soft control point on a face: its barycentric coordinates, its target and its weight (a vector
/// of them is what `ARAP::parameters::point_handles` takes).
struct Point_handle
{
  std::size_t face;             ///< the face's index, in the mesh's face order
  std::array<double, 3> b;      ///< the barycentric coordinates, for the face's vertices in its order
  std::array<double, 3> target; ///< where the point is pulled
  double weight;                ///< the relative weight (`Soft_constraint`)
};

/// A soft control point in a tetrahedron: its tetrahedron, barycentric coordinates, target and
/// weight (`Volume_deformation_3::insert_soft_control_point()`).
struct Tet_point_handle
{
  std::size_t tet;              ///< the tetrahedron's index, in the mesh's (the file's) order
  std::array<double, 4> b;      ///< the barycentric coordinates, for the tetrahedron's vertices in its order
  std::array<double, 3> target; ///< where the point is pulled
  double weight;                ///< the relative weight (`Soft_constraint`)
};

namespace internal {
// The lines of a point handle file: an element's index below `num_elements`, N barycentric
// coordinates, a target, a weight; `format` spells the line in messages. Calls add(index, values).
template <std::size_t N, class Add>
void read_element_points(std::istream& in, std::size_t num_elements, const std::string& name, const char* element,
                         const char* elements, const std::string& format, const Add& add)
{
  for_each_line(in, name, [&](const std::vector<std::string>& tokens, std::size_t number) {
    std::vector<double> v;
    for(const std::string& token : tokens)
      v.push_back(parse_number(token, name, number));
    const std::string at = where(name, number);
    if(v.size() != N + 5)
      throw Format_error(at + std::to_string(v.size()) + " numbers where '" + format + "' needs " +
                         std::to_string(N + 5));
    for(double x : v)
      if(!std::isfinite(x))
        throw Format_error(at + "a number is not finite");
    if(!(v[0] >= 0) || v[0] != std::floor(v[0]) || !(v[0] < double(num_elements)))
      throw Format_error(at + element + " " + tokens[0].substr(0, 32) + " is not a " + element +
                         " index below the mesh's " + std::to_string(num_elements) + " " + elements);
    double sum = 0;
    for(std::size_t k = 1; k <= N; ++k)
      sum += v[k];
    if(!(std::abs(sum - 1.0) <= Soft_constraint::barycentric_tolerance))
      throw Format_error(at + "the barycentric coordinates sum to " + std::to_string(sum) + ", not 1 (within 1e-9)");
    if(!(v[N + 4] > 0))
      throw Format_error(at + "the weight must be positive");
    add(std::size_t(v[0]), v);
  });
}
} // namespace internal

/// \brief Reads soft control points from `in`, one per line: `face b0 b1 b2 x y z weight`.
///
/// Comment lines (first non-blank character `#`) and blank lines are skipped. `face` is an index
/// below `num_faces`, `b0 b1 b2` the barycentric coordinates (finite, summing to 1 within
/// `Soft_constraint::barycentric_tolerance`), `x y z` the target (finite) and `weight` positive and finite.
/// \param in the stream to read to its end.
/// \param num_faces the number of faces of the mesh.
/// \param name the file name that messages give.
/// \return the points, in file order.
/// \throws Format_error on a line of the wrong form or values out of range, or a read error.
inline std::vector<Point_handle> read_point_handles(std::istream& in, std::size_t num_faces, const std::string& name)
{
  std::vector<Point_handle> handles;
  internal::read_element_points<3>(in, num_faces, name, "face", "faces", "face b0 b1 b2 x y z weight",
                                   [&](std::size_t face, const std::vector<double>& v) {
                                     handles.push_back(Point_handle{face, {v[1], v[2], v[3]}, {v[4], v[5], v[6]}, v[7]});
                                   });
  return handles;
}

/// \brief Reads soft control points in tetrahedra from `in`, one per line: `tet b0 b1 b2 b3 x y z weight`
/// (the tool's `--point-handles` for a tetrahedral mesh file).
///
/// As `read_point_handles()`: `tet` an index below `num_tets`, four barycentric coordinates for the
/// tetrahedron's vertices in the file's order (finite, summing to 1 within 1e-9), the target, the
/// weight (positive and finite).
/// \param in the stream to read to its end.
/// \param num_tets the number of tetrahedra of the mesh.
/// \param name the file name that messages give.
/// \return the points, in file order.
/// \throws Format_error on a line of the wrong form or values out of range, or a read error.
inline std::vector<Tet_point_handle> read_tet_point_handles(std::istream& in, std::size_t num_tets,
                                                            const std::string& name)
{
  std::vector<Tet_point_handle> handles;
  internal::read_element_points<4>(
    in, num_tets, name, "tetrahedron", "tetrahedra", "tet b0 b1 b2 b3 x y z weight", [&](std::size_t tet, const std::vector<double>& v) {
      handles.push_back(Tet_point_handle{tet, {v[1], v[2], v[3], v[4]}, {v[5], v[6], v[7]}, v[8]});
    });
  return handles;
}

/// \brief Reads the file of points in tetrahedra at `path`, as the stream overload does.
/// \param path the file; messages name it.
/// \param num_tets the number of tetrahedra of the mesh.
/// \return the points, in file order.
/// \throws Format_error if the file cannot be opened, or as the stream overload.
inline std::vector<Tet_point_handle> read_tet_point_handles(const std::string& path, std::size_t num_tets)
{
  std::ifstream in = internal::open_input(path, "point handle file");
  return read_tet_point_handles(in, num_tets, path);
}

/// \brief Reads the point handle file at `path`, as the stream overload does.
/// \param path the file; messages name it.
/// \param num_faces the number of faces of the mesh.
/// \return the points, in file order.
/// \throws Format_error if the file cannot be opened, or as the stream overload.
inline std::vector<Point_handle> read_point_handles(const std::string& path, std::size_t num_faces)
{
  std::ifstream in = internal::open_input(path, "point handle file");
  return read_point_handles(in, num_faces, path);
}

} // namespace IO
} // namespace ARAP

#endif // ARAP_IO_POINT_HANDLE_FILE_H
