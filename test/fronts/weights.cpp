// The weights of the surface front: a user weight map of cotangents equals the default, uniform
// weights differ, and obtuse triangles give negative spokes-and-rims weights, counted, and removed
// by clamping.
#include "fronts/grids.h"
#include "support/surface_models.h"

#include <ARAP/Surface_deformation_3.h>

#include <CGAL/Weights/cotangent_weights.h>
#include <CGAL/boost/graph/generators.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

using namespace arap_test;

namespace {

TEST(Weights, user_weight_map_with_cotangents_equals_default_and_uniform_differs)
{
  const Model& m = model("cylinder");
  Mesh a = m.mesh, b = m.mesh, c = m.mesh;
  std::map<Mesh::Halfedge_index, double> w;
  CGAL::Weights::Single_cotangent_weight<Mesh> cot;
  for(auto h : halfedges(a))
    w[h] = cot(h, a, get(CGAL::vertex_point, a));
  typedef ARAP::Weight_map_calculator<boost::associative_property_map<std::map<Mesh::Halfedge_index, double>>> From_map;
  struct Map_traits : ARAP::Surface_deformation_traits<Mesh, ARAP::Spokes_and_rims_tag>
  {
    typedef From_map Weight_calculator;
  };
  struct Uniform_traits : ARAP::Surface_deformation_traits<Mesh, ARAP::Spokes_and_rims_tag>
  {
    typedef ARAP::Uniform_weight Weight_calculator;
  };
  ARAP::Surface_deformation_3<Mesh> def(a);
  ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_and_rims_tag, CGAL::Default, Map_traits> from_map(
    b, CGAL::parameters::weight_calculator(From_map(boost::make_assoc_property_map(w))));
  ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_and_rims_tag, CGAL::Default, Uniform_traits> uniform(c);
  select(def, m, a);
  select(from_map, m, b);
  select(uniform, m, c);
  set_targets(def, m, a);
  set_targets(from_map, m, b);
  set_targets(uniform, m, c);
  ASSERT_TRUE(def.deform(10, 0));
  ASSERT_TRUE(from_map.deform(10, 0));
  ASSERT_TRUE(uniform.deform(10, 0));
  const double diag = bbox_diagonal(m.mesh);
  EXPECT_LE(max_deviation(positions(a), positions(b)) / diag, 1e-13);
  EXPECT_GT(max_deviation(positions(a), positions(c)) / diag, 1e-4);
}

// CGAL's SurfaceMeshDeformationWeights as CGAL's own example writes it: no default constructor, a
// non-const call operator taking the mesh by non-const reference. Twice the cotangent weights give
// the same deformation (the energy is scaled, not changed).
class Scaled_cotangent_weight
{
public:
  explicit Scaled_cotangent_weight(double scale) : m_scale(scale) {}
  template <class VertexPointMap>
  double operator()(Mesh::Halfedge_index h, Mesh& tm, VertexPointMap vpm)
  {
    return m_scale * m_cot(h, tm, vpm);
  }

private:
  double m_scale;
  CGAL::Weights::Single_cotangent_weight<Mesh> m_cot;
};
static_assert(!std::is_default_constructible<Scaled_cotangent_weight>::value, "the test needs a calculator without default constructor");

TEST(Weights, a_calculator_passed_in_needs_no_default_constructor)
{
  const Model& m = model("cylinder");
  Mesh a = m.mesh, b = m.mesh;
  struct Scaled_traits : ARAP::Surface_deformation_traits<Mesh, ARAP::Spokes_and_rims_tag>
  {
    typedef Scaled_cotangent_weight Weight_calculator;
  };
  ARAP::Surface_deformation_3<Mesh> def(a);
  ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_and_rims_tag, CGAL::Default, Scaled_traits> scaled(
    b, CGAL::parameters::weight_calculator(Scaled_cotangent_weight(2.0)));
  select(def, m, a);
  select(scaled, m, b);
  set_targets(def, m, a);
  set_targets(scaled, m, b);
  ASSERT_TRUE(def.deform(10, 0));
  ASSERT_TRUE(scaled.deform(10, 0)) << scaled.last_report().message;
  EXPECT_LE(max_deviation(positions(a), positions(b)) / bbox_diagonal(m.mesh), 1e-12);
}

TEST(Weights, obtuse_triangles_give_negative_spokes_and_rims_weights_which_clamp_removes)
{
  // A grid of right isosceles triangles has no obtuse angle; pushing one interior vertex towards a
  // neighbour makes obtuse angles around it.
  for(bool obtuse : {false, true})
  {
    Mesh g;
    CGAL::make_grid(6, 6, g, [](std::size_t i, std::size_t j) { return Point(double(i), double(j), 0); }, true);
    if(obtuse)
      g.point(interior_vertex()) = g.point(interior_vertex()) + K::Vector_3(0.45, 0.4, 0.3);
    for(ARAP::Negative_weights mode : {ARAP::Negative_weights::keep, ARAP::Negative_weights::clamp})
    {
      Mesh h = g;
      ARAP::Surface_deformation_3<Mesh> d(h, ARAP::parameters::negative_weights(mode));
      for(auto v : vertices(h))
        if(!is_border(v, h))
          d.insert_roi_vertex(v);
      d.insert_control_vertex(Mesh::Vertex_index(24));
      d.set_target_position(Mesh::Vertex_index(24), Point(3, 3, 1));
      ASSERT_TRUE(d.deform(20, 0)) << d.last_report().message;
      EXPECT_TRUE(all_finite(h));
      const ARAP::Weight_summary& w = d.solver().weights();
      EXPECT_GT(w.terms, 0u);
      if(!obtuse)
        EXPECT_EQ(w.negative, 0u);
      else
      {
        EXPECT_GT(w.negative, 0u);
        EXPECT_LT(w.most_negative, 0.0);
      }
      EXPECT_EQ(w.clamped, mode == ARAP::Negative_weights::clamp ? w.negative : 0u);
    }
  }
  // Changing the mode refactors: the clamped energy gives another shape.
  Mesh g;
  CGAL::make_grid(6, 6, g, [](std::size_t i, std::size_t j) { return Point(double(i), double(j), 0); }, true);
  g.point(interior_vertex()) = g.point(interior_vertex()) + K::Vector_3(0.45, 0.4, 0.3);
  ARAP::Surface_deformation_3<Mesh> d(g);
  for(auto v : vertices(g))
    if(!is_border(v, g))
      d.insert_roi_vertex(v);
  d.insert_control_vertex(Mesh::Vertex_index(24));
  d.set_target_position(Mesh::Vertex_index(24), Point(3, 3, 1));
  ASSERT_TRUE(d.deform(20, 0));
  const std::vector<Point> kept = positions(g);
  d.reset();
  d.set_negative_weights(ARAP::Negative_weights::clamp);
  d.set_target_position(Mesh::Vertex_index(24), Point(3, 3, 1));
  ASSERT_TRUE(d.deform(20, 0));
  EXPECT_GT(d.solver().weights().clamped, 0u);
  EXPECT_GT(max_deviation(kept, positions(g)), 1e-6);
}


// --- Polygon faces: the mean of the fan triangulations, the mesh untouched -----------------------

// A grid of n x n quads, planar rectangles (width 1, height 0.5) or bent (z varying), each face's
// vertex list rotated by `rotate`, or triangulated (the twin: the diagonal of make_grid).
Mesh quad_grid(std::size_t n, bool bent, std::size_t rotate, bool triangulated = false)
{
  Mesh g;
  auto at = [&](std::size_t i, std::size_t j) {
    return Point(double(i), 0.5 * double(j), bent ? 0.15 * double((i * j) % 3) : 0.0);
  };
  std::vector<Mesh::Vertex_index> v;
  for(std::size_t j = 0; j <= n; ++j)
    for(std::size_t i = 0; i <= n; ++i)
      v.push_back(g.add_vertex(at(i, j)));
  for(std::size_t j = 0; j < n; ++j)
    for(std::size_t i = 0; i < n; ++i)
    {
      std::vector<Mesh::Vertex_index> q = {v[j * (n + 1) + i], v[j * (n + 1) + i + 1], v[(j + 1) * (n + 1) + i + 1],
                                           v[(j + 1) * (n + 1) + i]};
      std::rotate(q.begin(), q.begin() + std::ptrdiff_t(rotate % 4), q.end());
      if(triangulated)
      {
        g.add_face(q[0], q[1], q[2]);
        g.add_face(q[0], q[2], q[3]);
      }
      else
        g.add_face(q);
    }
  return g;
}

// Deforms g: the bottom row fixed, the top row the handle, lifted and shifted; returns the positions.
template <class Tag>
std::vector<Point> bend_quads(Mesh& g, std::size_t n, std::size_t* degenerate = nullptr)
{
  ARAP::Surface_deformation_3<Mesh, Tag> d(g);
  for(auto u : vertices(g))
    if(std::size_t(u) > n) // not the bottom row
      d.insert_roi_vertex(u);
  for(auto u : vertices(g))
    if(std::size_t(u) >= n * (n + 1))
    {
      d.insert_control_vertex(u);
      d.set_target_position(u, g.point(u) + K::Vector_3(0.3, 0.2, 1.0));
    }
  EXPECT_TRUE(d.deform(30, 0)) << d.last_report().message;
  if(degenerate)
    *degenerate = d.number_of_degenerate_faces();
  return positions(g);
}

TEST(Polygon_faces, planar_rectangles_deform_as_their_triangulated_twin_with_spokes)
{
  // On rectangles the diagonals' cotangent weights are 0 and both triangulations weigh the sides
  // alike: the mean of the fans is the twin's spokes energy, so the results agree to rounding.
  const std::size_t n = 5;
  Mesh quads = quad_grid(n, false, 0), twin = quad_grid(n, false, 0, true);
  const std::size_t faces_before = num_faces(quads);
  const std::vector<Point> a = bend_quads<ARAP::Spokes_tag>(quads, n), b = bend_quads<ARAP::Spokes_tag>(twin, n);
  EXPECT_EQ(num_faces(quads), faces_before); // the mesh's faces are never changed
  for(auto f : faces(quads))
    EXPECT_EQ(quads.degree(f), 4u);
  EXPECT_LT(max_deviation(a, b), 1e-9);
}

template <class Tag>
void expect_independent_of_the_faces_first_vertex()
{
  // The fans from every vertex: rotating each face's vertex list changes nothing but rounding, on
  // bent (non-planar) quads where the two diagonals differ.
  const std::size_t n = 4;
  std::vector<Point> first;
  for(std::size_t r = 0; r < 4; ++r)
  {
    Mesh g = quad_grid(n, true, r);
    const std::vector<Point> rest = positions(g);
    const std::vector<Point> p = bend_quads<Tag>(g, n);
    for(const Point& q : p)
      ASSERT_TRUE(std::isfinite(q.x()) && std::isfinite(q.y()) && std::isfinite(q.z()));
    for(std::size_t i = 0; i <= n; ++i)
      EXPECT_EQ(p[i], rest[i]); // the fixed bottom row
    if(r == 0)
      first = p;
    else
      EXPECT_LT(max_deviation(first, p), 1e-9) << "first vertex rotated by " << r;
  }
}

TEST(Polygon_faces, independent_of_the_first_vertex_spokes) { expect_independent_of_the_faces_first_vertex<ARAP::Spokes_tag>(); }
TEST(Polygon_faces, independent_of_the_first_vertex_spokes_and_rims)
{
  expect_independent_of_the_faces_first_vertex<ARAP::Spokes_and_rims_tag>();
}
TEST(Polygon_faces, independent_of_the_first_vertex_sr_arap) { expect_independent_of_the_faces_first_vertex<ARAP::SR_ARAP_tag>(); }

TEST(Polygon_faces, rest_targets_leave_the_quads_at_rest)
{
  // The rest shape is the minimum of every energy on polygons too (the fans' edges are rest edges).
  const std::size_t n = 4;
  Mesh g = quad_grid(n, true, 0);
  const std::vector<Point> rest = positions(g);
  ARAP::Surface_deformation_3<Mesh, ARAP::SR_ARAP_tag> d(g);
  for(auto u : vertices(g))
    d.insert_roi_vertex(u);
  d.insert_control_vertex(Mesh::Vertex_index(0));
  d.insert_control_vertex(Mesh::Vertex_index(static_cast<Mesh::size_type>(n)));
  ASSERT_TRUE(d.deform(10, 0)) << d.last_report().message;
  EXPECT_LT(max_deviation(rest, positions(g)), 1e-9);
}

TEST(Polygon_faces, a_user_calculator_refuses_them)
{
  // Uniform weights are given per mesh halfedge: no weight for a diagonal, so a polygon fails clearly.
  struct Uniform_traits : ARAP::Surface_deformation_traits<Mesh, ARAP::Spokes_tag>
  {
    typedef ARAP::Uniform_weight Weight_calculator;
  };
  Mesh g = quad_grid(3, false, 0);
  ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_tag, CGAL::Default, Uniform_traits> d(g);
  for(auto u : vertices(g))
    d.insert_roi_vertex(u);
  d.insert_control_vertex(Mesh::Vertex_index(0));
  EXPECT_FALSE(d.preprocess());
  EXPECT_EQ(d.last_report().status, ARAP::Deformation_status::non_triangle_face);
  EXPECT_NE(d.last_report().message.find("default weights"), std::string::npos) << d.last_report().message;
}

} // namespace
