// Truncated Newton rounds (Acceleration::newton_krylov) on closed forms and hand-made terms: the
// conjugate-gradient solve on a quadratic is exact, stops on negative curvature as Steihaug's method
// does, the matrix-free Hessian is the derivative of the gradient, and the rounds reach exact
// Newton's minimum, stationary, with their work counted.
#include <ARAP/Solver/Local_global_solver.h>

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <vector>

#include "lattice_block.h"

#include "cgal_free.h"

// A namespace of its own: the solver tests are compiled as one translation unit.
namespace newton_krylov_test {

typedef ARAP::Local_global_solver<> Solver;
using lattice_block::Block;

// A symmetric positive definite matrix with a spread spectrum, and a preconditioner close to it.
Eigen::MatrixXd spd(int n, double shift)
{
  Eigen::MatrixXd B(n, n);
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
      B(i, j) = std::sin(1.0 + 3.0 * i + 7.0 * j);
  Eigen::MatrixXd A = B * B.transpose();
  A.diagonal().array() += shift;
  return A;
}

// On a quadratic energy with a positive definite Hessian, a tight forcing term makes the solve
// exact: one round lands on the minimum. A stop cuts the solve between two steps.
TEST(Newton_krylov, a_quadratic_converges_in_one_round_with_an_exact_solve)
{
  const int n = 12;
  const Eigen::MatrixXd A = spd(n, 0.5), M = A.diagonal().asDiagonal();
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0), x0 = Eigen::VectorXd::Ones(n);
  const Eigen::VectorXd g = A * x0 - b;
  const Eigen::VectorXd z0 = M.ldlt().solve(g);
  Eigen::VectorXd s;
  ARAP::internal::Cg_result cg;
  auto product = [&](const Eigen::VectorXd& p, Eigen::VectorXd& out) { out = A * p; };
  auto precondition = [&](Eigen::VectorXd& v) {
    v = M.ldlt().solve(v);
    return true;
  };
  ASSERT_TRUE(ARAP::internal::truncated_cg(product, precondition, g, z0, 1e-14, 100, s, cg));
  EXPECT_TRUE(cg.converged);
  EXPECT_FALSE(cg.negative_curvature);
  EXPECT_LE(cg.iterations, unsigned(n) + 2);
  EXPECT_EQ(cg.products, cg.iterations);
  const Eigen::VectorXd minimum = A.ldlt().solve(b);
  EXPECT_LE((x0 + s - minimum).norm(), 1e-10 * minimum.norm());
  // With the Hessian itself as preconditioner the first step is the whole Newton step.
  const Eigen::VectorXd exact = A.ldlt().solve(g);
  auto exact_inverse = [&](Eigen::VectorXd& v) {
    v = A.ldlt().solve(v);
    return true;
  };
  ASSERT_TRUE(ARAP::internal::truncated_cg(product, exact_inverse, g, exact, 1e-10, 100, s, cg));
  EXPECT_EQ(cg.iterations, 1u);
  EXPECT_LE((x0 + s - minimum).norm(), 1e-12 * minimum.norm());
  // A loose forcing term stops early, on a descent direction.
  ASSERT_TRUE(ARAP::internal::truncated_cg(product, precondition, g, z0, 0.5, 100, s, cg));
  EXPECT_TRUE(cg.converged);
  EXPECT_LT(cg.iterations, 6u);
  EXPECT_LT(g.dot(s), 0);
  // A solve's `stop` is asked after each step but the last: true at its first ask ends the solve
  // after one step, marked interrupted (not converged), with that step's iterate, a descent direction.
  unsigned asked = 0;
  ASSERT_TRUE(ARAP::internal::truncated_cg(product, precondition, g, z0, 1e-14, 100, s, cg,
                                           ARAP::internal::No_record(), [&] { return ++asked >= 1; }));
  EXPECT_TRUE(cg.interrupted);
  EXPECT_FALSE(cg.converged);
  EXPECT_EQ(cg.iterations, 1u);
  EXPECT_EQ(asked, 1u);
  EXPECT_LT(g.dot(s), 0.0);
  asked = 0;
  ASSERT_TRUE(ARAP::internal::truncated_cg(product, precondition, g, z0, 1e-14, 3, s, cg,
                                           ARAP::internal::No_record(), [&] { return ++asked > 100; }));
  EXPECT_EQ(cg.iterations, 3u);
  EXPECT_EQ(asked, 2u); // never after the last step the budget allows
  EXPECT_FALSE(cg.interrupted);
}

