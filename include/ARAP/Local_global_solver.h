// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_LOCAL_GLOBAL_SOLVER_H
#define ARAP_LOCAL_GLOBAL_SOLVER_H

/// \file Local_global_solver.h
/// \brief The mesh-agnostic alternating solver: it sees `Energy_terms` and dense arrays, never a mesh.

#include <ARAP/Closest_rotation_traits_3.h>
#include <ARAP/Deformation_status.h>
#include <ARAP/Energy_terms.h>
#include <ARAP/Solver_options.h>
#include <ARAP/internal/Block_hessian.h>
#include <ARAP/internal/Instruction_set.h>
#include <ARAP/internal/Spd_factorization.h>
#include <ARAP/internal/Sweep_schedule.h>
#include <ARAP/internal/parallel.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <string>
#include <type_traits>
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
// its sweep; above, each batch computes its own. Measured on 2 cores: first was faster with 24 MB of
// them (337k cells, 0.076 -> 0.072 s per iteration) and slower with 97 MB (1.35M cells, 0.32 -> 0.38
// s), where the extra pass over memory costs more than the sweep saves. A setting for tests, which
// compare the two ways.
inline std::size_t& gauss_seidel_fits_first_bytes()
{
  static std::size_t bytes = std::size_t(32) << 20;
  return bytes;
}

} // namespace internal

/// \ingroup PkgARAPRef
/// \brief Alternating minimisation of an `Energy_terms` energy.
///
/// The fronts (`Surface_deformation_3`, `Volume_deformation_3`) own one and expose it, read-only, as
/// `solver()`; use it directly to minimise an energy of your own builder (@ref ARAPEnergyBuilder).
///
/// `factor()` takes the terms, the rest positions `p` (one per point) and which points are free; it
/// assembles the weighted Laplacian restricted to the free points and factors it once (SPD Cholesky
/// with AMD ordering; sparse LU if the matrix is not positive definite, as negative cotangent weights can
/// make it). `run()` then alternates, from the current positions `q` (constrained points hold their
/// targets) and rotations `R` (one per cell):
///
/// - global step: solve `L q_free = b(R)` for the three coordinates;
/// - local step: per cell, `R_c` = closest rotation to `S_c = sum w (p_i - p_j)(q_i - q_j)^T`
///   (plus `sum w_cd R_d^T` for the smoothness term);
///
/// and stops as `CGAL::Surface_mesh_deformation::deform(iterations, tolerance)` does.
///
/// \tparam ClosestRotationTraits a model of CGAL's `DeformationClosestRotationTraits_3`.
template <class ClosestRotationTraits = Closest_rotation_traits_3>
class Local_global_solver
{
public:
  typedef Eigen::Vector3d Vector3;                                           ///< a point or an edge vector
  typedef Eigen::Matrix3d Matrix3;                                           ///< a rotation
  typedef std::vector<Vector3> Positions;                                    ///< one position per point
  typedef std::vector<Matrix3, Eigen::aligned_allocator<Matrix3>> Rotations; ///< one rotation per cell
  /// \brief Called by `run()` after each round with its number (from 1) and the full energy
  /// (`energy()`: fitting plus smoothness) after it.
  ///
  /// A callback makes every round compute that energy, so the value it receives is always computed,
  /// never a placeholder.
  typedef std::function<void(unsigned iteration, double energy)> Progress;

  /// \brief A solver with the given options; `factor()` must be called before `run()`.
  /// \param options the options, kept and changeable through `options()`.
  explicit Local_global_solver(Solver_options options = Solver_options()) : m_options(options) {}

  /// \brief The options, to change.
  ///
  /// They may change between runs without a new `factor()`, except `Solver_options::negative_weights`,
  /// which only the next `factor()` reads.
  /// \return a reference to the solver's options.
  Solver_options& options() { return m_options; }
  /// \brief The options.
  /// \return the solver's options.
  const Solver_options& options() const { return m_options; }

  /// \brief Whether the last `factor()` succeeded, so that `run()` may be called.
  /// \return true after a successful `factor()`; false before any, or after a failed one.
  bool is_factored() const { return m_factored; }
  /// \brief Number of free points (unknowns) of the last `factor()`.
  /// \return the number of points `factor()` was told are free.
  std::size_t num_free() const { return m_free_points.size(); }
  /// \brief Which factorization `factor()` ended up with, e.g. for a report.
  ///
  /// It describes the last `factor()` that reached the factorization: a `factor()` that fails with
  /// `Deformation_status::unconstrained_region` leaves it as it was.
  /// \return a Cholesky ("cholmod-amd-up-looking": CHOLMOD's AMD ordering and our parallel up-looking
  /// factorization, for surface meshes up to a few hundred thousand vertices; "cholmod-supernodal",
  /// for larger ones and for dense factors such as tetrahedral meshes; "eigen-simplicial-llt" in
  /// builds without CHOLMOD), or "eigen-sparse-lu" when the matrix
  /// was not positive definite.
  const char* factorization() const
  {
    if(m_use_lu)
      return "eigen-sparse-lu";
    return m_llt ? m_llt->name() : internal::Spd_factorization::default_name();
  }
  /// \brief Whether the last `factor()` fell back to sparse LU.
  ///
  /// As `factorization()`, a `factor()` that fails with `Deformation_status::unconstrained_region`
  /// leaves it as it was.
  /// \return true if the Cholesky factorization found the reduced Laplacian not positive definite
  /// (negative weights can make it so), so that sparse LU replaced it; false otherwise.
  bool fell_back_to_lu() const { return m_use_lu; }
  /// \brief The negative term weights the last `factor()` found, and how many it clamped.
  /// \return the counts of the last `factor()`, also when it failed.
  const Weight_summary& weights() const { return m_weights; }

  /// \brief Assembles the weighted Laplacian of `terms` restricted to the free points, and factors it.
  ///
  /// Call it once per region and constraint set; `run()` then reuses the factorization for any
  /// targets. Negative term weights are counted in `weights()` and, with
  /// `Negative_weights::clamp` in `options()`, set to 0 first. The factorization is Cholesky, or sparse
  /// LU if the matrix is not positive definite (`fell_back_to_lu()`).
  /// \param terms the energy; the solver keeps it.
  /// \param rest the rest positions `p`, one per point (`terms.num_points` entries).
  /// \param is_free per point (`terms.num_points` entries), non-zero for an unknown, 0 for a point
  /// whose position `run()` reads from `q` (a constraint).
  /// \return success, or the failure: `Deformation_status::unconstrained_region` (with `index` one of
  /// its points) if a set of free points connected by edges of non-zero weight reaches no constrained
  /// point, `Deformation_status::factorization_failed` if sparse LU fails too. `is_factored()` is
  /// false after a failure.
  Deformation_report factor(Energy_terms terms, const Positions& rest, const std::vector<char>& is_free)
  {
    m_factored = false;
    m_rows.reset();
    m_terms = std::move(terms);
    m_weights = Weight_summary();
    m_weights.terms = m_terms.edges.size();
    for(Weighted_edge& e : m_terms.edges)
      if(e.w < 0)
      {
        ++m_weights.negative;
        m_weights.most_negative = std::min(m_weights.most_negative, e.w);
        if(m_options.negative_weights == Negative_weights::clamp)
        {
          e.w = 0;
          ++m_weights.clamped;
        }
      }
    const Energy_terms& t = m_terms;
    const std::size_t n = t.num_points;

    m_free_index.assign(n, -1);
    m_free_points.clear();
    for(std::size_t i = 0; i < n; ++i)
      if(is_free[i])
      {
        m_free_index[i] = static_cast<std::int64_t>(m_free_points.size());
        m_free_points.push_back(static_cast<std::uint32_t>(i));
      }

    // The rest positions, not the rest edges: three times fewer to store (a spokes-and-rims cell has
    // 18 terms over 7 points), and the same differences when they are taken.
    m_rest = rest;

    if(Deformation_report r = check_constrained(); !r)
      return r;

    // What the local step and the right-hand side read does not depend on the factorization: it is
    // built on another thread beside the factorization's sequential part (while the rest of the
    // factorization has both threads).
    const std::function<void()> beside = [&] {
      m_rest_energy.assign(t.num_cells(), 0.0);
      for(std::size_t c = 0; c < t.num_cells(); ++c)
        for(std::size_t k = t.cell_offsets[c]; k < t.cell_offsets[c + 1]; ++k)
          m_rest_energy[c] += t.edges[k].w * rest_edge(t.edges[k]).squaredNorm();
      build_gauss_seidel_schedule();
      build_gathers();
      prepare_scratch(rest.size());
    };
    const Deformation_report factored = assemble_and_factor(beside);
    if(!factored)
      return factored;
    m_factored = true;
    return Deformation_report::ok();
  }

