// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_LOCAL_STEP_H
#define ARAP_INTERNAL_LOCAL_STEP_H

/// \file Solver/internal/Local_step.h
/// \brief The local step: per cell, the covariance and its closest rotation through the traits,
/// Jacobi (cells independent) or Gauss-Seidel (the sweep of `Sweep_schedule`), in the instruction set
/// the processor has.

#include <ARAP/Solver/Energy_terms.h>
#include <ARAP/Solver/Solver_options.h>
#include <ARAP/Solver/internal/Cell_layout.h>
#include <ARAP/Solver/internal/Instruction_set.h>
#include <ARAP/Solver/internal/Sweep_schedule.h>
#include <ARAP/Solver/internal/parallel.h>

#include <Eigen/Core>
#include <Eigen/StdVector>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <type_traits>
#include <utility>
#include <vector>

namespace ARAP {
namespace internal {

template <class Traits, class = void>
struct Has_warm_start : std::false_type
{};
template <class Traits>
struct Has_warm_start<Traits, std::void_t<decltype(std::declval<const Traits&>().compute_close_rotation_from(
                                std::declval<const Eigen::Matrix3d&>(), std::declval<Eigen::Matrix3d&>()))>>
  : std::true_type
{};

template <class Traits, class = void>
struct Has_batch_warm_start : std::false_type
{};
template <class Traits>
struct Has_batch_warm_start<Traits, std::void_t<decltype(std::declval<const Traits&>().compute_close_rotations_from(
                                      std::size_t(), std::declval<const Eigen::Matrix3d*>(),
                                      std::declval<Eigen::Matrix3d*>()))>> : std::true_type
{};

// Up to this many bytes of fitting covariances, the Gauss-Seidel local step computes them all before
// its sweep; above, each batch computes its own. While they stay in the cache, computing them first
// in parallel, without waits, leaves the sweep (whose threads wait for each other) less to do; once
// they leave it, the extra pass over memory costs more than the sweep saves. A setting for tests,
// which compare the two ways.
inline std::size_t& gauss_seidel_fits_first_bytes()
{
  static std::size_t bytes = std::size_t(32) << 20;
  return bytes;
}

/// S_c = sum w p_ij q_ij^T over the edges of cell c, stored at `at` in `layout` (c itself unless
/// `layout.by_sweep`), through its per-point form; `moving` receives sum w |q_ij|^2 when asked, which
/// needs the edges.
ARAP_FORCE_INLINE Eigen::Matrix3d fitting_covariance(const Energy_terms& terms, const Cell_layout& layout,
                                                     std::size_t at, std::size_t c,
                                                     const std::vector<Eigen::Vector3d>& q, double* moving)
{
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  const Eigen::Vector3d& r = q[layout.reference[at]];
  for(std::size_t k = layout.point_offsets[at]; k < layout.point_offsets[at + 1]; ++k)
    S.noalias() += layout.points[k].rest * (q[layout.points[k].index] - r).transpose();
  if(moving)
  {
    double a = 0;
    for(std::size_t k = terms.cell_offsets[c]; k < terms.cell_offsets[c + 1]; ++k)
    {
      const Weighted_edge& t = terms.edges[k];
      a += t.w * (q[t.i] - q[t.j]).squaredNorm();
    }
    *moving = a;
  }
  return S;
}

/// Arrays `Local_step::run()` needs, kept by the rounds of a run so that they are allocated once (a
/// fresh allocation of tens of megabytes is fresh pages, faulted in every round).
struct Local_step_work
{
  std::vector<Eigen::Matrix3d> fits;
  std::vector<double> moving, per_cell;
};

/// \brief The local step of `Local_global_solver<ClosestRotationTraits>`, with what it keeps from
/// `factor()`: the cells' lists (`Cell_layout`), the Gauss-Seidel sweep and the rest energies.
template <class ClosestRotationTraits>
class Local_step
{
public:
  typedef Eigen::Vector3d Vector3;
  typedef Eigen::Matrix3d Matrix3;
  typedef std::vector<Vector3> Positions;
  typedef std::vector<Matrix3, Eigen::aligned_allocator<Matrix3>> Rotations;

  /// Cells per call of the batched closest rotation.
  static constexpr std::size_t block = 32;

  typedef Local_step_work Work;

  /// What the local step reads of `terms` at the rest positions `rest`, in the layout `options`
  /// asks for (free points numbered by `free_index`, `nf` of them, for the right-hand side's lists).
  void build(const Energy_terms& t, const Positions& rest, const std::vector<std::int64_t>& free_index,
             std::size_t nf, const Solver_options& options)
  {
    m_rest_energy.assign(t.num_cells(), 0.0);
    for(std::size_t c = 0; c < t.num_cells(); ++c)
      for(std::size_t k = t.cell_offsets[c]; k < t.cell_offsets[c + 1]; ++k)
        m_rest_energy[c] += t.edges[k].w * rest_edge(rest, t.edges[k]).squaredNorm();
    build_gauss_seidel_schedule(t, options.threads);
    const bool by_sweep = t.has_smoothness() && options.smooth_update == Smooth_rotation_update::gauss_seidel;
    m_layout.build(t, rest, free_index, nf, by_sweep ? &m_sweep.items() : nullptr);
  }

