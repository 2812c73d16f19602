// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_LAPLACIAN_SYSTEM_H
#define ARAP_INTERNAL_LAPLACIAN_SYSTEM_H

/// \file Solver/internal/Laplacian_system.h
/// \brief The global step's linear system: which points are unknowns, the weighted Laplacian
/// restricted to them and its coupling to the constrained points, its factorization, and the solves
/// the rounds and the accelerations ask of it.

#include <ARAP/Deformation_status.h>
#include <ARAP/Solver/Energy_terms.h>
#include <ARAP/Solver/Solver_options.h>
#include <ARAP/Solver/internal/Laplacian_factorization.h>
#include <ARAP/Solver/internal/parallel.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace ARAP {
namespace internal {

/// Counts the negative term weights of `terms` and, with `Negative_weights::clamp`, sets them to 0:
/// before anything is assembled from them, so that the factorization and every energy see the same
/// weights.
inline Weight_summary clamp_negative_weights(Energy_terms& terms, Negative_weights policy)
{
  Weight_summary weights;
  weights.terms = terms.edges.size();
  for(Weighted_edge& e : terms.edges)
    if(e.w < 0)
    {
      ++weights.negative;
      weights.most_negative = std::min(weights.most_negative, e.w);
      if(policy == Negative_weights::clamp)
      {
        e.w = 0;
        ++weights.clamped;
      }
    }
  return weights;
}

/// Per free point f, the points it shares terms with (f itself excluded) and the summed weights,
/// and the sum of its terms' weights: row f of the Laplacian over all points is diagonal[f] at f and
/// -weight at each of those points.
struct Free_rows
{
  std::vector<std::size_t> offsets;
  std::vector<std::uint32_t> point;
  std::vector<double> weight;
  std::vector<double> diagonal;
};

/// \brief The linear system of the global step, `L q_free = b(R)`: the unknowns, the reduced
/// Laplacian's assembly, its factorization and the right-hand side's coupling to the constrained
/// points.
class Laplacian_system
{
public:
  typedef Eigen::Vector3d Vector3;
  typedef std::vector<Vector3> Positions;

  /// Numbers the free points (`is_free[i]` non-zero) of `n` points in increasing order, and forgets
  /// the rows of the previous system.
  void index(const std::vector<char>& is_free, std::size_t n)
  {
    m_free_index.assign(n, -1);
    m_free_points.clear();
    for(std::size_t i = 0; i < n; ++i)
      if(is_free[i])
      {
        m_free_index[i] = static_cast<std::int64_t>(m_free_points.size());
        m_free_points.push_back(static_cast<std::uint32_t>(i));
      }
  }

  /// Forgets the rows `laplacian_rows()` keeps.
  void reset_rows() { m_rows.reset(); }

  std::size_t num_free() const { return m_free_points.size(); }
  /// Per point, its index among the free points, or -1 for a constrained one.
  const std::vector<std::int64_t>& free_index() const { return m_free_index; }
  /// Per free point, its point.
  const std::vector<std::uint32_t>& free_points() const { return m_free_points; }
  const Laplacian_factorization& factorization() const { return m_factorization; }

