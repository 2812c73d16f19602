// Copies of one point (ARAP::parameters::vertex_copy_map): a non-manifold "bow-tie" vertex, split by
// CGAL's soup repair into one copy per fan, deforms as one point with two one-rings.
#include "support/surface_models.h"
#include "support/energy_types.h"

#include <ARAP/Surface_deformation_3.h>

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <boost/property_map/function_property_map.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

using namespace arap_test;

namespace {

// Two planar fans of two triangles that meet only at the origin: fan B is fan A turned by half a
// turn about the z axis. CGAL cannot build the soup as it is (the origin is a non-manifold vertex):
// orient_polygon_soup() appends a copy of it, and `copy_of` maps every vertex to its original.
struct Bow_tie
{
  Mesh mesh;
  std::vector<vertex_descriptor> copy_of; // by vertex index
  vertex_descriptor centre_a, centre_b;   // the two copies of the origin
  std::vector<vertex_descriptor> rim_a, rim_b;

  Bow_tie()
  {
    const Point a[3] = {Point(-1, 0.3, 0), Point(-0.8, 1, 0), Point(-0.1, 1.2, 0)};
    std::vector<Point> points = {Point(0, 0, 0)};
    for(const Point& p : a)
      points.push_back(p);
    for(const Point& p : a)
      points.push_back(Point(-p.x(), -p.y(), 0));
    std::vector<std::vector<std::size_t>> faces = {{0, 1, 2}, {0, 2, 3}, {0, 4, 5}, {0, 5, 6}};
    const std::size_t n = points.size();
    CGAL::Polygon_mesh_processing::orient_polygon_soup(points, faces);
    EXPECT_EQ(points.size(), n + 1); // one copy of the origin
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, mesh);
    EXPECT_EQ(num_vertices(mesh), n + 1);
    // The copy is at its original's position; the soup's other points are distinct.
    for(vertex_descriptor v : vertices(mesh))
    {
      vertex_descriptor o = v;
      for(vertex_descriptor u : vertices(mesh))
        if(u.idx() < n && mesh.point(u) == mesh.point(v))
          o = u;
      copy_of.push_back(v.idx() < n ? v : o);
    }
    // Which copy each fan's triangles use: fan A's have the rim vertices 1 to 3.
    for(const std::vector<std::size_t>& f : faces)
    {
      const bool fan_a = std::find_if(f.begin(), f.end(), [](std::size_t k) { return k >= 1 && k <= 3; }) != f.end();
      for(std::size_t k : f)
        if(points[k] == Point(0, 0, 0))
          (fan_a ? centre_a : centre_b) = vertex_descriptor(Mesh::size_type(k));
    }
    for(std::size_t i = 1; i <= 3; ++i)
    {
      rim_a.push_back(vertex_descriptor(Mesh::size_type(i)));
      rim_b.push_back(vertex_descriptor(Mesh::size_type(i + 3)));
    }
  }

  auto copy_map() const
  {
    return boost::make_function_property_map<vertex_descriptor>(
      [this](vertex_descriptor v) { return copy_of[v.idx()]; });
  }
};

template <class Tag>
struct Vertex_copies_by_energy : ::testing::Test
{};
typedef arap_test::Energy_types<ARAP::Surface_energies> Copy_energies;
TYPED_TEST_SUITE(Vertex_copies_by_energy, Copy_energies);

