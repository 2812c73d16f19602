// The local-global solver alone, on hand-made energy terms: rigid motions, repeated and concurrent
// runs, unconstrained components, negative weights and the LU fallback.
#include <ARAP/Solver/Local_global_solver.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

#include "cgal_free.h"

namespace {

TEST(Solver, chain_follows_a_rigid_motion_of_its_ends)
{
  // A bent chain of 6 points, one cell per point holding its two chain edges; ends constrained.
  ARAP::Energy_terms terms;
  terms.num_points = 6;
  for(std::uint32_t c = 0; c < 6; ++c)
  {
    if(c > 0)
      terms.edges.push_back(ARAP::Weighted_edge{c, c - 1, 1.0});
    if(c < 5)
      terms.edges.push_back(ARAP::Weighted_edge{c, c + 1, 1.0});
    terms.close_cell();
  }
  ARAP::Local_global_solver<>::Positions rest;
  for(int i = 0; i < 6; ++i)
    rest.emplace_back(i, 0.3 * i * i, 0.1 * i);
  std::vector<char> is_free{0, 1, 1, 1, 1, 0};
  ARAP::Local_global_solver<> solver;
  ASSERT_TRUE(solver.factor(terms, rest, is_free));
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.0, Eigen::Vector3d(0, 0, 1)).toRotationMatrix();
  ARAP::Local_global_solver<>::Positions q = rest;
  q[0] = R * rest[0];
  q[5] = R * rest[5];
  ARAP::Local_global_solver<>::Rotations rotations(6, Eigen::Matrix3d::Identity());
  // Two points and their images leave a rotation about their axis free; the chain must still keep
  // every length, and land on the rigid image when it starts there.
  for(int i = 1; i < 5; ++i)
    q[i] = R * rest[i];
  rotations.assign(6, R);
  const ARAP::Run_report r = solver.run(q, rotations, 5, 0, true);
  ASSERT_TRUE(r.status);
  for(int i = 0; i < 6; ++i)
    EXPECT_LE((q[i] - R * rest[i]).norm(), 1e-12);
  EXPECT_LE(r.energy_trace.back(), 1e-20);
}

