// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// Bad input to Volume_deformation_3: degenerate tetrahedra, non-finite coordinates, unconstrained
// regions and empty regions give a defined status; and the strong guarantee on every failure path.
#include "volume/volume_support.h"

#include <ARAP/Volume_deformation_3.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

using namespace arap_tet_test;

TEST(Volume_deformation_errors, degenerate_tetrahedron)
{
  Tet_mesh mesh;
  mesh.add_vertex(Point(0, 0, 0));
  mesh.add_vertex(Point(1, 0, 0));
  mesh.add_vertex(Point(0, 1, 0));
  mesh.add_vertex(Point(0, 0, 1));
  mesh.add_vertex(Point(0.5, 0.5, 0)); // in the plane of vertices 0, 1, 2
  mesh.add_cell(0, 1, 2, 3);
  mesh.add_cell(0, 1, 2, 4);
  ARAP::Volume_deformation_3<Tet_mesh, ARAP::Tet_spokes_and_rims_tag> deformation(mesh);
  deformation.insert_roi_vertex(4);
  deformation.insert_control_vertex(3);
  EXPECT_FALSE(deformation.preprocess());
  EXPECT_EQ(deformation.last_report().status, ARAP::Deformation_status::degenerate_element);
  EXPECT_NE(deformation.last_report().message.find("tetrahedron 1"), std::string::npos)
    << deformation.last_report().message;
  EXPECT_NE(deformation.last_report().message.find("zero volume"), std::string::npos);
  const Point before = mesh.point(4);
  EXPECT_FALSE(deformation.deform());
  EXPECT_EQ(mesh.point(4), before);
  EXPECT_THROW(mesh.add_cell(0, 1, 1, 2), std::invalid_argument);
  EXPECT_THROW(mesh.add_cell(0, 1, 2, 9), std::invalid_argument);
}

TEST(Volume_deformation_errors, non_finite_coordinate)
{
  Tet_mesh mesh;
  mesh.add_vertex(Point(0, 0, 0));
  mesh.add_vertex(Point(1, 0, 0));
  mesh.add_vertex(Point(0, 1, 0));
  mesh.add_vertex(Point(0, 0, std::numeric_limits<double>::quiet_NaN()));
  mesh.add_cell(0, 1, 2, 3);
  ARAP::Volume_deformation_3<Tet_mesh, ARAP::Tet_elements_tag> deformation(mesh);
  deformation.insert_roi_vertex(0);
  deformation.insert_control_vertex(1);
  EXPECT_FALSE(deformation.preprocess());
  EXPECT_EQ(deformation.last_report().status, ARAP::Deformation_status::non_finite_input);
}

TEST(Volume_deformation_errors, unconstrained_region_and_empty_roi)
{
  Delaunay dt;
  const std::vector<Point> points = cube_points(40, 1);
  dt.insert(points.begin(), points.end());
  Tet_mesh mesh = to_tet_mesh(dt);
  ARAP::Volume_deformation_3<Tet_mesh, ARAP::Tet_SR_ARAP_tag> deformation(mesh);
  EXPECT_FALSE(deformation.preprocess());
  EXPECT_EQ(deformation.last_report().status, ARAP::Deformation_status::empty_roi);
  for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
    deformation.insert_roi_vertex(v); // everything free, nothing fixed around it
  EXPECT_FALSE(deformation.preprocess());
  EXPECT_EQ(deformation.last_report().status, ARAP::Deformation_status::unconstrained_region);
  EXPECT_LT(deformation.last_report().index, mesh.number_of_vertices());
  deformation.insert_control_vertex(0);
  EXPECT_TRUE(deformation.preprocess()) << deformation.last_report().message;
}

