// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_ANDERSON_H
#define ARAP_INTERNAL_ANDERSON_H

/// \file Solver/internal/Anderson.h
/// \brief Anderson acceleration of the local-global map (`Acceleration::anderson`), over the run
/// driver of `Local_global_solver`.

#include <ARAP/Solver/Solver_options.h>
#include <ARAP/Solver/internal/Distance_rule.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace ARAP {
namespace internal {

/// How Anderson's rounds treat the rotations when the local step reads them (a smoothness term):
/// their entries join the positions in the extrapolated state, scaled by `rotation_length` times the
/// diagonal; an extrapolation is refused when its energy exceeds the plain round's by more than
/// `energy_slack` of it, and the history restarts when the fixed-point residual grew more than
/// `residual_growth` times over the round. The distance rule's move counts the rotations' change at
/// the same scale.
struct Rotation_state_rules
{
  /// A rotation change of 1 weighs as a move of this many diagonals.
  static constexpr double rotation_length = 1.0;
  /// The energy an extrapolation may exceed the plain round's by, relative to it.
  static constexpr double energy_slack = 1e-3;
  /// The growth of the residual over a round after which the history restarts.
  static constexpr double residual_growth = 2.0;
};

/// The rounds of `Local_global_solver::run_anderson()` (Peng et al. 2018, "Anderson Acceleration for
/// Geometry Optimization and Physics Simulation"), `depth` being `Solver_options::anderson_depth`.
/// `run` is the solver's run driver: its scratch holds the positions and rotations of the run, and it
/// gives the steps, the energy, the record of the rounds and the free positions as one vector. The
/// first round is a plain one.
///
/// Without a smoothness term the state is the free positions, the fixed-point map G(x) the global
/// step with the rotations of x; each round extrapolates from the last `depth` rounds, and the
/// extrapolation is kept only if its energy (after its local step) does not exceed the last
/// accepted one; otherwise the round falls back to the plain step, which is kept whatever its
/// energy, and the history restarts. The accepted energies therefore never rise when the plain
/// steps' do not: when the Laplacian is positive definite, the global and the local step are exact
/// minimisations. With one, the local step reads the rotations
/// it starts from, so the map's state is the positions and the rotations: extrapolating the
/// positions alone leaves the rotations to spread one ring of cells per round. The map's fixed
/// point (each cell's rotation fitted to its neighbours', as CGAL has it) is then not a minimum of
/// the energy, whose weights w_cd and w_dc of a pair differ: the rounds pass below its energy on
/// their way, so that the energy cannot judge them. `Rotation_state_rules` says what does: an
/// extrapolation is refused (the plain round taken, the history restarted) only if its energy exceeds
/// the plain round's by more than 1e-3 of it, and the history restarts when the fixed-point residual
/// grew more than twice over a round. A rotation change of 1 weighs as a move of the bounding-box
/// diagonal, and the local step at the extrapolated positions makes rotations of the extrapolated
/// matrices.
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

  const bool with_rotations = run.rotations_are_state();
  const std::size_t nf = run.system().num_free(), nc = with_rotations ? work_R.size() : 0;
  const Eigen::Index positions = Eigen::Index(3 * nf), dim = positions + Eigen::Index(9 * nc);
  const double rotation_length = Rotation_state_rules::rotation_length * run.diagonal();
  const Eigen::Index depth = Eigen::Index((std::max)(1u, depth_option));
  auto& free_q = scratch.free_q;
  // The state vector: the free positions, then (with rotations) each cell's nine entries.
  auto gather = [&](const auto& q, const auto& R, Eigen::VectorXd& v) {
    if(nc == 0)
    {
      run.system().gather_free(q, v);
      return;
    }
    run.system().gather_free(q, free_q);
    v.resize(dim);
    v.head(positions) = free_q;
    for(std::size_t c = 0; c < nc; ++c)
      v.segment<9>(positions + Eigen::Index(9 * c)) =
        rotation_length * Eigen::Map<const Eigen::Matrix<double, 9, 1>>(R[c].data());
  };
  auto scatter = [&](const Eigen::VectorXd& v, auto& q, auto& R) {
    run.system().scatter_free(v, q); // reads the positions' entries only
    for(std::size_t c = 0; c < nc; ++c)
      Eigen::Map<Eigen::Matrix<double, 9, 1>>(R[c].data()) =
        v.segment<9>(positions + Eigen::Index(9 * c)) / rotation_length;
  };

