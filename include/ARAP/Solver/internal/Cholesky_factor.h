// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_CHOLESKY_FACTOR_H
#define ARAP_INTERNAL_CHOLESKY_FACTOR_H

/// \file Solver/internal/Cholesky_factor.h
/// \brief A sparse Cholesky factor kept as plain arrays, its triangular solves on several threads, and
/// the split of the elimination tree into subtrees that the solves (and the up-looking
/// factorization) run in parallel.

#include <ARAP/Solver/internal/Large_array.h>
#include <ARAP/Solver/internal/parallel.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <numeric>
#include <vector>

namespace ARAP {
namespace internal {

/// One row of a three-column right-hand side, padded to four doubles: the triangular solves move it
/// with two SSE (or one AVX) operations instead of three scalar ones.
struct alignas(32) Padded_row3
{
  double v[4];
};

/// \brief The factor `L` of `P A P^T = L L^T` as the solves read it: its columns (for the backward
/// solve) and its rows (for the forward solve), without the diagonal, so that both solves only
/// gather, never scatter. Rows in disjoint subtrees of the elimination tree do not read each other,
/// so the solves run a few "bins" of subtrees in parallel, and the remaining top of the tree (the last
/// separators) after, or before, them. `Spd_factorization` fills it.
class Cholesky_factor
{
public:
  /// Number of unknowns.
  std::size_t size() const { return m_size; }

  /// Nonzeros of `L`, diagonal included (in the solves' own arrays; 0 when CHOLMOD's factor is kept).
  std::size_t factor_nonzeros() const
  {
    std::size_t nnz = m_inv_diagonal.size();
    for(const Column_view& c : m_columns)
      nnz += c.count;
    return nnz;
  }

  /// `position()[f]`: the row of unknown `f` in the permuted system that `solve_in_place()` solves.
  const std::vector<std::uint32_t>& position() const { return m_position; }

  /// Number of subtree groups solved in parallel (1: the solves are sequential).
  std::size_t parallel_bins() const { return m_bins.size(); }

protected:
  Cholesky_factor() = default;
  Cholesky_factor(const Cholesky_factor&) = delete;
  Cholesky_factor& operator=(const Cholesky_factor&) = delete;

  // Solves `L L^T x = b` in place with the arrays below (Spd_factorization::solve_in_place()).
  void solve_own(std::vector<Padded_row3>& x) const
  {

    typedef Eigen::Map<Eigen::Vector4d, Eigen::Aligned32> Row;
    typedef Eigen::Map<const Eigen::Vector4d, Eigen::Aligned32> Const_row;
    Padded_row3* const X = x.data();
    // Each row's sum runs in two chains of alternate entries, and reads last the entry solved just
    // before it (in the elimination tree's postorder, the next row is often the parent or the child):
    // so the sums of consecutive rows overlap instead of each waiting for the previous one's result
    // at its first step, which is what the solve waits on otherwise. The order is fixed by the factor
    // alone, so the result still does not depend on the threads.
    auto forward = [&](std::uint32_t i) {
      // A row lists its columns in increasing order (transpose()) or in topological order
      // (factorize_up_looking()): either way a child of the row, often the row solved just before,
      // comes last.
      const Row_view& r = m_row_views[i];
      Eigen::Vector4d a = Const_row(X[i].v), b = Eigen::Vector4d::Zero();
      std::uint32_t t = 0;
      for(; t + 2 <= r.count; t += 2)
      {
        a.noalias() -= r.values[t] * Const_row(X[r.columns[t]].v);
        b.noalias() -= r.values[t + 1] * Const_row(X[r.columns[t + 1]].v);
      }
      if(t < r.count)
        a.noalias() -= r.values[t] * Const_row(X[r.columns[t]].v);
      Row(X[i].v) = (a + b) * m_inv_diagonal[i];
    };
    auto backward = [&](std::uint32_t j) {
      // A column lists its rows in increasing order, the parent first: read from the end.
      const Column_view& c = m_columns[j];
      Eigen::Vector4d a = Const_row(X[j].v), b = Eigen::Vector4d::Zero();
      std::uint32_t t = c.count;
      for(; t >= 2; t -= 2)
      {
        a.noalias() -= c.values[t - 1] * Const_row(X[c.rows[t - 1]].v);
        b.noalias() -= c.values[t - 2] * Const_row(X[c.rows[t - 2]].v);
      }
      if(t == 1)
        a.noalias() -= c.values[0] * Const_row(X[c.rows[0]].v);
      Row(X[j].v) = (a + b) * m_inv_diagonal[j];
    };
    // Forward: every row reads rows of its own subtree only, so the bins go first and in parallel.
    run_bins([&](const std::vector<std::uint32_t>& rows) {
      for(std::uint32_t i : rows)
        forward(i);
    });
    for(std::uint32_t i : m_top)
      forward(i);
    // Backward: every column reads its ancestors only, so the top goes first.
    for(auto it = m_top.rbegin(); it != m_top.rend(); ++it)
      backward(*it);
    run_bins([&](const std::vector<std::uint32_t>& columns) {
      for(auto it = columns.rbegin(); it != columns.rend(); ++it)
        backward(*it);
    });
  }