  /// \brief One global step: the free entries of `q` are replaced by the solution for the rotations `R`.
  ///
  /// `run()` alternates it with `local_step()`; call it directly to drive the iteration yourself.
  /// \param q the positions, one per point: the constrained entries are read, the free ones replaced.
  /// \param R the rotations, one per cell.
  /// \return true on success (also when there is no free point); false, leaving `q` as it was, if the
  /// solve produced a non-finite value.
  /// \pre `is_factored()`.
  bool global_step(Positions& q, const Rotations& R) const
  {
    std::vector<internal::Padded_row3> work;
    return solve_positions(q, R, work);
  }

  /// \brief One local step: every cell's rotation becomes the closest rotation to its covariance.
  ///
  /// With a smoothness term the covariance includes the neighbours' rotations, read as
  /// `Solver_options::smooth_update` says.
  /// \param q the positions, one per point.
  /// \param R the rotations, one per cell: read (as the neighbours of the smoothness term, and as the
  /// starting point of traits with `compute_close_rotation_from()`, such as `Closest_rotation_traits_3`)
  /// and replaced.
  void local_step(const Positions& q, Rotations& R) const { local_step(q, R, nullptr); }

  /// \brief A local step that also returns, through `fitting`, the fitting energy of `q` with the new
  /// rotations, at no extra pass over the edges.
  ///
  /// Per cell, sum w |q_ij - R p_ij|^2 = sum w |q_ij|^2 + sum w |p_ij|^2 - 2 trace(R S). The
  /// cancellation costs digits when the energy is tiny against the edge lengths, so the CGAL-equal
  /// stopping rule keeps `fitting_energy()`.
  /// \param q the positions, one per point.
  /// \param R the rotations, one per cell, read and replaced as by `local_step(q, R)`.
  /// \param fitting if not null, receives the fitting energy of `q` with the new rotations; null makes
  /// it `local_step(q, R)`.
  void local_step(const Positions& q, Rotations& R, double* fitting) const
  {
    Local_step_work work;
    local_step(q, R, fitting, work);
  }

  /// \brief The fitting part `sum_c sum w |(q_i - q_j) - R_c (p_i - p_j)|^2`: what CGAL's stopping rule uses.
  /// \param q the positions, one per point.
  /// \param R the rotations, one per cell.
  /// \return the fitting energy, summed in cell order (the same whatever the number of threads).
  double fitting_energy(const Positions& q, const Rotations& R) const
  {
    return sum_per_cell([&](std::size_t c) {
      double e = 0;
      for(std::size_t k = m_terms.cell_offsets[c]; k < m_terms.cell_offsets[c + 1]; ++k)
      {
        const Weighted_edge& t = m_terms.edges[k];
        e += t.w * ((q[t.i] - q[t.j]) - R[c] * rest_edge(t)).squaredNorm();
      }
      return e;
    });
  }

  /// \brief The smoothness part `sum_c sum w_cd |R_c - R_d|_F^2`.
  /// \param R the rotations, one per cell.
  /// \return the smoothness energy, summed in cell order; 0 without a smoothness term.
  double smoothness_energy(const Rotations& R) const
  {
    if(!m_terms.has_smoothness())
      return 0;
    return sum_per_cell([&](std::size_t c) {
      double e = 0;
      for(std::size_t k = m_terms.neighbor_offsets[c]; k < m_terms.neighbor_offsets[c + 1]; ++k)
        e += m_terms.neighbors[k].w * (R[c] - R[m_terms.neighbors[k].cell]).squaredNorm();
      return e;
    });
  }

  /// \brief The full energy of `Energy_terms`: `fitting_energy(q, R) + smoothness_energy(R)`.
  ///
  /// It is what `Run_report::energy_trace` records and a `Progress` callback receives (with Anderson
  /// acceleration their fitting part comes from `local_step(q, R, fitting)`'s formula).
  /// \param q the positions, one per point.
  /// \param R the rotations, one per cell.
  /// \return the energy.
  double energy(const Positions& q, const Rotations& R) const { return fitting_energy(q, R) + smoothness_energy(R); }

  /// \brief Up to `iterations` rounds of global then local step, from `q` and `R`, with CGAL's stopping
  /// rule: after each round but the first and the last, stop when the relative change of the energy is
  /// below `tolerance`.
  ///
  /// This is the deformation itself; the fronts' `deform()` calls it. With `Acceleration::anderson` in
  /// `options()`, more than one round and at least one free point, it is `run_anderson()`; with
  /// `Acceleration::lbfgs` or `Acceleration::newton`, `run_lbfgs()` or `run_newton()`
  /// (`run_anderson()` for energies with a smoothness term); otherwise the
  /// rounds are plain, and the energy of the rule is the fitting energy when smooth rotations are
  /// updated Gauss-Seidel (as CGAL), the full energy otherwise. A plain round computes the energy only
  /// when the rule, `record_trace` or `progress` needs it (no energy is computed when `tolerance <= 0`,
  /// `record_trace` is false and `progress` is empty).
  /// \param q the positions, one per point, the constrained ones at their targets; on success, the
  /// positions after the last round.
  /// \param R the rotations, one per cell, from which the first global step starts; on success, those
  /// after the last round.
  /// \param iterations the maximum number of rounds; 0 leaves `q` and `R` as they are.
  /// \param tolerance the relative energy change below which the rounds stop; 0 (or less) runs every round.
  /// \param record_trace whether to record the full energy after every round in `Run_report::energy_trace`.
  /// \param progress if not empty, called after every round (see `Progress`).
  /// \return the number of rounds run, whether the rule stopped them, the Anderson fallbacks, the trace
  /// if asked, and the status: `Deformation_status::non_finite_result` if a global step produced a
  /// non-finite position, in which case `q` and `R` are left as they were.
  /// \pre `is_factored()`; `q` has `num_points` entries and `R` has `num_cells()` entries of the
  /// factored terms.
  Run_report run(Positions& q, Rotations& R, unsigned iterations, double tolerance, bool record_trace = false,
                 const Progress& progress = Progress()) const
  {
    if(m_options.acceleration != Acceleration::none && iterations > 1 && !m_free_points.empty())
    {
      if(m_options.acceleration == Acceleration::lbfgs && !m_terms.has_smoothness())
        return run_lbfgs(q, R, iterations, tolerance, record_trace, progress);
      if(m_options.acceleration == Acceleration::newton && !m_terms.has_smoothness())
        return run_newton(q, R, iterations, tolerance, record_trace, progress);
      return run_anderson(q, R, iterations, tolerance, record_trace, progress);
    }
    Run_report report;
    const Scratch_lease scratch(*this, q, R);
    Positions& work_q = scratch->q;
    Rotations& work_R = scratch->R;
    std::vector<internal::Padded_row3>& work = scratch->solve;
    Local_step_work& local_work = scratch->local;
    const bool cgal_rule = m_options.smooth_update == Smooth_rotation_update::gauss_seidel;
    double energy_this = 0, energy_last = 0;
    for(unsigned ite = 0; ite < iterations; ++ite)
    {
      if(!solve_positions(work_q, work_R, work))
      {
        report.status = Deformation_report::failure(Deformation_status::non_finite_result,
                                                    "the linear solve produced a non-finite position at iteration " +
                                                      std::to_string(ite + 1) + "; the input was left unchanged");
        return report;
      }
      local_step(work_q, work_R, nullptr, local_work);
      report.iterations = ite + 1;

      double fitting = std::numeric_limits<double>::quiet_NaN();
      double full = fitting;
      const bool rule = tolerance > 0.0 && (ite + 1) < iterations;
      if(rule || record_trace || progress)
      {
        fitting = fitting_energy(work_q, work_R);
        full = fitting + smoothness_energy(work_R);
      }
      if(record_trace)
        report.energy_trace.push_back(full);
      if(progress)
        progress(ite + 1, full);
      if(rule)
      {
        energy_last = energy_this;
        energy_this = cgal_rule ? fitting : full;
        if(ite != 0 && std::abs((energy_last - energy_this) / energy_this) < tolerance)
        {
          report.converged = true;
          break;
        }
      }
    }
    q.swap(work_q);
    R.swap(work_R);
    return report;
  }