  /// Every connected set of free points (linked by edges of non-zero weight) must reach a constrained
  /// point, or the Laplacian restricted to the free points is singular.
  Deformation_report check_constrained(const Energy_terms& terms) const
  {
    const std::size_t n = terms.num_points;
    std::vector<std::uint32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](std::uint32_t x) {
      while(parent[x] != x)
        x = parent[x] = parent[parent[x]];
      return x;
    };
    std::vector<char> anchored(n, 0);
    for(const Weighted_edge& e : terms.edges)
    {
      if(e.w == 0)
        continue;
      const bool fi = m_free_index[e.i] >= 0, fj = m_free_index[e.j] >= 0;
      if(fi && fj)
        parent[find(e.i)] = find(e.j);
    }
    // A soft constraint of positive weight links its free points and anchors them: its term makes
    // the Laplacian positive definite on their set (its barycentric coordinates sum to 1).
    auto first_free = [&](const Soft_constraint& s) -> std::int64_t {
      for(int k = 0; k < Soft_constraint::max_points; ++k)
        if(s.b[k] != 0 && m_free_index[s.point[k]] >= 0)
          return s.point[k];
      return -1;
    };
    for(const Soft_constraint& s : terms.soft_constraints)
      if(const std::int64_t first = first_free(s); first >= 0 && s.weight > 0)
        for(int k = 0; k < Soft_constraint::max_points; ++k)
          if(s.b[k] != 0 && m_free_index[s.point[k]] >= 0)
            parent[find(s.point[k])] = find(std::uint32_t(first));
    for(const Soft_constraint& s : terms.soft_constraints)
      if(const std::int64_t first = first_free(s); first >= 0 && s.weight > 0)
        anchored[find(std::uint32_t(first))] = 1;
    for(const Weighted_edge& e : terms.edges)
    {
      if(e.w == 0)
        continue;
      const bool fi = m_free_index[e.i] >= 0, fj = m_free_index[e.j] >= 0;
      if(fi && !fj)
        anchored[find(e.i)] = 1;
      if(fj && !fi)
        anchored[find(e.j)] = 1;
    }
    for(std::uint32_t p : m_free_points)
      if(!anchored[find(p)])
      {
        return Deformation_report::failure(Deformation_status::unconstrained_region,
                                           unconstrained_message(p, "point"), p);
      }
    return Deformation_report::ok();
  }

  /// Assembles the reduced Laplacian and its coupling, and factors it (`Laplacian_factorization`);
  /// `beside` as `Laplacian_factorization::compute()`.
  Deformation_report factor(const Energy_terms& terms, unsigned threads, const std::function<void()>& beside)
  {
    prepare_soft(terms);
    const Eigen::SparseMatrix<double> U = assemble(terms);
    return m_factorization.compute(U, threads, beside);
  }

