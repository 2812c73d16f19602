// Closest_rotation_traits_3, the local step's rotations: one at a time, warm-started and batched, the
// closest rotation for every kind of covariance, bitwise independent of how cells are grouped, and the
// AVX2 copy of the batched kernel equal to the baseline copy to rounding.
#include <ARAP/Solver/Closest_rotation_traits_3.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "../support/kernel_isa_guard.h"
#include "cgal_free.h"

using arap_test::Kernel_isa_guard;

namespace {

// The rotation maximising trace(R m), from a full SVD: the reference.
Eigen::Matrix3d svd_rotation(const Eigen::Matrix3d& m)
{
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d u = svd.matrixU();
  if((svd.matrixV() * u.transpose()).determinant() < 0)
    u.col(2) *= -1;
  return svd.matrixV() * u.transpose();
}

Eigen::Matrix3d random_rotation(std::mt19937& random, double max_angle)
{
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> angle(0, max_angle);
  const Eigen::Vector3d axis = Eigen::Vector3d(normal(random), normal(random), normal(random)).normalized();
  return Eigen::AngleAxisd(angle(random), axis).toRotationMatrix();
}

TEST(Rotations, warm_started_and_batched_rotations_are_the_closest_rotation)
{
  // Covariances of every kind the local step meets: generic, reflected (det < 0), flat (rank two, as
  // on a planar one-ring), nearly flat, and rank one (collinear, no unique answer: only a rotation is
  // asked for).
  const double pi = std::acos(-1.0);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> uniform(-1, 1), log_scale(-3, 3);
  std::vector<Eigen::Matrix3d> m, starts;
  std::vector<bool> unique;
  for(int k = 0; k < 400; ++k)
  {
    const Eigen::Matrix3d U = random_rotation(random, pi), V = random_rotation(random, pi);
    Eigen::Vector3d s(1.0, 0.2 + 0.8 * std::abs(uniform(random)), std::abs(uniform(random)));
    const int kind = k % 5;
    if(kind == 1)
      s.z() = -s.z();
    if(kind == 2)
      s.z() = 0;
    if(kind == 3)
      s.z() = 1e-9;
    if(kind == 4)
      s.y() = s.z() = 0;
    m.push_back(std::pow(10.0, log_scale(random)) * U * s.asDiagonal() * V.transpose());
    unique.push_back(kind != 4);
    // Starts near the answer (the local step's case), far from it, and the identity.
    const Eigen::Matrix3d answer = svd_rotation(m.back());
    const int start = (k / 5) % 3;
    starts.push_back(start == 0 ? Eigen::Matrix3d(random_rotation(random, 0.1) * answer)
                                : start == 1 ? random_rotation(random, pi) : Eigen::Matrix3d::Identity());
  }
  const ARAP::Closest_rotation_traits_3 traits;
  auto expect_rotation = [](const Eigen::Matrix3d& R, std::size_t k) {
    EXPECT_LE((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14) << k;
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14) << k;
  };
  std::vector<Eigen::Matrix3d> warm(m.size());
  for(std::size_t k = 0; k < m.size(); ++k)
  {
    Eigen::Matrix3d R;
    traits.compute_close_rotation(m[k], R);
    warm[k] = starts[k];
    traits.compute_close_rotation_from(m[k], warm[k]);
    expect_rotation(R, k);
    expect_rotation(warm[k], k);
    if(unique[k])
    {
      const Eigen::Matrix3d reference = svd_rotation(m[k]);
      EXPECT_LE((R - reference).cwiseAbs().maxCoeff(), 1e-12) << k;
      EXPECT_LE((warm[k] - reference).cwiseAbs().maxCoeff(), 1e-12) << k;
    }
    else
    {
      // Any rotation taking the one direction of m to its image is a maximiser.
      const Eigen::Matrix3d reference = svd_rotation(m[k]);
      EXPECT_NEAR((warm[k] * m[k]).trace(), (reference * m[k]).trace(), 1e-12 * m[k].norm()) << k;
    }
  }
  // Batched: the same rotations as one cell at a time (with the same instruction set: the AVX2 copy
  // rounds differently, which ill-conditioned cells amplify), and bitwise the same however the cells
  // are grouped (the local step splits them among threads), with either copy.
  std::vector<Eigen::Matrix3d> whole = starts, baseline = starts;
  traits.compute_close_rotations_from(m.size(), m.data(), whole.data());
  {
    const Kernel_isa_guard guard(ARAP::internal::Kernel_isa::baseline);
    traits.compute_close_rotations_from(m.size(), m.data(), baseline.data());
  }
  for(std::size_t k = 0; k < m.size(); ++k)
  {
    expect_rotation(whole[k], k);
    expect_rotation(baseline[k], k);
    EXPECT_LE((baseline[k] - warm[k]).cwiseAbs().maxCoeff(), 1e-14) << k;
    if(unique[k])
    {
      EXPECT_LE((whole[k] - svd_rotation(m[k])).cwiseAbs().maxCoeff(), 1e-12) << k;
    }
  }
  for(const auto isa : {ARAP::internal::Kernel_isa::automatic, ARAP::internal::Kernel_isa::baseline})
  {
    const Kernel_isa_guard guard(isa);
    const std::vector<Eigen::Matrix3d>& reference = isa == ARAP::internal::Kernel_isa::automatic ? whole : baseline;
    for(std::size_t group : {1u, 3u, 5u, 7u, 32u})
    {
      std::vector<Eigen::Matrix3d> pieces = starts;
      for(std::size_t first = 1; first < m.size(); first += group)
        traits.compute_close_rotations_from(std::min(group, m.size() - first), m.data() + first,
                                            pieces.data() + first);
      traits.compute_close_rotations_from(1, m.data(), pieces.data());
      for(std::size_t k = 0; k < m.size(); ++k)
        for(int e = 0; e < 9; ++e)
          ASSERT_EQ(pieces[k].data()[e], reference[k].data()[e]) << "group " << group << ", cell " << k;
    }
  }
}

TEST(Rotations, the_avx2_copy_of_the_batched_rotations_computes_what_the_baseline_computes)
{
  if(!ARAP::internal::processor_has_avx2_fma())
    GTEST_SKIP() << "no AVX2 copy in this build, or no AVX2 and FMA on this processor";
  using ARAP::internal::Kernel_isa;
  // Batched rotations: the same to rounding (the copies may contract products into fused multiply-adds).
  std::mt19937 random(5);
  std::uniform_real_distribution<double> uniform(-1, 1);
  std::vector<Eigen::Matrix3d> m(203), starts(203);
  for(std::size_t k = 0; k < m.size(); ++k)
  {
    for(int e = 0; e < 9; ++e)
      m[k].data()[e] = uniform(random);
    starts[k] = random_rotation(random, k % 2 ? 0.2 : 3.0) * svd_rotation(m[k]);
  }
  const ARAP::Closest_rotation_traits_3 traits;
  std::vector<Eigen::Matrix3d> baseline = starts, avx2 = starts;
  {
    const Kernel_isa_guard guard(Kernel_isa::baseline);
    traits.compute_close_rotations_from(m.size(), m.data(), baseline.data());
  }
  ASSERT_TRUE(ARAP::internal::use_avx2_copy());
  traits.compute_close_rotations_from(m.size(), m.data(), avx2.data());
  for(std::size_t k = 0; k < m.size(); ++k)
  {
    EXPECT_LE((avx2[k] - baseline[k]).cwiseAbs().maxCoeff(), 1e-13) << k;
    EXPECT_LE((avx2[k] - svd_rotation(m[k])).cwiseAbs().maxCoeff(), 1e-12) << k;
  }
}

} // namespace