  // Forgets the factor.
  void clear_arrays()
  {
    m_size = 0;
    m_position.clear();
    m_inv_diagonal.clear();
    m_columns.clear();
    m_own_rows.clear();
    m_own_values.clear();
    m_row_views.clear();
    m_row_columns.clear();
    m_row_values.clear();
    m_top_row_columns.clear();
    m_top_row_values.clear();
    m_bins.clear();
    m_top.clear();
  }

  template <class Body>
  void run_bins(const Body& body) const
  {
    if(m_bins.size() == 1)
      body(m_bins.front());
    else if(!m_bins.empty())
      parallel_tasks(m_bins.size(), m_threads, [&](std::size_t b) { body(m_bins[b]); });
  }

  // Runs `sequential`, and the caller's work passed to compute() beside it if that has not run yet.
  template <class Sequential>
  void with_beside(const Sequential& sequential)
  {
    const std::function<void()>* beside = m_beside;
    if(beside == nullptr)
    {
      sequential();
      return;
    }
    m_beside = nullptr;
    parallel_tasks(2, m_threads, [&](std::size_t task) {
      if(task == 0)
        sequential();
      else
        (*beside)();
    });
  }

  // The parent of a column in the elimination tree: its first row below the diagonal.
  std::vector<std::uint32_t> parents_of_columns() const
  {
    std::vector<std::uint32_t> parent(size(), std::uint32_t(-1));
    for(std::size_t j = 0; j < size(); ++j)
      for(std::uint32_t t = 0; t < m_columns[j].count; ++t)
        parent[j] = std::min(parent[j], std::uint32_t(m_columns[j].rows[t]));
    return parent;
  }

  // The rows of L from its columns, without their zeros (the explicit zeros of CHOLMOD's relaxed
  // supernodes, or entries that cancelled exactly).
  void transpose()
  {
    const std::size_t n = size();
    std::vector<std::size_t> offsets(n + 1, 0);
    for(const Column_view& c : m_columns)
      for(std::uint32_t t = 0; t < c.count; ++t)
        if(c.values[t] != 0.0)
          ++offsets[std::size_t(c.rows[t]) + 1];
    for(std::size_t k = 0; k < n; ++k)
      offsets[k + 1] += offsets[k];
    m_row_columns.resize(offsets[n]);
    m_row_values.resize(offsets[n]);
    std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
    for(std::size_t j = 0; j < n; ++j)
      for(std::uint32_t t = 0; t < m_columns[j].count; ++t)
        if(const double v = m_columns[j].values[t]; v != 0.0)
        {
          const std::size_t r = fill[std::size_t(m_columns[j].rows[t])]++;
          m_row_columns[r] = std::uint32_t(j);
          m_row_values[r] = v;
        }
    m_row_views.resize(n);
    for(std::size_t k = 0; k < n; ++k)
      m_row_views[k] = Row_view{m_row_values.data() + offsets[k], m_row_columns.data() + offsets[k],
                                std::uint32_t(offsets[k + 1] - offsets[k])};
  }

