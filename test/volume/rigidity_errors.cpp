// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// Volume_deformation_3::rigidity_errors(), per vertex, for vertex cells and tetrahedron cells: 0 at
// rest, (s - 1)^2 at every vertex of a cube scaled by s, 0 outside the region of solution and more
// than 0 inside it after a drag.
#include "volume/volume_support.h"

#include <ARAP/Volume_deformation_3.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace arap_tet_test;

namespace {

template <class EnergyTag>
void check_rigidity_errors()
{
  const Tet_mesh base = quality_cube(0.01);
  const std::size_t n = base.number_of_vertices();
  typedef ARAP::Volume_deformation_3<Tet_mesh, EnergyTag> Deformation;

  // Every vertex a control, targets s p: no free vertex, every cell scaled by s, its rotation the
  // identity (the closest rotation to s sum w p_ij p_ij^T).
  {
    Tet_mesh mesh = base;
    Deformation d(mesh);
    for(std::size_t v = 0; v < n; ++v)
      d.insert_control_vertex(v);
    const std::vector<double> at_rest = d.rigidity_errors();
    ASSERT_EQ(at_rest.size(), n);
    EXPECT_EQ(*std::max_element(at_rest.begin(), at_rest.end()), 0.0);
    const double s = 1.5;
    for(std::size_t v = 0; v < n; ++v)
      d.set_target_position(v, pt(s * vec(base.point(v))));
    ASSERT_TRUE(d.deform(2, 0)) << d.last_report().message;
    const std::vector<double> scaled = d.rigidity_errors();
    ASSERT_EQ(scaled.size(), n);
    for(std::size_t v = 0; v < n; ++v)
      ASSERT_NEAR(scaled[v], (s - 1) * (s - 1), 1e-12) << "vertex " << v;
  }

  // The ROI x < 0.5, its controls x < 0.1 turned and moved: the rest of the cube is fixed (the
  // vertices next to the ROI) or outside the region.
  Tet_mesh mesh = base;
  Deformation d(mesh);
  std::vector<char> in_roi(n, 0);
  for(std::size_t v = 0; v < n; ++v)
    if(base.point(v).x() < 0.5)
    {
      in_roi[v] = 1;
      if(base.point(v).x() < 0.1)
        d.insert_control_vertex(v);
      else
        d.insert_roi_vertex(v);
    }
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0, 1, 0)).toRotationMatrix();
  for(std::size_t v = 0; v < n; ++v)
    if(base.point(v).x() < 0.1)
      d.set_target_position(v, pt(R * vec(base.point(v)) + Eigen::Vector3d(0, 0, 0.2)));
  ASSERT_TRUE(d.deform(50, 0)) << d.last_report().message;
  std::vector<char> in_region = in_roi;
  for(const auto& tet : base.cells())
    if(std::any_of(tet.begin(), tet.end(), [&](std::size_t v) { return in_roi[v]; }))
      for(std::size_t v : tet)
        in_region[v] = 1;
  const std::vector<double> e = d.rigidity_errors();
  ASSERT_EQ(e.size(), n);
  double inside = 0;
  std::size_t outside = 0;
  for(std::size_t v = 0; v < n; ++v)
  {
    ASSERT_TRUE(std::isfinite(e[v]) && e[v] >= 0) << "vertex " << v << ": " << e[v];
    if(in_region[v])
      inside = std::max(inside, e[v]);
    else
    {
      EXPECT_EQ(e[v], 0.0) << "vertex " << v << " is outside the region";
      ++outside;
    }
  }
  EXPECT_GT(outside, n / 4);
  EXPECT_GT(inside, 1e-4);
}

TEST(Volume_rigidity_errors, vertex_cells)
{
  check_rigidity_errors<ARAP::Tet_spokes_and_rims_tag>();
}

TEST(Volume_rigidity_errors, tetrahedron_cells)
{
  check_rigidity_errors<ARAP::Tet_elements_tag>();
}

} // namespace