// Every rim vertex a control: fan A's where it is, fan B's moved by t in the plane. The problem is
// then symmetric under the half turn about the z axis through t/2 (it swaps the fans, their rest
// shapes being congruent, and the targets) and under z -> -z, so its one free point, the origin
// shared by both fans, lands at t/2. Copies left apart stay one at 0, one at t.
TYPED_TEST(Vertex_copies_by_energy, a_bow_tie_vertex_is_one_point_between_its_two_fans)
{
  const Eigen::Vector3d t(0.4, -0.25, 0);
  for(const bool with_copies : {true, false})
  {
    Bow_tie b;
    typedef ARAP::Surface_deformation_3<Mesh, TypeParam> Deformation;
    auto run = [&](Deformation& d) {
      for(auto v : vertices(b.mesh))
        d.insert_roi_vertex(v);
      for(vertex_descriptor v : b.rim_a)
        d.insert_control_vertex(v);
      for(vertex_descriptor v : b.rim_b)
      {
        d.insert_control_vertex(v);
        const Point& p = b.mesh.point(v);
        d.set_target_position(v, Point(p.x() + t.x(), p.y() + t.y(), p.z()));
      }
      d.set_acceleration(TypeParam::smooth_rotations ? ARAP::Acceleration::anderson : ARAP::Acceleration::newton);
      d.set_converge_to(1e-13);
      ASSERT_TRUE(d.deform(5000, 0)) << d.last_report().message;
      EXPECT_EQ(d.last_run().stop, ARAP::Stop_reason::distance_rule);
    };
    if(with_copies)
    {
      Deformation d(b.mesh, ARAP::parameters::vertex_copy_map(b.copy_map()));
      run(d);
    }
    else
    {
      Deformation d(b.mesh);
      run(d);
    }
    const Point a = b.mesh.point(b.centre_a), c = b.mesh.point(b.centre_b);
    if(with_copies)
    {
      EXPECT_EQ(a, c); // one point, bit for bit
      EXPECT_NEAR(a.x(), t.x() / 2, 1e-9);
      EXPECT_NEAR(a.y(), t.y() / 2, 1e-9);
      EXPECT_NEAR(a.z(), 0, 1e-9);
    }
    else
    {
      EXPECT_NEAR(std::hypot(a.x(), a.y()), 0, 1e-9);
      EXPECT_NEAR(std::hypot(c.x() - t.x(), c.y() - t.y()), 0, 1e-9);
    }
    for(vertex_descriptor v : b.rim_b)
      EXPECT_EQ(b.mesh.point(v).x(), -b.mesh.point(vertex_descriptor(v.idx() - 3)).x() + t.x());
  }
}

// Fan A held by its rim, fan B free and without a control: only the shared point anchors fan B, so
// keeping unconstrained parts keeps none, and nothing moves. Without the copy map fan B is a part of
// its own, and kept.
TEST(Vertex_copies, a_part_reached_only_through_a_copy_is_anchored_by_it)
{
  for(const bool with_copies : {true, false})
  {
    Bow_tie b;
    const std::vector<Point> rest = positions(b.mesh);
    typedef ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_and_rims_tag> Deformation;
    auto run = [&](Deformation& d) {
      for(auto v : vertices(b.mesh))
        d.insert_roi_vertex(v);
      for(vertex_descriptor v : b.rim_a)
        d.insert_control_vertex(v);
      ASSERT_TRUE(d.deform(10, 0)) << d.last_report().message;
      EXPECT_EQ(d.kept_parts(), with_copies ? 0u : 1u);
    };
    const auto np = ARAP::parameters::unconstrained_parts(ARAP::Unconstrained_parts::keep);
    if(with_copies)
    {
      Deformation d(b.mesh, ARAP::parameters::vertex_copy_map(b.copy_map(), np));
      run(d);
    }
    else
    {
      Deformation d(b.mesh, np);
      run(d);
    }
    const std::vector<Point> after = positions(b.mesh);
    for(std::size_t i = 0; i < rest.size(); ++i)
      EXPECT_NEAR(CGAL::squared_distance(rest[i], after[i]), 0, 1e-24) << "vertex " << i;
  }
}

TEST(Vertex_copies, copies_of_different_status_are_refused)
{
  Bow_tie b;
  const std::vector<Point> rest = positions(b.mesh);
  ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_and_rims_tag> d(b.mesh,
                                                                 ARAP::parameters::vertex_copy_map(b.copy_map()));
  for(auto v : vertices(b.mesh))
    if(v != b.centre_b)
      d.insert_roi_vertex(v);
  for(vertex_descriptor v : b.rim_a)
    d.insert_control_vertex(v);
  EXPECT_FALSE(d.preprocess());
  EXPECT_EQ(d.last_report().status, ARAP::Deformation_status::inconsistent_copies);
  EXPECT_NE(d.last_report().message.find("region of interest"), std::string::npos) << d.last_report().message;
  EXPECT_EQ(positions(b.mesh), rest);
}

TEST(Vertex_copies, a_copy_of_a_copy_is_refused)
{
  Bow_tie b;
  std::vector<vertex_descriptor> chain = b.copy_of;
  // vertex 1 a copy of the copy of the origin
  chain[1] = b.centre_a.idx() < b.centre_b.idx() ? b.centre_b : b.centre_a;
  auto map = boost::make_function_property_map<vertex_descriptor>([&](vertex_descriptor v) { return chain[v.idx()]; });
  typedef ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_and_rims_tag> Deformation;
  EXPECT_THROW(Deformation(b.mesh, ARAP::parameters::vertex_copy_map(map)), std::invalid_argument);
}

} // namespace
