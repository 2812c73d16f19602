// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_PLAIN_ROUNDS_H
#define ARAP_INTERNAL_PLAIN_ROUNDS_H

/// \file Solver/internal/Plain_rounds.h
/// \brief The plain local-global rounds of `Local_global_solver::run()` (`Acceleration::none`):
/// CGAL's iteration, round for round, over the run driver (internal/Solver_run.h).

#include <ARAP/Solver/Solver_options.h>
#include <ARAP/Solver/internal/Distance_rule.h>

#include <cmath>
#include <limits>

namespace ARAP {
namespace internal {

/// Up to `iterations` rounds of global then local step in `run`'s scratch, stopped by CGAL's rule
/// at `tolerance`, by the distance rule or, from the second round on, by the interrupt (`Local_global_solver::run()` says which energy the rule
/// reads). The energy is computed only when the rule, the trace or a progress callback needs it.
template <class Run>
Run_report plain_rounds(Run& run, unsigned iterations, double tolerance)
{
  auto& work_q = run.scratch().q;
  auto& work_R = run.scratch().R;
  Run_report& report = run.report();
  const Solver_options& options = run.options();
  const bool cgal_rule = options.smooth_update == Smooth_rotation_update::gauss_seidel;
  const bool distance_rule = options.converge_to > 0;
  double energy_this = 0, energy_last = 0;
  for(unsigned ite = 0; ite < iterations; ++ite)
  {
    // The step of the round is the fixed-point residual at the positions it starts from.
    run.system().gather_free(work_q, run.scratch().x);
    if(!run.global_step(work_q, work_R))
      return run.fail(ite + 1);
    run.local_step(work_q, work_R, nullptr);
    report.iterations = ite + 1;
    run.system().gather_free(work_q, run.scratch().x_next);
    const double move = largest_point_move(run.scratch().x_next, run.scratch().x);
    run.note_move(move, false, move, true);

    double fitting = std::numeric_limits<double>::quiet_NaN();
    double full = fitting;
    const bool rule = !distance_rule && tolerance > 0.0 && (ite + 1) < iterations;
    if(rule || run.records_trace() || run.has_progress())
    {
      fitting = run.fitting_energy(work_q, work_R);
      // CGAL's rule reads the fitting energy; with handles it is the fitting and the handle part.
      if(!run.terms().soft_constraints.empty())
        fitting += run.handle_energy(work_q);
      full = fitting + run.smoothness_energy(work_R);
    }
    run.record(ite + 1, full);
    if(distance_rule && run.distance_rule_holds())
      break;
    if(rule)
    {
      energy_last = energy_this;
      energy_this = cgal_rule ? fitting : full;
      if(ite != 0 && std::abs((energy_last - energy_this) / energy_this) < tolerance)
      {
        report.converged = true;
        report.stop = Stop_reason::energy_rule;
        break;
      }
    }
    if(ite != 0 && ite + 1 < iterations && run.interrupted())
      break;
  }
  return run.finish();
}

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_PLAIN_ROUNDS_H
