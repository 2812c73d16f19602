// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_LOCAL_GLOBAL_SOLVER_H
#define ARAP_LOCAL_GLOBAL_SOLVER_H

/// \file Solver/Local_global_solver.h
/// \brief The mesh-agnostic alternating solver: it sees `Energy_terms` and dense arrays, never a mesh.

#include <ARAP/Solver/Closest_rotation_traits_3.h>
#include <ARAP/Deformation_status.h>
#include <ARAP/Solver/Energy_terms.h>
#include <ARAP/Solver/Solver_options.h>
#include <ARAP/Solver/internal/Anderson.h>
#include <ARAP/Solver/internal/Distance_rule.h>
#include <ARAP/Solver/internal/Laplacian_system.h>
#include <ARAP/Solver/internal/Lbfgs.h>
#include <ARAP/Solver/internal/Local_step.h>
#include <ARAP/Solver/internal/Newton.h>
#include <ARAP/Solver/internal/Newton_krylov.h>
#include <ARAP/Solver/internal/Plain_rounds.h>
#include <ARAP/Solver/internal/Run_scratch.h>
#include <ARAP/Solver/internal/Solver_run.h>
#include <ARAP/Solver/internal/Spd_factorization.h>
#include <ARAP/Solver/internal/parallel.h>

#include <Eigen/Core>
#include <Eigen/StdVector>

