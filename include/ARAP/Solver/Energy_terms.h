// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_ENERGY_TERMS_H
#define ARAP_ENERGY_TERMS_H

/// \file Solver/Energy_terms.h
/// \brief The plain-array description of an ARAP energy that every builder produces and the solver consumes.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace ARAP {

/// \brief One weighted edge of a rotation cell: the term `w |(q_i - q_j) - R_c (p_i - p_j)|^2`.
/// `i` and `j` are dense point indices in `[0, Energy_terms::num_points)`.
struct Weighted_edge
{
  std::uint32_t i; ///< dense index of the first point of the edge
  std::uint32_t j; ///< dense index of the second point of the edge
  double w;        ///< the weight of the term; may be negative (obtuse cotangent weights)
};

/// A neighbouring cell in the rotation smoothness term `w |R_c - R_d|_F^2`.
struct Cell_neighbour
{
  std::uint32_t cell; ///< the neighbouring cell `d`, a cell index in `[0, Energy_terms::num_cells())`
  double w;           ///< the weight `w` of `|R_c - R_d|_F^2`
};

/// \brief A soft positional constraint, the handle term `W |sum_k b_k q_{point_k} - t|^2` of the
/// energy: a point of the mesh (a vertex, a point of a face or of a tetrahedron by its barycentric
/// coordinates) pulled towards a target `t` that `Local_global_solver::set_soft_targets()` gives.
///
/// `W = weight * s`, where `s` is the mean diagonal of the Laplacian of the cell terms over the free
/// points (`Local_global_solver::handle_scale()`): a weight of 1 pulls a point as hard as its cells
/// hold it, whatever the mesh, its size and its resolution. A vertex handle has `b = (1, 0, 0, 0)`, a
/// point of a triangle `b = (b0, b1, b2, 0)`, a point of a tetrahedron four coordinates: a slot whose
/// coordinate is 0 is not read (its point index may be anything in range), so that a constraint on
/// fewer points costs nothing more.
struct Soft_constraint
{
  /// How far from 1 the sum of the barycentric coordinates of a point on a face may be.
  static constexpr double barycentric_tolerance = 1e-9;
  /// The most points one constraint combines: the four corners of a tetrahedron.
  static constexpr int max_points = 4;

  std::uint32_t point[max_points]; ///< dense indices of the points (a vertex: the same index in every slot)
  double b[max_points];            ///< the barycentric coordinates of the handle in them, summing to 1
  double weight;                   ///< the relative weight, positive and finite
};

/// \brief The energy of a deformation as plain arrays: weighted edges per rotation cell, and optional
/// rotation smoothness neighbours.
///
/// The energy is
///
///     E(q, R) = sum_c sum_{(i,j,w) in cell c} w |(q_i - q_j) - R_c (p_i - p_j)|^2
///             + sum_c sum_{(d,w) in neighbours of c} w |R_c - R_d|_F^2
///             + sum_s W_s |sum_k b_sk q_{i_sk} - t_s|^2
///
/// over `num_points` points and `num_cells()` rotation cells, stored as compressed runs:
/// the edges of cell `c` are `edges[cell_offsets[c] .. cell_offsets[c+1])`, and its smoothness
/// neighbours `neighbours[neighbour_offsets[c] .. neighbour_offsets[c+1])` (both offset arrays have
/// `num_cells() + 1` entries; `neighbour_offsets` is empty when there is no smoothness term).
///
/// A smoothness neighbour list is one-sided: cell `c` lists the cells whose rotations pull on its own,
/// which is how CGAL's SRE_ARAP defines the term. The last sum is the handle energy of the
/// `soft_constraints` (`Soft_constraint`), whose targets `t_s` the solver takes apart, so that moving them
/// needs no new factorization. A symmetric term lists each pair in both cells.
///
/// A builder fills it cell by cell: push the cell's edges to `edges`, then call `close_cell()`; for a
/// smoothness term, fill `neighbours` and `neighbour_offsets` the same way (see @ref ARAPEnergyBuilder).
/// `Local_global_solver::factor()` then takes it.
struct Energy_terms
{
  /// Number of points: every `Weighted_edge::i` and `Weighted_edge::j` is below it.
  std::size_t num_points = 0;
  /// Start of the edges of each cell in `edges`, plus the end: `num_cells() + 1` entries, starting at 0.
  std::vector<std::size_t> cell_offsets{0};
  /// The weighted edges of all cells, cell after cell.
  std::vector<Weighted_edge> edges;
  /// \brief Start of the smoothness neighbours of each cell in `neighbours`, plus the end (`num_cells() + 1`
  /// entries, starting at 0); empty when the energy has no smoothness term.
  std::vector<std::size_t> neighbour_offsets;
  /// The smoothness neighbours of all cells, cell after cell.
  std::vector<Cell_neighbour> neighbours;
  /// The soft positional constraints (handle energies); empty for hard constraints only.
  std::vector<Soft_constraint> soft_constraints;

