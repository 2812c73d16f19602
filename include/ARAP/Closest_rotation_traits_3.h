// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_CLOSEST_ROTATION_TRAITS_3_H
#define ARAP_CLOSEST_ROTATION_TRAITS_3_H

/// \file Closest_rotation_traits_3.h
/// The default closest-rotation computer, a model of CGAL's `DeformationClosestRotationTraits_3`.

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <cmath>

namespace ARAP {

/// \ingroup PkgARAPRef
/// Model of CGAL's `DeformationClosestRotationTraits_3` on `Eigen::Matrix3d`.
///
/// `compute_close_rotation(m, R)` returns the rotation `R` (det +1) maximising `trace(R m)`, that is the
/// minimiser of `sum w |q - R p|^2` for `m = sum w p q^T`. Well-conditioned, orientation-preserving
/// covariances (almost every cell of a smooth deformation) take the polar decomposition through the
/// closed-form symmetric eigen-solver of `m^T m`, about five times cheaper than a 3x3 SVD; the others
/// (reflections, rank-deficient cells such as flat one-rings) take a full SVD with the smallest
/// singular direction flipped, which is exact in those cases.
class Closest_rotation_traits_3
{
public:
  typedef Eigen::Matrix3d Matrix;
  typedef Eigen::Vector3d Vector;

  void add_scalar_t_vector_t_vector_transpose(Matrix& result, double w, const Vector& v1, const Vector& v2) const
  { result.noalias() += w * (v1 * v2.transpose()); }

  void add__scalar_t_matrix_p_scalar_t_matrix__t_vector(Vector& result, double w1, const Matrix& m1,
                                                        double w2, const Matrix& m2, const Vector& v) const
  { result.noalias() += (w1 * m1 + w2 * m2) * v; }

  void add_scalar_t_matrix_sum_t_vector(Vector& result, double w, const Matrix& m1, const Matrix& m2,
                                        const Matrix& m3, const Vector& v) const
  { result.noalias() += w * (m1 + m2 + m3) * v; }

  double squared_norm_vector_scalar_vector_subs(const Vector& v1, const Matrix& m, const Vector& v2) const
  { return (v1 - m * v2).squaredNorm(); }

  Matrix identity_matrix() const { return Matrix::Identity(); }
  Matrix zero_matrix() const { return Matrix::Zero(); }
  Vector vector(double x, double y, double z) const { return Vector(x, y, z); }
  double vector_coordinate(const Vector& v, int i) const { return v(i); }

  void compute_close_rotation(const Matrix& m, Matrix& R) const
  {
    if(!polar(m, R))
      svd(m, R);
  }

private:
  static bool polar(const Matrix& m, Matrix& R)
  {
    if(!(m.determinant() > 0))
      return false;
    // Below this eigenvalue ratio of m^T m the closed-form eigenvectors lose too many digits.
    const double threshold = std::sqrt(Eigen::NumTraits<double>::dummy_precision());
    Eigen::SelfAdjointEigenSolver<Matrix> eig;
    eig.computeDirect(m.transpose() * m);
    const Vector& lambda = eig.eigenvalues();
    if(!(lambda(0) > 0) || lambda(0) / lambda(2) < threshold)
      return false;
    const Vector inv_sqrt = lambda.cwiseSqrt().cwiseInverse();
    // m = U_p H with H = V diag(sqrt(lambda)) V^T; the rotation we want is U_p^T.
    Matrix up = m * eig.eigenvectors() * inv_sqrt.asDiagonal() * eig.eigenvectors().transpose();
    if(std::abs(up.squaredNorm() - 3.) > threshold || up.determinant() < 0)
      return false;
    R = up.transpose();
    return true;
  }

  static void svd(const Matrix& m, Matrix& R)
  {
    Eigen::JacobiSVD<Matrix> solver(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Matrix u = solver.matrixU();
    const Matrix& v = solver.matrixV();
    R = v * u.transpose();
    if(R.determinant() < 0)
    {
      u.col(2) *= -1; // singular values are sorted decreasingly: flip the least significant direction
      R = v * u.transpose();
    }
  }
};

} // namespace ARAP

#endif // ARAP_CLOSEST_ROTATION_TRAITS_3_H