TEST(Solver, soft_constraints_enter_the_global_step_and_the_energy)
{
  // Point 0 fixed, points 1 and 2 free on a chain; a soft handle at point 2, and one at the point
  // 0.5 (q_1 + q_2). With R = I the global step minimises a quadratic whose normal equations are
  // written out here.
  ARAP::Energy_terms terms;
  terms.num_points = 3;
  terms.edges = {{0, 1, 1.0}, {1, 2, 1.0}};
  terms.close_cell();
  terms.soft_constraints.push_back(ARAP::Soft_constraint{{2, 2, 2}, {1.0, 0.0, 0.0}, 2.0});
  terms.soft_constraints.push_back(ARAP::Soft_constraint{{1, 2, 0}, {0.5, 0.5, 0.0}, 4.0});
  typedef ARAP::Local_global_solver<> Solver;
  const Solver::Positions rest{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  Solver solver;
  ASSERT_TRUE(solver.factor(terms, rest, {0, 1, 1}));
  // The cell terms' diagonal is 2 at point 1 and 1 at point 2: a mean of 1.5.
  EXPECT_EQ(solver.handle_scale(), 1.5);
  Solver::Positions q = rest;
  Solver::Rotations R(1, Eigen::Matrix3d::Identity());
  EXPECT_FALSE(solver.run(q, R, 1, 0).status); // no targets yet
  const Eigen::Vector3d t0(2, 1, 0), t1(1.5, 2, 0);
  EXPECT_FALSE(solver.set_soft_targets({t0}));
  ASSERT_TRUE(solver.set_soft_targets({t0, t1}));
  ASSERT_TRUE(solver.global_step(q, R));
  // Normal equations of |q1 - q0 - e|^2 + |q2 - q1 - e|^2 + W0 |q2 - t0|^2 + W1 |(q1 + q2) / 2 - t1|^2.
  const double W0 = 2.0 * 1.5, W1 = 4.0 * 1.5;
  Eigen::Matrix2d A;
  A << 2 + W1 / 4, -1 + W1 / 4, -1 + W1 / 4, 1 + W0 + W1 / 4;
  const Eigen::Vector3d e(1, 0, 0);
  Eigen::Matrix<double, 2, 3> b;
  b.row(0) = (rest[0] + e - e + W1 / 2 * t1).transpose();
  b.row(1) = (e + W0 * t0 + W1 / 2 * t1).transpose();
  const Eigen::Matrix<double, 2, 3> x = A.ldlt().solve(b);
  EXPECT_LE((q[1] - x.row(0).transpose()).norm(), 1e-12);
  EXPECT_LE((q[2] - x.row(1).transpose()).norm(), 1e-12);
  const double handle = W0 * (q[2] - t0).squaredNorm() + W1 * (0.5 * (q[1] + q[2]) - t1).squaredNorm();
  EXPECT_NEAR(solver.handle_energy(q), handle, 1e-12 * handle);
  EXPECT_NEAR(solver.energy(q, R), solver.fitting_energy(q, R) + handle, 1e-12 * handle);
}

// A soft constraint on four points (a point of a tetrahedron) and one on the same point twice: the
// global step is the minimum of the whole energy (its central differences vanish), and the handle
// energy is the constraint's term.
TEST(Solver, a_soft_constraint_on_four_points_is_minimised_by_the_global_step)
{
  ARAP::Energy_terms terms;
  terms.num_points = 5;
  terms.edges = {{0, 1, 1.0}, {1, 2, 0.5}, {2, 3, 2.0}, {3, 4, 1.0}, {1, 3, 0.25}};
  terms.close_cell();
  terms.soft_constraints.push_back(ARAP::Soft_constraint{{1, 2, 3, 4}, {0.1, 0.2, 0.3, 0.4}, 3.0});
  terms.soft_constraints.push_back(ARAP::Soft_constraint{{4, 2, 4, 4}, {0.5, 0.25, 0.25, 0.0}, 1.0});
  typedef ARAP::Local_global_solver<> Solver;
  const Solver::Positions rest{{0, 0, 0}, {1, 0, 0}, {2, 0.5, 0}, {3, 0, 0.2}, {4, 0.1, 0}};
  Solver solver;
  ASSERT_TRUE(solver.factor(terms, rest, {0, 1, 1, 1, 1}));
  const Eigen::Vector3d t0(1, 2, 3), t1(5, -1, 0);
  ASSERT_TRUE(solver.set_soft_targets({t0, t1}));
  Solver::Positions q = rest;
  Solver::Rotations R(1, Eigen::Matrix3d::Identity());
  ASSERT_TRUE(solver.global_step(q, R));
  const double s = solver.handle_scale();
  const Eigen::Vector3d p0 = 0.1 * q[1] + 0.2 * q[2] + 0.3 * q[3] + 0.4 * q[4], p1 = 0.75 * q[4] + 0.25 * q[2];
  const double handle = 3.0 * s * (p0 - t0).squaredNorm() + 1.0 * s * (p1 - t1).squaredNorm();
  EXPECT_NEAR(solver.handle_energy(q), handle, 1e-12 * handle);
  const double h = 1e-3;
  for(std::size_t i = 1; i < 5; ++i)
    for(int k = 0; k < 3; ++k)
    {
      Solver::Positions plus = q, minus = q;
      plus[i][k] += h;
      minus[i][k] -= h;
      EXPECT_NEAR((solver.energy(plus, R) - solver.energy(minus, R)) / (2 * h), 0.0, 1e-8) << "point " << i;
    }
}

// A run keeps its arrays in the solver for the next one (Run_scratch): a second run from the same
// start, a run after a failed one, and two runs at once on one solver from two threads (one of them
// in arrays of its own) each give, bit for bit, what the first run gave; the failed run leaves its
// inputs as they were.
TEST(Solver, runs_give_the_same_bits_again_after_a_failure_and_two_at_once)
{
  const std::uint32_t width = 60, n = width * width;
  ARAP::Energy_terms terms;
  terms.num_points = n;
  for(std::uint32_t c = 0; c < n; ++c)
  {
    const std::uint32_t i = c / width, j = c % width;
    for(std::uint32_t d : {c - 1, c + 1, c - width, c + width})
      if((d == c - 1 && j > 0) || (d == c + 1 && j + 1 < width) || (d == c - width && i > 0) ||
         (d == c + width && i + 1 < width))
        terms.edges.push_back(ARAP::Weighted_edge{c, d, 1.0 + 0.1 * std::sin(double(c + d))});
    terms.close_cell();
  }
  using Solver = ARAP::Local_global_solver<>;
  Solver::Positions rest, start;
  std::vector<char> is_free(n, 1);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, 0, 0)).toRotationMatrix();
  for(std::uint32_t c = 0; c < n; ++c)
  {
    const double x = double(c % width), y = double(c / width);
    rest.emplace_back(x, y, 0.3 * std::sin(0.2 * x + 0.1 * y));
    const bool last_row = c / width == width - 1;
    is_free[c] = (c / width == 0 || last_row) ? 0 : 1;
    start.push_back(last_row ? Eigen::Vector3d(turn * rest.back() + Eigen::Vector3d(0, 0, 5)) : rest.back());
  }
  const auto same = [](const auto& a, const auto& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
  };
  for(ARAP::Acceleration acceleration : {ARAP::Acceleration::none, ARAP::Acceleration::anderson})
  {
    ARAP::Solver_options options;
    options.acceleration = acceleration;
    Solver solver(options);
    ASSERT_TRUE(solver.factor(terms, rest, is_free));
    const Solver::Rotations identity(n, Eigen::Matrix3d::Identity());
    auto run = [&](Solver::Positions& q, Solver::Rotations& R) { return solver.run(q, R, 15, 0); };
    Solver::Positions first_q = start;
    Solver::Rotations first_R = identity;
    ASSERT_TRUE(run(first_q, first_R).status);
    EXPECT_GT((first_q[n / 2] - rest[n / 2]).norm(), 0.1); // the middle moved

    Solver::Positions q = start;
    Solver::Rotations R = identity;
    ASSERT_TRUE(run(q, R).status);
    EXPECT_TRUE(same(q, first_q) && same(R, first_R)) << "second run, acceleration " << int(acceleration);

    Solver::Positions bad = start;
    bad[n - 1].x() = std::numeric_limits<double>::quiet_NaN();
    Solver::Positions bad_kept = bad;
    R = identity;
    EXPECT_EQ(run(bad, R).status.status, ARAP::Deformation_status::non_finite_result);
    EXPECT_TRUE(std::equal(bad.begin(), bad.end() - 1, bad_kept.begin()) && std::isnan(bad[n - 1].x()) &&
                same(R, identity));
    q = start;
    R = identity;
    ASSERT_TRUE(run(q, R).status);
    EXPECT_TRUE(same(q, first_q) && same(R, first_R)) << "after a failed run, acceleration " << int(acceleration);

    Solver::Positions q1 = start, q2 = start;
    Solver::Rotations R1 = identity, R2 = identity;
    bool ok1 = false, ok2 = false;
    std::thread other([&] { ok1 = bool(run(q1, R1).status); });
    ok2 = bool(run(q2, R2).status);
    other.join();
    EXPECT_TRUE(ok1 && ok2);
    EXPECT_TRUE(same(q1, first_q) && same(R1, first_R) && same(q2, first_q) && same(R2, first_R))
      << "two at once, acceleration " << int(acceleration);
  }
}

