// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_SPD_FACTORIZATION_H
#define ARAP_INTERNAL_SPD_FACTORIZATION_H

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#if defined(ARAP_HAS_CHOLMOD)
#include <Eigen/CholmodSupport>
#endif

namespace ARAP {
namespace internal {

/// Cholesky factorization of the reduced Laplacian: CHOLMOD's supernodal factorization when the
/// package was built with it (dense kernels on the supernodes, all three coordinates solved in one
/// pass over the factor), Eigen's simplicial LLT with AMD ordering otherwise.
class Spd_factorization
{
public:
  typedef Eigen::SparseMatrix<double> Matrix;

#if defined(ARAP_HAS_CHOLMOD)
  // A matrix that is not positive definite is an answer here (the solver falls back to LU and
  // reports it), not something for CHOLMOD to print on stderr.
  Spd_factorization() { m_cholmod.cholmod().print = 0; }
#endif

  /// `A`: the upper triangle of the matrix. False if it is not (numerically) positive definite.
  bool compute(const Matrix& A)
  {
#if defined(ARAP_HAS_CHOLMOD)
    m_cholmod.compute(A);
    return m_cholmod.info() == Eigen::Success;
#else
    m_llt.compute(A);
    return m_llt.info() == Eigen::Success;
#endif
  }

  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const
  {
#if defined(ARAP_HAS_CHOLMOD)
    return m_cholmod.solve(b);
#else
    return m_llt.solve(b);
#endif
  }

  static const char* name()
  {
#if defined(ARAP_HAS_CHOLMOD)
    return "cholmod-supernodal";
#else
    return "eigen-simplicial-llt";
#endif
  }

private:
#if defined(ARAP_HAS_CHOLMOD)
  mutable Eigen::CholmodSupernodalLLT<Matrix, Eigen::Upper> m_cholmod;
#else
  Eigen::SimplicialLLT<Matrix, Eigen::Upper, Eigen::AMDOrdering<int>> m_llt;
#endif
};

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_SPD_FACTORIZATION_H