// A failing deform() after a successful one leaves the mesh as that one left it, and the object
// usable once the cause is undone: for each failure path of the volume front.
TEST(Volume_deformation_errors, strong_guarantee_on_every_failure_path)
{
  Tet_mesh mesh = quality_cube(0.01);
  // One extra vertex in the plane of a boundary face of the cube, with a cell on that face: a
  // zero-volume tetrahedron, outside the first region.
  std::size_t a = 0, b = 0, c = 0;
  bool found = false;
  for(const auto& cell : mesh.cells())
  {
    std::vector<std::size_t> on_top;
    for(std::size_t v : cell)
      if(mesh.point(v).z() == 1.0 && mesh.point(v).x() > 0.7)
        on_top.push_back(v);
    if(on_top.size() == 3)
    {
      a = on_top[0], b = on_top[1], c = on_top[2];
      found = true;
      break;
    }
  }
  ASSERT_TRUE(found);
  const Eigen::Vector3d centroid = (vec(mesh.point(a)) + vec(mesh.point(b)) + vec(mesh.point(c))) / 3;
  const std::size_t flat = mesh.add_vertex(pt(centroid));
  mesh.add_cell(a, b, c, flat);

  ARAP::Volume_deformation_3<Tet_mesh, ARAP::Tet_spokes_and_rims_tag> d(mesh);
  std::vector<std::size_t> left, handles;
  for(std::size_t v = 0; v < flat; ++v)
    if(mesh.point(v).x() < 0.3 && mesh.point(v).x() > 0)
      left.push_back(v);
  std::size_t handle = left.front();
  for(std::size_t v : left)
    if(mesh.point(v).x() > mesh.point(handle).x())
      handle = v;
  auto select_left = [&] {
    for(std::size_t v : left)
      d.insert_roi_vertex(v);
    d.insert_control_vertex(handle);
    d.set_target_position(handle, pt(vec(mesh.point(handle)) + Eigen::Vector3d(0, 0, 0.2)));
  };
  select_left();
  ASSERT_TRUE(d.deform(5, 0)) << d.last_report().message;
  const Point handle_target = mesh.point(handle);

  auto expect_kept = [&](ARAP::Deformation_status status, bool preprocess_fails) {
    const std::vector<Point> deformed = mesh.points();
    EXPECT_FALSE(d.deform(5, 0));
    EXPECT_EQ(d.last_report().status, status) << d.last_report().message;
    EXPECT_TRUE(mesh.points() == deformed);
    EXPECT_EQ(d.preprocess(), !preprocess_fails);
    EXPECT_TRUE(mesh.points() == deformed);
  };
  // A degenerate tetrahedron entering the region.
  d.insert_roi_vertex(flat);
  expect_kept(ARAP::Deformation_status::degenerate_element, true);
  d.erase_roi_vertex(flat);
  EXPECT_TRUE(d.deform(5, 0)) << d.last_report().message;
  // A non-finite target.
  d.set_target_position(handle, Point(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  expect_kept(ARAP::Deformation_status::non_finite_input, false);
  d.set_target_position(handle, handle_target);
  EXPECT_TRUE(d.deform(5, 0)) << d.last_report().message;
  // An empty region.
  d.clear_roi_vertices();
  expect_kept(ARAP::Deformation_status::empty_roi, true);
  select_left();
  EXPECT_TRUE(d.deform(5, 0)) << d.last_report().message;
  for(const Point& p : mesh.points())
    EXPECT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()));

  // The whole cube free but for the handle, which is then erased: nothing pins it.
  Tet_mesh cube = quality_cube(0.01);
  ARAP::Volume_deformation_3<Tet_mesh, ARAP::Tet_elements_tag> free_cube(cube);
  for(std::size_t v = 0; v < cube.number_of_vertices(); ++v)
    free_cube.insert_roi_vertex(v);
  free_cube.insert_control_vertex(0);
  free_cube.set_target_position(0, Point(-0.3, 0, 0));
  ASSERT_TRUE(free_cube.deform(5, 0)) << free_cube.last_report().message;
  const std::vector<Point> moved = cube.points();
  free_cube.erase_control_vertex(0);
  EXPECT_FALSE(free_cube.deform(5, 0));
  EXPECT_EQ(free_cube.last_report().status, ARAP::Deformation_status::unconstrained_region);
  EXPECT_TRUE(cube.points() == moved);
  free_cube.insert_control_vertex(0);
  free_cube.set_target_position(0, Point(-0.3, 0, 0));
  EXPECT_TRUE(free_cube.deform(5, 0)) << free_cube.last_report().message;
}
