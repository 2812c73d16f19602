// Intrinsic Delaunay weights (ARAP::parameters::weights): the flip algorithm against closed forms,
// equal to the cotangent weights on a Delaunay mesh, non-negative edge weights on obtuse triangles,
// and the uniform option equal to the Uniform_weight calculator.
#include "fronts/grids.h"
#include "support/surface_models.h"

#include <ARAP/Surface_deformation_3.h>
#include <ARAP/Energies/internal/Intrinsic_delaunay.h>

#include <CGAL/boost/graph/generators.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

using namespace arap_test;

namespace {

typedef std::vector<std::array<std::uint32_t, 3>> Triangles;

// The sum of the cotangents opposite each interior edge of a triangulation, by vertex pair.
std::map<std::pair<std::uint32_t, std::uint32_t>, double> edge_cotangent_sums(const ARAP::internal::Intrinsic_triangulation& it)
{
  std::map<std::pair<std::uint32_t, std::uint32_t>, double> sum;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> sides;
  for(std::size_t t = 0; t < it.triangles.size(); ++t)
    for(int k = 0; k < 3; ++k)
    {
      const std::uint32_t a = it.triangles[t][k], b = it.triangles[t][(k + 1) % 3];
      const auto key = std::minmax(a, b);
      const auto& l = it.lengths[t];
      sum[key] += ARAP::internal::cotangent_opposite(l[k], l[(k + 1) % 3], l[(k + 2) % 3]);
      ++sides[key];
    }
  for(auto s = sum.begin(); s != sum.end();)
    s = sides[s->first] == 2 ? std::next(s) : sum.erase(s);
  return sum;
}

TEST(Intrinsic_delaunay, a_non_delaunay_quad_flips_once_to_its_other_diagonal)
{
  // a = (0, 0), b = (4, 0), c = (2, 1), d = (2, -1): the angles at c and d are obtuse, their sum above
  // pi; the flip gives the diagonal c-d of length 2, and the cotangents of the other diagonal.
  const std::vector<std::array<double, 3>> p = {{{0, 0, 0}}, {{4, 0, 0}}, {{2, 1, 0}}, {{2, -1, 0}}};
  const ARAP::internal::Intrinsic_triangulation it = ARAP::internal::intrinsic_delaunay(Triangles{{{0, 1, 2}}, {{1, 0, 3}}}, p);
  EXPECT_EQ(it.non_delaunay_edges, 1u);
  EXPECT_EQ(it.flips, 1u);
  EXPECT_EQ(it.kept, 0u);
  const auto sums = edge_cotangent_sums(it);
  ASSERT_EQ(sums.size(), 1u);
  EXPECT_EQ(sums.begin()->first, std::make_pair(std::uint32_t(2), std::uint32_t(3)));
  // The angle at a (and at b) opposite c-d: tan(half) = 1/2, so the angle is 2 atan(1/2), cot = 3/4.
  EXPECT_NEAR(sums.begin()->second, 2 * 0.75, 1e-14);
  for(std::size_t t = 0; t < 2; ++t)
    for(int k = 0; k < 3; ++k)
    {
      const std::uint32_t a = it.triangles[t][k], b = it.triangles[t][(k + 1) % 3];
      const double exact = std::sqrt((p[a][0] - p[b][0]) * (p[a][0] - p[b][0]) + (p[a][1] - p[b][1]) * (p[a][1] - p[b][1]));
      EXPECT_NEAR(it.lengths[t][k], exact, 1e-14) << a << "-" << b; // planar: intrinsic lengths are distances
    }
  // Orientation kept: both new triangles counter-clockwise in the plane.
  for(const auto& t : it.triangles)
  {
    const double cross = (p[t[1]][0] - p[t[0]][0]) * (p[t[2]][1] - p[t[0]][1]) -
                         (p[t[1]][1] - p[t[0]][1]) * (p[t[2]][0] - p[t[0]][0]);
    EXPECT_GT(cross, 0);
  }
}

// A strip of equilateral triangles, rows of n + 1 vertices: every angle 60 degrees, Delaunay.
Mesh equilateral_lattice(std::size_t n)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  const double h = std::sqrt(3.0) / 2;
  for(std::size_t j = 0; j <= n; ++j)
    for(std::size_t i = 0; i <= n; ++i)
      v.push_back(m.add_vertex(Point(double(i) + 0.5 * double(j % 2), double(j) * h, 0)));
  auto at = [&](std::size_t i, std::size_t j) { return v[j * (n + 1) + i]; };
  for(std::size_t j = 0; j < n; ++j)
    for(std::size_t i = 0; i < n; ++i)
      if(j % 2 == 0)
      {
        m.add_face(at(i, j), at(i + 1, j), at(i, j + 1));
        m.add_face(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
      else
      {
        m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
        m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
      }
  return m;
}

template <class Tag>
std::vector<Point> bend(Mesh& m, ARAP::Edge_weights w, std::size_t* flips = nullptr)
{
  ARAP::Surface_deformation_3<Mesh, Tag> d(m, ARAP::parameters::weights(w));
  std::vector<Mesh::Vertex_index> border, inside;
  for(auto v : vertices(m))
    (is_border(v, m) ? border : inside).push_back(v);
  for(auto v : inside)
    d.insert_roi_vertex(v);
  const auto c = inside[inside.size() / 2];
  d.insert_control_vertex(c);
  d.set_target_position(c, m.point(c) + K::Vector_3(0.2, 0.1, 1.0));
  EXPECT_TRUE(d.deform(20, 0)) << d.last_report().message;
  EXPECT_EQ(d.weights(), w);
  if(flips)
    *flips = d.number_of_intrinsic_flips();
  return positions(m);
}

template <class Tag>
void expect_cotangent_on_a_delaunay_mesh()
{
  Mesh a = equilateral_lattice(6), b = a;
  std::size_t flips = 99;
  const std::vector<Point> cot = bend<Tag>(a, ARAP::Edge_weights::cotangent);
  const std::vector<Point> idt = bend<Tag>(b, ARAP::Edge_weights::intrinsic_delaunay, &flips);
  EXPECT_EQ(flips, 0u);
  EXPECT_LT(max_deviation(cot, idt) / bbox_diagonal(a), 1e-12);
}

TEST(Intrinsic_delaunay, on_a_delaunay_mesh_equals_cotangent_spokes) { expect_cotangent_on_a_delaunay_mesh<ARAP::Spokes_tag>(); }
TEST(Intrinsic_delaunay, on_a_delaunay_mesh_equals_cotangent_spokes_and_rims)
{
  expect_cotangent_on_a_delaunay_mesh<ARAP::Spokes_and_rims_tag>();
}
TEST(Intrinsic_delaunay, on_a_delaunay_mesh_equals_cotangent_sr_arap) { expect_cotangent_on_a_delaunay_mesh<ARAP::SR_ARAP_tag>(); }

// The grid of weights.cpp's obtuse test: one interior vertex pushed towards a neighbour.
Mesh obtuse_grid()
{
  Mesh g;
  CGAL::make_grid(6, 6, g, [](std::size_t i, std::size_t j) { return Point(double(i), double(j), 0); }, true);
  g.point(interior_vertex()) = g.point(interior_vertex()) + K::Vector_3(0.45, 0.4, 0.3);
  return g;
}

TEST(Intrinsic_delaunay, obtuse_triangles_get_non_negative_edge_weights)
{
  const Mesh g = obtuse_grid();
  Triangles tris;
  std::vector<std::array<double, 3>> p;
  for(auto v : vertices(g))
    p.push_back({g.point(v).x(), g.point(v).y(), g.point(v).z()});
  for(auto f : faces(g))
  {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for(auto v : vertices_around_face(halfedge(f, g), g))
      t[std::size_t(k++)] = std::uint32_t(v);
    tris.push_back(t);
  }
  ARAP::internal::Intrinsic_triangulation input;
  input.triangles = tris;
  for(const auto& t : tris)
  {
    std::array<double, 3> l{};
    for(int k = 0; k < 3; ++k)
    {
      const auto &a = p[t[k]], &b = p[t[(k + 1) % 3]];
      l[std::size_t(k)] = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    }
    input.lengths.push_back(l);
  }
  // The grid's other diagonals have two right angles (cot sum 0 up to rounding): Delaunay either way.
  std::size_t negative_before = 0;
  for(const auto& [e, w] : edge_cotangent_sums(input))
    negative_before += w < -1e-12;
  const ARAP::internal::Intrinsic_triangulation it = ARAP::internal::intrinsic_delaunay(tris, p);
  EXPECT_GT(negative_before, 0u);
  EXPECT_EQ(it.non_delaunay_edges, negative_before);
  EXPECT_GE(it.flips, negative_before);
  EXPECT_EQ(it.kept, 0u);
  EXPECT_EQ(it.triangles.size(), tris.size());
  for(const auto& [e, w] : edge_cotangent_sums(it))
    EXPECT_GE(w, -1e-12) << e.first << "-" << e.second;

  // The front deforms with them, and reports the same flips.
  for(ARAP::Edge_weights w : {ARAP::Edge_weights::cotangent, ARAP::Edge_weights::intrinsic_delaunay})
  {
    Mesh h = g;
    std::size_t flips = 0;
    bend<ARAP::Spokes_and_rims_tag>(h, w, &flips);
    EXPECT_EQ(flips, w == ARAP::Edge_weights::cotangent ? 0u : it.flips);
    EXPECT_TRUE(all_finite(h));
  }
}

TEST(Intrinsic_delaunay, uniform_equals_the_uniform_weight_calculator)
{
  struct Uniform_traits : ARAP::Surface_deformation_traits<Mesh, ARAP::Spokes_and_rims_tag>
  {
    typedef ARAP::Uniform_weight Weight_calculator;
  };
  Mesh a = obtuse_grid(), b = a;
  const std::vector<Point> by_option = bend<ARAP::Spokes_and_rims_tag>(a, ARAP::Edge_weights::uniform);
  ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_and_rims_tag, CGAL::Default, Uniform_traits> d(b);
  std::vector<Mesh::Vertex_index> inside;
  for(auto v : vertices(b))
    if(!is_border(v, b))
      inside.push_back(v);
  for(auto v : inside)
    d.insert_roi_vertex(v);
  const auto c = inside[inside.size() / 2];
  d.insert_control_vertex(c);
  d.set_target_position(c, b.point(c) + K::Vector_3(0.2, 0.1, 1.0));
  ASSERT_TRUE(d.deform(20, 0));
  EXPECT_TRUE(same_bits(by_option, positions(b)));
}

TEST(Intrinsic_delaunay, a_user_calculator_refuses_the_option)
{
  struct Uniform_traits : ARAP::Surface_deformation_traits<Mesh, ARAP::Spokes_tag>
  {
    typedef ARAP::Uniform_weight Weight_calculator;
  };
  Mesh m = obtuse_grid();
  typedef ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_tag, CGAL::Default, Uniform_traits> Deformation;
  EXPECT_THROW(Deformation(m, ARAP::parameters::weights(ARAP::Edge_weights::intrinsic_delaunay)), std::invalid_argument);
  EXPECT_NO_THROW(Deformation(m, ARAP::parameters::weights(ARAP::Edge_weights::cotangent)));
}

} // namespace
