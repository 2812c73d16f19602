// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_CLOSEST_ROTATION_TRAITS_3_H
#define ARAP_CLOSEST_ROTATION_TRAITS_3_H

/// \file Closest_rotation_traits_3.h
/// \brief The default closest-rotation computer, a model of CGAL's `DeformationClosestRotationTraits_3`.

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>

namespace ARAP {

/// \ingroup PkgARAPRef
/// \brief Model of CGAL's `DeformationClosestRotationTraits_3` on `Eigen::Matrix3d`.
///
/// `compute_close_rotation(m, R)` returns the rotation `R` (det +1) maximising `trace(R m)`, that is the
/// minimiser of `sum w |q - R p|^2` for `m = sum w p q^T`.
///
/// With `m = U diag(s1, s2, s3) V^T` (s1 >= s2 >= s3 >= 0), the answer is
/// `R = v1 u1^T + v2 u2^T + (v1 x v2)(u1 x u2)^T`: the rotation taking the two dominant left singular
/// directions to the right ones. It needs only the two dominant eigenvectors of `m^T m`, which the
/// closed-form 3x3 symmetric eigen-solver gives, and it holds whatever s3 is: orientation-preserving
/// cells, reflections (s3 flipped) and flat one-rings (s3 = 0, as on the Botsch08 plane) all take the same
/// path, about five times cheaper than a 3x3 SVD. Only rank-one covariances (collinear cells, where the
/// rotation is not unique) and ill-conditioned ones fall back to a full SVD.
///
/// It has no state: one object may be used from several threads at once.
///
/// \cgalModels @ref DeformationClosestRotationTraits_3
class Closest_rotation_traits_3
{
public:
  typedef Eigen::Matrix3d Matrix; ///< a 3x3 matrix: covariances and rotations
  typedef Eigen::Vector3d Vector; ///< a 3-vector

  /// \name Linear algebra of the concept
  /// The operations CGAL's `Surface_mesh_deformation` performs through the traits. The package's
  /// solver works on `Eigen::Matrix3d` directly and calls only `compute_close_rotation()` (and
  /// `compute_close_rotation_from()`) of this model.
  /// @{

  /// \brief `result += w v1 v2^T`.
  /// \param result the matrix added to.
  /// \param w the weight.
  /// \param v1 the column vector.
  /// \param v2 the row vector (transposed).
  void add_scalar_t_vector_t_vector_transpose(Matrix& result, double w, const Vector& v1, const Vector& v2) const
  { result.noalias() += w * (v1 * v2.transpose()); }

  /// \brief `result += (w1 m1 + w2 m2) v`.
  /// \param result the vector added to.
  /// \param w1 the weight of `m1`.
  /// \param m1 the first matrix.
  /// \param w2 the weight of `m2`.
  /// \param m2 the second matrix.
  /// \param v the vector multiplied.
  void add__scalar_t_matrix_p_scalar_t_matrix__t_vector(Vector& result, double w1, const Matrix& m1,
                                                        double w2, const Matrix& m2, const Vector& v) const
  { result.noalias() += (w1 * m1 + w2 * m2) * v; }

  /// \brief `result += w (m1 + m2 + m3) v`.
  /// \param result the vector added to.
  /// \param w the weight.
  /// \param m1 the first matrix of the sum.
  /// \param m2 the second matrix of the sum.
  /// \param m3 the third matrix of the sum.
  /// \param v the vector multiplied.
  void add_scalar_t_matrix_sum_t_vector(Vector& result, double w, const Matrix& m1, const Matrix& m2,
                                        const Matrix& m3, const Vector& v) const
  { result.noalias() += w * (m1 + m2 + m3) * v; }

  /// \brief The squared norm `|v1 - m v2|^2`.
  /// \param v1 the vector subtracted from.
  /// \param m the matrix.
  /// \param v2 the vector multiplied by `m`.
  /// \return `|v1 - m v2|^2`.
  double squared_norm_vector_scalar_vector_subs(const Vector& v1, const Matrix& m, const Vector& v2) const
  { return (v1 - m * v2).squaredNorm(); }

  /// \brief The identity.
  /// \return the 3x3 identity matrix.
  Matrix identity_matrix() const { return Matrix::Identity(); }
  /// \brief The zero matrix.
  /// \return the 3x3 zero matrix.
  Matrix zero_matrix() const { return Matrix::Zero(); }
  /// \brief A vector from its coordinates.
  /// \param x the first coordinate.
  /// \param y the second coordinate.
  /// \param z the third coordinate.
  /// \return the vector `(x, y, z)`.
  Vector vector(double x, double y, double z) const { return Vector(x, y, z); }
  /// \brief One coordinate of a vector.
  /// \param v the vector.
  /// \param i the coordinate, 0, 1 or 2.
  /// \return coordinate `i` of `v`.
  double vector_coordinate(const Vector& v, int i) const { return v(i); }
  /// @}

  /// \name Closest rotation
  /// @{

  /// \brief The rotation closest to the covariance `m`: what the local step computes for every cell.
  ///
  /// `R` is the rotation (orthogonal, det +1) maximising `trace(R m)`, that is the minimiser of
  /// `sum w |q - R p|^2` for `m = sum w p q^T`. It comes from the two dominant eigenvectors of
  /// `m^T m`, polished by one Newton step; rank-one and ill-conditioned `m` take a full SVD instead.
  /// \param m the covariance of the cell.
  /// \param R receives the rotation; its value on entry is not read.
  void compute_close_rotation(const Matrix& m, Matrix& R) const
  {
    if(!from_dominant_pair(m, R))
      svd(m, R);
  }