#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace ARAP {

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
  /// \brief How many times `factor()` was called: a front refactors only when its region, its
  /// controls or their weights change, not when targets move.
  /// \return the number of `factor()` calls on this solver.
  std::size_t factorizations() const { return m_factorizations; }
  /// \brief Number of free points (unknowns) of the last `factor()`.
  /// \return the number of points `factor()` was told are free.
  std::size_t num_free() const { return m_system.num_free(); }
  /// \brief Which factorization `factor()` ended up with, e.g. for a report.
  ///
  /// It describes the last `factor()` that reached the factorization: a `factor()` that fails with
  /// `Deformation_status::unconstrained_region` leaves it as it was.
  /// \return a Cholesky ("cholmod-amd-up-looking": CHOLMOD's AMD ordering and our parallel up-looking
  /// factorization, for surface meshes up to a few hundred thousand vertices; "cholmod-supernodal",
  /// for larger ones and for dense factors such as tetrahedral meshes; "eigen-simplicial-llt" in
  /// builds without CHOLMOD), or "eigen-sparse-lu" when the matrix
  /// was not positive definite.
  const char* factorization() const { return m_system.factorization().name(); }
  /// \brief Whether the last `factor()` fell back to sparse LU.
  ///
  /// As `factorization()`, a `factor()` that fails with `Deformation_status::unconstrained_region`
  /// leaves it as it was.
  /// \return true if the Cholesky factorization found the reduced Laplacian not positive definite
  /// (negative weights can make it so), so that sparse LU replaced it; false otherwise.
  bool fell_back_to_lu() const { return m_system.factorization().is_lu(); }
  /// \brief The negative term weights the last `factor()` found, and how many it clamped.
  /// \return the counts of the last `factor()`, also when it failed.
  const Weight_summary& weights() const { return m_weights; }

  /// \brief The method `run()` uses for the options' acceleration and the factored terms:
  /// `ARAP::acceleration_run()` of the options' acceleration and bound and of whether the terms have
  /// a smoothness term (@ref acceleration "the acceleration page" has the measurements).
  /// \return `Acceleration::none`, `anderson`, `lbfgs`, `newton` or `newton_krylov`.
  Acceleration acceleration_run() const
  {
    return ARAP::acceleration_run(m_options.acceleration, m_terms.has_smoothness(), m_options.converge_to);
  }

  /// \brief The length the distance rule's fractions are of: the bounding-box diagonal of the rest
  /// positions of the last `factor()` (1 if they are all equal).
  /// \return the diagonal.
  double diagonal() const { return m_diagonal; }

  /// \brief Assembles the weighted Laplacian of `terms` restricted to the free points, and factors it.
  ///
  /// Call it once per region and constraint set; `run()` then reuses the factorization for any
  /// targets. Negative term weights are counted in `weights()` and, with
  /// `Negative_weights::clamp` in `options()`, set to 0 first. The factorization is Cholesky, or sparse
  /// LU if the matrix is not positive definite (`fell_back_to_lu()`).
  /// \param terms the energy; the solver keeps it. Its soft constraints enter the Laplacian here (their
  /// weights scaled by `handle_scale()`); their targets, which `set_soft_targets()` gives after each
  /// `factor()`, only the right-hand side.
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
    ++m_factorizations;
    m_system.reset_rows();
    m_terms = std::move(terms);
    m_system.set_soft_targets(Positions());
    m_weights = internal::clamp_negative_weights(m_terms, m_options.negative_weights);
    const Energy_terms& t = m_terms;
    m_system.index(is_free, t.num_points);

    // The rest positions, not the rest edges: three times fewer to store (a spokes-and-rims cell has
    // 18 terms over 7 points), and the same differences when they are taken.
    m_rest = rest;
    m_diagonal = internal::bounding_box_diagonal(m_rest);

    if(Deformation_report r = m_system.check_constrained(t); !r)
      return r;

    // What the local step and the right-hand side read does not depend on the factorization: it is
    // built on another thread beside the factorization's sequential part (while the rest of the
    // factorization has both threads).
    const std::function<void()> beside = [&] {
      m_local.build(t, m_rest, m_system.free_index(), m_system.num_free(), m_options);
      m_scratch->prepare(rest.size(), t.num_cells(), m_system.num_free(),
                         m_options.acceleration != Acceleration::none);
    };
    const Deformation_report factored = m_system.factor(t, m_options.threads, beside);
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
    internal::Local_step_work work;
    local_step(q, R, fitting, work);
  }

  /// \brief The fitting part `sum_c sum w |(q_i - q_j) - R_c (p_i - p_j)|^2`: what CGAL's stopping rule uses.
  /// \param q the positions, one per point.
  /// \param R the rotations, one per cell.
  /// \return the fitting energy, summed in cell order (the same whatever the number of threads).
  double fitting_energy(const Positions& q, const Rotations& R) const
  {
    return sum_per_cell([&](std::size_t c) { return cell_fitting(q, R, c); });
  }

  /// \brief The relative fitting error of every cell, `sum_{(i,j,w) in c} w |(q_i - q_j) - R_c (p_i -
  /// p_j)|^2 / sum_{(i,j,w) in c} w |p_i - p_j|^2`: how far the cell is from a rigid motion of its
  /// rest shape, whatever the mesh's size and units.
  ///
  /// It is 0 for a cell that `q` moves rigidly with `R_c` its rotation, and `(s - 1)^2` for a cell
  /// scaled by `s` with `R_c` its rotation; the fronts' `rigidity_errors()` give it per vertex.
  /// \param q the positions, one per point.
  /// \param R the rotations, one per cell (those of the last `run()` or `local_step()` for the
  /// fitting the rounds reached).
  /// \return one value per cell of the factored terms (`Energy_terms::num_cells()`), dimensionless and
  /// >= 0; 0 for a cell whose weighted rest length is 0 (no terms, or weights of 0).
  /// \pre `is_factored()`; `q` and `R` have the sizes of `fitting_energy()`'s.
  std::vector<double> rigidity_errors(const Positions& q, const Rotations& R) const
  {
    return per_cell([&](std::size_t c) {
      const double rest = m_local.rest_energy(c);
      return rest > 0 ? cell_fitting(q, R, c) / rest : 0.0;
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
      for(std::size_t k = m_terms.neighbour_offsets[c]; k < m_terms.neighbour_offsets[c + 1]; ++k)
        e += m_terms.neighbours[k].w * (R[c] - R[m_terms.neighbours[k].cell]).squaredNorm();
      return e;
    });
  }

  /// \brief The handle part `sum_s W_s |sum_k b_sk q_{i_sk} - t_s|^2` of the soft constraints
  /// (`Soft_constraint`), at the targets of `set_soft_targets()`.
  /// \param q the positions, one per point.
  /// \return the handle energy, summed in constraint order; 0 without soft constraints.
  double handle_energy(const Positions& q) const
  {
    double e = 0;
    const Positions& t = m_system.soft_targets();
    for(std::size_t c = 0; c < m_terms.soft_constraints.size(); ++c)
    {
      const Soft_constraint& s = m_terms.soft_constraints[c];
      Vector3 p = -t[c];
      for(int k = 0; k < Soft_constraint::max_points; ++k)
        if(s.b[k] != 0)
          p += s.b[k] * q[s.point[k]];
      e += s.weight * m_system.handle_scale() * p.squaredNorm();
    }
    return e;
  }

  /// \brief The scale of the soft constraints' weights: the mean diagonal of the Laplacian of the
  /// cell terms over the free points at the last `factor()` (1 without soft constraints).
  /// \return the factor `s` of `W = weight * s` (`Soft_constraint`).
  double handle_scale() const { return m_system.handle_scale(); }

  /// \brief Sets the targets of the soft constraints of the factored terms: only the right-hand side
  /// changes, so that no new `factor()` is needed.
  /// \param targets one target per `Energy_terms::soft_constraints` entry, in their order.
  /// \return false, changing nothing, if the number of targets is not that of the soft constraints or
  /// a target is not finite.
  bool set_soft_targets(Positions targets)
  {
    if(targets.size() != m_terms.soft_constraints.size())
      return false;
    for(const Vector3& t : targets)
      if(!t.allFinite())
        return false;
    m_system.set_soft_targets(std::move(targets));
    return true;
  }

  /// \brief The full energy of `Energy_terms`: `fitting_energy(q, R) + smoothness_energy(R) +
  /// handle_energy(q)`.
  ///
  /// It is what `Run_report::energy_trace` records and a `Progress` callback receives (with Anderson
  /// acceleration their fitting part comes from `local_step(q, R, fitting)`'s formula).
  /// \param q the positions, one per point.
  /// \param R the rotations, one per cell.
  /// \return the energy.
  double energy(const Positions& q, const Rotations& R) const
  {
    return fitting_energy(q, R) + smoothness_energy(R) + handle_energy(q);
  }

  /// \brief Up to `iterations` rounds of global then local step, from `q` and `R`, with CGAL's stopping
  /// rule: after each round but the first and the last, stop when the relative change of the energy is
  /// below `tolerance`.
  ///
  /// This is the deformation itself; the fronts' `deform()` calls it. With more than one round, at
  /// least one free point and an acceleration in `options()`, it runs the method
  /// `acceleration_run()` names (`run_anderson()`, `run_lbfgs()`, `run_newton()` or
  /// `run_newton_krylov()`); otherwise the rounds are plain (internal/Plain_rounds.h), and the energy
  /// of the rule is the fitting energy (plus the handle energy of soft constraints) when smooth
  /// rotations are updated Gauss-Seidel (as CGAL), the full energy otherwise. A plain round computes
  /// the energy only when the rule, `record_trace` or `progress` needs it (no energy is computed when
  /// `tolerance <= 0`, `record_trace` is false and `progress` is empty). With
  /// `Solver_options::converge_to` > 0 the distance rule replaces CGAL's, whatever the acceleration.
  /// \param q the positions, one per point, the constrained ones at their targets; on success, the
  /// positions after the last round.
  /// \param R the rotations, one per cell, from which the first global step starts; on success, those
  /// after the last round.
  /// \param iterations the maximum number of rounds; 0 leaves `q` and `R` as they are.
  /// \param tolerance the relative energy change below which the rounds stop; 0 (or less) runs every round.
  /// \param record_trace whether to record the full energy after every round in `Run_report::energy_trace`.
  /// \param progress if not empty, called after every round (see `Progress`).
  /// \return the number of rounds run, why they stopped, the accelerated rounds' counts, the trace
  /// if asked, and the status: `Deformation_status::non_finite_result` if a global step produced a
  /// non-finite position, in which case `q` and `R` are left as they were.
  /// \pre `is_factored()`; `q` has `num_points` entries and `R` has `num_cells()` entries of the
  /// factored terms. With soft constraints, `set_soft_targets()` was called after `factor()` (else the
  /// run fails with `Deformation_status::non_finite_input`, changing nothing).
  Run_report run(Positions& q, Rotations& R, unsigned iterations, double tolerance, bool record_trace = false,
                 const Progress& progress = Progress()) const
  {
    if(m_system.soft_targets().size() != m_terms.soft_constraints.size())
    {
      Run_report report;
      report.status = Deformation_report::failure(
        Deformation_status::non_finite_input,
        "the soft constraints have " + std::to_string(m_system.soft_targets().size()) + " targets for " +
          std::to_string(m_terms.soft_constraints.size()) + " constraints; call set_soft_targets() after factor()");
      return report;
    }
    const Acceleration a = acceleration_run();
    if(a != Acceleration::none && iterations > 1 && m_system.num_free() != 0)
    {
      if(a == Acceleration::lbfgs)
        return run_lbfgs(q, R, iterations, tolerance, record_trace, progress);
      if(a == Acceleration::newton)
        return run_newton(q, R, iterations, tolerance, record_trace, progress);
      if(a == Acceleration::newton_krylov)
        return run_newton_krylov(q, R, iterations, tolerance, record_trace, progress);
      return run_anderson(q, R, iterations, tolerance, record_trace, progress);
    }
    Run run(*this, q, R, record_trace, progress);
    return internal::plain_rounds(run, iterations, tolerance);
  }

  /// \name Accelerated runs
  /// What `run()` does for each `Acceleration` (@ref acceleration "the acceleration page" says how
  /// each works; the internal header named says it in full). `run()` calls them only for more than
  /// one round and at least one free point; called directly, each runs its first round, a plain one,
  /// even for `iterations` 0. Their parameters, preconditions and report are `run()`'s; the rounds
  /// stop on CGAL's rule, on the full energy which every round computes, or on the distance rule.
  /// The accepted energies never rise when the Laplacian is positive definite (no
  /// `fell_back_to_lu()`), except Anderson's with a smoothness term, whose fixed point is not a
  /// minimum.
  /// @{

  /// \brief Anderson acceleration of the local-global map (Peng et al. 2018): `Acceleration::anderson`
  /// (internal/Anderson.h). Each round extrapolates from the last `anderson_depth` rounds, with an
  /// energy safeguard; with a smoothness term the rotations are extrapolated with the positions.
  /// `Run_report::fallbacks` counts the rounds whose extrapolation was rejected.
  /// \acceleratedRunParams
  Run_report run_anderson(Positions& q, Rotations& R, unsigned iterations, double tolerance, bool record_trace,
                          const Progress& progress) const
  {
    Run run(*this, q, R, record_trace, progress);
    return internal::anderson_rounds(run, iterations, tolerance, m_options.anderson_depth);
  }

  /// \brief L-BFGS on the energy with the rotations minimised out (Liu, Bouaziz and Kavan 2017), the
  /// Laplacian as initial Hessian: `Acceleration::lbfgs` for energies without a smoothness term
  /// (internal/Lbfgs.h). `Run_report::fallbacks` counts the rounds that took the plain step.
  /// \pre as `run()`, and the terms have no smoothness term.
  /// \acceleratedRunParams
  Run_report run_lbfgs(Positions& q, Rotations& R, unsigned iterations, double tolerance, bool record_trace,
                       const Progress& progress) const
  {
    Run run(*this, q, R, record_trace, progress);
    return internal::quasi_newton_rounds(run, iterations, tolerance, m_options.lbfgs_depth,
                                         static_cast<internal::No_second_order*>(nullptr));
  }

  /// \brief L-BFGS rounds that turn into exact Newton rounds, each factoring the Hessian, once it is
  /// positive definite: `Acceleration::newton` for energies without a smoothness term
  /// (internal/Newton.h for the Hessian, internal/Lbfgs.h for the rounds).
  /// `Run_report::newton_rounds` counts the Newton rounds, `Run_report::fallbacks` the L-BFGS rounds
  /// that took the plain step.
  /// \pre as `run()`, and the terms have no smoothness term.
  /// \acceleratedRunParams
  Run_report run_newton(Positions& q, Rotations& R, unsigned iterations, double tolerance, bool record_trace,
                        const Progress& progress) const
  {
    Run run(*this, q, R, record_trace, progress);
    internal::Newton_direction newton(m_terms, m_local.layout(), m_system);
    return internal::quasi_newton_rounds(run, iterations, tolerance, m_options.lbfgs_depth, &newton);
  }

  /// \brief Truncated Newton rounds on the same Hessian without factoring it: conjugate gradients
  /// preconditioned by the Laplacian's factorization, the Hessian applied cell by cell:
  /// `Acceleration::newton_krylov` for energies without a smoothness term (internal/Newton_krylov.h).
  /// `Run_report::newton_krylov_rounds` counts the rounds that took the truncated Newton step,
  /// `Run_report::cg_iterations` and `Run_report::hessian_products` their work, and
  /// `Run_report::fallbacks` the rounds that took the plain step.
  /// \pre as `run()`, and the terms have no smoothness term.
  /// \acceleratedRunParams
  Run_report run_newton_krylov(Positions& q, Rotations& R, unsigned iterations, double tolerance,
                               bool record_trace, const Progress& progress) const
  {
    Run run(*this, q, R, record_trace, progress);
    return internal::newton_krylov_rounds(run, iterations, tolerance);
  }
  /// @}
