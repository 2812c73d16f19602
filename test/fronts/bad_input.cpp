// Bad input to the surface front: a defined status and message, no NaN, the mesh untouched; and the
// strong guarantee: a failing preprocess() or deform() after a successful one leaves the mesh as that
// one left it, and the object usable once the cause is undone.
#include "fronts/grids.h"
#include "support/surface_models.h"

#include <ARAP/Surface_deformation_3.h>

#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/generators.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <utility>
#include <string>
#include <vector>

using namespace arap_test;

namespace {

// --- Bad input: a defined status, no NaN, the mesh untouched ----------------------------------------

template <class Deformation>
void expect_failure(Deformation& d, const Mesh& g, ARAP::Deformation_status status, const std::string& fragment)
{
  const std::vector<Point> before = positions(g);
  EXPECT_FALSE(d.preprocess());
  EXPECT_EQ(d.last_report().status, status) << d.last_report().message;
  EXPECT_NE(d.last_report().message.find(fragment), std::string::npos) << d.last_report().message;
  EXPECT_FALSE(d.deform(5, 0));
  EXPECT_TRUE(same_bits(before, positions(g)));
}

// Uniform weights are given per mesh halfedge, none for a polygon's diagonals: polygon faces need the
// default weights, so these deformations refuse them.
struct Triangle_only_traits : ARAP::Surface_deformation_traits<Mesh, ARAP::Spokes_and_rims_tag>
{
  typedef ARAP::Uniform_weight Weight_calculator;
};
typedef ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_and_rims_tag, CGAL::Default, Triangle_only_traits>
  Uniform_deformation;

TEST(Bad_input, non_triangle_face)
{
  Mesh g;
  CGAL::make_grid(5, 5, g, [](std::size_t i, std::size_t j) { return Point(double(i), double(j), 0); }, false);
  Uniform_deformation d(g);
  for(auto v : vertices(g))
    d.insert_roi_vertex(v);
  d.insert_control_vertex(*vertices(g).begin());
  expect_failure(d, g, ARAP::Deformation_status::non_triangle_face, "not a triangle");
}

// A grid whose interior vertex v lies on the segment of two of its neighbours that share a triangle
// with it: that triangle, a sliver, has zero area.
Mesh grid_with_flat_triangles(Mesh::Vertex_index v)
{
  Mesh g = grid();
  const auto h = halfedge(v, g);
  g.point(v) = CGAL::midpoint(g.point(source(h, g)), g.point(target(next(h, g), g)));
  return g;
}

template <class Tag>
void expect_flat_triangles_contribute_nothing()
{
  const Mesh::Vertex_index v = interior_vertex();
  Mesh g = grid_with_flat_triangles(v);
  const std::vector<Point> rest = positions(g);
  ARAP::Surface_deformation_3<Mesh, Tag> d(g);
  for(auto u : vertices(g))
    if(!is_border(u, g))
      d.insert_roi_vertex(u);
  const Mesh::Vertex_index handle(24); // row 3, column 3
  d.insert_control_vertex(handle);
  ASSERT_TRUE(d.preprocess()) << d.last_report().message;
  EXPECT_EQ(d.number_of_degenerate_faces(), 1u);
  // The weights are finite: the flat triangles' cotangents take no part.
  EXPECT_GT(d.solver().weights().terms, 0u);
  // Targets at rest: the rest shape is the minimum, energy 0, nothing moves.
  ASSERT_TRUE(d.deform(10, 0)) << d.last_report().message;
  EXPECT_LT(max_deviation(rest, positions(g)), 1e-9);
  // A real move: finite, the handle on its target, the border where it was.
  const Point target = g.point(handle) + K::Vector_3(0, 0, 1.5);
  d.set_target_position(handle, target);
  ASSERT_TRUE(d.deform(50, 0)) << d.last_report().message;
  EXPECT_TRUE(all_finite(g));
  EXPECT_EQ(g.point(handle), target);
  for(auto u : vertices(g))
  {
    if(is_border(u, g))
    {
      EXPECT_EQ(g.point(u), rest[std::size_t(u)]);
    }
  }
}

TEST(Degenerate_triangles, contribute_no_energy_spokes) { expect_flat_triangles_contribute_nothing<ARAP::Spokes_tag>(); }
TEST(Degenerate_triangles, contribute_no_energy_spokes_and_rims)
{
  expect_flat_triangles_contribute_nothing<ARAP::Spokes_and_rims_tag>();
}
TEST(Degenerate_triangles, contribute_no_energy_sr_arap) { expect_flat_triangles_contribute_nothing<ARAP::SR_ARAP_tag>(); }

// The spokes energy of every vertex of `m` as (cell, point) -> weight, built by build_surface_energy.
std::map<std::pair<std::uint32_t, std::uint32_t>, double> spoke_weights(const Mesh& m, std::size_t* degenerate)
{
  std::vector<Mesh::Vertex_index> points(vertices(m).begin(), vertices(m).end());
  std::vector<Eigen::Vector3d> rest;
  for(auto u : points)
    rest.emplace_back(m.point(u).x(), m.point(u).y(), m.point(u).z());
  auto local = [](Mesh::Vertex_index u) { return std::uint32_t(u); };
  auto user = [](Mesh::Vertex_index u) { return std::size_t(u); };
  ARAP::internal::Surface_region<Mesh, decltype(local), decltype(user)> region{&points, points.size(), &rest, local,
                                                                             user};
  ARAP::Energy_terms terms;
  const ARAP::Deformation_report r = ARAP::build_surface_energy<ARAP::Spokes_tag>(
    m, region, get(CGAL::vertex_point, m), CGAL::Weights::Cotangent_weight<Mesh>(), 0, 0, terms, degenerate);
  EXPECT_TRUE(bool(r)) << r.message;
  std::map<std::pair<std::uint32_t, std::uint32_t>, double> w;
  for(const ARAP::Weighted_edge& e : terms.edges)
    w[{e.i, e.j}] = e.w;
  return w;
}

TEST(Degenerate_triangles, spoke_weights_as_if_the_flat_triangles_were_holes)
{
  // A spoke of a flat triangle weighs the clamped half cotangent of its other triangle only: the
  // weights are those of the same mesh with the flat triangle removed (CGAL's border weights).
  Mesh g = grid_with_flat_triangles(interior_vertex());
  std::size_t flat = 0;
  const auto with = spoke_weights(g, &flat);
  EXPECT_EQ(flat, 1u);
  Mesh holed = g;
  std::vector<Mesh::Face_index> flat_faces;
  for(auto f : faces(holed))
  {
    const auto h = halfedge(f, holed);
    const K::Vector_3 e1 = holed.point(target(h, holed)) - holed.point(source(h, holed)),
                      e2 = holed.point(target(next(h, holed), holed)) - holed.point(source(h, holed));
    const double longest = (std::max)({e1.squared_length(), e2.squared_length(), (e2 - e1).squared_length()});
    if(!(std::sqrt(CGAL::cross_product(e1, e2).squared_length()) > 1e-12 * longest))
      flat_faces.push_back(f);
  }
  ASSERT_EQ(flat_faces.size(), 1u);
  for(auto f : flat_faces)
    CGAL::Euler::remove_face(halfedge(f, holed), holed);
  std::size_t none = 1;
  const auto without = spoke_weights(holed, &none);
  EXPECT_EQ(none, 0u);
  // An edge between two flat triangles is gone from the holed mesh, and weighs 0.
  for(const auto& [edge, w] : with)
  {
    ASSERT_TRUE(std::isfinite(w));
    const auto it = without.find(edge);
    EXPECT_NEAR(w, it == without.end() ? 0.0 : it->second, 1e-14) << "edge " << edge.first << " " << edge.second;
  }
}

TEST(Bad_input, every_triangle_of_a_vertex_degenerate)
{
  // Vertex v's neighbours moved onto v: every triangle around v has zero area.
  Mesh g = grid();
  const Mesh::Vertex_index v = interior_vertex();
  for(auto u : CGAL::vertices_around_target(v, g))
    g.point(u) = g.point(v);
  ARAP::Surface_deformation_3<Mesh> d(g);
  for(auto u : vertices(g))
    if(!is_border(u, g))
      d.insert_roi_vertex(u);
  expect_failure(d, g, ARAP::Deformation_status::degenerate_element, "zero area");
}

TEST(Bad_input, nan_coordinate)
{
  for(double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
  {
    Mesh g = grid();
    g.point(Mesh::Vertex_index(20)) = Point(bad, 0, 0);
    ARAP::Surface_deformation_3<Mesh> d(g);
    for(auto u : vertices(g))
      if(!is_border(u, g))
        d.insert_roi_vertex(u);
    expect_failure(d, g, ARAP::Deformation_status::non_finite_input, "vertex 20");
  }
}

TEST(Bad_input, nan_target_leaves_mesh_and_state_untouched)
{
  Mesh g = grid();
  ARAP::Surface_deformation_3<Mesh> d(g);
  for(auto u : vertices(g))
    if(!is_border(u, g))
      d.insert_roi_vertex(u);
  const Mesh::Vertex_index handle = interior_vertex();
  d.insert_control_vertex(handle);
  d.set_target_position(handle, Point(2, 2, 1));
  ASSERT_TRUE(d.deform(5, 0));
  const std::vector<Point> good = positions(g);
  d.set_target_position(handle, Point(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  EXPECT_FALSE(d.deform(5, 0));
  EXPECT_EQ(d.last_report().status, ARAP::Deformation_status::non_finite_input);
  EXPECT_TRUE(same_bits(good, positions(g)));
  // The state survives: a finite target again deforms from where it was.
  d.set_target_position(handle, Point(2, 2, 1));
  EXPECT_TRUE(d.deform(5, 0));
  EXPECT_TRUE(all_finite(g));
}

TEST(Bad_input, free_region_without_constraint)
{
  // The closed cactus entirely in the ROI, no control: nothing pins it.
  Mesh g = model("cactus").mesh;
  ARAP::Surface_deformation_3<Mesh> d(g);
  for(auto v : vertices(g))
    d.insert_roi_vertex(v);
  expect_failure(d, g, ARAP::Deformation_status::unconstrained_region, "no fixed or control vertex");
}

TEST(Bad_input, one_component_without_constraint)
{
  // Two disjoint copies of a grid, all in the ROI; only the first has a control vertex.
  Mesh g = grid(), second = grid();
  for(auto v : vertices(second))
    second.point(v) = second.point(v) + K::Vector_3(10, 0, 0);
  CGAL::copy_face_graph(second, g);
  ARAP::Surface_deformation_3<Mesh> d(g);
  for(auto v : vertices(g))
    d.insert_roi_vertex(v);
  d.insert_control_vertex(Mesh::Vertex_index(0));
  expect_failure(d, g, ARAP::Deformation_status::unconstrained_region, "no fixed or control vertex");
  // The report names a vertex of the second copy, the one without a control.
  EXPECT_GE(d.last_report().index, num_vertices(second));
  EXPECT_NE(d.last_report().message.find("vertex " + std::to_string(d.last_report().index)), std::string::npos);
}

TEST(Unconstrained_parts, kept_in_place_and_the_rest_as_alone)
{
  // Two disjoint grids, all in the ROI, a control only in the first: with keep, the second stays
  // bit for bit where it is, and the first deforms as it would alone.
  Mesh alone = grid(), g = grid(), second = grid();
  for(auto v : vertices(second))
    second.point(v) = second.point(v) + K::Vector_3(10, 0, 0);
  CGAL::copy_face_graph(second, g);
  const std::vector<Point> before = positions(g);
  const Point target = alone.point(Mesh::Vertex_index(0)) + K::Vector_3(0.3, -0.2, 0.5);

  ARAP::Surface_deformation_3<Mesh> single(alone);
  for(auto v : vertices(alone))
    single.insert_roi_vertex(v);
  single.insert_control_vertex(Mesh::Vertex_index(0));
  single.set_target_position(Mesh::Vertex_index(0), target);
  ASSERT_TRUE(single.deform(20, 0)) << single.last_report().message;

  ARAP::Surface_deformation_3<Mesh> d(g, ARAP::parameters::unconstrained_parts(ARAP::Unconstrained_parts::keep));
  EXPECT_EQ(d.unconstrained_parts(), ARAP::Unconstrained_parts::keep);
  for(auto v : vertices(g))
    d.insert_roi_vertex(v);
  d.insert_control_vertex(Mesh::Vertex_index(0));
  d.set_target_position(Mesh::Vertex_index(0), target);
  ASSERT_TRUE(d.deform(20, 0)) << d.last_report().message;
  EXPECT_EQ(d.kept_parts(), 1u);
  EXPECT_EQ(d.kept_part_vertices(), num_vertices(second));

  const std::vector<Point> after = positions(g), first = positions(alone);
  for(std::size_t i = num_vertices(alone); i < after.size(); ++i)
    EXPECT_EQ(after[i], before[i]) << "vertex " << i << " of the part without constraint moved";
  double worst = 0;
  for(std::size_t i = 0; i < first.size(); ++i)
    worst = (std::max)(worst, std::sqrt(CGAL::squared_distance(after[i], first[i])));
  EXPECT_LT(worst, 1e-9 * bbox_diagonal(alone));

  // Back to CGAL's behaviour: the same region fails again, naming a vertex of the second grid.
  d.set_unconstrained_parts(ARAP::Unconstrained_parts::fail);
  EXPECT_FALSE(d.preprocess());
  EXPECT_EQ(d.last_report().status, ARAP::Deformation_status::unconstrained_region);
  EXPECT_GE(d.last_report().index, num_vertices(alone));
  EXPECT_EQ(d.kept_parts(), 0u);
}

TEST(Unconstrained_parts, a_soft_handle_holds_its_part)
{
  // The second grid has a soft control vertex: it is held by it, not kept in place.
  Mesh g = grid(), second = grid();
  for(auto v : vertices(second))
    second.point(v) = second.point(v) + K::Vector_3(10, 0, 0);
  const std::size_t n = num_vertices(g);
  CGAL::copy_face_graph(second, g);
  ARAP::Surface_deformation_3<Mesh> d(g, ARAP::parameters::unconstrained_parts(ARAP::Unconstrained_parts::keep));
  for(auto v : vertices(g))
    d.insert_roi_vertex(v);
  d.insert_control_vertex(Mesh::Vertex_index(0));
  d.insert_soft_control_vertex(Mesh::Vertex_index(static_cast<Mesh::size_type>(n)), 1.0);
  ASSERT_TRUE(d.preprocess()) << d.last_report().message;
  EXPECT_EQ(d.kept_parts(), 0u);
  EXPECT_EQ(d.kept_part_vertices(), 0u);
}

TEST(Bad_input, empty_roi)
{
  Mesh g = grid();
  ARAP::Surface_deformation_3<Mesh> d(g);
  expect_failure(d, g, ARAP::Deformation_status::empty_roi, "empty");
}

TEST(Bad_input, control_outside_roi_is_inserted_in_roi)
{
  Mesh g = grid();
  ARAP::Surface_deformation_3<Mesh> d(g);
  const Mesh::Vertex_index v = interior_vertex();
  EXPECT_FALSE(d.is_roi_vertex(v));
  EXPECT_TRUE(d.insert_control_vertex(v));
  EXPECT_TRUE(d.is_roi_vertex(v));
  EXPECT_TRUE(d.is_control_vertex(v));
  EXPECT_FALSE(d.insert_control_vertex(v));
  EXPECT_EQ(d.roi_vertices().size(), 1u);
  // A ROI of control vertices only has nothing to solve: the handle goes to its target.
  d.set_target_position(v, Point(1, 2, 3));
  ASSERT_TRUE(d.deform(3, 0));
  EXPECT_EQ(g.point(v), Point(1, 2, 3));
}

// --- Strong guarantee: a failing preprocess() or deform() after a successful deform() leaves the mesh
// as that deform() left it, and the object usable once the cause is undone.

template <class Deformation, class Break, class Repair>
void expect_strong_guarantee(Deformation& d, const Mesh& g, ARAP::Deformation_status status,
                             const Break& break_it, const Repair& repair, bool preprocess_fails = true)
{
  ASSERT_TRUE(d.deform(5, 0)) << d.last_report().message;
  const std::vector<Point> deformed = positions(g);
  break_it();
  EXPECT_FALSE(d.deform(5, 0));
  EXPECT_EQ(d.last_report().status, status) << d.last_report().message;
  EXPECT_TRUE(same_bits(deformed, positions(g)));
  EXPECT_EQ(d.preprocess(), !preprocess_fails); // a target is not part of preprocessing
  EXPECT_TRUE(same_bits(deformed, positions(g)));
  repair();
  EXPECT_TRUE(d.deform(5, 0)) << d.last_report().message;
  EXPECT_TRUE(all_finite(g));
}

// The ROI: the interior vertices with x < 3 of a 7 x 7 grid; the handle: vertex 16 (row 2, column 2).
template <class Deformation>
void left_roi(Deformation& d, const Mesh& g)
{
  for(auto v : vertices(g))
    if(!is_border(v, g) && g.point(v).x() < 3)
      d.insert_roi_vertex(v);
  d.insert_control_vertex(interior_vertex());
  d.set_target_position(interior_vertex(), Point(2, 2, 1));
}

TEST(Strong_guarantee, degenerate_triangle_entering_the_roi)
{
  Mesh g = grid();
  // Vertex 33 (row 4, column 5) with its neighbours moved onto it: every triangle around it is flat.
  const Mesh::Vertex_index flat(33);
  for(auto u : CGAL::vertices_around_target(flat, g))
    g.point(u) = g.point(flat);
  ARAP::Surface_deformation_3<Mesh> d(g);
  left_roi(d, g);
  expect_strong_guarantee(d, g, ARAP::Deformation_status::degenerate_element,
                          [&] { d.insert_roi_vertex(flat); }, [&] { d.erase_roi_vertex(flat); });
}

TEST(Strong_guarantee, quad_entering_the_roi)
{
  // A 6 x 6 grid of quads, triangulated where x < 3 only.
  Mesh g;
  CGAL::make_grid(6, 6, g, [](std::size_t i, std::size_t j) { return Point(double(i), double(j), 0.1 * double(i * j % 3)); }, false);
  std::vector<Mesh::Face_index> left;
  for(auto f : faces(g))
  {
    bool all_left = true;
    for(auto v : CGAL::vertices_around_face(halfedge(f, g), g))
      all_left = all_left && g.point(v).x() < 4.5;
    if(all_left)
      left.push_back(f);
  }
  for(auto f : left)
    CGAL::Euler::split_face(halfedge(f, g), next(next(halfedge(f, g), g), g), g);
  Uniform_deformation d(g);
  left_roi(d, g);
  const Mesh::Vertex_index right(33);
  expect_strong_guarantee(d, g, ARAP::Deformation_status::non_triangle_face,
                          [&] { d.insert_roi_vertex(right); }, [&] { d.erase_roi_vertex(right); });
}

TEST(Strong_guarantee, last_control_erased_from_an_unpinned_region)
{
  // The whole grid in the ROI: the handle is all that pins it.
  Mesh g = grid();
  ARAP::Surface_deformation_3<Mesh> d(g);
  for(auto v : vertices(g))
    d.insert_roi_vertex(v);
  d.insert_control_vertex(Mesh::Vertex_index(0));
  d.set_target_position(Mesh::Vertex_index(0), Point(0, 0, 1));
  expect_strong_guarantee(d, g, ARAP::Deformation_status::unconstrained_region,
                          [&] { d.erase_control_vertex(Mesh::Vertex_index(0)); },
                          [&] {
                            d.insert_control_vertex(Mesh::Vertex_index(0));
                            d.set_target_position(Mesh::Vertex_index(0), Point(0, 0, 1));
                          });
}

TEST(Strong_guarantee, roi_cleared)
{
  Mesh g = grid();
  ARAP::Surface_deformation_3<Mesh> d(g);
  left_roi(d, g);
  expect_strong_guarantee(d, g, ARAP::Deformation_status::empty_roi, [&] { d.clear_roi_vertices(); },
                          [&] { left_roi(d, g); });
}

TEST(Strong_guarantee, non_finite_target)
{
  Mesh g = grid();
  ARAP::Surface_deformation_3<Mesh> d(g);
  left_roi(d, g);
  expect_strong_guarantee(d, g, ARAP::Deformation_status::non_finite_input,
                          [&] { d.set_target_position(interior_vertex(), Point(0, std::numeric_limits<double>::infinity(), 0)); },
                          [&] { d.set_target_position(interior_vertex(), Point(2, 2, 1)); }, false);
}

TEST(Strong_guarantee, roi_shrink_with_a_non_finite_target)
{
  // The ROI loses its x = 2 column while the target becomes NaN: the failing deform() moves nothing,
  // not even the vertices that left the ROI (they go back to rest once a deform() succeeds).
  Mesh g = grid();
  const std::vector<Point> rest = positions(g);
  ARAP::Surface_deformation_3<Mesh> d(g);
  left_roi(d, g);
  ASSERT_TRUE(d.deform(5, 0));
  const std::vector<Point> deformed = positions(g);
  std::vector<Mesh::Vertex_index> leaving;
  for(auto v : vertices(g))
    if(d.is_roi_vertex(v) && rest[v.idx()].x() == 2 && v != interior_vertex())
      leaving.push_back(v);
  ASSERT_FALSE(leaving.empty());
  bool moved = false;
  for(auto v : leaving)
  {
    moved = moved || deformed[v.idx()] != rest[v.idx()];
    d.erase_roi_vertex(v);
  }
  ASSERT_TRUE(moved);
  d.set_target_position(interior_vertex(), Point(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  EXPECT_FALSE(d.deform(5, 0));
  EXPECT_TRUE(same_bits(deformed, positions(g)));
  d.set_target_position(interior_vertex(), Point(2, 2, 1));
  ASSERT_TRUE(d.deform(5, 0)) << d.last_report().message;
  for(auto v : leaving)
    EXPECT_EQ(g.point(v), rest[v.idx()]);
}

} // namespace