  /// \brief Anderson-accelerated rounds (Peng et al. 2018, "Anderson Acceleration for Geometry Optimization
  /// and Physics Simulation"): what `run()` does with `Acceleration::anderson`.
  ///
  /// The fixed-point map is G(x) = global step with the rotations of x; each
  /// round extrapolates from the last `anderson_depth` rounds, and the extrapolated positions are kept
  /// only if their energy (after their local step) does not exceed the last accepted energy; otherwise
  /// the round falls back to the plain step, which is kept whatever its energy, and the history
  /// restarts. The accepted energies therefore never rise when the plain steps' do not: when the
  /// Laplacian is positive definite (no `fell_back_to_lu()`) and the energy has no smoothness term,
  /// the global and the local step are exact minimisations. The first round is a plain one. The
  /// stopping rule is CGAL's, on the full energy, which every round computes.
  ///
  /// `run()` calls it only for more than one round and at least one free point; called directly it
  /// always runs the first round, even for `iterations` 0.
  /// \param q the positions, one per point, the constrained ones at their targets; on success, the
  /// positions after the last round.
  /// \param R the rotations, one per cell, from which the first global step starts; on success, those
  /// after the last round.
  /// \param iterations the maximum number of rounds.
  /// \param tolerance the relative energy change below which the rounds stop; 0 (or less) runs every round.
  /// \param record_trace whether to record the full energy after every round in `Run_report::energy_trace`.
  /// \param progress if not empty, called after every round (see `Progress`).
  /// \return as `run()`; `Run_report::fallbacks` counts the rounds whose extrapolation was rejected.
  /// \pre as `run()`.
  Run_report run_anderson(Positions& q, Rotations& R, unsigned iterations, double tolerance, bool record_trace,
                          const Progress& progress) const
  {
    Run_report report;
    const Scratch_lease scratch(*this, q, R);
    Positions& work_q = scratch->q;
    Rotations& work_R = scratch->R;
    std::vector<internal::Padded_row3>& work = scratch->solve;
    Local_step_work& local_work = scratch->local;
    auto fail = [&](unsigned ite) { return failed_solve(report, ite); };
    auto record = [&](unsigned ite, double e) { record_round(report, ite, e, record_trace, progress); };

    // A plain first round: the rotations then belong to the positions.
    if(!solve_positions(work_q, work_R, work))
      return fail(1);
    double fitting = 0;
    local_step(work_q, work_R, &fitting, local_work);
    double energy_accepted = fitting + smoothness_energy(work_R);
    record(1, energy_accepted);

    const std::size_t nf = m_free_points.size(), dim = 3 * nf;
    const Eigen::Index depth = Eigen::Index((std::max)(1u, m_options.anderson_depth));
    auto scatter = [&](const Eigen::VectorXd& x, Positions& p) { scatter_free(x, p); };

    Eigen::MatrixXd& dF = scratch->history_a;
    Eigen::MatrixXd& dG = scratch->history_b;
    dF.resize(Eigen::Index(dim), depth);
    dG.resize(Eigen::Index(dim), depth);
    Eigen::Index stored = 0, next_column = 0;
    Eigen::VectorXd &x = scratch->x, &g = scratch->g, &f = scratch->f, &f_prev = scratch->f_prev,
                    &g_prev = scratch->g_prev, &x_next = scratch->x_next;
    gather_free(work_q, x);
    bool have_prev = false;
    Positions& candidate_q = scratch->candidate_q;
    Rotations& candidate_R = scratch->candidate_R;
    candidate_R = work_R;
    for(unsigned ite = 1; ite < iterations; ++ite)
    {
      candidate_q = work_q;
      if(!solve_positions(candidate_q, work_R, work))
        return fail(ite + 1);
      gather_free(candidate_q, g);
      f = g - x;
      if(have_prev)
      {
        dF.col(next_column) = f - f_prev;
        dG.col(next_column) = g - g_prev;
        next_column = (next_column + 1) % depth;
        stored = (std::min)(stored + 1, depth);
      }
      f_prev = f;
      g_prev = g;
      have_prev = true;

      x_next = g;
      if(stored > 0)
      {
        const auto F = dF.leftCols(stored);
        Eigen::MatrixXd normal = F.transpose() * F;
        // A relative Tikhonov term keeps the tiny least-squares problem solvable when columns align.
        normal.diagonal().array() += 1e-10 * (normal.trace() / double(stored) + 1e-300);
        const Eigen::VectorXd gamma = normal.ldlt().solve(F.transpose() * f);
        if(gamma.allFinite())
          x_next = g - dG.leftCols(stored) * gamma;
      }
      scatter(x_next, candidate_q);
      candidate_R = work_R;
      local_step(candidate_q, candidate_R, &fitting, local_work);
      double energy_next = fitting + smoothness_energy(candidate_R);
      if(stored > 0 && !(energy_next <= energy_accepted))
      {
        // The extrapolation raised the energy: take the plain step instead and forget the history.
        x_next = g;
        scatter(g, candidate_q);
        candidate_R = work_R;
        local_step(candidate_q, candidate_R, &fitting, local_work);
        energy_next = fitting + smoothness_energy(candidate_R);
        stored = 0;
        next_column = 0;
        have_prev = false;
        ++report.fallbacks;
      }
      x.swap(x_next);
      work_q.swap(candidate_q);
      work_R.swap(candidate_R);
      record(ite + 1, energy_next);
      const double energy_last = energy_accepted;
      energy_accepted = energy_next;
      if(tolerance > 0.0 && (ite + 1) < iterations &&
         std::abs((energy_last - energy_accepted) / energy_accepted) < tolerance)
      {
        report.converged = true;
        break;
      }
    }
    q.swap(work_q);
    R.swap(work_R);
    return report;
  }

  /// \brief L-BFGS rounds on the energy with the rotations minimised out: what `run()` does with
  /// `Acceleration::lbfgs` for energies without a smoothness term.
  ///
  /// With the rotations at their closest, E(x) = min_R E(x, R) has the gradient 2 (L x - b(R(x))) in
  /// the free positions x (the rotations' own derivative vanishes at their minimum), and a plain
  /// round is the step -L^-1 (L x - b): preconditioned gradient descent. Each round here takes the
  /// L-BFGS direction of the last `lbfgs_depth` steps with L as the initial Hessian (one solve with
  /// the factorization, as a plain round), halves the step until the energy falls by the Armijo
  /// amount, and falls back to the plain step, which always does, when ten halvings do not (or the
  /// direction does not descend); the history then restarts. The energies therefore never rise when
  /// the Laplacian is positive definite. The first round is a plain one; the stopping rule is
  /// CGAL's, on the energy, which every round computes. The Laplacian's rows, which the gradient
  /// needs, are built at the first call after each `factor()` and kept.
  ///
  /// `run()` calls it only for more than one round, at least one free point and no smoothness term;
  /// called directly it always runs the first round, even for `iterations` 0.
  /// \param q the positions, one per point, the constrained ones at their targets; on success, the
  /// positions after the last round.
  /// \param R the rotations, one per cell, from which the first global step starts; on success, those
  /// after the last round.
  /// \param iterations the maximum number of rounds.
  /// \param tolerance the relative energy change below which the rounds stop; 0 (or less) runs every round.
  /// \param record_trace whether to record the energy after every round in `Run_report::energy_trace`.
  /// \param progress if not empty, called after every round (see `Progress`).
  /// \return as `run()`; `Run_report::fallbacks` counts the rounds that took the plain step.
  /// \pre as `run()`, and the terms have no smoothness term.
  Run_report run_lbfgs(Positions& q, Rotations& R, unsigned iterations, double tolerance, bool record_trace,
                       const Progress& progress) const
  {
    return run_quasi_newton(q, R, iterations, tolerance, record_trace, progress, false);
  }