private:
  // The driver of one run (internal/Solver_run.h) reads the solver's state.
  typedef internal::Solver_run<Local_global_solver> Run;
  friend class internal::Solver_run<Local_global_solver>;

  // global_step() with a work buffer owned by the caller, so that the rounds of run() do not allocate.
  bool solve_positions(Positions& q, const Rotations& R, std::vector<internal::Padded_row3>& work) const
  {
    const internal::Cell_layout& layout = m_local.layout();
    return m_system.solve_positions(
      q, [&](std::size_t f) { return layout.rotated_rest(f, R); }, m_options.threads, work);
  }

  // local_step(q, R, fitting) with its arrays in `work`, the rotations computed from `start` if not null.
  void local_step(const Positions& q, Rotations& R, double* fitting, internal::Local_step_work& work,
                  const Rotations* start = nullptr) const
  {
    m_local.run(m_terms, m_options, q, R, fitting, work, start);
  }

  // Cell c's fitting energy, sum w |q_ij - R_c p_ij|^2 over its terms.
  double cell_fitting(const Positions& q, const Rotations& R, std::size_t c) const
  {
    double e = 0;
    for(std::size_t k = m_terms.cell_offsets[c]; k < m_terms.cell_offsets[c + 1]; ++k)
    {
      const Weighted_edge& t = m_terms.edges[k];
      e += t.w * ((q[t.i] - q[t.j]) - R[c] * internal::rest_edge(m_rest, t)).squaredNorm();
    }
    return e;
  }

  // f(c) for every cell, in parallel.
  template <class F>
  std::vector<double> per_cell(const F& f) const
  {
    const std::size_t nc = m_terms.num_cells();
    std::vector<double> values(nc);
    internal::parallel_chunks(nc, m_options.threads, [&](std::size_t begin, std::size_t end) {
      for(std::size_t c = begin; c < end; ++c)
        values[c] = f(c);
    });
    return values;
  }

  template <class F>
  double sum_per_cell(const F& f) const
  {
    // Per-cell values summed in cell order: the same total whatever the number of threads.
    const std::vector<double> values = per_cell(f);
    return std::accumulate(values.begin(), values.end(), 0.0);
  }

  Solver_options m_options;
  Energy_terms m_terms;
  Positions m_rest; // one per point
  internal::Laplacian_system m_system;
  internal::Local_step<ClosestRotationTraits> m_local;
  mutable std::unique_ptr<internal::Run_scratch> m_scratch =
    std::make_unique<internal::Run_scratch>(); // held by one run at a time
  mutable std::unique_ptr<std::mutex> m_scratch_mutex = std::make_unique<std::mutex>();
  double m_diagonal = 1.0;
  bool m_factored = false;
  std::size_t m_factorizations = 0;
  Weight_summary m_weights;
};

#ifdef ARAP_COMPILED_SOLVER
// A program that links the solver compiled once (src/Solver/Local_global_solver.cpp, the CMake target
// ARAP_compiled_solver) instantiates it in that unit only: a unit that runs a deformation spends about
// a quarter of its compile on the solver's instantiation otherwise.
extern template class Local_global_solver<Closest_rotation_traits_3>;
#endif

} // namespace ARAP

#endif // ARAP_LOCAL_GLOBAL_SOLVER_H
