// Bad input to the surface front: a defined status and message, no NaN, the mesh untouched; and the
// strong guarantee: a failing preprocess() or deform() after a successful one leaves the mesh as that
// one left it, and the object usable once the cause is undone.
#include "fronts/grids.h"
#include "support/surface_models.h"

#include <ARAP/Surface_deformation_3.h>

#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/generators.h>

#include <limits>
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

TEST(Bad_input, non_triangle_face)
{
  Mesh g;
  CGAL::make_grid(5, 5, g, [](std::size_t i, std::size_t j) { return Point(double(i), double(j), 0); }, false);
  ARAP::Surface_deformation_3<Mesh> d(g);
  for(auto v : vertices(g))
    d.insert_roi_vertex(v);
  d.insert_control_vertex(*vertices(g).begin());
  expect_failure(d, g, ARAP::Deformation_status::non_triangle_face, "not a triangle");
}

TEST(Bad_input, degenerate_triangle_in_roi)
{
  Mesh g = grid();
  // Put an interior vertex on the segment of two of its neighbours: two triangles get zero area.
  const Mesh::Vertex_index v = interior_vertex();
  ASSERT_FALSE(is_border(v, g));
  const auto h = halfedge(v, g);
  g.point(v) = CGAL::midpoint(g.point(source(h, g)), g.point(target(next(h, g), g)));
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

template <class Break, class Repair>
void expect_strong_guarantee(ARAP::Surface_deformation_3<Mesh>& d, const Mesh& g, ARAP::Deformation_status status,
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
void left_roi(ARAP::Surface_deformation_3<Mesh>& d, const Mesh& g)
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
  // Vertex 33 (row 4, column 5) on the segment of two neighbours: its triangles are flat.
  const Mesh::Vertex_index flat(33);
  const auto h = halfedge(flat, g);
  g.point(flat) = CGAL::midpoint(g.point(source(h, g)), g.point(target(next(h, g), g)));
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
  ARAP::Surface_deformation_3<Mesh> d(g);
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
