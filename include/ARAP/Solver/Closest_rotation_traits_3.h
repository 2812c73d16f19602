// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_CLOSEST_ROTATION_TRAITS_3_H
#define ARAP_CLOSEST_ROTATION_TRAITS_3_H

/// \file Solver/Closest_rotation_traits_3.h
/// \brief The default closest-rotation computer, a model of CGAL's `DeformationClosestRotationTraits_3`.

#include <ARAP/Solver/internal/Instruction_set.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace ARAP {
namespace internal {

// Lane operations shared by the scalar Newton steps (double, with bool masks) and the ones that run
// four cells at once (Lanes4, with Lane_mask4 masks), so that both run one implementation. Masks
// combine with & | ^; vectors go by reference, since a 32-byte vector passed or returned by value
// has another ABI with -mavx than without (GCC warns about it).
ARAP_FORCE_INLINE bool lane_any(const bool& a) { return a; }
ARAP_FORCE_INLINE void lane_select(const bool& m, const double& a, double& b) { b = m ? a : b; }
ARAP_FORCE_INLINE void lane_inverse_sqrt(double& x) { x = 1.0 / std::sqrt(x); }

#if defined(__GNUC__)
// GCC's and Clang's vector extensions: one AVX operation, or two SSE2 ones without -mavx.
typedef double Lanes4 __attribute__((vector_size(32)));
typedef decltype(Lanes4() > Lanes4()) Lane_mask4; // each lane all ones (true) or all zeros
ARAP_FORCE_INLINE bool lane_any(const Lane_mask4& a) { return (a[0] | a[1] | a[2] | a[3]) != 0; }
ARAP_FORCE_INLINE void lane_select(const Lane_mask4& m, const Lanes4& a, Lanes4& b)
{ b = (Lanes4)(((Lane_mask4)a & m) | ((Lane_mask4)b & ~m)); }
ARAP_FORCE_INLINE void lane_inverse_sqrt(Lanes4& x)
{
  for(int l = 0; l < 4; ++l)
    x[l] = 1.0 / std::sqrt(x[l]);
}
#endif

} // namespace internal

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
  /// a few degrees of the new one): two to four steps of about a hundred flops each. The iterate is
  /// accepted only once the step is below 1e-10 and the Hessian is positive definite, which certifies
  /// the global maximum; anything else (a far or a rank-one start) takes `compute_close_rotation`.
  /// \param m the covariance of the cell.
  /// \param R on entry, a rotation to start from (e.g. the cell's previous rotation); on exit, the
  /// closest rotation to `m`.
  void compute_close_rotation_from(const Matrix& m, Matrix& R) const
  {
    double X[9];
    std::copy(R.data(), R.data() + 9, X);
    bool done;
    newton_from(m.data(), X, done);
    if(done)
      std::copy(X, X + 9, R.data());
    else
      compute_close_rotation(m, R);
  }

  /// \brief `compute_close_rotation_from()` on `count` cells at once: `R[k]` becomes the closest
  /// rotation to `m[k]`, warm-started from its value on entry.
  ///
  /// The same Newton steps, run on four cells side by side in vector registers when the compiler has
  /// vector extensions (GCC, Clang): two SSE2 operations per step of the four cells without `-mavx`,
  /// one with it; on x86-64 a copy compiled for AVX2 with FMA runs when the processor has them, even in
  /// a program built for the baseline x86-64 (internal/Instruction_set.h). A cell stops changing once it has
  /// converged, so its rotation does not depend on the cells it was grouped with: callers may split
  /// the cells among threads anyhow. The rotations equal `compute_close_rotation_from()`'s up to
  /// rounding. Cells whose steps do not converge take `compute_close_rotation()`.
  /// \param count the number of cells.
  /// \param m the covariances, `count` of them.
  /// \param R `count` rotations: on entry the starting points, on exit the closest rotations.
  void compute_close_rotations_from(std::size_t count, const Matrix* m, Matrix* R) const
  {
#if defined(__GNUC__)
#if ARAP_HAS_AVX2_COPY
    if(internal::use_avx2_copy())
    {
      rotations_in_lanes_avx2(count, m, R);
      return;
    }
#endif
    rotations_in_lanes(count, m, R);
#else
    for(std::size_t c = 0; c < count; ++c)
      compute_close_rotation_from(m[c], R[c]);
#endif
  }
  /// @}

private:
#if defined(__GNUC__)
  // compute_close_rotations_from() four cells at a time in the lanes of internal::Lanes4.
  ARAP_FORCE_INLINE void rotations_in_lanes(std::size_t count, const Matrix* m, Matrix* R) const
  {
    typedef internal::Lanes4 V;
    for(std::size_t first = 0; first < count; first += 4)
    {
      // A short last group repeats its last cell in the unused lanes.
      V mv[9] = {}, X[9] = {};
      for(std::size_t l = 0; l < 4; ++l)
      {
        const std::size_t c = std::min(first + l, count - 1);
        for(int k = 0; k < 9; ++k)
        {
          mv[k][l] = m[c].data()[k];
          X[k][l] = R[c].data()[k];
        }
      }
      internal::Lane_mask4 done;
      newton_from(mv, X, done);
      for(std::size_t l = 0; l < 4 && first + l < count; ++l)
      {
        if(done[l])
          for(int k = 0; k < 9; ++k)
            R[first + l].data()[k] = X[k][l];
        else
          compute_close_rotation(m[first + l], R[first + l]);
      }
    }
  }