  /// Row f of the right-hand side: `rotated`, its share sum_c R_c a_fc of the rotations, plus the
  /// coupling to the constrained points and the soft targets' pull.
  Vector3 right_hand_side(std::size_t f, const Vector3& rotated, const Positions& q) const
  {
    Vector3 acc = rotated;
    for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(m_coupling, Eigen::Index(f)); it; ++it)
      acc.noalias() += it.value() * q[std::size_t(it.col())];
    if(!m_soft_rhs.empty())
      acc += soft_pull(f);
    return acc;
  }

  /// The soft targets' share of row f of the right-hand side: sum_s W_s b_sf t_s.
  Vector3 soft_pull(std::size_t f) const
  {
    Vector3 acc = Vector3::Zero();
    for(std::size_t k = m_soft_rhs_offsets[f]; k < m_soft_rhs_offsets[f + 1]; ++k)
      acc.noalias() += m_soft_rhs[k].second * m_soft_targets[m_soft_rhs[k].first];
    return acc;
  }

  /// The scale s of the soft constraints' weights (`Soft_constraint`): the mean diagonal of the
  /// Laplacian of the cell terms over the free points, 1 when there is none or it is not positive.
  double handle_scale() const { return m_handle_scale; }

  /// The targets of the soft constraints, one each; `right_hand_side()` reads them.
  void set_soft_targets(Positions targets) { m_soft_targets = std::move(targets); }
  const Positions& soft_targets() const { return m_soft_targets; }

  /// The global step: the free entries of `q` replaced by the solution, `rotated(f)` giving the
  /// rotations' share of row f; false, leaving `q` as it was, if the solution is not finite.
  template <class Rotated>
  bool solve_positions(Positions& q, const Rotated& rotated, unsigned threads, std::vector<Padded_row3>& work) const
  {
    const std::size_t nf = m_free_points.size();
    if(nf == 0)
      return true;
    return m_factorization.solve(
      nf, threads, [&](std::size_t f) { return right_hand_side(f, rotated(f), q); },
      [&](std::size_t f, const Vector3& x) { q[m_free_points[f]] = x; }, work);
  }

  /// d := L^-1 d over the free positions (`gather_free()`'s layout); false if the result is not finite.
  bool apply_inverse(Eigen::VectorXd& d, std::vector<Padded_row3>& work) const
  {
    return m_factorization.solve_in_place(m_free_points.size(), d, work);
  }

  /// Half the gradient of the fitting and handle energy in the free positions: L q - b per free
  /// point, the constrained points' share of L q included, `rotated(f)` giving the rotations' share
  /// of b.
  template <class Rotated>
  Eigen::VectorXd half_gradient(const Free_rows& rows, const Positions& q, const Rotated& rotated,
                                unsigned threads) const
  {
    Eigen::VectorXd g(Eigen::Index(3 * m_free_points.size()));
    parallel_chunks(m_free_points.size(), threads, [&](std::size_t begin, std::size_t end) {
      for(std::size_t f = begin; f < end; ++f)
      {
        Vector3 acc = rows.diagonal[f] * q[m_free_points[f]] - rotated(f);
        if(!m_soft_rhs.empty())
          acc -= soft_pull(f);
        for(std::size_t k = rows.offsets[f]; k < rows.offsets[f + 1]; ++k)
          acc.noalias() -= rows.weight[k] * q[rows.point[k]];
        g.segment<3>(Eigen::Index(3 * f)) = acc;
      }
    });
    return g;
  }

  /// The free positions as one vector (x, y, z of each free point in turn), and back.
  Eigen::VectorXd gather_free(const Positions& p) const
  {
    Eigen::VectorXd x;
    gather_free(p, x);
    return x;
  }
  void gather_free(const Positions& p, Eigen::VectorXd& x) const
  {
    x.resize(Eigen::Index(3 * m_free_points.size()));
    for(std::size_t f = 0; f < m_free_points.size(); ++f)
      x.segment<3>(Eigen::Index(3 * f)) = p[m_free_points[f]];
  }
  void scatter_free(const Eigen::VectorXd& x, Positions& p) const
  {
    for(std::size_t f = 0; f < m_free_points.size(); ++f)
      p[m_free_points[f]] = x.segment<3>(Eigen::Index(3 * f));
  }

  /// The rows of the Laplacian, built at the first call after `reset_rows()` and kept: only L-BFGS and
  /// Newton read them.
  const Free_rows& laplacian_rows(const Energy_terms& terms) const
  {
    std::lock_guard<std::mutex> lock(*m_rows_mutex);
    if(!m_rows)
      m_rows = std::make_unique<const Free_rows>(free_rows(terms));
    return *m_rows;
  }

  /// Per free point, its terms merged by the other point (`Free_rows`). Linear in the number of
  /// terms: a dense marker over the points replaces sorting.
  Free_rows free_rows(const Energy_terms& terms) const
  {
    const std::size_t n = terms.num_points, nf = m_free_points.size();
    std::vector<std::size_t> offsets(nf + 1, 0);
    for(const Weighted_edge& e : terms.edges)
    {
      if(m_free_index[e.i] >= 0)
        ++offsets[std::size_t(m_free_index[e.i]) + 1];
      if(m_free_index[e.j] >= 0)
        ++offsets[std::size_t(m_free_index[e.j]) + 1];
    }
    std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
    // The terms at each free point, by index: a third of the memory of copying their other point and
    // weight, and the terms of a point lie in a few nearby cells.
    std::vector<std::uint32_t> incident(offsets.back());
    {
      std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
      for(std::size_t t = 0; t < terms.edges.size(); ++t)
      {
        const Weighted_edge& e = terms.edges[t];
        if(m_free_index[e.i] >= 0)
          incident[fill[std::size_t(m_free_index[e.i])]++] = std::uint32_t(t);
        if(m_free_index[e.j] >= 0)
          incident[fill[std::size_t(m_free_index[e.j])]++] = std::uint32_t(t);
      }
    }
    Free_rows rows;
    rows.offsets.assign(nf + 1, 0);
    rows.diagonal.assign(nf, 0.0);
    rows.point.reserve(offsets.back() / 2 + nf);
    rows.weight.reserve(offsets.back() / 2 + nf);
    std::vector<std::int64_t> slot(n, -1); // where point p sits in the current row
    for(std::size_t f = 0; f < nf; ++f)
    {
      const std::size_t first = rows.point.size();
      double diagonal = 0;
      for(std::size_t k = offsets[f]; k < offsets[f + 1]; ++k)
      {
        const Weighted_edge& e = terms.edges[incident[k]];
        diagonal += e.w;
        const std::uint32_t p = e.i == m_free_points[f] ? e.j : e.i;
        if(p == m_free_points[f])
        {
          diagonal -= e.w; // a term from a point to itself contributes nothing
          continue;
        }
        if(slot[p] < 0)
        {
          slot[p] = std::int64_t(rows.point.size());
          rows.point.push_back(p);
          rows.weight.push_back(0.0);
        }
        rows.weight[std::size_t(slot[p])] += e.w;
      }
      // The soft constraints at f: W b_f b_l for each of their points l, after the cell terms so
      // that a region without them sums as before.
      for(std::size_t k = m_soft_by_free.empty() ? 0 : m_soft_by_free_offsets[f];
          k < (m_soft_by_free.empty() ? 0 : m_soft_by_free_offsets[f + 1]); ++k)
      {
        const Soft_constraint& s = terms.soft_constraints[m_soft_by_free[k]];
        const double W = s.weight * m_handle_scale;
        double bf = 0;
        for(int a = 0; a < Soft_constraint::max_points; ++a)
          if(s.point[a] == m_free_points[f])
            bf += s.b[a];
        for(int a = 0; a < Soft_constraint::max_points; ++a)
        {
          const std::uint32_t p = s.point[a];
          if(s.b[a] == 0)
            continue;
          if(p == m_free_points[f])
          {
            diagonal += W * bf * s.b[a];
            continue;
          }
          if(slot[p] < 0)
          {
            slot[p] = std::int64_t(rows.point.size());
            rows.point.push_back(p);
            rows.weight.push_back(0.0);
          }
          rows.weight[std::size_t(slot[p])] -= W * bf * s.b[a];
        }
      }
      for(std::size_t k = first; k < rows.point.size(); ++k)
        slot[rows.point[k]] = -1;
      rows.diagonal[f] = diagonal;
      rows.offsets[f + 1] = rows.point.size();
    }
    return rows;
  }

