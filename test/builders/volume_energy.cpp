// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The volume energy builders (Volume_energy_builders.h): the cotangent weights of a tetrahedron
// against closed forms and the dihedral angle formula, and the Laplacian they make, which vanishes on
// linear functions at interior vertices.
#include <ARAP/Energies/Volume_energy_builders.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <random>
#include <set>
#include <vector>

#include "../support/tet_meshes.h"

using namespace arap_tet_test;

namespace {

// The Tet_region of a whole mesh: every vertex a cell.
ARAP::Tet_region whole_region(const Tet_mesh& mesh, const std::vector<Eigen::Vector3d>& rest)
{
  ARAP::Tet_region region;
  region.num_points = mesh.number_of_vertices();
  region.rest = &rest;
  for(const auto& c : mesh.cells())
    region.tets.push_back({{std::uint32_t(c[0]), std::uint32_t(c[1]), std::uint32_t(c[2]), std::uint32_t(c[3])}});
  region.num_vertex_cells = mesh.number_of_vertices();
  std::vector<std::vector<std::uint32_t>> around(mesh.number_of_vertices());
  for(std::size_t t = 0; t < region.tets.size(); ++t)
    for(std::uint32_t v : region.tets[t])
      around[v].push_back(std::uint32_t(t));
  region.incident_offsets.assign(1, 0);
  for(const auto& a : around)
  {
    region.incident.insert(region.incident.end(), a.begin(), a.end());
    region.incident_offsets.push_back(region.incident.size());
  }
  return region;
}

// The interior dihedral angle of tetrahedron p at edge (k, l), from the two faces (k, l, i) and
// (k, l, j): an independent route to the cotangent weight of edge (i, j).
double dihedral_cotangent(const Eigen::Vector3d& pi, const Eigen::Vector3d& pj, const Eigen::Vector3d& pk,
                          const Eigen::Vector3d& pl)
{
  const Eigen::Vector3d e = (pl - pk).normalized();
  Eigen::Vector3d a = pi - pk, b = pj - pk;
  a -= a.dot(e) * e;
  b -= b.dot(e) * e;
  const double cos_theta = a.dot(b) / (a.norm() * b.norm());
  const double sin_theta = a.cross(b).norm() / (a.norm() * b.norm());
  return cos_theta / sin_theta;
}

TEST(Tet_cotangent_weights, regular_tetrahedron)
{
  // Edge a = 2 sqrt(2); dihedral angle arccos(1/3), cot = 1/(2 sqrt 2): w = a cot / 6 = 1/6.
  const Eigen::Vector3d p0(1, 1, 1), p1(1, -1, -1), p2(-1, 1, -1), p3(-1, -1, 1);
  std::array<double, 6> w;
  double volume = 0;
  ASSERT_TRUE(ARAP::tet_cotangent_weights(p0, p1, p2, p3, w, &volume));
  EXPECT_NEAR(volume, 8.0 / 3.0, 1e-14);
  for(double x : w)
    EXPECT_NEAR(x, 1.0 / 6.0, 1e-15);
  // The weights have the unit of a length.
  ASSERT_TRUE(ARAP::tet_cotangent_weights(3 * p0, 3 * p1, 3 * p2, 3 * p3, w));
  for(double x : w)
    EXPECT_NEAR(x, 0.5, 1e-14);
}

TEST(Tet_cotangent_weights, match_dihedral_angle_formula)
{
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<std::array<Eigen::Vector3d, 4>> tets;
  // A flat tetrahedron has obtuse dihedral angles, hence negative weights.
  tets.push_back({{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0.3, 0.3, 0.05)}});
  for(int k = 0; k < 20; ++k)
    tets.push_back({{Eigen::Vector3d(u(gen), u(gen), u(gen)), Eigen::Vector3d(u(gen), u(gen), u(gen)),
                     Eigen::Vector3d(u(gen), u(gen), u(gen)), Eigen::Vector3d(u(gen), u(gen), u(gen))}});
  double most_negative = 0;
  for(const auto& p : tets)
  {
    std::array<double, 6> w;
    ASSERT_TRUE(ARAP::tet_cotangent_weights(p[0], p[1], p[2], p[3], w));
    for(int e = 0; e < 6; ++e)
    {
      const int i = ARAP::tet_edge_vertices[e][0], j = ARAP::tet_edge_vertices[e][1];
      int kl[2], n = 0;
      for(int m = 0; m < 4; ++m)
        if(m != i && m != j)
          kl[n++] = m;
      const double expected =
        (p[std::size_t(kl[1])] - p[std::size_t(kl[0])]).norm() *
        dihedral_cotangent(p[std::size_t(i)], p[std::size_t(j)], p[std::size_t(kl[0])], p[std::size_t(kl[1])]) / 6;
      EXPECT_NEAR(w[std::size_t(e)], expected, 1e-10 * (1 + std::abs(expected)));
      most_negative = (std::min)(most_negative, w[std::size_t(e)]);
    }
  }
  EXPECT_LT(most_negative, 0);
  for(int a = 0; a < 4; ++a)
    for(int b = 0; b < 4; ++b)
      if(a != b)
      {
        const int e = ARAP::tet_edge_index(a, b);
        EXPECT_TRUE((ARAP::tet_edge_vertices[e][0] == (std::min)(a, b)) && (ARAP::tet_edge_vertices[e][1] == (std::max)(a, b)));
      }
}