  // Splits the elimination tree (`parent`, none for a root) into a top part, run sequentially, and
  // subtrees grouped into bins of about equal `work` (per column), one per thread. The top grows from
  // the roots, always by the heaviest subtree, for as long as that lowers the estimated time (top work
  // + heaviest bin).
  void plan(const std::vector<std::uint32_t>& parent, const std::vector<std::size_t>& work)
  {
    const std::size_t n = size();
    const std::size_t threads = m_threads == 0 ? default_thread_count() : m_threads;
    m_bins.clear();
    m_top.clear();
    // Below this much work (factor entries for a solve) it takes microseconds: not worth a thread.
    const std::size_t min_parallel_work = 20000;
    const std::size_t total_work = std::accumulate(work.begin(), work.end(), std::size_t(0));
    if(threads <= 1 || total_work < min_parallel_work)
    {
      m_bins.emplace_back(n);
      for(std::size_t k = 0; k < n; ++k)
        m_bins.front()[k] = std::uint32_t(k);
      return;
    }
    // Children come before parents.
    const std::uint32_t none = std::uint32_t(-1);
    std::vector<std::size_t> subtree(work);
    for(std::size_t j = 0; j < n; ++j)
      if(parent[j] != none)
        subtree[parent[j]] += subtree[j];
    std::vector<std::size_t> child_offsets(n + 1, 0);
    for(std::size_t j = 0; j < n; ++j)
      if(parent[j] != none)
        ++child_offsets[parent[j] + 1];
    for(std::size_t k = 0; k < n; ++k)
      child_offsets[k + 1] += child_offsets[k];
    std::vector<std::uint32_t> children(child_offsets[n]);
    {
      std::vector<std::size_t> fill(child_offsets.begin(), child_offsets.end() - 1);
      for(std::size_t j = 0; j < n; ++j)
        if(parent[j] != none)
          children[fill[parent[j]]++] = std::uint32_t(j);
    }

    auto heavier = [&](std::uint32_t a, std::uint32_t b) { return subtree[a] < subtree[b]; };
    std::vector<std::uint32_t> frontier; // a max-heap on subtree work
    for(std::size_t j = 0; j < n; ++j)
      if(parent[j] == none)
        frontier.push_back(std::uint32_t(j));
    std::make_heap(frontier.begin(), frontier.end(), heavier);

    // Longest-processing-time assignment of the frontier to the bins; returns the heaviest bin.
    std::vector<std::uint32_t> sorted;
    std::vector<std::size_t> load(threads);
    std::vector<std::size_t> bin_of_root;
    auto assign = [&](bool keep) {
      sorted = frontier;
      std::sort(sorted.begin(), sorted.end(), [&](std::uint32_t a, std::uint32_t b) { return heavier(b, a); });
      std::fill(load.begin(), load.end(), 0);
      if(keep)
        bin_of_root.resize(sorted.size());
      for(std::size_t k = 0; k < sorted.size(); ++k)
      {
        const std::size_t b = std::size_t(std::min_element(load.begin(), load.end()) - load.begin());
        load[b] += subtree[sorted[k]];
        if(keep)
          bin_of_root[k] = b;
      }
      return *std::max_element(load.begin(), load.end());
    };

    std::vector<std::uint32_t> top;
    std::size_t top_work = 0, best_time = assign(false), best_top = 0;
    const std::size_t max_expansions = 512, patience = 64;
    for(std::size_t e = 0; e < max_expansions && !frontier.empty(); ++e)
    {
      std::pop_heap(frontier.begin(), frontier.end(), heavier);
      std::uint32_t r = frontier.back();
      frontier.pop_back();
      // A chain (the dense last columns of a minimum-degree ordering) is sequential anyway: one step.
      while(child_offsets[r + 1] - child_offsets[r] == 1)
      {
        top.push_back(r);
        top_work += subtree[r] - subtree[children[child_offsets[r]]];
        r = children[child_offsets[r]];
      }
      top.push_back(r);
      top_work += subtree[r] - subtree_children_work(r, subtree, child_offsets, children);
      for(std::size_t t = child_offsets[r]; t < child_offsets[r + 1]; ++t)
      {
        frontier.push_back(children[t]);
        std::push_heap(frontier.begin(), frontier.end(), heavier);
      }
      const std::size_t time = top_work + assign(false);
      if(time < best_time)
      {
        best_time = time;
        best_top = top.size();
      }
      else if(top.size() - best_top > patience)
        break;
    }
    // Rebuild the frontier of the best top found.
    top.resize(best_top);
    std::vector<char> in_top(n, 0);
    for(std::uint32_t r : top)
      in_top[r] = 1;
    frontier.clear();
    for(std::size_t j = 0; j < n; ++j)
      if(!in_top[j] && (parent[j] == none || in_top[parent[j]]))
        frontier.push_back(std::uint32_t(j));
    assign(true);
    if(best_time * 10 > total_work * 9)
    {
      // Not worth it (a tree that is mostly one chain): one sequential bin.
      m_bins.emplace_back(n);
      for(std::size_t k = 0; k < n; ++k)
        m_bins.front()[k] = std::uint32_t(k);
      return;
    }
    // Label every column with its bin (top: threads), then list each bin's columns in order.
    std::vector<std::uint32_t> label(n, std::uint32_t(threads));
    std::vector<std::uint32_t> stack;
    for(std::size_t k = 0; k < sorted.size(); ++k)
    {
      stack.push_back(sorted[k]);
      while(!stack.empty())
      {
        const std::uint32_t j = stack.back();
        stack.pop_back();
        label[j] = std::uint32_t(bin_of_root[k]);
        for(std::size_t t = child_offsets[j]; t < child_offsets[j + 1]; ++t)
          stack.push_back(children[t]);
      }
    }
    m_bins.assign(threads, {});
    for(std::size_t j = 0; j < n; ++j)
      (label[j] == threads ? m_top : m_bins[label[j]]).push_back(std::uint32_t(j));
    m_bins.erase(std::remove_if(m_bins.begin(), m_bins.end(), [](const auto& b) { return b.empty(); }), m_bins.end());
  }

