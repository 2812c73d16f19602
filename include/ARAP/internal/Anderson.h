// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_ANDERSON_H
#define ARAP_INTERNAL_ANDERSON_H

/// \file Anderson.h
/// \brief Anderson acceleration of the local-global map (`Acceleration::anderson`), over the run
/// driver of `Local_global_solver`.

#include <ARAP/Solver_options.h>
#include <ARAP/internal/Distance_rule.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace ARAP {
namespace internal {

/// The rounds of `Local_global_solver::run_anderson()` (see there), `depth` being
/// `Solver_options::anderson_depth`. `run` is the solver's run driver: its scratch holds the
/// positions and rotations of the run, and it gives the steps, the energy, the record of the rounds
/// and the free positions as one vector.
template <class Run>
Run_report anderson_rounds(Run& run, unsigned iterations, double tolerance, unsigned depth_option)
{
  auto& scratch = run.scratch();
  auto& work_q = scratch.q;
  auto& work_R = scratch.R;
  Run_report& report = run.report();

  // A plain first round: the rotations then belong to the positions.
  double fitting = 0;
  if(!run.first_round(fitting))
    return run.fail(1);
  double energy_accepted = fitting + run.smoothness_energy(work_R);
  run.record(1, energy_accepted);

  const std::size_t nf = run.system().num_free(), dim = 3 * nf;
  const Eigen::Index depth = Eigen::Index((std::max)(1u, depth_option));
  auto scatter = [&](const Eigen::VectorXd& x, auto& p) { run.system().scatter_free(x, p); };

  Eigen::MatrixXd& dF = scratch.history_a;
  Eigen::MatrixXd& dG = scratch.history_b;
  dF.resize(Eigen::Index(dim), depth);
  dG.resize(Eigen::Index(dim), depth);
  Eigen::Index stored = 0, next_column = 0;
  Eigen::VectorXd &x = scratch.x, &g = scratch.g, &f = scratch.f, &f_prev = scratch.f_prev, &g_prev = scratch.g_prev,
                  &x_next = scratch.x_next;
  run.system().gather_free(work_q, x);
  bool have_prev = false;
  auto& candidate_q = scratch.candidate_q;
  auto& candidate_R = scratch.candidate_R;
  candidate_R = work_R;
  for(unsigned ite = 1; ite < iterations; ++ite)
  {
    candidate_q = work_q;
    if(!run.global_step(candidate_q, work_R))
      return run.fail(ite + 1);
    run.system().gather_free(candidate_q, g);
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
    run.local_step(candidate_q, candidate_R, &fitting);
    double energy_next = fitting + run.smoothness_energy(candidate_R);
    if(stored > 0 && !(energy_next <= energy_accepted))
    {
      // The extrapolation raised the energy: take the plain step instead and forget the history.
      x_next = g;
      scatter(g, candidate_q);
      candidate_R = work_R;
      run.local_step(candidate_q, candidate_R, &fitting);
      energy_next = fitting + run.smoothness_energy(candidate_R);
      stored = 0;
      next_column = 0;
      have_prev = false;
      ++report.fallbacks;
    }
    run.note_move(largest_point_move(x_next, x), false, largest_point_length(f), true);
    x.swap(x_next);
    run.accept_candidate(ite + 1, energy_next);
    const double energy_last = energy_accepted;
    energy_accepted = energy_next;
    if(run.stops(ite + 1, iterations, tolerance, energy_last, energy_accepted))
      break;
  }
  return run.finish();
}

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_ANDERSON_H