#if ARAP_HAS_AVX2_COPY
  // The same, compiled for AVX2 with FMA: one 4-wide operation per step of the four cells.
  ARAP_TARGET_AVX2 void rotations_in_lanes_avx2(std::size_t count, const Matrix* m, Matrix* R) const
  { rotations_in_lanes(count, m, R); }
#endif
#endif

  // One Newton step of f(w) = trace(exp([w]) X m) at w = 0, on scalars (T = double) or on four cells
  // at once (T = internal::Lanes4), all matrices column-major. With C = X m, the gradient is the axial
  // vector of C - C^T and the Hessian H = trace(C) I - sym(C); w = H^-1 g through H's adjugate, and Y
  // = exp([w]) X through the unit quaternion (1, w/2), orthogonal to rounding and exact to O(|w|^3).
  // `ok` is false where H is not positive definite (X is not near the maximum, or the maximum is not
  // unique: relative thresholds) or w is not finite; `ww` = |w|^2.
  template <class T, class Mask>
  ARAP_FORCE_INLINE static void newton_step(const T m[9], const T X[9], T Y[9], Mask& ok, T& ww)
  {
    T C[9];
    for(int j = 0; j < 3; ++j)
      for(int i = 0; i < 3; ++i)
        C[i + 3 * j] = X[i] * m[3 * j] + X[i + 3] * m[1 + 3 * j] + X[i + 6] * m[2 + 3 * j];
    const T g0 = C[7] - C[5], g1 = C[2] - C[6], g2 = C[3] - C[1];
    const T t = C[0] + C[4] + C[8];
    const T h00 = t - C[0], h11 = t - C[4], h22 = t - C[8];
    const T h01 = -0.5 * (C[3] + C[1]), h02 = -0.5 * (C[6] + C[2]), h12 = -0.5 * (C[7] + C[5]);
    const T a00 = h11 * h22 - h12 * h12, a01 = h02 * h12 - h01 * h22, a02 = h01 * h12 - h02 * h11;
    const T a11 = h00 * h22 - h02 * h02, a12 = h01 * h02 - h00 * h12, a22 = h00 * h11 - h01 * h01;
    const T det = h00 * a00 + h01 * a01 + h02 * a02;
    const T scale = h00 + h11 + h22;
    const T scale2 = 1e-12 * scale * scale;
    // The leading minors h00, a22 and det tell positive definiteness.
    ok = (h00 > 0.0) & (a22 > scale2) & (det > scale2 * scale);
    const T inv = 1.0 / det;
    const T w0 = (a00 * g0 + a01 * g1 + a02 * g2) * inv;
    const T w1 = (a01 * g0 + a11 * g1 + a12 * g2) * inv;
    const T w2 = (a02 * g0 + a12 * g1 + a22 * g2) * inv;
    ww = w0 * w0 + w1 * w1 + w2 * w2;
    ok = ok & (ww < std::numeric_limits<double>::infinity()); // false for NaN too
    T r = 1.0 + 0.25 * ww;
    internal::lane_inverse_sqrt(r);
    const T qx = 0.5 * w0 * r, qy = 0.5 * w1 * r, qz = 0.5 * w2 * r;
    const T tx = 2.0 * qx, ty = 2.0 * qy, tz = 2.0 * qz;
    const T twx = tx * r, twy = ty * r, twz = tz * r;
    const T txx = tx * qx, txy = ty * qx, txz = tz * qx;
    const T tyy = ty * qy, tyz = tz * qy, tzz = tz * qz;
    const T Q[9] = {1.0 - (tyy + tzz), txy + twz, txz - twy, txy - twz, 1.0 - (txx + tzz),
                    tyz + twx, txz + twy, tyz - twx, 1.0 - (txx + tyy)};
    for(int j = 0; j < 3; ++j)
      for(int i = 0; i < 3; ++i)
        Y[i + 3 * j] = Q[i] * X[3 * j] + Q[i + 3] * X[1 + 3 * j] + Q[i + 6] * X[2 + 3 * j];
  }

  // Up to four Newton steps from X; true (per cell) once a step below 1e-10 was taken, with X the
  // rotation; false if a step failed or was too long (|w| > 1/2), or the steps ran out.
  template <class T, class Mask>
  ARAP_FORCE_INLINE static void newton_from(const T m[9], T X[9], Mask& done)
  {
    const Mask yes = (T() == T()); // true in every lane
    Mask active = yes;
    done = yes ^ yes;
    for(int step = 0; step < 4 && internal::lane_any(active); ++step)
    {
      T Y[9], ww;
      Mask ok;
      newton_step(m, X, Y, ok, ww);
      active = active & ok & (ww <= 0.25);
      for(int k = 0; k < 9; ++k)
        internal::lane_select(active, Y[k], X[k]);
      const Mask converged = active & (ww < 1e-20);
      done = done | converged;
      active = active & (converged ^ yes);
    }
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
    double Y[9], ww;
    bool ok;
    newton_step(m.data(), R.data(), Y, ok, ww);
    if(ok && ww <= 1e-6)
      std::copy(Y, Y + 9, R.data());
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
