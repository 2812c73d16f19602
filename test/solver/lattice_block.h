// A block of points on a lattice with one rotation cell per point, its bottom and top layers
// constrained: the hand-made terms of the solver's tests (stopping_rule.cpp, newton_krylov.cpp).
#ifndef ARAP_TEST_LATTICE_BLOCK_H
#define ARAP_TEST_LATTICE_BLOCK_H

#include <ARAP/Solver/Local_global_solver.h>

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

namespace lattice_block {

typedef std::vector<Eigen::Vector3d> Positions;

// A block of nx * ny * nz points, one cell per point holding the edges to its lattice neighbours;
// `label[k]` is the index of lattice point k (a relabelling of the points and of the cells).
struct Block
{
  ARAP::Energy_terms terms;
  Positions rest;
  std::vector<char> is_free;
  std::vector<std::uint32_t> label;
};

// With `smoothness` > 0, each cell also lists its lattice neighbours' cells as smoothness
// neighbours, with the weight smoothness * scale^2 / (their number), one-sided as SR-ARAP's.
inline Block make_block(const std::vector<std::uint32_t>& label, double scale, double smoothness = 0)
{
  const std::uint32_t nx = 4, ny = 4, nz = 6, n = nx * ny * nz;
  Block b;
  b.label = label;
  std::vector<std::uint32_t> lattice_of(n);
  for(std::uint32_t k = 0; k < n; ++k)
    lattice_of[label[k]] = k;
  b.terms.num_points = n;
  b.rest.resize(n);
  b.is_free.assign(n, 1);
  for(std::uint32_t c = 0; c < n; ++c)
  {
    const std::uint32_t k = lattice_of[c], x = k % nx, y = (k / nx) % ny, z = k / (nx * ny);
    b.rest[c] = scale * Eigen::Vector3d(x + 0.1 * std::sin(1.0 * k), y + 0.1 * std::cos(2.0 * k), 1.2 * z);
    b.is_free[c] = (z == 0 || z == nz - 1) ? 0 : 1;
    std::vector<std::uint32_t> neighbours;
    auto link = [&](bool inside, std::uint32_t neighbour) {
      if(inside)
      {
        b.terms.edges.push_back(ARAP::Weighted_edge{c, label[neighbour], 1.0 + 0.05 * ((k + neighbour) % 3)});
        neighbours.push_back(label[neighbour]);
      }
    };
    link(x > 0, k - 1);
    link(x + 1 < nx, k + 1);
    link(y > 0, k - nx);
    link(y + 1 < ny, k + nx);
    link(z > 0, k - nx * ny);
    link(z + 1 < nz, k + nx * ny);
    b.terms.close_cell();
    if(smoothness > 0)
    {
      if(b.terms.neighbour_offsets.empty())
        b.terms.neighbour_offsets.push_back(0);
      for(std::uint32_t d : neighbours)
        b.terms.neighbours.push_back(ARAP::Cell_neighbour{d, smoothness * scale * scale / double(neighbours.size())});
      b.terms.neighbour_offsets.push_back(b.terms.neighbours.size());
    }
  }
  return b;
}

inline std::vector<std::uint32_t> identity_labels() { std::vector<std::uint32_t> l(96); std::iota(l.begin(), l.end(), 0u); return l; }

// The top layer bent over and shifted: a deformation that takes tens of plain rounds.
inline Positions bent_targets(const Block& b, double scale)
{
  Positions q = b.rest;
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, 0, 0)).toRotationMatrix();
  for(std::size_t c = 0; c < q.size(); ++c)
    if(!b.is_free[c] && b.rest[c].z() > 0)
      q[c] = turn * b.rest[c] + scale * Eigen::Vector3d(1.5, 0, 0);
  return q;
}

// A run of `a` from `start` on one thread, recording the trace; `result`, if not null, receives the
// positions; `interrupt`, if set, is the run's Solver_options::interrupt, asked inside rounds too if
// `inside_rounds`.
inline ARAP::Run_report run_block(const Block& b, const ARAP::Local_global_solver<>::Positions& start, ARAP::Acceleration a, double converge_to,
                           unsigned iterations, double tolerance, ARAP::Local_global_solver<>::Positions* result = nullptr,
                           std::function<bool()> interrupt = {}, bool inside_rounds = false)
{
  ARAP::Solver_options options;
  options.acceleration = a;
  options.converge_to = converge_to;
  options.threads = 1;
  options.interrupt = std::move(interrupt);
  options.interrupt_inside_rounds = inside_rounds;
  ARAP::Local_global_solver<> solver(options);
  EXPECT_TRUE(solver.factor(b.terms, b.rest, b.is_free));
  ARAP::Local_global_solver<>::Positions q = start;
  ARAP::Local_global_solver<>::Rotations R(b.terms.num_cells(), Eigen::Matrix3d::Identity());
  const ARAP::Run_report r = solver.run(q, R, iterations, tolerance, true);
  if(result)
    *result = q;
  return r;
}

} // namespace lattice_block

#endif // ARAP_TEST_LATTICE_BLOCK_H
