// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The ARAP residual of a surface's one-ring cells, with uniform weights: how far a region's own
// shape is from rigid, whatever energy deformed it (test/fronts/ and test/volume/).
#ifndef ARAP_TEST_ONE_RING_RESIDUAL_H
#define ARAP_TEST_ONE_RING_RESIDUAL_H

#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Core>
#include <Eigen/SVD>

#include <utility>
#include <vector>

namespace arap_test {

// Sum over the cells of min_R sum_j |(q_i - q_j) - R (p_i - p_j)|^2, the rotation by SVD, for the
// one-rings of `cells` on `rest` and `deformed` (the same connectivity).
template <class SurfaceMesh, class VertexRange>
double one_ring_residual(const SurfaceMesh& rest, const SurfaceMesh& deformed, const VertexRange& cells)
{
  auto vec = [](const auto& p) { return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())); };
  double e = 0;
  for(auto v : cells)
  {
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> edges;
    for(auto h : CGAL::halfedges_around_target(v, rest))
    {
      const auto u = source(h, rest);
      const Eigen::Vector3d p = vec(rest.point(v)) - vec(rest.point(u)), q = vec(deformed.point(v)) - vec(deformed.point(u));
      S += p * q.transpose();
      edges.emplace_back(p, q);
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d V = svd.matrixV();
    if((V * svd.matrixU().transpose()).determinant() < 0)
      V.col(2) *= -1;
    const Eigen::Matrix3d R = V * svd.matrixU().transpose();
    for(const auto& [p, q] : edges)
      e += (q - R * p).squaredNorm();
  }
  return e;
}

} // namespace arap_test

#endif