  Eigen::MatrixXd& dF = scratch.history_a;
  Eigen::MatrixXd& dG = scratch.history_b;
  dF.resize(dim, depth);
  dG.resize(dim, depth);
  Eigen::Index stored = 0, next_column = 0;
  Eigen::VectorXd &x = scratch.x, &g = scratch.g, &f = scratch.f, &f_prev = scratch.f_prev, &g_prev = scratch.g_prev,
                  &x_next = scratch.x_next;
  gather(work_q, work_R, x);
  bool have_prev = false, last_extrapolated = false;
  auto forget_history = [&]() {
    stored = 0;
    next_column = 0;
    have_prev = false;
    ++report.fallbacks;
  };
  auto& candidate_q = scratch.candidate_q;
  auto& candidate_R = scratch.candidate_R;
  auto& plain_R = scratch.plain_R;
  candidate_R = work_R;
  double plain_energy = 0;
  for(unsigned ite = 1; ite < iterations; ++ite)
  {
    candidate_q = work_q;
    if(!run.global_step(candidate_q, work_R))
      return run.fail(ite + 1);
    if(with_rotations)
    {
      // The plain round's rotations: the map's value, and the candidate if no extrapolation is kept.
      plain_R = work_R;
      run.local_step(candidate_q, plain_R, &fitting);
      plain_energy = fitting + run.smoothness_energy(plain_R);
    }
    gather(candidate_q, plain_R, g);
    f = g - x;
    if(with_rotations && last_extrapolated && f.norm() > Rotation_state_rules::residual_growth * f_prev.norm())
      forget_history();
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
    bool extrapolated = false;
    if(stored > 0)
    {
      const auto F = dF.leftCols(stored);
      Eigen::MatrixXd normal = F.transpose() * F;
      // A relative Tikhonov term keeps the tiny least-squares problem solvable when columns align.
      normal.diagonal().array() += 1e-10 * (normal.trace() / double(stored) + 1e-300);
      const Eigen::VectorXd gamma = normal.ldlt().solve(F.transpose() * f);
      if(gamma.allFinite())
      {
        x_next = g - dG.leftCols(stored) * gamma;
        extrapolated = true;
      }
    }
    double energy_next = plain_energy;
    if(!with_rotations)
    {
      scatter(x_next, candidate_q, candidate_R);
      candidate_R = work_R;
      run.local_step(candidate_q, candidate_R, &fitting);
      energy_next = fitting + run.smoothness_energy(candidate_R);
      if(stored > 0 && !(energy_next <= energy_accepted))
      {
        // The extrapolation raised the energy: take the plain step instead and forget the history.
        x_next = g;
        scatter(g, candidate_q, candidate_R);
        candidate_R = work_R;
        run.local_step(candidate_q, candidate_R, &fitting);
        energy_next = fitting + run.smoothness_energy(candidate_R);
        forget_history();
      }
    }
    else if(extrapolated)
    {
      // The extrapolated rotations are matrices, not rotations: the local step at the extrapolated
      // positions reads them as the neighbours' and makes rotations, iterating from the last ones.
      scatter(x_next, candidate_q, candidate_R);
      run.local_step(candidate_q, candidate_R, &fitting, &work_R);
      energy_next = fitting + run.smoothness_energy(candidate_R);
      if(!(energy_next <= plain_energy + Rotation_state_rules::energy_slack * std::abs(plain_energy)))
      {
        extrapolated = false;
        forget_history();
      }
      else
        gather(candidate_q, candidate_R, x_next); // the state holds the rotations the step made
    }
    if(with_rotations && !extrapolated)
    {
      x_next = g;
      run.system().scatter_free(g, candidate_q); // the rotations are plain_R's
      candidate_R = plain_R;
      energy_next = plain_energy;
    }
    last_extrapolated = extrapolated;
    // A rotation still to turn by d carries points by up to d times the diagonal: the rotations'
    // entries, scaled by it, count in the move the distance rule reads.
    double move = largest_point_move(x_next.head(positions), x.head(positions));
    for(std::size_t c = 0; c < nc; ++c)
    {
      const Eigen::Index at = positions + Eigen::Index(9 * c);
      move = (std::max)(move, (x_next.segment<9>(at) - x.segment<9>(at)).norm());
    }
    run.note_move(move, false, largest_point_length(f.head(positions)), true);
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