  /// \brief The same rotation as `compute_close_rotation()`, warm-started from the rotation that `R`
  /// holds on entry.
  ///
  /// `Local_global_solver` calls it instead of `compute_close_rotation()` because it exists (an
  /// extension of CGAL's concept). Newton's method on `f(w) = trace(exp([w]) R m)` from the rotation
  /// that `R` holds on entry (the cell's rotation of the previous iteration, which is usually within
  /// a few degrees of the new one): two or three steps of a few dozen flops each. The iterate is
  /// accepted only once the step is below 1e-10 and the Hessian is positive definite, which certifies
  /// the global maximum; anything else (a far or a rank-one start) takes `compute_close_rotation`.
  /// \param m the covariance of the cell.
  /// \param R on entry, a rotation to start from (e.g. the cell's previous rotation); on exit, the
  /// closest rotation to `m`.
  void compute_close_rotation_from(const Matrix& m, Matrix& R) const
  {
    Matrix X = R;
    for(int step = 0; step < 4; ++step)
    {
      Vector w;
      if(!newton_step(m, X, w) || w.squaredNorm() > 0.25)
        break;
      const Eigen::Quaterniond q(1.0, 0.5 * w.x(), 0.5 * w.y(), 0.5 * w.z());
      X = q.normalized().toRotationMatrix() * X;
      if(w.squaredNorm() < 1e-20)
      {
        R = X;
        return;
      }
    }
    compute_close_rotation(m, R);
  }
  /// @}

private:
  // Newton step w of f(w) = trace(exp([w]) R m) at w = 0: with C = R m, the gradient is the axial vector
  // of C - C^T and the Hessian trace(C) I - sym(C). False if the Hessian is not positive definite (R is
  // then not near the maximum, or the maximum is not unique).
  static bool newton_step(const Matrix& m, const Matrix& R, Vector& w)
  {
    const Matrix C = R * m;
    const Vector g(C(1, 2) - C(2, 1), C(2, 0) - C(0, 2), C(0, 1) - C(1, 0));
    const Matrix H = C.trace() * Matrix::Identity() - 0.5 * (C + C.transpose());
    // H is symmetric 3x3: its adjugate solves the system in a few dozen flops, and its leading minors
    // (H00, adj22, det) tell positive definiteness.
    Matrix adj;
    adj(0, 0) = H(1, 1) * H(2, 2) - H(1, 2) * H(1, 2);
    adj(0, 1) = H(0, 2) * H(1, 2) - H(0, 1) * H(2, 2);
    adj(0, 2) = H(0, 1) * H(1, 2) - H(0, 2) * H(1, 1);
    adj(1, 1) = H(0, 0) * H(2, 2) - H(0, 2) * H(0, 2);
    adj(1, 2) = H(0, 1) * H(0, 2) - H(0, 0) * H(1, 2);
    adj(2, 2) = H(0, 0) * H(1, 1) - H(0, 1) * H(0, 1);
    adj(1, 0) = adj(0, 1);
    adj(2, 0) = adj(0, 2);
    adj(2, 1) = adj(1, 2);
    const double det = H(0, 0) * adj(0, 0) + H(0, 1) * adj(1, 0) + H(0, 2) * adj(2, 0);
    // Relative thresholds: a Hessian this close to singular means a non-unique rotation.
    const double scale = H.trace();
    if(!(H(0, 0) > 0) || !(adj(2, 2) > 1e-12 * scale * scale) || !(det > 1e-12 * scale * scale * scale))
      return false;
    w = adj * g / det;
    return w.allFinite();
  }

  static bool from_dominant_pair(const Matrix& m, Matrix& R)
  {
    Eigen::SelfAdjointEigenSolver<Matrix> eig;
    eig.computeDirect(m.transpose() * m);
    const Vector& lambda = eig.eigenvalues(); // increasing
    // s2 / s1 below 1e-6 (lambda ratio 1e-12): u2 would carry too few correct digits.
    if(!(lambda(2) > 0) || !(lambda(1) > 1e-12 * lambda(2)))
      return false;
    const Vector v1 = eig.eigenvectors().col(2);
    Vector v2 = eig.eigenvectors().col(1);
    v2 -= v1.dot(v2) * v1; // the closed-form solver's vectors are orthogonal to a few ulps only
    v2.normalize();
    Vector u1 = m * v1;
    u1.normalize();
    Vector u2 = m * v2;
    u2 -= u1.dot(u2) * u1;
    const double n2 = u2.norm();
    if(!(n2 > 0) || !u1.allFinite())
      return false;
    u2 /= n2;
    R.noalias() = v1 * u1.transpose() + v2 * u2.transpose() + v1.cross(v2) * u1.cross(u2).transpose();
    if(!R.allFinite())
      return false;
    newton_polish(m, R);
    return true;
  }

  // The closed-form eigenvectors carry errors up to ~1e-9 on nearly flat cells; one Newton step
  // squares that error away.
  static void newton_polish(const Matrix& m, Matrix& R)
  {
    Vector w;
    if(!newton_step(m, R, w) || w.squaredNorm() > 1e-6)
      return;
    // exp([w]) through the unit quaternion (1, w/2): orthogonal to rounding, exact to O(|w|^3).
    const Eigen::Quaterniond q(1.0, 0.5 * w.x(), 0.5 * w.y(), 0.5 * w.z());
    R = q.normalized().toRotationMatrix() * R;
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
