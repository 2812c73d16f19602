// internal::Spd_factorization, the Cholesky factorization of the reduced Laplacian: every sparse
// method and ordering solves the system, on any number of threads with the same bits, runs the
// caller's work beside it exactly once, and refuses what is not positive definite.
#include <ARAP/Solver/internal/Spd_factorization.h>

#include <gtest/gtest.h>

#include <Eigen/SparseCore>

#include <atomic>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "cgal_free.h"

namespace {

// Factors U (given by its upper triangle) and solves U x = b on `threads` threads; returns the relative
// residual and, through `rows`, the solution in the factor's row order, through `method` the
// factorization's name; `sparse`, `ordering` and `beside` are given to the factorization.
double solve_and_residual(const Eigen::SparseMatrix<double>& U, const Eigen::MatrixXd& b, unsigned threads,
                          std::vector<ARAP::internal::Padded_row3>& rows, std::size_t* bins = nullptr,
                          std::string* method = nullptr,
                          ARAP::internal::Spd_factorization::Sparse_method sparse =
                            ARAP::internal::Spd_factorization::Sparse_method::by_flops,
                          ARAP::internal::Spd_factorization::Sparse_ordering ordering =
                            ARAP::internal::Spd_factorization::Sparse_ordering::by_flops,
                          const std::function<void()>& beside = std::function<void()>())
{
  const Eigen::Index n = U.rows();
  ARAP::internal::Spd_factorization f;
  if(!f.compute(U, threads, sparse, ordering, beside))
    return std::numeric_limits<double>::infinity();
  if(bins)
    *bins = f.parallel_bins();
  if(method)
    *method = f.name();
  rows.assign(std::size_t(n), {});
  for(Eigen::Index u = 0; u < n; ++u)
    rows[f.position()[std::size_t(u)]] = {{b(u, 0), b(u, 1), b(u, 2), 0.0}};
  f.solve_in_place(rows);
  Eigen::MatrixXd X(n, 3);
  for(Eigen::Index u = 0; u < n; ++u)
    for(int c = 0; c < 3; ++c)
      X(u, c) = rows[f.position()[std::size_t(u)]].v[c];
  const Eigen::SparseMatrix<double> A = U.selfadjointView<Eigen::Upper>();
  return (A * X - b).norm() / b.norm();
}


TEST(Solver, parallel_factorization_and_solves_solve_the_system_and_do_not_depend_on_the_thread_count)
{
  // A triangulated 150 x 150 grid Laplacian, plus a small diagonal shift: large enough for the
  // elimination tree to be split into parallel bins, for the factorization and for the solves.
  const int N = 150, n = N * N;
  std::vector<Eigen::Triplet<double>> t;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> weight(0.5, 2.0);
  std::vector<double> diagonal(std::size_t(n), 1e-3);
  const int steps[3][2] = {{1, 0}, {0, 1}, {1, 1}};
  for(int i = 0; i < N; ++i)
    for(int j = 0; j < N; ++j)
      for(const auto& s : steps)
        if(i + s[0] < N && j + s[1] < N)
        {
          const int a = i * N + j, b = (i + s[0]) * N + j + s[1];
          const double w = weight(random);
          t.emplace_back(a, b, -w);
          diagonal[std::size_t(a)] += w;
          diagonal[std::size_t(b)] += w;
        }
  for(int a = 0; a < n; ++a)
    t.emplace_back(a, a, diagonal[std::size_t(a)]);
  Eigen::SparseMatrix<double> U(n, n);
  U.setFromTriplets(t.begin(), t.end());
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, 3);

