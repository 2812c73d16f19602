// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_SOLVER_RUN_H
#define ARAP_INTERNAL_SOLVER_RUN_H

/// \file Solver/internal/Solver_run.h
/// \brief The driver of one run of `Local_global_solver`, plain or accelerated: the services the
/// rounds of internal/Anderson.h and internal/Lbfgs.h call (steps, energies, the distance rule, the
/// trace, the stopping rules).

#include <ARAP/Deformation_status.h>
#include <ARAP/Solver/Energy_terms.h>
#include <ARAP/Solver/Solver_options.h>
#include <ARAP/Solver/internal/Cell_layout.h>
#include <ARAP/Solver/internal/Distance_rule.h>
#include <ARAP/Solver/internal/Laplacian_system.h>
#include <ARAP/Solver/internal/Run_scratch.h>

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <string>

namespace ARAP {
namespace internal {

// The set-up and the services of one run, plain or accelerated (internal/Anderson.h,
// internal/Lbfgs.h): it leases the scratch and copies q and R into it, runs the steps in the
// scratch's arrays, records the rounds, and on success swaps the result into q and R. On failure q
// and R are left as they were.
template <class Solver>
class Solver_run
{
public:
  typedef typename Solver::Positions Positions;
  typedef typename Solver::Rotations Rotations;
  typedef typename Solver::Progress Progress;

  Solver_run(const Solver& solver, Positions& q, Rotations& R, bool record_trace, const Progress& progress)
      : m_solver(solver), m_q(q), m_R(R), m_record_trace(record_trace), m_progress(progress),
        m_lease(*solver.m_scratch, *solver.m_scratch_mutex, q, R), m_distance(solver.m_diagonal)
  {}

  internal::Run_scratch& scratch() const { return *m_lease; }
  // The length the distance rule's fractions are of.
  double diagonal() const { return m_distance.diagonal(); }
  Run_report& report() { return m_report; }
  const internal::Laplacian_system& system() const { return m_solver.m_system; }
  const Energy_terms& terms() const { return m_solver.m_terms; }
  // The cells' lists of the local step, which the right-hand side and the Hessians read too.
  const internal::Cell_layout& layout() const { return m_solver.m_local.layout(); }
  unsigned threads() const { return m_solver.m_options.threads; }
  const Solver_options& options() const { return m_solver.m_options; }
  double fitting_energy(const Positions& q, const Rotations& R) const { return m_solver.fitting_energy(q, R); }
  double handle_energy(const Positions& q) const { return m_solver.handle_energy(q); }
  bool has_progress() const { return bool(m_progress); }

  // The global step in the scratch's solve buffer.
  bool global_step(Positions& q, const Rotations& R) const { return m_solver.solve_positions(q, R, m_lease->solve); }
  // The local step in the scratch's arrays; `fitting`, if not null, receives the fitting and the
  // handle energy, what the accelerations minimise with the smoothness.
  // `start`, if not null, the rotations the closest-rotation iterations start from (else R).
  void local_step(const Positions& q, Rotations& R, double* fitting, const Rotations* start = nullptr) const
  {
    m_solver.local_step(q, R, fitting, m_lease->local, start);
    if(fitting && !m_solver.m_terms.soft_constraints.empty())
      *fitting += m_solver.handle_energy(q);
  }
  double smoothness_energy(const Rotations& R) const { return m_solver.smoothness_energy(R); }
  // Whether the local step reads the rotations it starts from (the smoothness term), so that the
  // rotations are part of the fixed-point map's state.
  bool rotations_are_state() const { return m_solver.m_terms.has_smoothness(); }
  // The first round of L-BFGS's and truncated Newton's runs: the plain first round, recorded with its
  // energy `energy`; false if its solve failed.
  bool start(double& energy)
  {
    if(!first_round(energy))
      return false;
    record(1, energy);
    return true;
  }
  // The energy's Armijo line search of L-BFGS's and truncated Newton's rounds: from the free positions
  // x of energy `energy`, tries x + t d for t = 1, 1/2, ... down to 1/512 in the candidate, the
  // rotations iterated from the current ones, until the energy falls by 1e-4 t `slope` (2 g.d);
  // `energy_next` and `step` receive the last try's energy and t. False if no try did, or `d` is not a
  // descent direction.
  bool line_search(const Eigen::VectorXd& x, const Eigen::VectorXd& d, double slope, double energy,
                   double& energy_next, double& step)
  {
    if(!d.allFinite() || !(slope < 0))
      return false;
    for(double t = 1.0; t > 1e-3; t *= 0.5)
    {
      step = t;
      system().scatter_free(x + t * d, m_lease->candidate_q);
      m_lease->candidate_R = m_lease->R;
      local_step(m_lease->candidate_q, m_lease->candidate_R, &energy_next);
      if(energy_next <= energy + 1e-4 * t * slope)
        return true;
    }
    return false;
  }
  // The plain first round of an accelerated run, in the scratch's state: false if its solve failed,
  // else `fitting` receives the fitting energy after it.
  bool first_round(double& fitting)
  {
    const Eigen::VectorXd before = system().gather_free(m_lease->q);
    if(!global_step(m_lease->q, m_lease->R))
      return false;
    local_step(m_lease->q, m_lease->R, &fitting);
    const double move = internal::largest_point_move(system().gather_free(m_lease->q), before);
    note_move(move, false, move, true);
    return true;
  }