// Steihaug's stop: a direction of non-positive curvature ends the solve; on the first direction the
// step is the preconditioned gradient's, later the last iterate, a descent direction either way.
TEST(Newton_krylov, negative_curvature_stops_the_solve_on_a_descent_direction)
{
  const int n = 10;
  Eigen::MatrixXd A = spd(n, 0.1);
  // Two strongly negative eigenvalues.
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(A);
  Eigen::VectorXd l = eigen.eigenvalues();
  l[0] = -5.0 * l[n - 1];
  l[1] = -3.0 * l[n - 1];
  A = eigen.eigenvectors() * l.asDiagonal() * eigen.eigenvectors().transpose();
  auto product = [&](const Eigen::VectorXd& p, Eigen::VectorXd& out) { out = A * p; };
  auto identity = [&](Eigen::VectorXd&) { return true; };
  // A gradient along a negative eigenvector: the first direction curves down.
  const Eigen::VectorXd g_down = eigen.eigenvectors().col(0);
  Eigen::VectorXd s;
  ARAP::internal::Cg_result cg;
  ASSERT_TRUE(ARAP::internal::truncated_cg(product, identity, g_down, g_down, 1e-12, 100, s, cg));
  EXPECT_TRUE(cg.negative_curvature);
  EXPECT_EQ(cg.iterations, 0u);
  EXPECT_EQ(cg.products, 1u);
  EXPECT_EQ((s + g_down).norm(), 0.0);
  // A gradient mostly along positive directions: some steps, then the stop, still descending.
  Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
  for(int i = 2; i < n; ++i)
    g += eigen.eigenvectors().col(i) * (1.0 + i);
  g += 0.3 * eigen.eigenvectors().col(0);
  ASSERT_TRUE(ARAP::internal::truncated_cg(product, identity, g, g, 1e-12, 100, s, cg));
  EXPECT_TRUE(cg.negative_curvature);
  EXPECT_GT(cg.iterations, 0u);
  EXPECT_EQ(cg.products, cg.iterations + 1);
  EXPECT_LT(g.dot(s), 0);
}