  /// \brief L-BFGS rounds that turn into Newton rounds once the energy's Hessian is positive definite:
  /// what `run()` does with `Acceleration::newton` for energies without a smoothness term.
  ///
  /// Per cell, min_R -2 trace(R S) = -2 (s_1 + s_2 + s_3) with the singular values s of the
  /// covariance S (the last one negative when det S < 0), whose second derivative along dS is
  /// sum_{i<j} (u_i^T dS v_j - u_j^T dS v_i)^2 / (s_i + s_j). The Hessian of E(x) (`run_lbfgs()`) is
  /// therefore 2 (L - N), N a sum of three rank-one terms per cell (a pair with s_i + s_j <= 0 is
  /// left out). Far from the minimum L - N is indefinite (compressed cells curve down), so the rounds
  /// start as `run_lbfgs()`'s. When a round lowers the energy by less than 1e-4 of it, the next one
  /// factors L - N; if it is positive definite and its step, halved until the energy falls by the
  /// Armijo amount (at most ten times), descends, that round is a Newton round, and the next one tries
  /// again. Otherwise the round is an L-BFGS one, and the next try waits twice as
  /// many rounds as the last (16 at first). A Newton round factors a matrix of 3x3 blocks over the
  /// free points, two of them coupled when a cell holds both: several times a plain round's
  /// factorization, once per round, in exchange for quadratic convergence near the minimum. The
  /// sparsity is analysed once per call, at the first try. The energies never rise when the
  /// Laplacian is positive definite.
  ///
  /// `run()` calls it only for more than one round, at least one free point and no smoothness term;
  /// called directly it always runs the first round, even for `iterations` 0.
  /// \param q the positions, one per point, the constrained ones at their targets; on success, the
  /// positions after the last round.
  /// \param R the rotations, one per cell, from which the first global step starts; on success, those
  /// after the last round.
  /// \param iterations the maximum number of rounds.
  /// \param tolerance the relative energy change below which the rounds stop; 0 (or less) runs every round.
  /// \param record_trace whether to record the energy after every round in `Run_report::energy_trace`.
  /// \param progress if not empty, called after every round (see `Progress`).
  /// \return as `run()`; `Run_report::newton_rounds` counts the Newton rounds, `Run_report::fallbacks`
  /// the L-BFGS rounds that took the plain step.
  /// \pre as `run()`, and the terms have no smoothness term.
  Run_report run_newton(Positions& q, Rotations& R, unsigned iterations, double tolerance, bool record_trace,
                        const Progress& progress) const
  {
    return run_quasi_newton(q, R, iterations, tolerance, record_trace, progress, true);
  }

private:
  // run_lbfgs() and, with `newton`, run_newton().
  Run_report run_quasi_newton(Positions& q, Rotations& R, unsigned iterations, double tolerance, bool record_trace,
                              const Progress& progress, bool newton) const
  {
    Run_report report;
    const Scratch_lease scratch(*this, q, R);
    Positions& work_q = scratch->q;
    Rotations& work_R = scratch->R;
    std::vector<internal::Padded_row3>& work = scratch->solve;
    Local_step_work& local_work = scratch->local;
    if(!solve_positions(work_q, work_R, work))
      return failed_solve(report, 1);
    double energy = 0;
    local_step(work_q, work_R, &energy, local_work);
    record_round(report, 1, energy, record_trace, progress);

    const Free_rows& rows = laplacian_rows();
    const Eigen::Index depth = Eigen::Index((std::max)(1u, m_options.lbfgs_depth));
    const Eigen::Index dim = Eigen::Index(3 * m_free_points.size());
    Eigen::MatrixXd& steps = scratch->history_a; // s_k = x_k+1 - x_k
    Eigen::MatrixXd& changes = scratch->history_b; // y_k = grad_k+1 - grad_k
    steps.resize(dim, depth);
    changes.resize(dim, depth);
    Eigen::VectorXd rho(depth), alpha(depth);
    Eigen::Index stored = 0, newest = -1;
    Eigen::VectorXd x = gather_free(work_q), g = half_gradient(rows, work_q, work_R);
    Positions& candidate_q = scratch->candidate_q;
    Rotations& candidate_R = scratch->candidate_R;
    candidate_q = work_q;
    candidate_R = work_R;
    double energy_next = energy;
    // Tries `d` from x, halving it until the energy falls by the Armijo amount; `slope` is 2 g.d.
    auto line_search = [&](const Eigen::VectorXd& d, double slope) {
      if(!d.allFinite() || !(slope < 0))
        return false;
      for(double t = 1.0; t > 1e-3; t *= 0.5)
      {
        scatter_free(x + t * d, candidate_q);
        candidate_R = work_R;
        local_step(candidate_q, candidate_R, &energy_next, local_work);
        if(energy_next <= energy + 1e-4 * t * slope)
          return true;
      }
      return false;
    };

    std::unique_ptr<internal::Block_hessian> hessian;
    bool newton_now = false;
    unsigned wait = 0, backoff = 16;
    for(unsigned ite = 1; ite < iterations; ++ite)
    {
      bool accepted = false;
      if(newton && newton_now && wait == 0)
      {
        if(!hessian)
          hessian = newton_pattern();
        fill_hessian(*hessian, rows, work_q);
        if(hessian->factorize())
        {
          Eigen::VectorXd d = -g;
          hessian->solve(d);
          accepted = line_search(d, 2.0 * g.dot(d));
        }
        if(accepted)
          ++report.newton_rounds;
        else
        {
          wait = backoff;
          backoff *= 2;
        }
      }
      const bool newton_round = accepted;
      if(!accepted)
      {
        // The two-loop recursion: d = -H g, H the L-BFGS inverse Hessian from H_0 = L^-1. The
        // gradient is 2 g, so that H_0 (2 g) / 2 is a plain round's step.
        Eigen::VectorXd d = -g;
        for(Eigen::Index k = 0; k < stored; ++k)
        {
          const Eigen::Index i = (newest - k + depth) % depth;
          alpha[i] = rho[i] * steps.col(i).dot(d);
          d.noalias() -= alpha[i] * changes.col(i);
        }
        if(!apply_laplacian_inverse(d, work))
          return failed_solve(report, ite + 1);
        for(Eigen::Index k = stored - 1; k >= 0; --k)
        {
          const Eigen::Index i = (newest - k + depth) % depth;
          const double beta = rho[i] * changes.col(i).dot(d);
          d.noalias() += (alpha[i] - beta) * steps.col(i);
        }
        // With no history the direction is the plain round's, taken whole below.
        if(stored > 0)
          accepted = line_search(d, 2.0 * g.dot(d));
        if(!accepted)
        {
          if(stored > 0)
            ++report.fallbacks;
          stored = 0;
          candidate_q = work_q;
          if(!solve_positions(candidate_q, work_R, work))
            return failed_solve(report, ite + 1);
          candidate_R = work_R;
          local_step(candidate_q, candidate_R, &energy_next, local_work);
        }
        if(wait > 0)
          --wait;
      }
      Eigen::VectorXd x_next = gather_free(candidate_q);
      Eigen::VectorXd g_next = half_gradient(rows, candidate_q, candidate_R);
      // Keep the step only if the curvature along it is positive, which keeps H positive definite.
      const Eigen::VectorXd s = x_next - x, y = 2.0 * (g_next - g);
      const double sy = s.dot(y);
      if(sy > 1e-12 * s.norm() * y.norm())
      {
        newest = (newest + 1) % depth;
        steps.col(newest) = s;
        changes.col(newest) = y;
        rho[newest] = 1.0 / sy;
        stored = (std::min)(stored + 1, depth);
      }
      x.swap(x_next);
      g.swap(g_next);
      work_q.swap(candidate_q);
      work_R.swap(candidate_R);
      record_round(report, ite + 1, energy_next, record_trace, progress);
      const double energy_last = energy;
      energy = energy_next;
      // A Newton round is followed by another; an L-BFGS round by a try once the energy stalls.
      newton_now = newton_round || energy_last - energy < 1e-4 * std::abs(energy);
      if(tolerance > 0.0 && (ite + 1) < iterations && std::abs((energy_last - energy) / energy) < tolerance)
      {
        report.converged = true;
        break;
      }
    }
    q.swap(work_q);
    R.swap(work_R);
    return report;
  }