  // Both ways of factoring a sparse factor: the up-looking one (the default at this size), and
  // CHOLMOD's supernodal one with its columns read in place (the default above 400 flops per factor
  // entry); and the up-looking one on METIS's ordering (tried above 400 flops per AMD factor entry,
  // about a million vertices, and kept if its fill is lower).
  typedef ARAP::internal::Spd_factorization::Sparse_method Sparse_method;
  typedef ARAP::internal::Spd_factorization::Sparse_ordering Sparse_ordering;
  const std::tuple<Sparse_method, Sparse_ordering, std::string> methods[] = {
    {Sparse_method::by_flops, Sparse_ordering::by_flops, ARAP::internal::Spd_factorization::default_name()},
    {Sparse_method::up_looking, Sparse_ordering::amd, ARAP::internal::Spd_factorization::default_name()},
#if defined(ARAP_HAS_CHOLMOD)
    {Sparse_method::supernodal, Sparse_ordering::by_flops, "cholmod-supernodal"},
    {Sparse_method::up_looking, Sparse_ordering::metis, "cholmod-metis-up-looking"},
#endif
  };
  for(const auto& [sparse, ordering, expected] : methods)
  {
    std::vector<std::vector<ARAP::internal::Padded_row3>> solutions;
    for(unsigned threads : {1u, 2u, 3u, 0u})
    {
      std::vector<ARAP::internal::Padded_row3> x;
      std::size_t bins = 0;
      std::string method;
      // The caller's work beside the factorization runs once and leaves the factor as it is.
      std::atomic<int> beside_runs{0};
      std::vector<double> beside_output;
      const auto beside = [&] {
        ++beside_runs;
        beside_output.assign(std::size_t(n), 1.0);
      };
      EXPECT_LE(solve_and_residual(U, b, threads, x, &bins, &method, sparse, ordering, beside), 1e-12) << threads << " threads";
      EXPECT_EQ(beside_runs.load(), 1) << threads << " threads, " << expected;
      EXPECT_EQ(beside_output.size(), std::size_t(n));
      EXPECT_EQ(method, expected);
      if(threads != 1 && ARAP::internal::default_thread_count() > 1)
      {
        EXPECT_GE(bins, 2u) << threads << " threads, " << expected;
      }
      solutions.push_back(x);
    }
    // Every row, of the factor and of the solution, is computed by the same operations whichever
    // thread runs it.
    for(std::size_t s = 1; s < solutions.size(); ++s)
      for(int k = 0; k < n; ++k)
        for(int c = 0; c < 3; ++c)
          ASSERT_EQ(solutions[s][std::size_t(k)].v[c], solutions[0][std::size_t(k)].v[c]) << expected;
  }

  // A 3D grid (27-point neighbourhood, 8,000 unknowns): a dense factor as tetrahedral meshes give,
  // which the CHOLMOD build keeps and solves with CHOLMOD.
  {
    const int M = 20, m3 = M * M * M;
    std::vector<Eigen::Triplet<double>> t3;
    std::vector<double> d3(std::size_t(m3), 1e-3);
    for(int i = 0; i < M; ++i)
      for(int j = 0; j < M; ++j)
        for(int k = 0; k < M; ++k)
          for(int s = 1; s < 8; ++s)
          {
            const int di = s & 1, dj = (s >> 1) & 1, dk = (s >> 2) & 1;
            if(i + di >= M || j + dj >= M || k + dk >= M)
              continue;
            const int a = (i * M + j) * M + k, c = ((i + di) * M + j + dj) * M + k + dk;
            const double w = weight(random);
            t3.emplace_back(a, c, -w);
            d3[std::size_t(a)] += w;
            d3[std::size_t(c)] += w;
          }
    for(int a = 0; a < m3; ++a)
      t3.emplace_back(a, a, d3[std::size_t(a)]);
    Eigen::SparseMatrix<double> U3(m3, m3);
    U3.setFromTriplets(t3.begin(), t3.end());
    const Eigen::MatrixXd b3 = Eigen::MatrixXd::Random(m3, 3);
    std::vector<ARAP::internal::Padded_row3> x;
    std::string method;
    EXPECT_LE(solve_and_residual(U3, b3, 0, x, nullptr, &method), 1e-12);
#if defined(ARAP_HAS_CHOLMOD)
    EXPECT_EQ(method, "cholmod-supernodal");
#endif
  }

  // Not positive definite: refused, so that the solver can fall back to LU.
  Eigen::SparseMatrix<double> indefinite = U;
  indefinite.coeffRef(n / 2, n / 2) = -1.0;
  ARAP::internal::Spd_factorization f;
  EXPECT_FALSE(f.compute(indefinite, 0));
  // The caller's work beside it runs once also when the factorization fails, at once or midway, and
  // when there is nothing to factor.
  for(const auto& [sparse, ordering, expected] : methods)
  {
    std::atomic<int> beside_runs{0};
    const auto beside = [&] { ++beside_runs; };
    ARAP::internal::Spd_factorization g;
    EXPECT_FALSE(g.compute(indefinite, 0, sparse, ordering, beside)) << expected;
    EXPECT_EQ(beside_runs.load(), 1) << expected;
    EXPECT_FALSE(g.compute(Eigen::SparseMatrix<double>(-U), 0, sparse, ordering, beside)) << expected;
    EXPECT_EQ(beside_runs.load(), 2) << expected;
    EXPECT_TRUE(g.compute(Eigen::SparseMatrix<double>(0, 0), 0, sparse, ordering, beside)) << expected;
    EXPECT_EQ(beside_runs.load(), 3) << expected;
  }
}

} // namespace