// The product is the derivative of the half gradient L x - b(R(x)), the rotations at their closest:
// central differences of the gradient along a direction agree with it to their truncation error.
TEST(Newton_krylov, the_hessian_product_is_the_derivative_of_the_gradient)
{
  const Block b = lattice_block::make_block(lattice_block::identity_labels(), 1.0);
  ARAP::Solver_options options;
  options.threads = 1;
  Solver solver(options);
  ASSERT_TRUE(solver.factor(b.terms, b.rest, b.is_free));
  // A few plain rounds: an interior point, where every cell is stretched and turned.
  Solver::Positions q = lattice_block::bent_targets(b, 1.0);
  Solver::Rotations R(b.terms.num_cells(), Eigen::Matrix3d::Identity());
  ASSERT_TRUE(solver.run(q, R, 3, 0).status);
  typedef ARAP::internal::Solver_run<Solver> Run;
  const Run::Progress none;
  Run run(solver, q, R, false, none);
  const ARAP::internal::Free_rows& rows = run.laplacian_rows();
  ARAP::internal::Hessian_product<Run> hessian(run, rows);
  hessian.prepare(q, R);
  const std::size_t nf = solver.num_free();
  Eigen::VectorXd d(Eigen::Index(3 * nf));
  for(Eigen::Index k = 0; k < d.size(); ++k)
    d[k] = std::sin(0.7 * double(k) + 0.2);
  Eigen::VectorXd hd;
  hessian(d, hd);
  const Eigen::VectorXd x = run.system().gather_free(q);
  auto gradient_at = [&](const Eigen::VectorXd& y) {
    Solver::Positions p = q;
    run.system().scatter_free(y, p);
    Solver::Rotations Rp = R;
    solver.local_step(p, Rp);
    return run.half_gradient(rows, p, Rp);
  };
  const double h = 1e-5;
  const Eigen::VectorXd difference = (gradient_at(x + h * d) - gradient_at(x - h * d)) / (2 * h);
  EXPECT_LE((difference - hd).norm(), 1e-6 * hd.norm()) << "product " << hd.norm();
  // The rotations' term matters here: the product is not the Laplacian's alone.
  Eigen::VectorXd laplacian_only = hd;
  for(std::size_t f = 0; f < nf; ++f)
  {
    Eigen::Vector3d acc = rows.diagonal[f] * d.segment<3>(Eigen::Index(3 * f));
    for(std::size_t k = rows.offsets[f]; k < rows.offsets[f + 1]; ++k)
      if(const std::int64_t g = run.system().free_index()[rows.point[k]]; g >= 0)
        acc -= rows.weight[k] * d.segment<3>(Eigen::Index(3 * g));
    laplacian_only.segment<3>(Eigen::Index(3 * f)) = acc;
  }
  EXPECT_GT((laplacian_only - hd).norm(), 1e-2 * hd.norm());
  // The product is symmetric, as a Hessian.
  Eigen::VectorXd e(d.size()), he;
  for(Eigen::Index k = 0; k < e.size(); ++k)
    e[k] = std::cos(1.3 * double(k));
  hessian(e, he);
  EXPECT_NEAR(e.dot(hd), d.dot(he), 1e-10 * std::abs(e.dot(hd)));
}

// The rounds reach exact Newton's minimum, to 1e-10 of the diagonal, where the plain residual (the
// gradient preconditioned by the Laplacian) is below the bound asked for; they count their work, and
// lower the energy at every round.
TEST(Newton_krylov, the_rounds_reach_exact_newtons_minimum_and_stop_stationary)
{
  const Block b = lattice_block::make_block(lattice_block::identity_labels(), 1.0);
  const Solver::Positions start = lattice_block::bent_targets(b, 1.0);
  const double diagonal = ARAP::internal::bounding_box_diagonal(b.rest);
  Solver::Positions newton, krylov;
  ASSERT_TRUE(lattice_block::run_block(b, start, ARAP::Acceleration::newton, 1e-12, 5000, 0, &newton).status);
  const ARAP::Run_report r = lattice_block::run_block(b, start, ARAP::Acceleration::newton_krylov, 1e-10, 5000, 0, &krylov);
  ASSERT_TRUE(r.status);
  EXPECT_EQ(r.stop, ARAP::Stop_reason::distance_rule);
  double distance = 0;
  for(std::size_t c = 0; c < krylov.size(); ++c)
    distance = std::max(distance, (krylov[c] - newton[c]).norm() / diagonal);
  EXPECT_LE(distance, 1e-10);
  // Stationary: the residual at the result is below the distance bound.
  EXPECT_LE(r.gradient_norm, 1e-10);
  EXPECT_GT(r.newton_krylov_rounds, 0u);
  EXPECT_EQ(r.newton_rounds, 0u);
  EXPECT_GE(r.cg_iterations, r.newton_krylov_rounds);
  EXPECT_GE(r.hessian_products, r.cg_iterations);
  EXPECT_LE(r.hessian_products, r.cg_iterations + r.iterations);
  // Far fewer rounds than L-BFGS needs to the same bound.
  Solver::Positions lbfgs;
  const ARAP::Run_report rl = lattice_block::run_block(b, start, ARAP::Acceleration::lbfgs, 1e-10, 5000, 0, &lbfgs);
  EXPECT_LT(r.iterations, rl.iterations);
  for(std::size_t k = 1; k < r.energy_trace.size(); ++k)
    EXPECT_LE(r.energy_trace[k], r.energy_trace[k - 1] * (1 + 1e-12)) << "round " << k;
}

} // namespace newton_krylov_test