TEST(Solver, detects_an_unconstrained_component)
{
  ARAP::Energy_terms terms;
  terms.num_points = 4;
  // Points 0-1 linked, 2-3 linked, no edge between the pairs; only point 0 constrained.
  terms.edges = {{0, 1, 1.0}, {2, 3, 1.0}};
  terms.cell_offsets = {0, 1, 2};
  ARAP::Local_global_solver<>::Positions rest{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  ARAP::Local_global_solver<> solver;
  const ARAP::Deformation_report r = solver.factor(terms, rest, {0, 1, 1, 1});
  EXPECT_EQ(r.status, ARAP::Deformation_status::unconstrained_region);
  EXPECT_TRUE(r.index == 2 || r.index == 3);
}

TEST(Solver, negative_weights_are_counted_and_an_indefinite_laplacian_falls_back_to_lu)
{
  // Point 0 fixed, 1 and 2 free; the free-free weight -5 makes the reduced Laplacian
  // [[1 - 5, 5], [5, 1 - 5]] indefinite: Cholesky must refuse it, and the solver says so.
  ARAP::Energy_terms terms;
  terms.num_points = 3;
  terms.edges = {{1, 0, 1.0}, {1, 2, -5.0}, {2, 0, 1.0}, {2, 1, -5.0}};
  terms.cell_offsets = {0, 0, 2, 4};
  ARAP::Local_global_solver<>::Positions rest{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  ARAP::Local_global_solver<> keep;
  ASSERT_TRUE(keep.factor(terms, rest, {0, 1, 1}));
  EXPECT_TRUE(keep.fell_back_to_lu());
  EXPECT_STREQ(keep.factorization(), "eigen-sparse-lu");
  EXPECT_EQ(keep.weights().terms, 4u);
  EXPECT_EQ(keep.weights().negative, 2u);
  EXPECT_EQ(keep.weights().clamped, 0u);
  EXPECT_EQ(keep.weights().most_negative, -5.0);
  // The LU solve still solves the system: the rest pose with identity rotations stays put.
  ARAP::Local_global_solver<>::Positions q = rest;
  ARAP::Local_global_solver<>::Rotations rotations(3, Eigen::Matrix3d::Identity());
  ASSERT_TRUE(keep.global_step(q, rotations));
  for(int i = 0; i < 3; ++i)
    EXPECT_LE((q[i] - rest[i]).norm(), 1e-12);

  // Clamped, the free points hang on their positive edges only: Cholesky again.
  ARAP::Solver_options options;
  options.negative_weights = ARAP::Negative_weights::clamp;
  ARAP::Local_global_solver<> clamp(options);
  ASSERT_TRUE(clamp.factor(terms, rest, {0, 1, 1}));
  EXPECT_FALSE(clamp.fell_back_to_lu());
  EXPECT_EQ(clamp.weights().negative, 2u);
  EXPECT_EQ(clamp.weights().clamped, 2u);
  // Clamping can cut a free point off: then it is an unconstrained region, not a silent solve.
  ARAP::Energy_terms cut;
  cut.num_points = 3;
  cut.edges = {{1, 0, 1.0}, {2, 1, -1.0}};
  cut.cell_offsets = {0, 0, 1, 2};
  EXPECT_EQ(clamp.factor(cut, rest, {0, 1, 1}).status, ARAP::Deformation_status::unconstrained_region);
}

} // namespace
