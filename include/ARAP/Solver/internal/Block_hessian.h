// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_BLOCK_HESSIAN_H
#define ARAP_INTERNAL_BLOCK_HESSIAN_H

/// \file Solver/internal/Block_hessian.h
/// \brief A symmetric matrix of 3x3 blocks over the free points, with the sparsity of the cells
/// (two free points are coupled when a cell holds both), and its Cholesky factorization: the
/// Hessian of Newton's rounds (`Acceleration::newton`).

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#if defined(ARAP_HAS_CHOLMOD)
#include <Eigen/CholmodSupport>
#endif

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ARAP {
namespace internal {

class Block_hessian
{
public:
#if defined(ARAP_HAS_CHOLMOD)
  typedef Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Upper> Factorization;
#else
  typedef Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Upper> Factorization;
#endif

  /// The pattern: `cell_free[cell_offsets[c] .. cell_offsets[c + 1]]` are the points of cell c, as free
  /// indices (-1 for a constrained point), in the order `add_cell_outer()` receives their vectors.
  /// Every pair of free points of a cell is coupled; the symbolic factorization is done here, once.
  Block_hessian(std::size_t num_free, const std::vector<std::size_t>& cell_offsets,
                const std::vector<std::int64_t>& cell_free)
    : m_num_free(num_free), m_cell_offsets(cell_offsets)
  {
    const std::size_t nc = cell_offsets.size() - 1;
    // Per column g, the free points f < g coupled to it, sorted.
    std::vector<std::vector<std::uint32_t>> above(num_free);
    for(std::size_t c = 0; c < nc; ++c)
      for(std::size_t a = cell_offsets[c]; a < cell_offsets[c + 1]; ++a)
        for(std::size_t b = cell_offsets[c]; b < cell_offsets[c + 1]; ++b)
          if(cell_free[a] >= 0 && cell_free[b] >= 0 && cell_free[a] < cell_free[b])
            above[std::size_t(cell_free[b])].push_back(std::uint32_t(cell_free[a]));
    m_above_offsets.assign(num_free + 1, 0);
    for(std::size_t g = 0; g < num_free; ++g)
    {
      std::vector<std::uint32_t>& r = above[g];
      std::sort(r.begin(), r.end());
      r.erase(std::unique(r.begin(), r.end()), r.end());
      m_above_offsets[g + 1] = m_above_offsets[g] + r.size();
    }
    m_above.reserve(m_above_offsets.back());
    for(const std::vector<std::uint32_t>& r : above)
      m_above.insert(m_above.end(), r.begin(), r.end());
    m_column_of_rank.resize(m_above.size() + num_free);
    for(std::size_t g = 0; g < num_free; ++g)
    {
      for(std::size_t t = m_above_offsets[g]; t < m_above_offsets[g + 1]; ++t)
        m_column_of_rank[t] = std::uint32_t(g);
      m_column_of_rank[m_above.size() + g] = std::uint32_t(g);
    }

    // Scalar column 3g + k: rows 3f .. 3f + 2 of each block (f, g) above the diagonal, then the rows
    // 3g .. 3g + k of the diagonal block.
    const Eigen::Index n = Eigen::Index(3 * num_free);
    std::vector<int> outer(std::size_t(n) + 1, 0), inner;
    inner.reserve(9 * m_above.size() + 6 * num_free);
    for(std::size_t g = 0; g < num_free; ++g)
      for(int k = 0; k < 3; ++k)
      {
        for(std::size_t t = m_above_offsets[g]; t < m_above_offsets[g + 1]; ++t)
          for(int r = 0; r < 3; ++r)
            inner.push_back(int(3 * m_above[t]) + r);
        for(int r = 0; r <= k; ++r)
          inner.push_back(int(3 * g) + r);
        outer[3 * g + std::size_t(k) + 1] = int(inner.size());
      }
    std::vector<double> zeros(inner.size(), 0.0);
    m_matrix = Eigen::Map<const Eigen::SparseMatrix<double>>(n, n, Eigen::Index(inner.size()), outer.data(),
                                                           inner.data(), zeros.data());
    m_base.assign(inner.size(), 0.0);
    m_curvature.assign(inner.size(), 0.0);

    // Per cell, the rank of each ordered pair (a, b) of free points with f_a <= f_b in its column.
    m_cell_pair_offsets.assign(nc + 1, 0);
    for(std::size_t c = 0; c < nc; ++c)
    {
      const std::size_t k = cell_offsets[c + 1] - cell_offsets[c];
      m_cell_pair_offsets[c + 1] = m_cell_pair_offsets[c] + k * k;
    }
    m_cell_pair_rank.assign(m_cell_pair_offsets.back(), -1);
    for(std::size_t c = 0; c < nc; ++c)
    {
      const std::size_t first = cell_offsets[c], k = cell_offsets[c + 1] - first;
      for(std::size_t a = 0; a < k; ++a)
        for(std::size_t b = 0; b < k; ++b)
        {
          const std::int64_t fa = cell_free[first + a], fb = cell_free[first + b];
          if(fa >= 0 && fb >= 0 && fa <= fb)
            m_cell_pair_rank[m_cell_pair_offsets[c] + a * k + b] = rank(std::size_t(fa), std::size_t(fb));
        }
    }
#if defined(ARAP_HAS_CHOLMOD)
    // A matrix that is not positive definite is an answer here (the caller takes another step), not
    // a message on stderr.
    m_factorization.cholmod().print = 0;
#endif
    m_factorization.analyzePattern(m_matrix);
    m_analysed = m_factorization.info() == Eigen::Success && factorization_status_ok();
  }

  std::size_t num_free() const { return m_num_free; }

  /// Zeroes both parts: the matrix is base - curvature.
  void clear()
  {
    std::fill(m_base.begin(), m_base.end(), 0.0);
    std::fill(m_curvature.begin(), m_curvature.end(), 0.0);
  }

  /// Adds `w I` to the block (f, g) of the base; f and g must be coupled (or equal).
  void add_base_identity(std::size_t f, std::size_t g, double w)
  {
    if(f > g)
      std::swap(f, g);
    const std::int64_t r = rank(f, g);
    for(int k = 0; k < 3; ++k)
      m_base[entry(g, r, k, k)] += w;
  }

  /// Adds `v_a v_b^T` to the curvature's block of every pair (a, b) of free points of cell c, `v`
  /// holding one vector per point of the cell in the pattern's order.
  void add_cell_outer(std::size_t c, const Eigen::Vector3d* v)
  {
    const std::size_t k = m_cell_offsets[c + 1] - m_cell_offsets[c];
    const std::int64_t* ranks = &m_cell_pair_rank[m_cell_pair_offsets[c]];
    for(std::size_t a = 0; a < k; ++a)
      for(std::size_t b = 0; b < k; ++b)
      {
        const std::int64_t r = ranks[a * k + b];
        if(r < 0)
          continue;
        const std::size_t g = m_column_of_rank[std::size_t(r)];
        const Eigen::Vector3d& va = v[a];
        const bool diagonal = std::size_t(r) >= m_above_offsets.back();
        for(int col = 0; col < 3; ++col)
          for(int row = 0; row < (diagonal ? col + 1 : 3); ++row)
            m_curvature[entry(g, r, row, col)] += va[row] * v[b][col];
      }
  }

  /// Factors base - curvature; false if it is not positive definite.
  bool factorize()
  {
    double* values = m_matrix.valuePtr();
    for(std::size_t k = 0; k < m_base.size(); ++k)
      values[k] = m_base[k] - m_curvature[k];
    if(!m_analysed)
      return false;
    m_factorization.factorize(m_matrix);
    return m_factorization.info() == Eigen::Success && factorization_status_ok();
  }

  /// x := M^-1 x for the last successful factorize(), x holding 3 values per free point.
  void solve(Eigen::VectorXd& x) const { x = m_factorization.solve(x); }

private:
  // Whether the factorization reported no failure of its own (running out of memory, above all: the
  // matrix has several times the entries of the Laplacian, and its factor more).
  bool factorization_status_ok()
  {
#if defined(ARAP_HAS_CHOLMOD)
    return m_factorization.cholmod().status == CHOLMOD_OK;
#else
    return true;
#endif
  }

  // The rank of block (f, g), f <= g: its place among the blocks above the diagonal (by column,
  // then row), or m_above.size() + g for the diagonal block.
  std::int64_t rank(std::size_t f, std::size_t g) const
  {
    if(f == g)
      return std::int64_t(m_above.size() + g);
    const auto begin = m_above.begin() + std::ptrdiff_t(m_above_offsets[g]);
    const auto end = m_above.begin() + std::ptrdiff_t(m_above_offsets[g + 1]);
    const auto it = std::lower_bound(begin, end, std::uint32_t(f));
    return std::int64_t(it - m_above.begin());
  }

  // Where entry (row, col) of the block of rank r in column block g sits among the values.
  std::size_t entry(std::size_t g, std::int64_t r, int row, int col) const
  {
    const std::size_t start = std::size_t(m_matrix.outerIndexPtr()[3 * g + std::size_t(col)]);
    const std::size_t blocks_above = m_above_offsets[g + 1] - m_above_offsets[g];
    if(std::size_t(r) >= m_above.size())
      return start + 3 * blocks_above + std::size_t(row);
    return start + 3 * (std::size_t(r) - m_above_offsets[g]) + std::size_t(row);
  }

  std::size_t m_num_free;
  std::vector<std::size_t> m_cell_offsets;
  std::vector<std::size_t> m_above_offsets;
  std::vector<std::uint32_t> m_above;
  std::vector<std::uint32_t> m_column_of_rank;
  std::vector<std::size_t> m_cell_pair_offsets;
  std::vector<std::int64_t> m_cell_pair_rank;
  Eigen::SparseMatrix<double> m_matrix;
  std::vector<double> m_base, m_curvature;
  Factorization m_factorization;
  bool m_analysed = false;
};

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_BLOCK_HESSIAN_H