  /// \brief Number of rotation cells, i.e. of cells closed so far.
  /// \return `cell_offsets.size() - 1`.
  std::size_t num_cells() const { return cell_offsets.size() - 1; }
  /// \brief Whether the energy has a rotation smoothness term.
  /// \return `true` if `neighbour_offsets` is not empty.
  bool has_smoothness() const { return !neighbour_offsets.empty(); }

  /// \brief Scales every term of each cell (its weighted edges and its smoothness neighbours) by the
  /// cell's rigidity weight.
  /// \param weights one non-negative finite weight per cell (`num_cells()` entries).
  void scale_cells(const std::vector<double>& weights)
  {
    for(std::size_t c = 0; c + 1 < cell_offsets.size(); ++c)
    {
      for(std::size_t k = cell_offsets[c]; k < cell_offsets[c + 1]; ++k)
        edges[k].w *= weights[c];
      if(has_smoothness())
        for(std::size_t k = neighbour_offsets[c]; k < neighbour_offsets[c + 1]; ++k)
          neighbours[k].w *= weights[c];
    }
  }

  /// Closes the current cell: the edges pushed since the last call belong to it.
  void close_cell() { cell_offsets.push_back(edges.size()); }

  /// \brief Whether the smoothness neighbours have the shape an energy declaring `smooth_rotations`
  /// gives: a run of neighbours per cell (`num_cells() + 1` offsets from 0 to the end) if it is true,
  /// no neighbour and no offset at all if it is false.
  /// \param smooth_rotations the energy tag's declaration.
  /// \return true if they match.
  bool smoothness_matches(bool smooth_rotations) const
  {
    if(!smooth_rotations)
      return neighbour_offsets.empty() && neighbours.empty();
    return neighbour_offsets.size() == cell_offsets.size() && neighbour_offsets.front() == 0 &&
           neighbour_offsets.back() == neighbours.size();
  }
};

/// \brief Checks that the terms a builder made for `EnergyTag` have the smoothness its tag declares
/// (`Energy_terms::smoothness_matches()`), so that a cell builder and its tag cannot disagree.
/// \tparam EnergyTag an energy tag (its `name()` and `smooth_rotations`).
/// \param terms the terms built.
/// \throws std::logic_error naming the energy if they do not match: the builder's error, not the input's.
template <class EnergyTag>
void check_declared_smoothness(const Energy_terms& terms)
{
  if(!terms.smoothness_matches(EnergyTag::smooth_rotations))
    throw std::logic_error(std::string("the cells built for the energy ") + EnergyTag::name() +
                           (EnergyTag::smooth_rotations ? " have no smoothness neighbours for every cell, although its tag declares "
                                                          "smooth_rotations"
                                                        : " have smoothness neighbours, although its tag does not declare "
                                                          "smooth_rotations") +
                           "; fix its cell builder or its tag");
}

} // namespace ARAP

#endif // ARAP_ENERGY_TERMS_H