TEST(Tet_cotangent_weights, laplacian_vanishes_on_linear_functions_at_interior_vertices)
{
  Delaunay dt;
  const std::vector<Point> points = cube_points(300, 11);
  dt.insert(points.begin(), points.end());
  const Tet_mesh mesh = to_tet_mesh(dt);
  std::vector<Eigen::Vector3d> rest;
  for(const Point& p : mesh.points())
    rest.push_back(vec(p));
  std::set<std::size_t> hull;
  {
    const auto index = get(ARAP::tet_vertex_index, dt);
    std::vector<Delaunay::Vertex_handle> on_hull;
    dt.adjacent_vertices(dt.infinite_vertex(), std::back_inserter(on_hull));
    for(auto v : on_hull)
      hull.insert(get(index, v));
  }
  ARAP::Energy_terms terms;
  ASSERT_TRUE(bool(ARAP::build_tet_energy<ARAP::Tet_spokes_tag>(whole_region(mesh, rest), 0, 0, terms)));
  // A linear function f(p) = A p + b: L f = A (L p) at every vertex, so checking L p = 0 suffices.
  const Eigen::Matrix3d A = (Eigen::Matrix3d() << 1, 2, -1, 0.5, -3, 2, 4, 1, 1).finished();
  const Eigen::Vector3d b(0.3, -2, 5);
  std::size_t interior = 0;
  for(std::size_t c = 0; c < terms.num_cells(); ++c)
  {
    if(hull.count(c))
      continue;
    ++interior;
    Eigen::Vector3d lf = Eigen::Vector3d::Zero();
    double scale = 0;
    for(std::size_t k = terms.cell_offsets[c]; k < terms.cell_offsets[c + 1]; ++k)
    {
      const auto& e = terms.edges[k];
      ASSERT_EQ(e.i, c);
      const Eigen::Vector3d d = (A * rest[e.j] + b) - (A * rest[e.i] + b);
      lf += e.w * d;
      scale += std::abs(e.w) * d.norm();
    }
    EXPECT_LT(lf.norm(), 1e-11 * scale) << "interior vertex " << c;
  }
  EXPECT_GT(interior, 200u);
  // At a hull vertex the sum is the boundary term, not zero: the check above is not vacuous.
  const std::size_t h = *hull.begin();
  Eigen::Vector3d lp = Eigen::Vector3d::Zero();
  for(std::size_t k = terms.cell_offsets[h]; k < terms.cell_offsets[h + 1]; ++k)
    lp += terms.edges[k].w * (rest[terms.edges[k].j] - rest[terms.edges[k].i]);
  EXPECT_GT(lp.norm(), 1e-3);
}

} // namespace
