// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_CELL_LAYOUT_H
#define ARAP_INTERNAL_CELL_LAYOUT_H

/// \file Solver/internal/Cell_layout.h
/// \brief The terms regrouped by point, as the local step's covariances and the global step's
/// right-hand side read them, in the order the local step visits the cells.

#include <ARAP/Solver/Energy_terms.h>

#include <Eigen/Core>
#include <Eigen/StdVector>

#include <cstddef>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace ARAP {
namespace internal {

/// The rest edge p_i - p_j of a term.
inline Eigen::Vector3d rest_edge(const std::vector<Eigen::Vector3d>& rest, const Weighted_edge& e)
{
  return rest[e.i] - rest[e.j];
}

/// The contribution a_v = sum of +-w (p_i - p_j) of point v to cell c (`Cell_layout::build()`), filed
/// under the cell (`Cell_layout::points`: `index` is the point v) and under the free point
/// (`Cell_layout::gather`: `index` is the cell c). The right-hand side of free point f is
/// sum_c R_c a_f: one matrix-vector product per cell touching f instead of one per edge (3x fewer for
/// spokes and rims).
struct Contribution
{
  std::uint32_t index;
  Eigen::Vector3d rest;
};

/// \brief Per cell, the contribution a_v = sum_edges +-w (p_i - p_j) of each of its points v (+ for i,
/// - for j), so that S_c = sum_v a_v q_v^T = sum_{v != r} a_v (q_v - q_r)^T (the a_v sum to zero; r is
/// the cell's first point, and the differences keep the digits of meshes far from the origin), and
/// the right-hand side row of a free point f is sum_c R_c a_f. One point per entry instead of one
/// edge: 6 instead of 18 entries for a spokes-and-rims one-ring.
struct Cell_layout
{
  typedef Eigen::Vector3d Vector3;
  typedef Eigen::Matrix3d Matrix3;
  typedef std::vector<Matrix3, Eigen::aligned_allocator<Matrix3>> Rotations;

  /// Builds the lists of `terms` at the rest positions `rest`. With `sweep_order` (the Gauss-Seidel
  /// sweep's cells, slot by slot) the cells' points are stored by slot, otherwise in cell order.
  void build(const Energy_terms& terms, const std::vector<Vector3>& rest, const std::vector<std::int64_t>& free_index,
             std::size_t nf, const std::vector<std::uint32_t>* sweep_order)
  {
    const std::size_t nc = terms.num_cells();
    // Gauss-Seidel visits the cells in the sweep's order: their points go in that order, so that it
    // reads them one after the other (the cells of a level lie apart). Jacobi then visits them in
    // that order too; in cell order (the layout otherwise) it reads the mesh's neighbours together.
    // The right-hand side's lists (gather) keep cell order, and the same sums, in both layouts.
    by_sweep = sweep_order != nullptr;
    std::vector<std::uint32_t> slot_of;
    if(by_sweep)
    {
      slot_of.resize(nc);
      for(std::size_t slot = 0; slot < nc; ++slot)
        slot_of[(*sweep_order)[slot]] = std::uint32_t(slot);
    }
    auto slot = [&](std::size_t c) { return by_sweep ? std::size_t(slot_of[c]) : c; };
    // Cell c's points with their a_v, the first being r.
    std::vector<std::pair<std::uint32_t, Vector3>> cell_sum;
    auto sum_cell = [&](std::size_t c) {
      cell_sum.clear();
      auto add = [&](std::uint32_t point, const Vector3& v) {
        for(auto& e : cell_sum)
          if(e.first == point)
          {
            e.second += v;
            return;
          }
        cell_sum.emplace_back(point, v);
      };
      for(std::size_t k = terms.cell_offsets[c]; k < terms.cell_offsets[c + 1]; ++k)
      {
        const Weighted_edge& e = terms.edges[k];
        const Vector3 d = rest_edge(rest, e);
        add(e.i, e.w * d);
        add(e.j, -e.w * d);
      }
    };
    // Two passes over the cells, the first to count: the sums are cheap, and the lists are then
    // written once where they stay rather than through a temporary as large as they are.
    point_offsets.assign(nc + 1, 0);
    gather_offsets.assign(nf + 1, 0);
    for(std::size_t c = 0; c < nc; ++c)
    {
      sum_cell(c);
      point_offsets[slot(c) + 1] = cell_sum.empty() ? 0 : cell_sum.size() - 1;
      for(const auto& e : cell_sum)
        if(free_index[e.first] >= 0)
          ++gather_offsets[std::size_t(free_index[e.first]) + 1];
    }
    std::partial_sum(point_offsets.begin(), point_offsets.end(), point_offsets.begin());
    std::partial_sum(gather_offsets.begin(), gather_offsets.end(), gather_offsets.begin());
    reference.assign(nc, 0);
    points.resize(point_offsets[nc]);
    gather.resize(gather_offsets[nf]);
    std::vector<std::size_t> fill(gather_offsets.begin(), gather_offsets.end() - 1);
    for(std::size_t c = 0; c < nc; ++c)
    {
      sum_cell(c);
      const std::size_t s = slot(c);
      for(std::size_t k = 0; k < cell_sum.size(); ++k)
      {
        const auto& e = cell_sum[k];
        if(k == 0)
          reference[s] = e.first;
        else
          points[point_offsets[s] + k - 1] = Contribution{e.first, e.second};
        if(free_index[e.first] >= 0)
          gather[fill[std::size_t(free_index[e.first])]++] = Contribution{std::uint32_t(c), e.second};
      }
    }
  }

  /// sum_c R_c a_fc over the cells c touching free point f: b(R) of row f, without the coupling to
  /// the constrained points.
  Vector3 rotated_rest(std::size_t f, const Rotations& R) const
  {
    Vector3 acc = Vector3::Zero();
    for(std::size_t t = gather_offsets[f]; t < gather_offsets[f + 1]; ++t)
      acc.noalias() += R[gather[t].index] * gather[t].rest;
    return acc;
  }

  /// Per cell, the point r of the covariance, and the other points v with their a_v: in cell order,
  /// or in the sweep's order if `by_sweep`, chosen by the smooth rotation update set when factoring
  /// (either layout serves either update, the other one more slowly).
  bool by_sweep = false;
  std::vector<std::uint32_t> reference;
  std::vector<std::size_t> point_offsets;
  std::vector<Contribution> points;
  /// Per free point, the cells touching it with its a_v, in cell order.
  std::vector<std::size_t> gather_offsets;
  std::vector<Contribution> gather;
};

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_CELL_LAYOUT_H
