// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_ENERGY_TERMS_H
#define ARAP_ENERGY_TERMS_H

/// \file Energy_terms.h
/// The plain-array description of an ARAP energy that every builder produces and the solver consumes.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ARAP {

/// One weighted edge of a rotation cell: the term `w |(q_i - q_j) - R_c (p_i - p_j)|^2`.
/// `i` and `j` are dense point indices in `[0, Energy_terms::num_points)`.
struct Weighted_edge
{
  std::uint32_t i;
  std::uint32_t j;
  double w;
};

/// A neighbouring cell in the rotation smoothness term `w |R_c - R_d|_F^2`.
struct Cell_neighbor
{
  std::uint32_t cell;
  double w;
};

/// The energy
///
///     E(q, R) = sum_c sum_{(i,j,w) in cell c} w |(q_i - q_j) - R_c (p_i - p_j)|^2
///             + sum_c sum_{(d,w) in neighbors of c} w |R_c - R_d|_F^2
///
/// over `num_points` points and `num_cells()` rotation cells, stored as compressed runs:
/// the edges of cell `c` are `edges[cell_offsets[c] .. cell_offsets[c+1])`, and its smoothness
/// neighbours `neighbors[neighbor_offsets[c] .. neighbor_offsets[c+1])` (both offset arrays have
/// `num_cells() + 1` entries; `neighbor_offsets` is empty when there is no smoothness term).
///
/// A smoothness neighbour list is one-sided: cell `c` lists the cells whose rotations pull on its own,
/// which is how CGAL's SRE_ARAP defines the term. A symmetric term lists each pair in both cells.
struct Energy_terms
{
  std::size_t num_points = 0;
  std::vector<std::size_t> cell_offsets{0};
  std::vector<Weighted_edge> edges;
  std::vector<std::size_t> neighbor_offsets;
  std::vector<Cell_neighbor> neighbors;

  std::size_t num_cells() const { return cell_offsets.size() - 1; }
  bool has_smoothness() const { return !neighbor_offsets.empty(); }

  /// Closes the current cell: the edges pushed since the last call belong to it.
  void close_cell() { cell_offsets.push_back(edges.size()); }
};

} // namespace ARAP

#endif // ARAP_ENERGY_TERMS_H
