// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_NEWTON_H
#define ARAP_INTERNAL_NEWTON_H

/// \file Solver/internal/Newton.h
/// \brief Newton's direction for `Acceleration::newton`: the exact Hessian of the energy with the
/// rotations minimised out, filled into a `Block_hessian` and factored; the rounds that use it are
/// L-BFGS's (internal/Lbfgs.h).

#include <ARAP/Solver/Energy_terms.h>
#include <ARAP/Solver/internal/Block_hessian.h>
#include <ARAP/Solver/internal/Cell_layout.h>
#include <ARAP/Solver/internal/Laplacian_system.h>
#include <ARAP/Solver/internal/Local_step.h>

#include <Eigen/Core>
#include <Eigen/SVD>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace ARAP {
namespace internal {

/// \brief The Newton direction of `Local_global_solver::run_newton()`, for `quasi_newton_rounds()`.
/// The sparsity is analysed at the first `direction()`, once per run.
///
/// Per cell, min_R -2 trace(R S) = -2 (s_1 + s_2 + s_3) with the singular values s of the
/// covariance S (the last one negative when det S < 0), whose second derivative along dS is
/// sum_{i<j} (u_i^T dS v_j - u_j^T dS v_i)^2 / (s_i + s_j). The Hessian of E(x) (`quasi_newton_rounds()`)
/// is therefore 2 (L - N), N a sum of three rank-one terms per cell (a pair with s_i + s_j <= 0 is
/// left out).
class Newton_direction
{
public:
  typedef Eigen::Vector3d Vector3;
  typedef Eigen::Matrix3d Matrix3;
  typedef std::vector<Vector3> Positions;

  Newton_direction(const Energy_terms& terms, const Cell_layout& layout, const Laplacian_system& system)
      : m_terms(terms), m_layout(layout), m_system(system)
  {}

  /// d := -H^-1 g, H the Hessian at `q` over the Laplacian's `rows`; false if H is not positive
  /// definite.
  bool direction(const Free_rows& rows, const Positions& q, const Eigen::VectorXd& g, Eigen::VectorXd& d)
  {
    if(!m_hessian)
      m_hessian = pattern();
    fill(*m_hessian, rows, q);
    if(!m_hessian->factorize())
      return false;
    d = -g;
    m_hessian->solve(d);
    return true;
  }

private:
  // The pattern of Newton's Hessian: the points of each cell (its reference point first, then the
  // layout's order) as free indices.
  std::unique_ptr<Block_hessian> pattern() const
  {
    const std::vector<std::int64_t>& free_index = m_system.free_index();
    const std::size_t nc = m_terms.num_cells();
    std::vector<std::size_t> offsets(nc + 1, 0);
    std::vector<std::int64_t> free;
    free.reserve(nc + m_layout.points.size());
    for(std::size_t c = 0; c < nc; ++c)
    {
      free.push_back(free_index[m_layout.reference[c]]);
      for(std::size_t k = m_layout.point_offsets[c]; k < m_layout.point_offsets[c + 1]; ++k)
        free.push_back(free_index[m_layout.points[k].index]);
      offsets[c + 1] = free.size();
    }
    return std::make_unique<Block_hessian>(m_system.num_free(), offsets, free);
  }

  // The Laplacian as Newton's base, and per cell the three rank-one terms of the rotations' curvature
  // at q: the pair (i, j) of singular vectors gives the vector of d -> u_i^T dS v_j - u_j^T dS v_i
  // over the cell's points, dS = sum_v a_v (d_v - d_r)^T.
  void fill(Block_hessian& hessian, const Free_rows& rows, const Positions& q) const
  {
    const std::vector<std::int64_t>& free_index = m_system.free_index();
    hessian.clear();
    for(std::size_t f = 0; f < m_system.num_free(); ++f)
    {
      hessian.add_base_identity(f, f, rows.diagonal[f]);
      for(std::size_t k = rows.offsets[f]; k < rows.offsets[f + 1]; ++k)
        if(const std::int64_t g = free_index[rows.point[k]]; g > std::int64_t(f))
          hessian.add_base_identity(f, std::size_t(g), -rows.weight[k]);
    }
    const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
    std::vector<Vector3> v;
    for(std::size_t c = 0; c < m_terms.num_cells(); ++c)
    {
      const std::size_t first = m_layout.point_offsets[c], count = m_layout.point_offsets[c + 1] - first;
      v.resize(count + 1);
      const Eigen::JacobiSVD<Matrix3> svd(fitting_covariance(m_terms, m_layout, c, c, q, nullptr),
                                          Eigen::ComputeFullU | Eigen::ComputeFullV);
      const Matrix3 U = svd.matrixU();
      Matrix3 V = svd.matrixV();
      Vector3 s = svd.singularValues();
      if((V * U.transpose()).determinant() < 0)
      {
        s[2] = -s[2];
        V.col(2) = -V.col(2);
      }
      // Per pair, the vector scaled by sqrt(1 / (s_i + s_j)), so that its outer product is the term.
      for(const auto& [i, j] : pairs)
      {
        const double sum = s[i] + s[j];
        if(!(sum > 1e-12 * s[0]))
          continue;
        const double scale = 1.0 / std::sqrt(sum);
        v[0] = Vector3::Zero();
        for(std::size_t k = 0; k < count; ++k)
        {
          const Vector3& a = m_layout.points[first + k].rest;
          v[k + 1] = scale * (U.col(i).dot(a) * V.col(j) - U.col(j).dot(a) * V.col(i));
          v[0] -= v[k + 1];
        }
        hessian.add_cell_outer(c, v.data());
      }
    }
  }

  const Energy_terms& m_terms;
  const Cell_layout& m_layout;
  const Laplacian_system& m_system;
  std::unique_ptr<Block_hessian> m_hessian;
};

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_NEWTON_H