  // Per free point f, the points it shares terms with (f itself excluded) and the summed weights,
  // and the sum of its terms' weights: row f of the Laplacian over all points is diagonal[f] at f and
  // -weight at each of those points.
  struct Free_rows
  {
    std::vector<std::size_t> offsets;
    std::vector<std::uint32_t> point;
    std::vector<double> weight;
    std::vector<double> diagonal;
  };

  static Run_report& failed_solve(Run_report& report, unsigned ite)
  {
    report.status = Deformation_report::failure(Deformation_status::non_finite_result,
                                                "the linear solve produced a non-finite position at iteration " +
                                                  std::to_string(ite) + "; the input was left unchanged");
    return report;
  }

  static void record_round(Run_report& report, unsigned ite, double energy, bool record_trace, const Progress& progress)
  {
    report.iterations = ite;
    if(record_trace)
      report.energy_trace.push_back(energy);
    if(progress)
      progress(ite, energy);
  }

  // The free positions as one vector (x, y, z of each free point in turn), and back.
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

  // Half the gradient of the fitting energy in the free positions for the rotations R: L q - b(R)
  // per free point, the constrained points' share of L q included.
  Eigen::VectorXd half_gradient(const Free_rows& rows, const Positions& q, const Rotations& R) const
  {
    Eigen::VectorXd g(Eigen::Index(3 * m_free_points.size()));
    internal::parallel_chunks(m_free_points.size(), m_options.threads, [&](std::size_t begin, std::size_t end) {
      for(std::size_t f = begin; f < end; ++f)
      {
        Vector3 acc = rows.diagonal[f] * q[m_free_points[f]] - rotated_rest(f, R);
        for(std::size_t k = rows.offsets[f]; k < rows.offsets[f + 1]; ++k)
          acc.noalias() -= rows.weight[k] * q[rows.point[k]];
        g.segment<3>(Eigen::Index(3 * f)) = acc;
      }
    });
    return g;
  }

  // d := L^-1 d, with the factorization (Cholesky or LU); false if the result is not finite.
  bool apply_laplacian_inverse(Eigen::VectorXd& d, std::vector<internal::Padded_row3>& work) const
  {
    const std::size_t nf = m_free_points.size();
    if(m_use_lu)
    {
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>> rows(d.data(), Eigen::Index(nf), 3);
      const Eigen::MatrixXd x = m_lu->solve(Eigen::MatrixXd(rows));
      rows = x;
    }
    else
    {
      work.resize(nf);
      const std::vector<std::uint32_t>& row_of = m_llt->position();
      for(std::size_t f = 0; f < nf; ++f)
      {
        internal::Padded_row3& b = work[row_of[f]];
        for(int k = 0; k < 3; ++k)
          b.v[k] = d[Eigen::Index(3 * f) + k];
        b.v[3] = 0.0;
      }
      m_llt->solve_in_place(work);
      for(std::size_t f = 0; f < nf; ++f)
        for(int k = 0; k < 3; ++k)
          d[Eigen::Index(3 * f) + k] = work[row_of[f]].v[k];
    }
    return d.allFinite();
  }

  // The pattern of Newton's Hessian: the points of each cell (its reference point first, then
  // m_cell_points' order) as free indices.
  std::unique_ptr<internal::Block_hessian> newton_pattern() const
  {
    const std::size_t nc = m_terms.num_cells();
    std::vector<std::size_t> offsets(nc + 1, 0);
    std::vector<std::int64_t> free;
    free.reserve(nc + m_cell_points.size());
    for(std::size_t c = 0; c < nc; ++c)
    {
      free.push_back(m_free_index[m_cell_reference[c]]);
      for(std::size_t k = m_cell_point_offsets[c]; k < m_cell_point_offsets[c + 1]; ++k)
        free.push_back(m_free_index[m_cell_points[k].index]);
      offsets[c + 1] = free.size();
    }
    return std::make_unique<internal::Block_hessian>(m_free_points.size(), offsets, free);
  }

