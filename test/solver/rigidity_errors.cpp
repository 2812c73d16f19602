// Local_global_solver::rigidity_errors() on hand-made cells, against closed forms: a rigid motion
// of every point gives 0 in every cell, a uniform scale by s gives (s - 1)^2, and the stretch of one
// edge of a cell gives that edge's share of the cell's weighted rest length.
#include <ARAP/Solver/Local_global_solver.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

#include "cgal_free.h"

namespace {

typedef ARAP::Local_global_solver<> Solver;

// Four points of a tetrahedron, two vertex-like cells over their edges with different weights, and
// a third cell whose only edge has weight 0; point 0 constrained.
struct Rigidity_cells
{
  ARAP::Energy_terms terms;
  Solver::Positions rest{{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0.3, 0.4, 1.5}};
  Solver solver;

  Rigidity_cells()
  {
    terms.num_points = 4;
    terms.edges = {{0, 1, 1.0}, {0, 2, 3.0}, {0, 3, 0.5}};
    terms.close_cell();
    terms.edges.insert(terms.edges.end(), {{1, 2, 2.0}, {2, 3, 0.25}, {3, 1, 1.0}});
    terms.close_cell();
    terms.edges.push_back({1, 3, 0.0});
    terms.close_cell();
    EXPECT_TRUE(solver.factor(terms, rest, {0, 1, 1, 1}));
  }
};

TEST(Rigidity_errors, a_rigid_motion_of_every_point_is_zero_in_every_cell)
{
  Rigidity_cells c;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(3, -1, 2);
  Solver::Positions q;
  for(const Eigen::Vector3d& p : c.rest)
    q.push_back(R * p + t);
  const std::vector<double> e = c.solver.rigidity_errors(q, Solver::Rotations(3, R));
  ASSERT_EQ(e.size(), 3u);
  for(double x : e)
    EXPECT_NEAR(x, 0.0, 1e-28);
}

TEST(Rigidity_errors, a_uniform_scale_by_s_is_s_minus_one_squared_with_the_identity)
{
  Rigidity_cells c;
  for(double s : {0.5, 1.0, 1.25, 3.0})
  {
    Solver::Positions q;
    for(const Eigen::Vector3d& p : c.rest)
      q.push_back(s * p);
    const std::vector<double> e = c.solver.rigidity_errors(q, Solver::Rotations(3, Eigen::Matrix3d::Identity()));
    ASSERT_EQ(e.size(), 3u);
    EXPECT_NEAR(e[0], (s - 1) * (s - 1), 1e-14) << "s " << s;
    EXPECT_NEAR(e[1], (s - 1) * (s - 1), 1e-14) << "s " << s;
    EXPECT_EQ(e[2], 0.0) << "a cell of weight 0 has no rest length to compare with";
  }
}

TEST(Rigidity_errors, one_stretched_edge_counts_with_its_weight_in_its_cells_only)
{
  Rigidity_cells c;
  // Point 1 moves along the edge 0-1 (rest length 1) to twice its distance from point 0: in cell 0
  // only that edge changes, by (1, 0, 0), so the error is w01 / sum w |p_ij|^2 = 1 / (1 + 3 * 4 +
  // 0.5 * |p3|^2). Cell 1 reads point 1 in two edges, 1-2 and 3-1, each changed by (1, 0, 0).
  Solver::Positions q = c.rest;
  q[1] = Eigen::Vector3d(2, 0, 0);
  const std::vector<double> e = c.solver.rigidity_errors(q, Solver::Rotations(3, Eigen::Matrix3d::Identity()));
  const double p3 = c.rest[3].squaredNorm();
  EXPECT_NEAR(e[0], 1.0 / (1.0 + 3.0 * 4.0 + 0.5 * p3), 1e-15);
  const double rest1 = 2.0 * (c.rest[1] - c.rest[2]).squaredNorm() + 0.25 * (c.rest[2] - c.rest[3]).squaredNorm() +
                       1.0 * (c.rest[3] - c.rest[1]).squaredNorm();
  EXPECT_NEAR(e[1], (2.0 + 1.0) / rest1, 1e-15);
  // The sum of the cells' numerators is the fitting energy.
  EXPECT_NEAR(e[0] * (1.0 + 3.0 * 4.0 + 0.5 * p3) + e[1] * rest1,
              c.solver.fitting_energy(q, Solver::Rotations(3, Eigen::Matrix3d::Identity())), 1e-14);
}

} // namespace
