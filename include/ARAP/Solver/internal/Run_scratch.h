// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_RUN_SCRATCH_H
#define ARAP_INTERNAL_RUN_SCRATCH_H

/// \file Solver/internal/Run_scratch.h
/// \brief The arrays a run of `Local_global_solver` works in, kept by the solver from one run to the
/// next, and the lease that lends them to one run at a time.

#include <ARAP/Solver/internal/Local_step.h>
#include <ARAP/Solver/internal/Spd_factorization.h>

#include <Eigen/Core>
#include <Eigen/StdVector>

#include <cstddef>
#include <mutex>
#include <vector>

namespace ARAP {
namespace internal {

/// The arrays a run works in, kept from one run to the next: at a million points they hold hundreds
/// of megabytes, and fresh ones cost a page fault every 4 KiB the first time they are written, which
/// on a virtual machine costs more than copying into kept ones. The caller's q and R are swapped with
/// the kept copies at the end, so both stay faulted in.
struct Run_scratch
{
  typedef std::vector<Eigen::Vector3d> Positions;
  typedef std::vector<Eigen::Matrix3d, Eigen::aligned_allocator<Eigen::Matrix3d>> Rotations;

  Positions q, candidate_q;
  Rotations R, candidate_R;
  Rotations plain_R; // Anderson's plain round when the rotations are part of its state
  std::vector<Padded_row3> solve;
  Local_step_work local;
  Eigen::MatrixXd history_a, history_b; // Anderson's differences, L-BFGS's pairs
  Eigen::VectorXd x, g, f, f_prev, g_prev, x_next, free_q;

  /// Sizes the arrays and writes them once, so that their pages are faulted in while factoring
  /// (beside its sequential part) rather than in the first run; the candidates only for accelerated
  /// runs, which alone use them.
  void prepare(std::size_t num_points, std::size_t num_cells, std::size_t num_free, bool accelerated)
  {
    q.assign(num_points, Eigen::Vector3d::Zero());
    R.assign(num_cells, Eigen::Matrix3d::Zero());
    solve.assign(num_free, Padded_row3{});
    if(accelerated)
    {
      candidate_q = q;
      candidate_R = R;
    }
  }
};

/// A run's scratch: the solver's own if no other run holds it (runs on one solver from several
/// threads each get one), else one of its own.
class Scratch_lease
{
public:
  /// Takes `kept` if `mutex` is free, else a scratch of its own, and copies q and R into it.
  Scratch_lease(Run_scratch& kept, std::mutex& mutex, const Run_scratch::Positions& q, const Run_scratch::Rotations& R)
      : m_lock(mutex, std::try_to_lock), m_scratch(m_lock.owns_lock() ? kept : m_own)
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

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_RUN_SCRATCH_H