private:
  // The soft constraints per free point (each once, in constraint order), their share of the
  // right-hand side, and the scale of their weights.
  void prepare_soft(const Energy_terms& terms)
  {
    const std::size_t nf = m_free_points.size();
    m_soft_by_free_offsets.assign(nf + 1, 0);
    m_soft_by_free.clear();
    m_soft_rhs_offsets.assign(nf + 1, 0);
    m_soft_rhs.clear();
    m_handle_scale = 1;
    if(terms.soft_constraints.empty())
      return;
    double diagonal = 0;
    for(const Weighted_edge& e : terms.edges)
      if(e.i != e.j)
        diagonal += e.w * double((m_free_index[e.i] >= 0) + (m_free_index[e.j] >= 0));
    if(nf > 0 && diagonal > 0 && std::isfinite(diagonal))
      m_handle_scale = diagonal / double(nf);
    std::vector<std::vector<std::pair<std::uint32_t, double>>> at(nf);
    for(std::size_t c = 0; c < terms.soft_constraints.size(); ++c)
    {
      const Soft_constraint& s = terms.soft_constraints[c];
      for(int a = 0; a < Soft_constraint::max_points; ++a)
      {
        const std::int64_t f = m_free_index[s.point[a]];
        if(s.b[a] == 0 || f < 0)
          continue;
        auto& list = at[std::size_t(f)];
        if(!list.empty() && list.back().first == c)
          list.back().second += s.weight * m_handle_scale * s.b[a];
        else
          list.emplace_back(std::uint32_t(c), s.weight * m_handle_scale * s.b[a]);
      }
    }
    for(std::size_t f = 0; f < nf; ++f)
    {
      for(const auto& e : at[f])
      {
        m_soft_by_free.push_back(e.first);
        m_soft_rhs.push_back(e);
      }
      m_soft_by_free_offsets[f + 1] = m_soft_by_free.size();
      m_soft_rhs_offsets[f + 1] = m_soft_rhs.size();
    }
  }

  // The Laplacian restricted to the free points, as its upper triangle (column f holds rows g <= f),
  // and the coupling rows to the constrained points (m_coupling). Built row by row with a dense marker
  // over the points: linear in the number of terms, without the four triplets per term that
  // setFromTriplets would sort and merge.
  Eigen::SparseMatrix<double> assemble(const Energy_terms& terms)
  {
    const std::size_t n = terms.num_points, nf = m_free_points.size();
    const Free_rows rows = free_rows(terms);
    std::vector<int> outer(nf + 1, 0), inner;
    std::vector<double> values;
    std::vector<int> coupling_outer(nf + 1, 0), coupling_inner;
    std::vector<double> coupling_values;
    inner.reserve(rows.point.size() / 2 + nf);
    values.reserve(rows.point.size() / 2 + nf);
    std::vector<std::pair<int, double>> upper; // free columns g < f
    for(std::size_t f = 0; f < nf; ++f)
    {
      upper.clear();
      for(std::size_t k = rows.offsets[f]; k < rows.offsets[f + 1]; ++k)
      {
        const std::uint32_t p = rows.point[k];
        if(m_free_index[p] < 0)
        {
          coupling_inner.push_back(int(p));
          coupling_values.push_back(rows.weight[k]);
        }
        else if(m_free_index[p] < std::int64_t(f))
          upper.emplace_back(int(m_free_index[p]), -rows.weight[k]);
      }
      std::sort(upper.begin(), upper.end());
      for(const auto& [g, v] : upper)
      {
        inner.push_back(g);
        values.push_back(v);
      }
      inner.push_back(int(f));
      values.push_back(rows.diagonal[f]);
      outer[f + 1] = int(inner.size());
      coupling_outer[f + 1] = int(coupling_inner.size());
    }
    // Coupling columns need not be sorted for the row iteration of the right-hand side, but Eigen's
    // compressed format requires it.
    for(std::size_t f = 0; f < nf; ++f)
    {
      std::vector<std::pair<int, double>> r;
      for(int k = coupling_outer[f]; k < coupling_outer[f + 1]; ++k)
        r.emplace_back(coupling_inner[std::size_t(k)], coupling_values[std::size_t(k)]);
      std::sort(r.begin(), r.end());
      for(std::size_t k = 0; k < r.size(); ++k)
      {
        coupling_inner[std::size_t(coupling_outer[f]) + k] = r[k].first;
        coupling_values[std::size_t(coupling_outer[f]) + k] = r[k].second;
      }
    }
    m_coupling = Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor>>(
      Eigen::Index(nf), Eigen::Index(n), Eigen::Index(coupling_inner.size()), coupling_outer.data(),
      coupling_inner.data(), coupling_values.data());
    return Eigen::Map<const Eigen::SparseMatrix<double>>(Eigen::Index(nf), Eigen::Index(nf), Eigen::Index(inner.size()),
                                                       outer.data(), inner.data(), values.data());
  }

  std::vector<std::int64_t> m_free_index;
  std::vector<std::uint32_t> m_free_points;
  Eigen::SparseMatrix<double, Eigen::RowMajor> m_coupling;
  Laplacian_factorization m_factorization;
  std::vector<std::size_t> m_soft_by_free_offsets{0}, m_soft_rhs_offsets{0};
  std::vector<std::uint32_t> m_soft_by_free;
  std::vector<std::pair<std::uint32_t, double>> m_soft_rhs; // (constraint, W_s b_sf)
  Positions m_soft_targets;
  double m_handle_scale = 1;
  mutable std::unique_ptr<const Free_rows> m_rows; // laplacian_rows(), reset by reset_rows()
  mutable std::unique_ptr<std::mutex> m_rows_mutex = std::make_unique<std::mutex>();
};

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_LAPLACIAN_SYSTEM_H
