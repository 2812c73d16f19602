// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_UP_LOOKING_CHOLESKY_H
#define ARAP_INTERNAL_UP_LOOKING_CHOLESKY_H

/// \file Solver/internal/Up_looking_cholesky.h
/// \brief Our numeric Cholesky factorization of sparse factors (surface meshes), row by row, the
/// subtrees of the elimination tree in parallel.

#include <ARAP/Solver/internal/Cholesky_factor.h>
#include <ARAP/Solver/internal/parallel.h>

#include <Eigen/SparseCore>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace ARAP {
namespace internal {

/// \brief A `Cholesky_factor` computed by `factorize_up_looking()`, from an ordering and column
/// counts of a symbolic analysis (CHOLMOD's, in `Spd_factorization`). For the narrow supernodes of
/// surface meshes it beats a supernodal factorization, whose BLAS calls per supernode cost more than
/// their arithmetic there.
class Up_looking_cholesky : public Cholesky_factor
{
protected:
  typedef Eigen::SparseMatrix<double> Matrix;

  Up_looking_cholesky() = default;

  // Up-looking Cholesky of P A P^T (P from `perm`, `col_count` the columns' lengths, diagonal included,
  // both from CHOLMOD's analysis). Row k of L solves a triangular system on the rows of its pattern,
  // which lie in k's subtree of the elimination tree, and its entries are appended to their columns:
  // rows of disjoint subtrees read and write disjoint columns, so plan()'s bins are factored in
  // parallel and the top after them. Every column still receives its rows in increasing order, and
  // every row is computed by the same operations in the same order whatever the bins: the factor does
  // not depend on the number of threads. The rows are the forward solve's: each is written where it is
  // computed, so that no transposition follows.
  bool factorize_up_looking(const Matrix& U, const int* perm, const int* col_count, std::vector<std::uint32_t>& parent)
  {
    const std::size_t n = size();
    const std::uint32_t none = std::uint32_t(-1);
    std::vector<std::uint32_t> inverse(n);
    for(std::size_t k = 0; k < n; ++k)
      inverse[std::size_t(perm[k])] = std::uint32_t(k);
    // C, the upper triangle of P A P^T: column max(a, b) holds row min(a, b).
    const int* up = U.outerIndexPtr();
    const int* ui = U.innerIndexPtr();
    const double* ux = U.valuePtr();
    std::vector<std::size_t> cp(n + 1, 0);
    for(std::size_t j = 0; j < n; ++j)
      for(int t = up[j]; t < up[j + 1]; ++t)
        if(std::size_t(ui[t]) <= j)
          ++cp[std::max(inverse[std::size_t(ui[t])], inverse[j]) + 1];
    std::partial_sum(cp.begin(), cp.end(), cp.begin());
    std::vector<std::uint32_t> ci(cp[n]);
    std::vector<double> cx(cp[n]);
    {
      std::vector<std::size_t> fill(cp.begin(), cp.end() - 1);
      for(std::size_t j = 0; j < n; ++j)
        for(int t = up[j]; t < up[j + 1]; ++t)
          if(std::size_t(ui[t]) <= j)
          {
            const std::uint32_t a = inverse[std::size_t(ui[t])], b = inverse[j];
            const std::size_t slot = fill[std::max(a, b)]++;
            ci[slot] = std::min(a, b);
            cx[slot] = ux[t];
          }
    }
    // The elimination tree of C, with path compression through `ancestor`.
    parent.assign(n, none);
    std::vector<std::uint32_t> ancestor(n, none);
    for(std::size_t k = 0; k < n; ++k)
      for(std::size_t t = cp[k]; t < cp[k + 1]; ++t)
        for(std::uint32_t i = ci[t]; i != none && i < k;)
        {
          const std::uint32_t next = ancestor[i];
          ancestor[i] = std::uint32_t(k);
          if(next == none)
            parent[i] = std::uint32_t(k);
          i = next;
        }

    std::vector<std::size_t> offsets(n + 1, 0);
    for(std::size_t j = 0; j < n; ++j)
      offsets[j + 1] = offsets[j] + std::size_t(std::max(col_count[j] - 1, 0));
    m_own_rows.resize(offsets[n]);
    m_own_values.resize(offsets[n]);
    std::vector<std::size_t> end(offsets.begin(), offsets.end() - 1); // where column j's next entry goes
    std::vector<double> diagonal(n, 0.0), x(n, 0.0);
    std::vector<std::uint32_t> mark(n, none);
    m_row_views.resize(n);
    // Row k: x holds column k of C scattered, then row k of L; `stack` gets k's pattern in topological
    // order (every row before its ancestors), as in Davis' cs_chol. Its nonzeros go to `columns` and
    // `values` from `written` on, in that order.
    auto row = [&](std::uint32_t k, std::vector<std::uint32_t>& stack, std::uint32_t* columns, double* values,
                   std::size_t& written) {
      std::size_t top = n;
      mark[k] = k;
      for(std::size_t t = cp[k]; t < cp[k + 1]; ++t)
      {
        std::uint32_t i = ci[t];
        x[i] = cx[t];
        std::size_t length = 0;
        for(; mark[i] != k; i = parent[i])
        {
          stack[length++] = i;
          mark[i] = k;
        }
        while(length > 0)
          stack[--top] = stack[--length];
      }
      double d = x[k];
      x[k] = 0;
      const std::size_t first = written;
      for(; top < n; ++top)
      {
        const std::uint32_t i = stack[top];
        const double lki = x[i] / diagonal[i];
        x[i] = 0;
        for(std::size_t t = offsets[i]; t < end[i]; ++t)
          x[std::size_t(m_own_rows[t])] -= m_own_values[t] * lki;
        d -= lki * lki;
        if(end[i] == offsets[i + 1])
          return false; // more entries than the analysis counted: do not write past the column
        m_own_rows[end[i]] = int(k);
        m_own_values[end[i]++] = lki;
        if(lki != 0.0)
        {
          columns[written] = i;
          values[written++] = lki;
        }
      }
      m_row_views[k] = Row_view{values + first, columns + first, std::uint32_t(written - first)};
      if(!(d > 0) || !std::isfinite(d))
        return false; // not (numerically) positive definite
      diagonal[k] = std::sqrt(d);
      return true;
    };
    // The factorization's work per column is about its length squared.
    std::vector<std::size_t> work(n);
    for(std::size_t j = 0; j < n; ++j)
      work[j] = std::size_t(col_count[j]) * std::size_t(col_count[j]);
    plan(parent, work);
    // A row's entries lie in columns of its own subtree, so a bin's rows hold at most as many entries
    // as its columns (fewer by those of the top's rows): each bin writes its rows into a region of
    // that size (the unused end is never touched, so never paged in), and the top, whose size is then
    // known, into arrays of its own.
    std::vector<std::size_t> region(m_bins.size() + 1, 0);
    for(std::size_t b = 0; b < m_bins.size(); ++b)
    {
      region[b + 1] = region[b];
      for(std::uint32_t j : m_bins[b])
        region[b + 1] += offsets[j + 1] - offsets[j];
    }
    m_row_columns.resize(region.back());
    m_row_values.resize(region.back());
    std::vector<std::size_t> written(region.begin(), region.end() - 1);
    std::atomic<bool> ok{true};
    auto rows = [&](const std::vector<std::uint32_t>& list, std::uint32_t* columns, double* values, std::size_t& at) {
      std::vector<std::uint32_t> stack(n);
      for(std::uint32_t k : list)
        if(!ok.load(std::memory_order_relaxed) || !row(k, stack, columns, values, at))
        {
          ok = false;
          return;
        }
    };
    if(m_bins.size() == 1)
      with_beside([&] { rows(m_bins.front(), m_row_columns.data(), m_row_values.data(), written.front()); });
    else
      parallel_tasks(m_bins.size(), m_threads, [&](std::size_t b) {
        rows(m_bins[b], m_row_columns.data(), m_row_values.data(), written[b]);
      });
    if(ok && !m_top.empty())
    {
      std::size_t in_bins = 0;
      for(std::size_t b = 0; b < m_bins.size(); ++b)
        in_bins += written[b] - region[b];
      std::size_t at = 0;
      m_top_row_columns.resize(offsets[n] - in_bins);
      m_top_row_values.resize(offsets[n] - in_bins);
      with_beside([&] { rows(m_top, m_top_row_columns.data(), m_top_row_values.data(), at); });
    }
    m_bins.clear();
    m_top.clear();
    if(!ok)
      return false;

    m_inv_diagonal.resize(n);
    m_columns.resize(n);
    m_position = std::move(inverse);
    for(std::size_t j = 0; j < n; ++j)
    {
      m_inv_diagonal[j] = 1.0 / diagonal[j];
      m_columns[j] = Column_view{m_own_values.data() + offsets[j], m_own_rows.data() + offsets[j],
                                 std::uint32_t(end[j] - offsets[j])};
    }
    return true;
  }
};

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_UP_LOOKING_CHOLESKY_H