  /// Cell c's `sum w |p_ij|^2` at the rest positions of `build()`.
  double rest_energy(std::size_t c) const { return m_rest_energy[c]; }

  /// The cells' lists, which the right-hand side and Newton's Hessian read too.
  const Cell_layout& layout() const { return m_layout; }

  /// Every cell's rotation becomes the closest rotation to its covariance
  /// (`Local_global_solver::local_step()`); `fitting`, if not null, receives the fitting energy.
  /// `start`, if not null, holds the rotations the closest-rotation iterations start from; else they
  /// start from `R`, which the smoothness term reads as the neighbours' rotations in any case. An
  /// extrapolated `R` (Anderson's, internal/Anderson.h) is not made of rotations, and an iteration
  /// started from it may settle on a matrix that is not one.
  void run(const Energy_terms& t, const Solver_options& options, const Positions& q, Rotations& R, double* fitting,
           Work& work, const Rotations* start = nullptr) const
  {
    const std::size_t nc = t.num_cells();
    // Every cell's entry is written below.
    work.per_cell.resize(fitting ? nc : 0);
    double* const energies = fitting ? work.per_cell.data() : nullptr;
    const bool sequential = t.has_smoothness() && options.smooth_update == Smooth_rotation_update::gauss_seidel;
#if ARAP_HAS_AVX2_COPY
    const bool avx2 = use_avx2_copy();
#else
    const bool avx2 = false;
#endif
    if(sequential)
    {
      // Gauss-Seidel, CGAL's order: cell c reads the new rotations of its neighbours d < c and the old
      // ones of d > c. m_sweep (build_gauss_seidel_schedule()) orders the cells so that this holds
      // with batches of cells that read none of each other's rotations, which gives what computing
      // them one after the other in cell order gives. The fitting covariances do not depend on the
      // rotations. While they stay in the cache, they are computed first, in parallel without waits,
      // by slot, so that the sweep, whose threads wait for each other, has less to do; larger, the
      // extra pass over memory costs more than that, and each chunk computes its own before waiting.
      const bool fits_first = nc * sizeof(Matrix3) <= gauss_seidel_fits_first_bytes();
      work.fits.resize(fits_first ? nc : 0);
      Matrix3* const fits = fits_first ? work.fits.data() : nullptr;
      work.moving.resize(fits_first && fitting ? nc : 0);
      double* const moving = fits_first && fitting ? work.moving.data() : nullptr;
      if(fits_first)
        parallel_chunks(nc, options.threads, [&](std::size_t begin, std::size_t end) {
          if(avx2)
            sweep_fits_avx2(t, begin, end, q, fits, moving);
          else
            sweep_fits(t, begin, end, q, fits, moving);
        });
      const Matrix3* const from = start ? start->data() : nullptr;
      m_sweep.run(options.threads, [&](std::size_t first, std::size_t end, const auto& wait) {
        if(avx2)
          sweep_chunk_avx2(t, first, end, wait, q, fits, moving, from, R, energies);
        else
          sweep_chunk(t, first, end, wait, q, fits, moving, from, R, energies);
      });
    }
    else
    {
      const Rotations previous = t.has_smoothness() ? R : Rotations();
      const Rotations& neighbours = t.has_smoothness() ? previous : R;
      if(start)
        R = *start;
      parallel_chunks(nc, options.threads, [&](std::size_t begin, std::size_t end) {
        if(avx2)
          independent_cells_avx2(t, begin, end, q, neighbours, R, energies);
        else
          independent_cells(t, begin, end, q, neighbours, R, energies);
      });
    }
    if(fitting)
      *fitting = std::accumulate(work.per_cell.begin(), work.per_cell.end(), 0.0);
  }

private:
  // The order of the Gauss-Seidel sweep: for every cell c and smoothness neighbour d, the lower of
  // the two is updated first (c reads d's new rotation if d < c, its old one if d > c). Both sides
  // count, as a cell may list a neighbour that does not list it back.
  void build_gauss_seidel_schedule(const Energy_terms& t, unsigned threads)
  {
    m_sweep = Sweep_schedule();
    if(!t.has_smoothness())
      return;
    const std::size_t nc = t.num_cells();
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    pairs.reserve(t.neighbours.size());
    for(std::size_t c = 0; c < nc; ++c)
      for(std::size_t k = t.neighbour_offsets[c]; k < t.neighbour_offsets[c + 1]; ++k)
        if(const std::size_t d = t.neighbours[k].cell; d != c)
          pairs.emplace_back(std::uint32_t(std::min(c, d)), std::uint32_t(std::max(c, d)));
    // Windows of about 4096 cells: their rotations and points stay in the second-level cache while a
    // window's levels are swept, and a level holds enough cells to fill the batches.
    const std::size_t window = 4096, chunk = block;
    m_sweep = Sweep_schedule(nc, pairs, window, chunk, threads == 0 ? default_thread_count() : threads);
  }

