// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_LAPLACIAN_FACTORIZATION_H
#define ARAP_INTERNAL_LAPLACIAN_FACTORIZATION_H

/// \file Solver/internal/Laplacian_factorization.h
/// \brief The factorization of the global step's reduced Laplacian and its solves: the seam where a
/// new linear solver goes (@ref extending).

#include <ARAP/Solver/internal/Spd_factorization.h>
#include <ARAP/Solver/internal/parallel.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace ARAP {
namespace internal {
/// \brief The factorization of the reduced Laplacian and its solves, whichever it is: Cholesky
/// (`Spd_factorization`), or sparse LU when the matrix is not positive definite.
///
/// The callers see unknowns in their own order only: the permutation and the row layout of each
/// factorization stay in here, so that another linear solver is a change of this class alone.
class Laplacian_factorization
{
public:
  typedef Eigen::SparseMatrix<double> Matrix;

  /// Factors `U`, the upper triangle of the reduced Laplacian: Cholesky, or sparse LU if it is not
  /// positive definite. `beside` runs exactly once, beside the Cholesky factorization's sequential
  /// part (`Spd_factorization::compute()`), or at once when there is no unknown.
  Deformation_report compute(const Matrix& U, unsigned threads, const std::function<void()>& beside)
  {
    m_use_lu = false;
    m_llt.reset();
    m_lu.reset();
    if(U.rows() == 0)
    {
      beside();
      return Deformation_report::ok();
    }
    m_llt = std::make_unique<Spd_factorization>();
    if(m_llt->compute(U, threads, Spd_factorization::Sparse_method::by_flops,
                      Spd_factorization::Sparse_ordering::by_flops, beside))
      return Deformation_report::ok();
    m_llt.reset();
    m_use_lu = true;
    m_lu = std::make_unique<Sparse_lu>();
    const Matrix L = U.selfadjointView<Eigen::Upper>();
    m_lu->compute(L);
    if(m_lu->info() != Eigen::Success)
      return Deformation_report::failure(Deformation_status::factorization_failed,
                                         "the sparse factorization of the Laplacian failed (" + m_lu->lastErrorMessage() +
                                           "); check the mesh for degenerate or inverted elements");
    return Deformation_report::ok();
  }

  /// Whether the last `compute()` fell back to sparse LU.
  bool is_lu() const { return m_use_lu; }

  /// The factorization's name (`Local_global_solver::factorization()`).
  const char* name() const
  {
    if(m_use_lu)
      return "eigen-sparse-lu";
    return m_llt ? m_llt->name() : Spd_factorization::default_name();
  }

  /// Solves for the three coordinate columns of `nf` unknowns: `rhs(f)` gives row f of the
  /// right-hand side (called on `threads` threads), `store(f, x)` receives row f of the solution, once
  /// all of it is known to be finite. False, with no `store()` call, if it is not.
  template <class Rhs, class Store>
  bool solve(std::size_t nf, unsigned threads, const Rhs& rhs, const Store& store, std::vector<Padded_row3>& work) const
  {
    typedef Eigen::Vector3d Vector3;
    if(m_use_lu)
    {
      Eigen::MatrixXd b(static_cast<Eigen::Index>(nf), 3);
      parallel_chunks(nf, threads, [&](std::size_t begin, std::size_t end) {
        for(std::size_t f = begin; f < end; ++f)
          b.row(Eigen::Index(f)) = rhs(f).transpose();
      });
      const Eigen::MatrixXd x = m_lu->solve(b);
      if(!x.allFinite())
        return false;
      for(std::size_t f = 0; f < nf; ++f)
        store(f, x.row(Eigen::Index(f)).transpose());
      return true;
    }
    work.resize(nf);
    const std::vector<std::uint32_t>& row_of = m_llt->position();
    parallel_chunks(nf, threads, [&](std::size_t begin, std::size_t end) {
      for(std::size_t f = begin; f < end; ++f)
      {
        const Vector3 acc = rhs(f);
        Padded_row3& b = work[row_of[f]];
        b.v[0] = acc.x();
        b.v[1] = acc.y();
        b.v[2] = acc.z();
        b.v[3] = 0.0;
      }
    });
    m_llt->solve_in_place(work);
    // Both passes on all threads: the solution is in the factor's order, so copying it back reads it
    // scattered, and one thread alone waits on memory.
    std::atomic<bool> finite{true};
    parallel_chunks(nf, threads, [&](std::size_t begin, std::size_t end) {
      for(std::size_t r = begin; r < end; ++r)
        if(const Padded_row3& x = work[r]; !(std::isfinite(x.v[0]) && std::isfinite(x.v[1]) && std::isfinite(x.v[2])))
        {
          finite.store(false, std::memory_order_relaxed);
          return;
        }
    });
    if(!finite.load(std::memory_order_relaxed))
      return false;
    parallel_chunks(nf, threads, [&](std::size_t begin, std::size_t end) {
      for(std::size_t f = begin; f < end; ++f)
      {
        const Padded_row3& x = work[row_of[f]];
        store(f, Vector3(x.v[0], x.v[1], x.v[2]));
      }
    });
    return true;
  }

  /// d := L^-1 d, `d` holding x, y, z of each of the `nf` unknowns in turn; false if the result is
  /// not finite.
  bool solve_in_place(std::size_t nf, Eigen::VectorXd& d, std::vector<Padded_row3>& work) const
  {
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
        Padded_row3& b = work[row_of[f]];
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

private:
  typedef Eigen::SparseLU<Matrix, Eigen::COLAMDOrdering<int>> Sparse_lu;
  std::unique_ptr<Spd_factorization> m_llt;
  std::unique_ptr<Sparse_lu> m_lu;
  bool m_use_lu = false;
};

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_LAPLACIAN_FACTORIZATION_H