  // The round about to be recorded moved the free points by at most `move` (a Newton round if
  // `quadratic`); `residual`, if not negative, is the length of x - G(x) it saw (NaN: not known).
  // `every_round`: the round computes that residual whether or not a trace is recorded, so that the
  // estimate may use it without making the run depend on the recording.
  void note_move(double move, bool quadratic, double residual, bool every_round)
  {
    m_distance.add_round(move, quadratic, every_round ? residual : -1.0);
    m_report.estimated_distance = m_distance.estimate();
    if(!(residual < 0))
      m_report.gradient_norm = residual / m_distance.diagonal();
  }
  // A round that knows the residual at its result, `end_residual` (truncated Newton's rounds, which
  // need it for the next round anyway): the estimate is at least half of it, and it is the report's.
  void note_move_to(double move, bool quadratic, double end_residual)
  {
    m_distance.add_round(move, quadratic, -1.0, end_residual);
    m_report.estimated_distance = m_distance.estimate();
    m_report.gradient_norm = end_residual / m_distance.diagonal();
  }
  // The distance rule's estimate after the last round (over the diagonal).
  double estimated_distance() const { return m_distance.estimate(); }
  // A distance to the minimum known otherwise (over the diagonal) raises the estimate to it.
  void raise_estimate(double distance)
  {
    m_distance.raise_to(distance);
    m_report.estimated_distance = m_distance.estimate();
  }
  // The fixed-point residual at the result, when it is computed after its round was recorded.
  void note_residual(double residual) { m_report.gradient_norm = residual / m_distance.diagonal(); }
  // The fixed-point residual's length at the positions q, from the half gradient g there (one solve).
  double residual_of(const Eigen::VectorXd& g) const
  {
    Eigen::VectorXd d = g;
    if(!apply_laplacian_inverse(d))
      return std::numeric_limits<double>::quiet_NaN();
    return internal::largest_point_length(d);
  }
  // Whether the trace is recorded (L-BFGS and Newton then compute the residual every round).
  bool records_trace() const { return m_record_trace; }
  // The distance rule after a round: true, the run marked converged, if the estimate is at most
  // `Solver_options::converge_to`.
  bool distance_rule_holds()
  {
    if(m_distance.estimate() <= m_solver.m_options.converge_to)
    {
      m_report.converged = true;
      m_report.stop = Stop_reason::distance_rule;
      return true;
    }
    return false;
  }

  // The rows of the Laplacian, half the gradient L q - b(R) over them, and d := L^-1 d (L-BFGS, Newton).
  const internal::Free_rows& laplacian_rows() const { return m_solver.m_system.laplacian_rows(m_solver.m_terms); }
  Eigen::VectorXd half_gradient(const internal::Free_rows& rows, const Positions& q, const Rotations& R) const
  {
    return m_solver.m_system.half_gradient(
      rows, q, [&](std::size_t f) { return m_solver.m_local.layout().rotated_rest(f, R); },
      m_solver.m_options.threads);
  }
  bool apply_laplacian_inverse(Eigen::VectorXd& d) const { return m_solver.m_system.apply_inverse(d, m_lease->solve); }

  // Round `ite` (from 1) is done, with energy `energy`.
  void record(unsigned ite, double energy)
  {
    m_report.iterations = ite;
    if(m_record_trace)
    {
      m_report.energy_trace.push_back(energy);
      m_report.handle_trace.push_back(m_solver.handle_energy(m_lease->q));
      m_report.distance_trace.push_back(m_report.estimated_distance);
      m_report.gradient_trace.push_back(m_report.gradient_norm);
    }
    if(m_progress)
      m_progress(ite, energy);
  }
  // An accelerated round `ite` keeps its candidate, of energy `energy`: it becomes the run's state.
  void accept_candidate(unsigned ite, double energy)
  {
    m_lease->q.swap(m_lease->candidate_q);
    m_lease->R.swap(m_lease->candidate_R);
    record(ite, energy);
  }
  // The stopping rule after an accelerated round `ite` of `iterations`: the distance rule with
  // `Solver_options::converge_to` > 0, else CGAL's, from the energy before the round and after:
  // true, the run marked converged, if the relative change is below `tolerance`. Then the
  // interrupt, if no rule held.
  bool stops(unsigned ite, unsigned iterations, double tolerance, double energy_last, double energy)
  {
    if(m_solver.m_options.converge_to > 0)
    {
      if(distance_rule_holds())
        return true;
    }
    else if(tolerance > 0.0 && ite < iterations && std::abs((energy_last - energy) / energy) < tolerance)
    {
      m_report.converged = true;
      m_report.stop = Stop_reason::energy_rule;
      return true;
    }
    return ite < iterations && interrupted();
  }
  // `Solver_options::interrupt` after a round: true, the run marked interrupted, if it asks to stop.
  bool interrupted()
  {
    if(!m_solver.m_options.interrupt || !m_solver.m_options.interrupt())
      return false;
    m_report.stop = Stop_reason::interrupted;
    return true;
  }
  // The report of a run whose linear solve of round `ite` failed.
  Run_report fail(unsigned ite)
  {
    m_report.stop = Stop_reason::failed;
    m_report.status = Deformation_report::failure(Deformation_status::non_finite_result,
                                                  "the linear solve produced a non-finite position at iteration " +
                                                    std::to_string(ite) + "; the input was left unchanged");
    return m_report;
  }
  // The report of a run that went to its end: q and R receive the scratch's positions and rotations.
  Run_report finish()
  {
    m_q.swap(m_lease->q);
    m_R.swap(m_lease->R);
    return m_report;
  }

private:
  const Solver& m_solver;
  Positions& m_q;
  Rotations& m_R;
  bool m_record_trace;
  const Progress& m_progress;
  const internal::Scratch_lease m_lease;
  internal::Distance_estimate m_distance;
  Run_report m_report;
};

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_SOLVER_RUN_H