  // The fitting covariances of the `count` cells at m_sweep's slots from `first` on, into `fits[0..count)`,
  // and their sums w |q_ij|^2 if `moving` is not null.
  ARAP_FORCE_INLINE void sweep_fits_of_chunk(const Energy_terms& t, std::size_t first, std::size_t count,
                                             const Positions& q, Matrix3* fits, double* moving) const
  {
    const std::vector<std::uint32_t>& cells = m_sweep.items();
    for(std::size_t k = 0; k < count; ++k)
    {
      const std::size_t slot = first + k, c = cells[slot];
      fits[k] = fitting_covariance(t, m_layout, m_layout.by_sweep ? slot : c, c, q, moving ? &moving[k] : nullptr);
    }
  }

  // sweep_fits_of_chunk() on the slots [begin, end), by slot.
  ARAP_FORCE_INLINE void sweep_fits(const Energy_terms& t, std::size_t begin, std::size_t end, const Positions& q,
                                    Matrix3* fits, double* moving) const
  {
    sweep_fits_of_chunk(t, begin, end - begin, q, fits + begin, moving ? moving + begin : nullptr);
  }

  // The local step on the chunk [first, end) of m_sweep's slots (1 to `block` cells that read none of
  // each other's rotations), from their fitting covariances `fits` (and `moving`, by slot, as
  // sweep_fits() gives them) or, if `fits` is null, from its own, computed before waiting;
  // `energies`, if not null, receives their fitting energies.
  template <class Wait>
  ARAP_FORCE_INLINE void sweep_chunk(const Energy_terms& t, std::size_t first, std::size_t end, const Wait& wait,
                                     const Positions& q, const Matrix3* fits, const double* moving,
                                     const Matrix3* start, Rotations& R, double* energies) const
  {
    ClosestRotationTraits traits;
    Matrix3 own_fit[block], total[block], rotation[block];
    double own_moving[block];
    // Saying that a chunk holds at most `block` cells lets the compiler see that the rotation call
    // reads only what was written.
    const std::size_t count = std::min(block, end - first);
    if(count == 0)
      return;
    const std::vector<std::uint32_t>& cells = m_sweep.items();
    const Matrix3* fit = fits ? fits + first : own_fit;
    const double* fit_moving = moving ? moving + first : own_moving;
    if(!fits)
      sweep_fits_of_chunk(t, first, count, q, own_fit, energies ? own_moving : nullptr);
    wait();
    for(std::size_t k = 0; k < count; ++k)
    {
      const std::size_t c = cells[first + k];
      total[k] = fit[k] + smoothness_covariance(t, c, R);
      rotation[k] = start ? start[c] : R[c];
    }
    update_rotations(traits, count, total, rotation);
    for(std::size_t k = 0; k < count; ++k)
    {
      const std::size_t c = cells[first + k];
      R[c] = rotation[k];
      if(energies)
        energies[c] = fit_moving[k] + m_rest_energy[c] - 2.0 * (rotation[k] * fit[k]).trace();
    }
  }

  // The local step on the cells stored at [begin, end) when no cell reads another's new rotation
  // (Jacobi, or no smoothness term), `neighbours` holding the rotations the smoothness term reads.
  // The cells go in the order their data is stored in (Cell_layout); the order does not change the
  // result. Covariances of a block of cells, then their rotations in one call.
  ARAP_FORCE_INLINE void independent_cells(const Energy_terms& t, std::size_t begin, std::size_t end,
                                           const Positions& q, const Rotations& neighbours, Rotations& R,
                                           double* energies) const
  {
    const bool by_sweep = m_layout.by_sweep;
    ClosestRotationTraits traits;
    Matrix3 fit[block], total[block], rotation[block];
    double moving[block];
    const Matrix3* covariance = t.has_smoothness() ? total : fit;
    for(std::size_t first = begin; first < end; first += block)
    {
      const std::size_t count = std::min(block, end - first);
      for(std::size_t k = 0; k < count; ++k)
      {
        const std::size_t c = by_sweep ? m_sweep.items()[first + k] : first + k;
        fit[k] = fitting_covariance(t, m_layout, first + k, c, q, energies ? &moving[k] : nullptr);
        if(t.has_smoothness())
          total[k] = fit[k] + smoothness_covariance(t, c, neighbours);
        if(by_sweep)
          rotation[k] = R[c];
      }
      update_rotations(traits, count, covariance, by_sweep ? rotation : &R[first]);
      for(std::size_t k = 0; k < count; ++k)
      {
        const std::size_t c = by_sweep ? m_sweep.items()[first + k] : first + k;
        if(by_sweep)
          R[c] = rotation[k];
        if(energies)
          energies[c] = moving[k] + m_rest_energy[c] - 2.0 * (R[c] * fit[k]).trace();
      }
    }
  }