  static std::size_t subtree_children_work(std::uint32_t r, const std::vector<std::size_t>& subtree,
                                           const std::vector<std::size_t>& child_offsets,
                                           const std::vector<std::uint32_t>& children)
  {
    std::size_t w = 0;
    for(std::size_t t = child_offsets[r]; t < child_offsets[r + 1]; ++t)
      w += subtree[children[t]];
    return w;
  }

  unsigned m_threads = 0;
  const std::function<void()>* m_beside = nullptr; // compute()'s `beside` until it has run
  std::size_t m_size = 0;
  std::vector<std::uint32_t> m_position;
  std::vector<double> m_inv_diagonal;
  // Column j of L below the diagonal: `count` values and their rows, in CHOLMOD's supernodes (explicit
  // zeros of relaxed supernodes included) or in m_own_* (Eigen's factor).
  struct Column_view
  {
    const double* values;
    const int* rows;
    std::uint32_t count;
  };
  std::vector<Column_view> m_columns;
  Large_array<int> m_own_rows;
  Large_array<double> m_own_values;
  // Row i of L left of the diagonal, without zeros: in m_row_* (transpose(), or the bins of the
  // up-looking factorization) or m_top_row_* (the top of the up-looking factorization).
  struct Row_view
  {
    const double* values;
    const std::uint32_t* columns;
    std::uint32_t count;
  };
  std::vector<Row_view> m_row_views;
  Large_array<std::uint32_t> m_row_columns;
  Large_array<double> m_row_values;
  Large_array<std::uint32_t> m_top_row_columns;
  Large_array<double> m_top_row_values;
  std::vector<std::vector<std::uint32_t>> m_bins; // columns of each bin, increasing
  std::vector<std::uint32_t> m_top;               // the rest, increasing
};

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_CHOLESKY_FACTOR_H
