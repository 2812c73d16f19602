// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_POLYGON_FACES_H
#define ARAP_INTERNAL_POLYGON_FACES_H

// The triangles the surface energies see in a face with more than three vertices. The mesh is never
// changed: a polygon of n vertices counts as the mean of its n fan triangulations (the fan from each
// vertex, each with weight 1/n), which depends on no choice of diagonal; a triangle is itself.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cstddef>

namespace ARAP {
namespace internal {

// Calls f(a, b, c, share) for every triangle (a, b, c) of the fans of a polygon of n vertices, as
// indices into the polygon in its orientation, with its share 1/n.
template <class F>
void for_each_fan_triangle(std::size_t n, const F& f)
{
  const double share = 1.0 / double(n);
  for(std::size_t r = 0; r < n; ++r)
    for(std::size_t t = 1; t + 1 < n; ++t)
      f(r, (r + t) % n, (r + t + 1) % n, share);
}

// Whether the triangle (p, q, r) has zero area: twice its area at most 1e-12 times the square of its
// longest edge, so that the test does not depend on the model's scale.
inline bool is_flat_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r)
{
  const Eigen::Vector3d e1 = q - p, e2 = r - p;
  const double longest = (std::max)({e1.squaredNorm(), e2.squaredNorm(), (e2 - e1).squaredNorm()});
  return !(e1.cross(e2).norm() > 1e-12 * longest);
}

// The cotangent of the angle at q of the triangle (p, q, r), 0 for a flat one (as CGAL's Weights).
inline double cotangent_at(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r)
{
  const Eigen::Vector3d u = r - q, v = p - q;
  const double sine = u.cross(v).norm();
  return sine != 0 ? u.dot(v) / sine : 0.0;
}

// The area of a polygon as the energies see it: the mean area of its fan triangulations.
template <class Points>
double fan_area(const Points& p)
{
  double area = 0;
  for_each_fan_triangle(p.size(), [&](std::size_t a, std::size_t b, std::size_t c, double share) {
    area += share * 0.5 * (p[b] - p[a]).cross(p[c] - p[a]).norm();
  });
  return area;
}

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_POLYGON_FACES_H
