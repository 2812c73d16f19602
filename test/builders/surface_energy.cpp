// The surface energy builders (Surface_energy_builders.h), without a deformation object: the
// spokes-and-rims cotangent Laplacian on a flat irregular triangulation.
#include <ARAP/Energies/Surface_energy_builders.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Weights/cotangent_weights.h>
#include <CGAL/boost/graph/generators.h>

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace {

typedef CGAL::Simple_cartesian<double> K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;

// The cotangent Laplacian of the spokes-and-rims terms is zero on linear functions at interior vertices
// of a flat, irregular triangulation (its weights are not clamped, unlike CGAL's spokes weights).
TEST(Builders, spokes_and_rims_laplacian_reproduces_linear_functions)
{
  Mesh g;
  CGAL::make_grid(8, 8, g, [](std::size_t i, std::size_t j) {
    const double jitter = 0.3 * std::sin(double(7 * i + 13 * j));
    return Point(double(i) + jitter, double(j) + 0.5 * jitter * std::cos(double(i)), 0);
  }, true);
  std::vector<Mesh::Vertex_index> points(vertices(g).begin(), vertices(g).end());
  std::vector<Eigen::Vector3d> rest;
  for(auto v : points)
    rest.emplace_back(g.point(v).x(), g.point(v).y(), 0);
  auto local = [](Mesh::Vertex_index v) { return std::uint32_t(v.idx()); };
  auto user = [](Mesh::Vertex_index v) { return std::size_t(v.idx()); };
  ARAP::internal::Surface_region<Mesh, decltype(local), decltype(user)> region{&points, points.size(), &rest, local, user};
  ARAP::Energy_terms terms;
  ASSERT_TRUE(ARAP::build_surface_energy<ARAP::Spokes_and_rims_tag>(
    g, region, get(CGAL::vertex_point, g), CGAL::Weights::Single_cotangent_weight<Mesh>(), 0, 0, terms));
  std::vector<double> lf(points.size(), 0.0);
  auto f = [&](std::uint32_t i) { return 2.0 * rest[i].x() - 3.0 * rest[i].y() + 1.0; };
  double largest_weight = 0;
  for(const ARAP::Weighted_edge& e : terms.edges)
  {
    lf[e.i] += e.w * (f(e.i) - f(e.j));
    lf[e.j] -= e.w * (f(e.i) - f(e.j));
    largest_weight = (std::max)(largest_weight, std::abs(e.w));
  }
  std::size_t interior = 0;
  for(auto v : points)
    if(!is_border(v, g))
    {
      ++interior;
      EXPECT_NEAR(lf[v.idx()], 0.0, 1e-12 * largest_weight) << "vertex " << v.idx();
    }
  EXPECT_GT(interior, 20u);
}

} // namespace