  // sweep_fits(), sweep_chunk() and independent_cells() compiled for AVX2 with FMA
  // (internal/Instruction_set.h); where there is no such copy, the same code again, never called.
  ARAP_TARGET_AVX2 void sweep_fits_avx2(const Energy_terms& t, std::size_t begin, std::size_t end, const Positions& q,
                                        Matrix3* fits, double* moving) const
  { sweep_fits(t, begin, end, q, fits, moving); }

  template <class Wait>
  ARAP_TARGET_AVX2 void sweep_chunk_avx2(const Energy_terms& t, std::size_t first, std::size_t end, const Wait& wait,
                                         const Positions& q, const Matrix3* fits, const double* moving,
                                         const Matrix3* start, Rotations& R, double* energies) const
  { sweep_chunk(t, first, end, wait, q, fits, moving, start, R, energies); }

  ARAP_TARGET_AVX2 void independent_cells_avx2(const Energy_terms& t, std::size_t begin, std::size_t end,
                                               const Positions& q, const Rotations& neighbours, Rotations& R,
                                               double* energies) const
  { independent_cells(t, begin, end, q, neighbours, R, energies); }

  // The smoothness term's share of the covariance: sum w_cd R_d^T.
  ARAP_FORCE_INLINE static Matrix3 smoothness_covariance(const Energy_terms& t, std::size_t c,
                                                         const Rotations& neighbours)
  {
    Matrix3 S = Matrix3::Zero();
    for(std::size_t k = t.neighbour_offsets[c]; k < t.neighbour_offsets[c + 1]; ++k)
      S.noalias() += t.neighbours[k].w * neighbours[t.neighbours[k].cell].transpose();
    return S;
  }

  // Traits that can start from the previous rotation (ours) do; CGAL's models compute from scratch.
  static void update_rotation(ClosestRotationTraits& traits, const Matrix3& S, Matrix3& R)
  {
    if constexpr(Has_warm_start<ClosestRotationTraits>::value)
      traits.compute_close_rotation_from(S, R);
    else
      R = closest_rotation(traits, S);
  }

  // update_rotation() on `count` cells; traits that can do several at once (ours) do.
  ARAP_FORCE_INLINE static void update_rotations(ClosestRotationTraits& traits, std::size_t count, const Matrix3* S,
                                                Matrix3* R)
  {
    if constexpr(Has_batch_warm_start<ClosestRotationTraits>::value)
      traits.compute_close_rotations_from(count, S, R);
    else
      for(std::size_t k = 0; k < count; ++k)
        update_rotation(traits, S[k], R[k]);
  }

  static Matrix3 closest_rotation(ClosestRotationTraits& traits, const Matrix3& S)
  {
    Matrix3 R;
    if constexpr(std::is_same<typename ClosestRotationTraits::Matrix, Matrix3>::value)
      traits.compute_close_rotation(S, R);
    else
    {
      // The concept gives no element access: build the matrix from rank-one updates e_k s_k^T and read
      // its columns back as products with the unit vectors.
      typename ClosestRotationTraits::Matrix m = traits.zero_matrix(), r = traits.identity_matrix();
      for(int k = 0; k < 3; ++k)
        traits.add_scalar_t_vector_t_vector_transpose(m, 1.0, traits.vector(k == 0, k == 1, k == 2),
                                                      traits.vector(S(k, 0), S(k, 1), S(k, 2)));
      traits.compute_close_rotation(m, r);
      for(int k = 0; k < 3; ++k)
      {
        typename ClosestRotationTraits::Vector col = traits.vector(0, 0, 0);
        traits.add__scalar_t_matrix_p_scalar_t_matrix__t_vector(col, 1.0, r, 0.0, r, traits.vector(k == 0, k == 1, k == 2));
        for(int i = 0; i < 3; ++i)
          R(i, k) = traits.vector_coordinate(col, i);
      }
    }
    return R;
  }

  Sweep_schedule m_sweep; // the Gauss-Seidel order (smoothness terms only)
  std::vector<double> m_rest_energy; // per cell, sum w |p_ij|^2
  Cell_layout m_layout;
};

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_LOCAL_STEP_H