  // The Laplacian as Newton's base, and per cell the three rank-one terms of the rotations' curvature
  // at q (run_newton()): the pair (i, j) of singular vectors gives the vector of
  // d -> u_i^T dS v_j - u_j^T dS v_i over the cell's points, dS = sum_v a_v (d_v - d_r)^T.
  void fill_hessian(internal::Block_hessian& hessian, const Free_rows& rows, const Positions& q) const
  {
    hessian.clear();
    for(std::size_t f = 0; f < m_free_points.size(); ++f)
    {
      hessian.add_base_identity(f, f, rows.diagonal[f]);
      for(std::size_t k = rows.offsets[f]; k < rows.offsets[f + 1]; ++k)
        if(const std::int64_t g = m_free_index[rows.point[k]]; g > std::int64_t(f))
          hessian.add_base_identity(f, std::size_t(g), -rows.weight[k]);
    }
    const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
    std::vector<Vector3> v;
    for(std::size_t c = 0; c < m_terms.num_cells(); ++c)
    {
      const std::size_t first = m_cell_point_offsets[c], count = m_cell_point_offsets[c + 1] - first;
      v.resize(count + 1);
      const Eigen::JacobiSVD<Matrix3> svd(fitting_covariance(c, c, q, nullptr), Eigen::ComputeFullU | Eigen::ComputeFullV);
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
          const Vector3& a = m_cell_points[first + k].rest;
          v[k + 1] = scale * (U.col(i).dot(a) * V.col(j) - U.col(j).dot(a) * V.col(i));
          v[0] -= v[k + 1];
        }
        hessian.add_cell_outer(c, v.data());
      }
    }
  }

  // The rows of the Laplacian, built at the first call after factor() (L-BFGS and Newton read them).
  const Free_rows& laplacian_rows() const
  {
    std::lock_guard<std::mutex> lock(*m_rows_mutex);
    if(!m_rows)
      m_rows = std::make_unique<const Free_rows>(free_rows());
    return *m_rows;
  }

  // Per free point, its terms merged by the other point (free_rows()' description). Linear in the
  // number of terms: a dense marker over the points replaces sorting.
  Free_rows free_rows() const
  {
    const std::size_t n = m_terms.num_points, nf = m_free_points.size();
    std::vector<std::size_t> offsets(nf + 1, 0);
    for(const Weighted_edge& e : m_terms.edges)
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
      for(std::size_t t = 0; t < m_terms.edges.size(); ++t)
      {
        const Weighted_edge& e = m_terms.edges[t];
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
        const Weighted_edge& e = m_terms.edges[incident[k]];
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
      for(std::size_t k = first; k < rows.point.size(); ++k)
        slot[rows.point[k]] = -1;
      rows.diagonal[f] = diagonal;
      rows.offsets[f + 1] = rows.point.size();
    }
    return rows;
  }


  // Arrays local_step() needs, kept by the rounds of run() and its accelerated forms so that they are
  // allocated once (a fresh allocation of tens of megabytes is fresh pages, faulted in every round).
  struct Local_step_work
  {
    std::vector<Matrix3> fits;
    std::vector<double> moving, per_cell;
  };

  // The arrays a run works in, kept from one run to the next: at a million points they hold hundreds
  // of megabytes, and fresh ones cost a page fault every 4 KiB the first time they are written, which
  // on a virtual machine took longer than copying into kept ones (the copies of q and R alone: 0.29 s
  // a run at 1.35M points, against 0.35 s for an iteration). The caller's q and R are swapped with
  // the kept copies at the end, so both stay faulted in.
  struct Run_scratch
  {
    Positions q, candidate_q;
    Rotations R, candidate_R;
    std::vector<internal::Padded_row3> solve;
    Local_step_work local;
    Eigen::MatrixXd history_a, history_b; // Anderson's differences, L-BFGS's pairs
    Eigen::VectorXd x, g, f, f_prev, g_prev, x_next;
  };
  // Sizes the kept arrays of a run and writes them once, so that their pages are faulted in while
  // factoring (beside its sequential part) rather than in the first run.
  void prepare_scratch(std::size_t num_points)
  {
    Run_scratch& s = *m_scratch;
    s.q.assign(num_points, Vector3::Zero());
    s.R.assign(m_terms.num_cells(), Matrix3::Zero());
    s.solve.assign(m_free_points.size(), internal::Padded_row3{});
    if(m_options.acceleration != Acceleration::none)
    {
      s.candidate_q = s.q;
      s.candidate_R = s.R;
    }
  }
  // A run's scratch: the solver's own if no other run holds it (runs on one solver from several
  // threads each get one), else one of its own.
  class Scratch_lease
  {
  public:
    // Takes a scratch and copies q and R into it.
    Scratch_lease(const Local_global_solver& solver, const Positions& q, const Rotations& R)
        : m_lock(*solver.m_scratch_mutex, std::try_to_lock),
          m_scratch(m_lock.owns_lock() ? *solver.m_scratch : m_own)
    {
      m_scratch.q = q;
      m_scratch.R = R;
    }
    Run_scratch& operator*() const { return m_scratch; }
    Run_scratch* operator->() const { return &m_scratch; }

  private:
    std::unique_lock<std::mutex> m_lock;
    Run_scratch m_own;
    Run_scratch& m_scratch;
  };

  // local_step(q, R, fitting) with its arrays in `work`.
  void local_step(const Positions& q, Rotations& R, double* fitting, Local_step_work& work) const
  {
    const std::size_t nc = m_terms.num_cells();
    // Every cell's entry is written below.
    work.per_cell.resize(fitting ? nc : 0);
    double* const energies = fitting ? work.per_cell.data() : nullptr;
    const bool sequential = m_terms.has_smoothness() && m_options.smooth_update == Smooth_rotation_update::gauss_seidel;
#if ARAP_HAS_AVX2_COPY
    const bool avx2 = internal::use_avx2_copy();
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
      // by slot, so that the sweep, whose threads wait for each other, has less to do (the plane, 40k
      // cells: the local step 3.6 to 3.2 ms); larger, the extra pass over memory costs more than that
      // (1.35M cells: 0.32 to 0.38 s per iteration), and each chunk computes its own before waiting.
      const bool fits_first = nc * sizeof(Matrix3) <= internal::gauss_seidel_fits_first_bytes();
      work.fits.resize(fits_first ? nc : 0);
      Matrix3* const fits = fits_first ? work.fits.data() : nullptr;
      work.moving.resize(fits_first && fitting ? nc : 0);
      double* const moving = fits_first && fitting ? work.moving.data() : nullptr;
      if(fits_first)
        internal::parallel_chunks(nc, m_options.threads, [&](std::size_t begin, std::size_t end) {
          if(avx2)
            sweep_fits_avx2(begin, end, q, fits, moving);
          else
            sweep_fits(begin, end, q, fits, moving);
        });
      m_sweep.run(m_options.threads, [&](std::size_t first, std::size_t end, const auto& wait) {
        if(avx2)
          sweep_chunk_avx2(first, end, wait, q, fits, moving, R, energies);
        else
          sweep_chunk(first, end, wait, q, fits, moving, R, energies);
      });
    }
    else
    {
      const Rotations previous = m_terms.has_smoothness() ? R : Rotations();
      const Rotations& neighbours = m_terms.has_smoothness() ? previous : R;
      internal::parallel_chunks(nc, m_options.threads, [&](std::size_t begin, std::size_t end) {
        if(avx2)
          independent_cells_avx2(begin, end, q, neighbours, R, energies);
        else
          independent_cells(begin, end, q, neighbours, R, energies);
      });
    }
    if(fitting)
      *fitting = std::accumulate(work.per_cell.begin(), work.per_cell.end(), 0.0);
  }

  // Cells per call of the batched closest rotation in the local step.
  static constexpr std::size_t local_step_block = 32;

  // The contribution a_v = sum of +-w (p_i - p_j) of point v to cell c (build_gathers()), filed under
  // the cell (m_cell_points: `index` is the point v) and under the free point (m_gather: `index` is
  // the cell c). The right-hand side of free point f is sum_c R_c a_f: one matrix-vector product per
  // cell touching f instead of one per edge (3x fewer for spokes and rims).
  struct Contribution
  {
    std::uint32_t index;
    Vector3 rest;
  };

  // global_step() with a work buffer owned by the caller, so that the rounds of run() do not allocate.
  bool solve_positions(Positions& q, const Rotations& R, std::vector<internal::Padded_row3>& work) const
  {
    const std::size_t nf = m_free_points.size();
    if(nf == 0)
      return true;
    if(m_use_lu)
      return global_step_lu(q, R);
    work.resize(nf);
    const std::vector<std::uint32_t>& row_of = m_llt->position();
    internal::parallel_chunks(nf, m_options.threads, [&](std::size_t begin, std::size_t end) {
      for(std::size_t f = begin; f < end; ++f)
      {
        const Vector3 acc = right_hand_side(f, q, R);
        internal::Padded_row3& b = work[row_of[f]];
        b.v[0] = acc.x();
        b.v[1] = acc.y();
        b.v[2] = acc.z();
        b.v[3] = 0.0;
      }
    });
    m_llt->solve_in_place(work);
    // Both passes on all threads: the solution is in the factor's order, so copying it back reads it
    // scattered (5-7 ms on two threads at 1.35M points).
    std::atomic<bool> finite{true};
    internal::parallel_chunks(nf, m_options.threads, [&](std::size_t begin, std::size_t end) {
      for(std::size_t r = begin; r < end; ++r)
        if(const internal::Padded_row3& x = work[r]; !(std::isfinite(x.v[0]) && std::isfinite(x.v[1]) && std::isfinite(x.v[2])))
        {
          finite.store(false, std::memory_order_relaxed);
          return;
        }
    });
    if(!finite.load(std::memory_order_relaxed))
      return false;
    internal::parallel_chunks(nf, m_options.threads, [&](std::size_t begin, std::size_t end) {
      for(std::size_t f = begin; f < end; ++f)
      {
        const internal::Padded_row3& x = work[row_of[f]];
        q[m_free_points[f]] = Vector3(x.v[0], x.v[1], x.v[2]);
      }
    });
    return true;
  }

  // sum_c R_c a_fc over the cells c touching free point f: b(R) of row f.
  Vector3 rotated_rest(std::size_t f, const Rotations& R) const
  {
    Vector3 acc = Vector3::Zero();
    for(std::size_t t = m_gather_offsets[f]; t < m_gather_offsets[f + 1]; ++t)
      acc.noalias() += R[m_gather[t].index] * m_gather[t].rest;
    return acc;
  }

  // Row f of the right-hand side: sum_c R_c a_fc plus the coupling to the constrained points.
  Vector3 right_hand_side(std::size_t f, const Positions& q, const Rotations& R) const
  {
    Vector3 acc = rotated_rest(f, R);
    for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(m_coupling, Eigen::Index(f)); it; ++it)
      acc.noalias() += it.value() * q[std::size_t(it.col())];
    return acc;
  }

  // The global step through the LU factorization of an indefinite Laplacian.
  bool global_step_lu(Positions& q, const Rotations& R) const
  {
    const std::size_t nf = m_free_points.size();
    Eigen::MatrixXd b(static_cast<Eigen::Index>(nf), 3);
    internal::parallel_chunks(nf, m_options.threads, [&](std::size_t begin, std::size_t end) {
      for(std::size_t f = begin; f < end; ++f)
        b.row(Eigen::Index(f)) = right_hand_side(f, q, R).transpose();
    });
    const Eigen::MatrixXd x = m_lu->solve(b);
    if(!x.allFinite())
      return false;
    for(std::size_t f = 0; f < nf; ++f)
      q[m_free_points[f]] = x.row(Eigen::Index(f)).transpose();
    return true;
  }

  template <class F>
  double sum_per_cell(const F& f) const
  {
    // Per-cell values summed in cell order: the same total whatever the number of threads.
    const std::size_t nc = m_terms.num_cells();
    std::vector<double> per_cell(nc);
    internal::parallel_chunks(nc, m_options.threads, [&](std::size_t begin, std::size_t end) {
      for(std::size_t c = begin; c < end; ++c)
        per_cell[c] = f(c);
    });
    return std::accumulate(per_cell.begin(), per_cell.end(), 0.0);
  }

  // The fitting covariances of the `count` cells at m_sweep's slots from `first` on, into `fits[0..count)`,
  // and their sums w |q_ij|^2 if `moving` is not null.
  ARAP_FORCE_INLINE void sweep_fits_of_chunk(std::size_t first, std::size_t count, const Positions& q, Matrix3* fits,
                                             double* moving) const
  {
    const std::vector<std::uint32_t>& cells = m_sweep.items();
    for(std::size_t k = 0; k < count; ++k)
    {
      const std::size_t slot = first + k, c = cells[slot];
      fits[k] = fitting_covariance(m_sweep_layout ? slot : c, c, q, moving ? &moving[k] : nullptr);
    }
  }

  // sweep_fits_of_chunk() on the slots [begin, end), by slot.
  ARAP_FORCE_INLINE void sweep_fits(std::size_t begin, std::size_t end, const Positions& q, Matrix3* fits,
                                    double* moving) const
  {
    sweep_fits_of_chunk(begin, end - begin, q, fits + begin, moving ? moving + begin : nullptr);
  }

  // The local step on the chunk [first, end) of m_sweep's slots (1 to local_step_block cells that read
  // none of each other's rotations), from their fitting covariances `fits` (and `moving`, by slot,
  // as sweep_fits() gives them) or, if `fits` is null, from its own, computed before waiting;
  // `energies`, if not null, receives their fitting energies.
  template <class Wait>
  ARAP_FORCE_INLINE void sweep_chunk(std::size_t first, std::size_t end, const Wait& wait, const Positions& q,
                                     const Matrix3* fits, const double* moving, Rotations& R, double* energies) const
  {
    constexpr std::size_t block = local_step_block;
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
      sweep_fits_of_chunk(first, count, q, own_fit, energies ? own_moving : nullptr);
    wait();
    for(std::size_t k = 0; k < count; ++k)
    {
      const std::size_t c = cells[first + k];
      total[k] = fit[k] + smoothness_covariance(c, R);
      rotation[k] = R[c];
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
  // The cells go in the order their data is stored in (build_gathers()); the order does not change
  // the result. Covariances of a block of cells, then their rotations in one call.
  ARAP_FORCE_INLINE void independent_cells(std::size_t begin, std::size_t end, const Positions& q,
                                           const Rotations& neighbours, Rotations& R, double* energies) const
  {
    constexpr std::size_t block = local_step_block;
    const bool by_sweep = m_sweep_layout;
    ClosestRotationTraits traits;
    Matrix3 fit[block], total[block], rotation[block];
    double moving[block];
    const Matrix3* covariance = m_terms.has_smoothness() ? total : fit;
    for(std::size_t first = begin; first < end; first += block)
    {
      const std::size_t count = std::min(block, end - first);
      for(std::size_t k = 0; k < count; ++k)
      {
        const std::size_t c = by_sweep ? m_sweep.items()[first + k] : first + k;
        fit[k] = fitting_covariance(first + k, c, q, energies ? &moving[k] : nullptr);
        if(m_terms.has_smoothness())
          total[k] = fit[k] + smoothness_covariance(c, neighbours);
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
  ARAP_TARGET_AVX2 void sweep_fits_avx2(std::size_t begin, std::size_t end, const Positions& q, Matrix3* fits,
                                        double* moving) const
  { sweep_fits(begin, end, q, fits, moving); }

  template <class Wait>
  ARAP_TARGET_AVX2 void sweep_chunk_avx2(std::size_t first, std::size_t end, const Wait& wait, const Positions& q,
                                         const Matrix3* fits, const double* moving, Rotations& R,
                                         double* energies) const
  { sweep_chunk(first, end, wait, q, fits, moving, R, energies); }

  ARAP_TARGET_AVX2 void independent_cells_avx2(std::size_t begin, std::size_t end, const Positions& q,
                                               const Rotations& neighbours, Rotations& R, double* energies) const
  { independent_cells(begin, end, q, neighbours, R, energies); }

  // S_c = sum w p_ij q_ij^T over the edges of cell c, stored at `at` (c itself unless m_sweep_layout),
  // through the per-point form of build_gathers(); `moving` receives sum w |q_ij|^2 when asked, which
  // needs the edges.
  ARAP_FORCE_INLINE Matrix3 fitting_covariance(std::size_t at, std::size_t c, const Positions& q, double* moving) const
  {
    Matrix3 S = Matrix3::Zero();
    const Vector3& r = q[m_cell_reference[at]];
    for(std::size_t k = m_cell_point_offsets[at]; k < m_cell_point_offsets[at + 1]; ++k)
      S.noalias() += m_cell_points[k].rest * (q[m_cell_points[k].index] - r).transpose();
    if(moving)
    {
      double a = 0;
      for(std::size_t k = m_terms.cell_offsets[c]; k < m_terms.cell_offsets[c + 1]; ++k)
      {
        const Weighted_edge& t = m_terms.edges[k];
        a += t.w * (q[t.i] - q[t.j]).squaredNorm();
      }
      *moving = a;
    }
    return S;
  }

  // The smoothness term's share of the covariance: sum w_cd R_d^T.
  ARAP_FORCE_INLINE Matrix3 smoothness_covariance(std::size_t c, const Rotations& neighbours) const
  {
    Matrix3 S = Matrix3::Zero();
    for(std::size_t k = m_terms.neighbor_offsets[c]; k < m_terms.neighbor_offsets[c + 1]; ++k)
      S.noalias() += m_terms.neighbors[k].w * neighbours[m_terms.neighbors[k].cell].transpose();
    return S;
  }

  // Traits that can start from the previous rotation (ours) do; CGAL's models compute from scratch.
  static void update_rotation(ClosestRotationTraits& traits, const Matrix3& S, Matrix3& R)
  {
    if constexpr(internal::Has_warm_start<ClosestRotationTraits>::value)
      traits.compute_close_rotation_from(S, R);
    else
      R = closest_rotation(traits, S);
  }

  // update_rotation() on `count` cells; traits that can do several at once (ours) do.
  ARAP_FORCE_INLINE static void update_rotations(ClosestRotationTraits& traits, std::size_t count, const Matrix3* S,
                                                Matrix3* R)
  {
    if constexpr(internal::Has_batch_warm_start<ClosestRotationTraits>::value)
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

  // Every connected set of free points (linked by edges of non-zero weight) must reach a constrained
  // point, or the Laplacian restricted to the free points is singular.
  Deformation_report check_constrained() const
  {
    const std::size_t n = m_terms.num_points;
    std::vector<std::uint32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](std::uint32_t x) {
      while(parent[x] != x)
        x = parent[x] = parent[parent[x]];
      return x;
    };
    std::vector<char> anchored(n, 0);
    for(const Weighted_edge& e : m_terms.edges)
    {
      if(e.w == 0)
        continue;
      const bool fi = m_free_index[e.i] >= 0, fj = m_free_index[e.j] >= 0;
      if(fi && fj)
        parent[find(e.i)] = find(e.j);
    }
    for(const Weighted_edge& e : m_terms.edges)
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

  // The reduced Laplacian and its factorization: Cholesky, or sparse LU if it is not positive definite.
  // `beside` runs once, beside the Cholesky factorization's sequential part (Spd_factorization::compute()).
  Deformation_report assemble_and_factor(const std::function<void()>& beside)
  {
    const Eigen::SparseMatrix<double> U = assemble();
    m_use_lu = false;
    m_llt.reset();
    m_lu.reset();
    if(m_free_points.empty())
    {
      beside();
      return Deformation_report::ok();
    }
    m_llt = std::make_unique<internal::Spd_factorization>();
    if(m_llt->compute(U, m_options.threads, internal::Spd_factorization::Sparse_method::by_flops,
                       internal::Spd_factorization::Sparse_ordering::by_flops, beside))
      return Deformation_report::ok();
    m_llt.reset();
    m_use_lu = true;
    m_lu = std::make_unique<Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>>>();
    const Eigen::SparseMatrix<double> L = U.selfadjointView<Eigen::Upper>();
    m_lu->compute(L);
    if(m_lu->info() != Eigen::Success)
      return Deformation_report::failure(Deformation_status::factorization_failed,
                                         "the sparse factorization of the Laplacian failed (" + m_lu->lastErrorMessage() +
                                           "); check the mesh for degenerate or inverted elements");
    return Deformation_report::ok();
  }

  // The Laplacian restricted to the free points, as its upper triangle (column f holds rows g <= f),
  // and the coupling rows to the constrained points (m_coupling). Built row by row with a dense marker
  // over the points: linear in the number of terms, without the four triplets per term that
  // setFromTriplets would sort and merge.
  Eigen::SparseMatrix<double> assemble()
  {
    const std::size_t n = m_terms.num_points, nf = m_free_points.size();
    const Free_rows rows = free_rows();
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

  // The order of the Gauss-Seidel sweep: for every cell c and smoothness neighbour d, the lower of
  // the two is updated first (c reads d's new rotation if d < c, its old one if d > c). Both sides
  // count, as a cell may list a neighbour that does not list it back.
  void build_gauss_seidel_schedule()
  {
    m_sweep = internal::Sweep_schedule();
    if(!m_terms.has_smoothness())
      return;
    const std::size_t nc = m_terms.num_cells();
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    pairs.reserve(m_terms.neighbors.size());
    for(std::size_t c = 0; c < nc; ++c)
      for(std::size_t k = m_terms.neighbor_offsets[c]; k < m_terms.neighbor_offsets[c + 1]; ++k)
        if(const std::size_t d = m_terms.neighbors[k].cell; d != c)
          pairs.emplace_back(std::uint32_t(std::min(c, d)), std::uint32_t(std::max(c, d)));
    // Windows of about 4096 cells: their rotations and points stay in the second-level cache while a
    // window's levels are swept, and a level holds enough cells to fill the batches.
    const std::size_t window = 4096, chunk = local_step_block;
    m_sweep = internal::Sweep_schedule(nc, pairs, window, chunk,
                                       m_options.threads == 0 ? internal::default_thread_count() : m_options.threads);
  }

  // Per cell, the contribution a_v = sum_edges +-w (p_i - p_j) of each of its points v (+ for i, - for
  // j), so that S_c = sum_v a_v q_v^T = sum_{v != r} a_v (q_v - q_r)^T (the a_v sum to zero; r is the
  // cell's first point, and the differences keep the digits of meshes far from the origin), and the
  // right-hand side row of a free point f is sum_c R_c a_f. One point per entry instead of one edge:
  // 6 instead of 18 entries for a spokes-and-rims one-ring.
  void build_gathers()
  {
    const std::size_t nf = m_free_points.size(), nc = m_terms.num_cells();
    // Gauss-Seidel visits the cells in the sweep's order: their points go in that order, so that it
    // reads them one after the other (the cells of a level lie apart). Jacobi then visits them in
    // that order too; in cell order (the layout otherwise) it reads the mesh's neighbours together.
    // The right-hand side's lists (m_gather) keep cell order, and the same sums, in both layouts.
    m_sweep_layout = m_terms.has_smoothness() && m_options.smooth_update == Smooth_rotation_update::gauss_seidel;
    std::vector<std::uint32_t> slot_of;
    if(m_sweep_layout)
    {
      slot_of.resize(nc);
      for(std::size_t slot = 0; slot < nc; ++slot)
        slot_of[m_sweep.items()[slot]] = std::uint32_t(slot);
    }
    auto slot = [&](std::size_t c) { return m_sweep_layout ? std::size_t(slot_of[c]) : c; };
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
      for(std::size_t k = m_terms.cell_offsets[c]; k < m_terms.cell_offsets[c + 1]; ++k)
      {
        const Weighted_edge& e = m_terms.edges[k];
        const Vector3 d = rest_edge(e);
        add(e.i, e.w * d);
        add(e.j, -e.w * d);
      }
    };
    // Two passes over the cells, the first to count: the sums are cheap, and the lists are then
    // written once where they stay rather than through a temporary as large as they are.
    m_cell_point_offsets.assign(nc + 1, 0);
    m_gather_offsets.assign(nf + 1, 0);
    for(std::size_t c = 0; c < nc; ++c)
    {
      sum_cell(c);
      m_cell_point_offsets[slot(c) + 1] = cell_sum.empty() ? 0 : cell_sum.size() - 1;
      for(const auto& e : cell_sum)
        if(m_free_index[e.first] >= 0)
          ++m_gather_offsets[std::size_t(m_free_index[e.first]) + 1];
    }
    std::partial_sum(m_cell_point_offsets.begin(), m_cell_point_offsets.end(), m_cell_point_offsets.begin());
    std::partial_sum(m_gather_offsets.begin(), m_gather_offsets.end(), m_gather_offsets.begin());
    m_cell_reference.assign(nc, 0);
    m_cell_points.resize(m_cell_point_offsets[nc]);
    m_gather.resize(m_gather_offsets[nf]);
    std::vector<std::size_t> fill(m_gather_offsets.begin(), m_gather_offsets.end() - 1);
    for(std::size_t c = 0; c < nc; ++c)
    {
      sum_cell(c);
      const std::size_t s = slot(c);
      for(std::size_t k = 0; k < cell_sum.size(); ++k)
      {
        const auto& e = cell_sum[k];
        if(k == 0)
          m_cell_reference[s] = e.first;
        else
          m_cell_points[m_cell_point_offsets[s] + k - 1] = Contribution{e.first, e.second};
        if(m_free_index[e.first] >= 0)
          m_gather[fill[std::size_t(m_free_index[e.first])]++] = Contribution{std::uint32_t(c), e.second};
      }
    }
  }

  // The rest edge p_i - p_j of a term.
  Vector3 rest_edge(const Weighted_edge& e) const { return m_rest[e.i] - m_rest[e.j]; }

  Solver_options m_options;
  Energy_terms m_terms;
  Positions m_rest; // one per point
  std::vector<double> m_rest_energy; // per cell, sum w |p_ij|^2
  std::vector<std::int64_t> m_free_index;
  std::vector<std::uint32_t> m_free_points;
  std::vector<std::size_t> m_gather_offsets;
  std::vector<Contribution> m_gather;
  // Per cell, the point r of the covariance, and the other points v with their a_v: in cell order,
  // or in the sweep's order (m_sweep.items()) if m_sweep_layout, chosen by the smooth rotation
  // update set when factoring (either layout serves either update, the other one more slowly).
  bool m_sweep_layout = false;
  std::vector<std::uint32_t> m_cell_reference;
  std::vector<std::size_t> m_cell_point_offsets;
  std::vector<Contribution> m_cell_points;
  internal::Sweep_schedule m_sweep; // the Gauss-Seidel order (smoothness terms only)
  Eigen::SparseMatrix<double, Eigen::RowMajor> m_coupling;
  std::unique_ptr<internal::Spd_factorization> m_llt;
  mutable std::unique_ptr<const Free_rows> m_rows; // laplacian_rows(), reset by factor()
  mutable std::unique_ptr<std::mutex> m_rows_mutex = std::make_unique<std::mutex>();
  mutable std::unique_ptr<Run_scratch> m_scratch = std::make_unique<Run_scratch>(); // held by one run at a time
  mutable std::unique_ptr<std::mutex> m_scratch_mutex = std::make_unique<std::mutex>();
  std::unique_ptr<Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>>> m_lu;
  bool m_use_lu = false;
  bool m_factored = false;
  Weight_summary m_weights;
};

} // namespace ARAP

#endif // ARAP_LOCAL_GLOBAL_SOLVER_H
