// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_LBFGS_H
#define ARAP_INTERNAL_LBFGS_H

/// \file Solver/internal/Lbfgs.h
/// \brief L-BFGS on the energy with the rotations minimised out (`Acceleration::lbfgs`), over the
/// run driver of `Local_global_solver`; Newton's rounds (`Acceleration::newton`, internal/Newton.h)
/// are tried inside these rounds, so the loop is here once, for both.

#include <ARAP/Solver/Solver_options.h>
#include <ARAP/Solver/internal/Distance_rule.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace ARAP {
namespace internal {

/// L-BFGS rounds without Newton's: the second-order direction `quasi_newton_rounds()` never tries.
struct No_second_order
{
  template <class Rows, class Positions>
  bool direction(const Rows&, const Positions&, const Eigen::VectorXd&, Eigen::VectorXd&)
  {
    return false;
  }
};

/// The rounds of `Local_global_solver::run_lbfgs()` and, with `newton` not null, of
/// `Local_global_solver::run_newton()`, `depth` being `Solver_options::lbfgs_depth`.
/// `newton->direction(rows, q, g, d)` sets `d` to the Newton direction at `q` for the half gradient
/// `g`, or returns false if the Hessian is not positive definite. `run` is the solver's run driver,
/// as for `anderson_rounds()`.
///
/// With the rotations at their closest, E(x) = min_R E(x, R) has the gradient 2 (L x - b(R(x))) in
/// the free positions x (the rotations' own derivative vanishes at their minimum), and a plain
/// round is the step -L^-1 (L x - b): preconditioned gradient descent. Each L-BFGS round takes the
/// direction of the last `depth` steps with L as the initial Hessian (one solve with the
/// factorization, as a plain round), halves the step until the energy falls by the Armijo amount,
/// and falls back to the plain step, which always does, when ten halvings do not (or the direction
/// does not descend); the history then restarts. The first round is a plain one. The Laplacian's
/// rows, which the gradient needs, are built at the first call after each `factor()` and kept.
///
/// With `newton` (`Newton_direction` has the Hessian), far from the minimum the Hessian is
/// indefinite (compressed cells curve down), so the rounds start as L-BFGS's. When a round lowers
/// the energy by less than 1e-4 of it, the next one factors the Hessian; if it is positive definite
/// and its step, halved until the energy falls by the Armijo amount (at most ten times), descends,
/// that round is a Newton round, and the next one tries again. Otherwise the round is an L-BFGS one,
/// and the next try waits twice as many rounds as the last (16 at first). A Newton round factors a
/// matrix of 3x3 blocks over the free points, two of them coupled when a cell holds both: several
/// times a plain round's factorization, once per round, in exchange for quadratic convergence near
/// the minimum. The sparsity is analysed once per call, at the first try.
template <class Run, class Second_order>
Run_report quasi_newton_rounds(Run& run, unsigned iterations, double tolerance, unsigned depth_option,
                               Second_order* newton)
{
  auto& scratch = run.scratch();
  auto& work_q = scratch.q;
  auto& work_R = scratch.R;
  Run_report& report = run.report();
  // A plain first round: the rotations then belong to the positions.
  double energy = 0;
  if(!run.start(energy))
    return run.fail(1);

  const auto& rows = run.laplacian_rows();
  const Eigen::Index depth = Eigen::Index((std::max)(1u, depth_option));
  const Eigen::Index dim = Eigen::Index(3 * run.system().num_free());
  Eigen::MatrixXd& steps = scratch.history_a;   // s_k = x_k+1 - x_k
  Eigen::MatrixXd& changes = scratch.history_b; // y_k = grad_k+1 - grad_k
  steps.resize(dim, depth);
  changes.resize(dim, depth);
  Eigen::VectorXd rho(depth), alpha(depth);
  Eigen::Index stored = 0, newest = -1;
  Eigen::VectorXd x = run.system().gather_free(work_q), g = run.half_gradient(rows, work_q, work_R);
  auto& candidate_q = scratch.candidate_q;
  auto& candidate_R = scratch.candidate_R;
  candidate_q = work_q;
  candidate_R = work_R;
  double energy_next = energy;
  double step = 1.0; // the fraction of the direction the last line search took
  // Tries `d` from x, halving it until the energy falls by the Armijo amount; `slope` is 2 g.d.
  auto line_search = [&](const Eigen::VectorXd& d, double slope) {
    return run.line_search(x, d, slope, energy, energy_next, step);
  };

  bool newton_now = false;
  unsigned wait = 0, backoff = 16;
  for(unsigned ite = 1; ite < iterations; ++ite)
  {
    bool accepted = false;
    if(newton && newton_now && wait == 0)
    {
      Eigen::VectorXd d;
      if(newton->direction(rows, work_q, g, d))
        accepted = line_search(d, 2.0 * g.dot(d));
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
      if(!run.apply_laplacian_inverse(d))
        return run.fail(ite + 1);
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
        if(!run.global_step(candidate_q, work_R))
          return run.fail(ite + 1);
        candidate_R = work_R;
        run.local_step(candidate_q, candidate_R, &energy_next);
      }
      if(wait > 0)
        --wait;
    }
    Eigen::VectorXd x_next = run.system().gather_free(candidate_q);
    Eigen::VectorXd g_next = run.half_gradient(rows, candidate_q, candidate_R);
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
    // The residual x - G(x) = L^-1 g costs a solve: every round only for the trace, else at the end.
    const bool last = ite + 1 == iterations;
    const double residual = run.records_trace() || last ? run.residual_of(g_next) : -1.0;
    // A whole Newton step is in the quadratic regime; a shortened one is not yet.
    run.note_move(largest_point_move(x_next, x), newton_round && step == 1.0, residual, false);
    x.swap(x_next);
    g.swap(g_next);
    run.accept_candidate(ite + 1, energy_next);
    const double energy_last = energy;
    energy = energy_next;
    // A Newton round is followed by another; an L-BFGS round by a try once the energy stalls.
    newton_now = newton_round || energy_last - energy < 1e-4 * std::abs(energy);
    if(run.stops(ite + 1, iterations, tolerance, energy_last, energy))
    {
      if(!run.records_trace() && !last)
        run.note_residual(run.residual_of(g));
      break;
    }
  }
  return run.finish();
}

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_LBFGS_H
