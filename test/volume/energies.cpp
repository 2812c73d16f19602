// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The four volume energies through Volume_deformation_3 on one mesh each: rigid motions followed,
// negative weights reported and clamped, uniformly scaled input giving the scaled result, handles on
// target and the outside untouched, and the energy of the plain energies never rising.
#include "volume/volume_support.h"
#include "support/energy_types.h"

#include <ARAP/Volume_deformation_3.h>

#include <CGAL/property_map.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

using namespace arap_tet_test;

template <class Tag>
class Volume_energy : public ::testing::Test
{};
typedef arap_test::Energy_types<ARAP::Volume_energies> All_energies;
TYPED_TEST_SUITE(Volume_energy, All_energies);

namespace {

// The Kuhn subdivision of an n x n x n grid of unit cubes (six tetrahedra per cube around its main
// diagonal), scaled to the unit cube: no dihedral angle is obtuse, so no weight is negative.
Tet_mesh kuhn_grid(int n)
{
  Tet_mesh mesh;
  auto id = [n](int i, int j, int k) { return std::size_t((i * (n + 1) + j) * (n + 1) + k); };
  for(int i = 0; i <= n; ++i)
    for(int j = 0; j <= n; ++j)
      for(int k = 0; k <= n; ++k)
        mesh.add_vertex(Point(double(i) / n, double(j) / n, double(k) / n));
  const int axes[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
      for(int k = 0; k < n; ++k)
        for(const auto& a : axes)
        {
          int c[3] = {i, j, k};
          std::size_t v[4];
          v[0] = id(c[0], c[1], c[2]);
          for(int s = 0; s < 3; ++s)
          {
            ++c[a[s]];
            v[s + 1] = id(c[0], c[1], c[2]);
          }
          mesh.add_cell(v[0], v[1], v[2], v[3]);
        }
  return mesh;
}

template <class Tag>
double rigid_motion_error(Tet_mesh mesh, ARAP::Negative_weights negative_weights = ARAP::Negative_weights::keep)
{
  const std::vector<Point> rest = mesh.points();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(0.4, -1.0, 2.5);
  ARAP::Volume_deformation_3<Tet_mesh, Tag> deformation(mesh, ARAP::parameters::negative_weights(negative_weights));
  for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
  {
    deformation.insert_roi_vertex(v);
    if(rest[v].x() < 0.25 || rest[v].x() > 0.75)
      deformation.insert_control_vertex(v);
  }
  EXPECT_TRUE(deformation.preprocess()) << deformation.last_report().message;
  for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
    if(deformation.is_control_vertex(v))
      deformation.set_target_position(v, pt(R * vec(rest[v]) + t));
  EXPECT_TRUE(deformation.deform(400, 0)) << deformation.last_report().message;
  EXPECT_STRNE(deformation.solver().factorization(), "eigen-sparse-lu");
  double worst = 0;
  for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
    worst = (std::max)(worst, (vec(mesh.point(v)) - (R * vec(rest[v]) + t)).norm());
  return worst;
}

} // namespace

// The rigid motion has zero energy. It is the minimum when the energy is a sum of non-negative
// terms: always for the per-tetrahedron energies (a tetrahedron's six cotangent terms are
// V |F - R|^2, F its deformation gradient, whatever their signs), but for tet spokes only when no
// summed weight is negative, since a vertex's spokes are not whole tetrahedra. Hence the quality
// TetGen mesh (obtuse dihedral angles) for all energies but tet spokes.
TYPED_TEST(Volume_energy, rigid_motion_of_all_constraints_is_followed_by_every_vertex)
{
  EXPECT_LT(rigid_motion_error<TypeParam>(kuhn_grid(5)), 1e-8) << TypeParam::name() << " on a Kuhn grid";
  if(!std::is_same<TypeParam, ARAP::Tet_spokes_tag>::value)
  {
    EXPECT_LT(rigid_motion_error<TypeParam>(quality_cube(0.003)), 1e-8) << TypeParam::name() << " on a TetGen mesh";
  }
  // Clamped, every term is non-negative: the rigid motion is the minimum for tet spokes too.
  EXPECT_LT(rigid_motion_error<TypeParam>(quality_cube(0.003), ARAP::Negative_weights::clamp), 1e-8)
    << TypeParam::name() << " on a TetGen mesh, negative weights clamped";
}

// The TetGen mesh has obtuse dihedral angles: the weights say so, and clamping zeroes them.
TYPED_TEST(Volume_energy, negative_weights_are_reported_and_clamped)
{
  Tet_mesh mesh = quality_cube(0.003);
  for(ARAP::Negative_weights mode : {ARAP::Negative_weights::keep, ARAP::Negative_weights::clamp})
  {
    ARAP::Volume_deformation_3<Tet_mesh, TypeParam> deformation(mesh, ARAP::parameters::negative_weights(mode));
    for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
    {
      deformation.insert_roi_vertex(v);
      if(mesh.point(v).x() < 0.25)
        deformation.insert_control_vertex(v);
    }
    ASSERT_TRUE(deformation.preprocess()) << deformation.last_report().message;
    const ARAP::Weight_summary& w = deformation.solver().weights();
    EXPECT_GT(w.negative, 0u) << TypeParam::name();
    EXPECT_LT(w.negative, w.terms);
    EXPECT_LT(w.most_negative, 0.0);
    EXPECT_EQ(w.clamped, mode == ARAP::Negative_weights::clamp ? w.negative : 0u);
  }
}

// Every threshold is relative: a uniformly scaled mesh and targets give the scaled result (plain
// iteration, 30 rounds), from 1e-30 to 1e30.
TYPED_TEST(Volume_energy, uniform_scale_gives_the_scaled_result)
{
  const Tet_mesh base = quality_cube(0.01);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitX()).toRotationMatrix();
  std::vector<Point> reference;
  for(double scale : {1.0, 1e6, 1e-6, 1e30, 1e-30})
  {
    Tet_mesh mesh = base;
    for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
      mesh.points()[v] = pt(scale * vec(base.point(v)));
    ARAP::Volume_deformation_3<Tet_mesh, TypeParam> deformation(mesh);
    for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
    {
      deformation.insert_roi_vertex(v);
      if(base.point(v).x() < 0.2 || base.point(v).x() > 0.8)
        deformation.insert_control_vertex(v);
    }
    for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
      if(base.point(v).x() > 0.8)
        deformation.set_target_position(v, pt(scale * (R * (vec(base.point(v)) - Eigen::Vector3d(1, 0.5, 0.5)) +
                                                       Eigen::Vector3d(1.2, 0.5, 0.5))));
    ASSERT_TRUE(deformation.deform(30, 0)) << deformation.last_report().message;
    std::vector<Point> unscaled;
    for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
      unscaled.push_back(pt(vec(mesh.point(v)) / scale));
    if(scale == 1.0)
    {
      reference = unscaled;
      continue;
    }
    double worst = 0;
    for(std::size_t v = 0; v < unscaled.size(); ++v)
      worst = (std::max)(worst, (vec(unscaled[v]) - vec(reference[v])).norm());
    EXPECT_LE(worst / std::sqrt(3.0), 1e-9) << TypeParam::name() << " at scale " << scale;
  }
}

TYPED_TEST(Volume_energy, handles_on_target_and_outside_untouched)
{
  Delaunay dt;
  const std::vector<Point> points = cube_points(150, 5);
  dt.insert(points.begin(), points.end());
  Tet_mesh mesh = to_tet_mesh(dt);
  const std::vector<Point> rest = mesh.points();
  ARAP::Volume_deformation_3<Tet_mesh, TypeParam> deformation(mesh);
  for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
    if(rest[v].x() < 0.6)
      deformation.insert_roi_vertex(v);
  for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
    if(rest[v].x() < 0.15)
      deformation.insert_control_vertex(v);
  const Eigen::Vector3d shift(0.1, 0.3, -0.2);
  for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
    if(deformation.is_control_vertex(v))
      deformation.translate(v, shift);
  ASSERT_TRUE(deformation.deform(50, 1e-6)) << deformation.last_report().message;
  std::size_t moved = 0;
  for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
  {
    if(deformation.is_control_vertex(v))
      EXPECT_LT((vec(mesh.point(v)) - (vec(rest[v]) + shift)).norm(), 1e-14);
    else if(!deformation.is_roi_vertex(v))
      EXPECT_EQ(mesh.point(v), rest[v]) << "vertex " << v << " is outside the ROI";
    else
      moved += (mesh.point(v) != rest[v]) ? 1 : 0;
  }
  EXPECT_GT(moved, 0u);
  deformation.reset();
  for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
    EXPECT_EQ(mesh.point(v), rest[v]);
}

template <class Tag>
class Monotone_energy : public ::testing::Test
{};
typedef arap_test::Energy_types_without_smoothness<ARAP::Volume_energies> Plain_energies;
TYPED_TEST_SUITE(Monotone_energy, Plain_energies);

// Each global step minimizes the energy over the free positions and each local step over every
// rotation: the energy can only fall (up to round-off). Smooth rotations with a Jacobi update have no
// such guarantee, hence the three plain energies only.
TYPED_TEST(Monotone_energy, never_rises_in_local_global_iterations)
{
  Tet_mesh mesh = quality_cube(0.002);
  const std::vector<Point> rest = mesh.points();
  ARAP::Volume_deformation_3<Tet_mesh, TypeParam> deformation(mesh);
  for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
  {
    deformation.insert_roi_vertex(v);
    if(rest[v].x() < 0.2 || rest[v].x() > 0.8)
      deformation.insert_control_vertex(v);
  }
  const Eigen::Quaterniond q(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX()));
  for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
    if(rest[v].x() > 0.8)
    {
      deformation.rotate(v, Eigen::Vector3d(0.9, 0.5, 0.5), q);
      deformation.translate(v, Eigen::Vector3d(0.5, 0.2, 0));
    }
  deformation.set_record_energy(true);
  ASSERT_TRUE(deformation.deform(40, 0)) << deformation.last_report().message;
  // The guarantee needs a positive definite Laplacian, which the Cholesky factorization certifies.
  ASSERT_STRNE(deformation.solver().factorization(), "eigen-sparse-lu");
  const std::vector<double>& trace = deformation.last_run().energy_trace;
  ASSERT_EQ(trace.size(), 40u);
  for(std::size_t k = 1; k < trace.size(); ++k)
    EXPECT_LE(trace[k], trace[k - 1] * (1 + 1e-12)) << "iteration " << k + 1;
  EXPECT_LT(trace.back(), trace.front());
}

// A rigidity weight of 1 for every cell (vertices, or tetrahedra for tet elements) gives the
// default result bit for bit; soft handles of a large weight land near the hard handles' result.
TYPED_TEST(Volume_energy, uniform_rigidity_is_the_default_and_soft_handles_approach_hard_ones)
{
  const Tet_mesh base = kuhn_grid(3);
  const bool elements = TypeParam::cells == ARAP::Rotation_cells::tetrahedra;
  std::vector<double> ones(elements ? base.number_of_cells() : base.number_of_vertices(), 1.0);
  auto run = [&](bool weighted, double soft) {
    Tet_mesh mesh = base;
    auto deform = [&](auto& deformation) {
      for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
      {
        deformation.insert_roi_vertex(v);
        if(base.point(v).x() < 0.1)
          deformation.insert_control_vertex(v);
        if(base.point(v).x() > 0.9)
        {
          if(soft > 0)
            deformation.insert_soft_control_vertex(v, soft);
          else
            deformation.insert_control_vertex(v);
          deformation.set_target_position(v, pt(vec(base.point(v)) + Eigen::Vector3d(0, 0, 0.3)));
        }
      }
      EXPECT_TRUE(deformation.deform(30, 0)) << deformation.last_report().message;
    };
    if(weighted)
    {
      ARAP::Volume_deformation_3<Tet_mesh, TypeParam> d(mesh, ARAP::parameters::cell_weight_map(CGAL::make_property_map(ones)));
      deform(d);
    }
    else
    {
      ARAP::Volume_deformation_3<Tet_mesh, TypeParam> d(mesh);
      deform(d);
    }
    return mesh.points();
  };
  const std::vector<Point> hard = run(false, 0);
  const std::vector<Point> uniform = run(true, 0);
  for(std::size_t v = 0; v < hard.size(); ++v)
    for(int k = 0; k < 3; ++k)
      EXPECT_EQ(hard[v][k], uniform[v][k]) << TypeParam::name() << " vertex " << v;
  double worst = 0;
  const std::vector<Point> soft = run(false, 1e4);
  for(std::size_t v = 0; v < soft.size(); ++v)
    worst = (std::max)(worst, (vec(soft[v]) - vec(hard[v])).norm());
  EXPECT_LT(worst, 1e-2) << TypeParam::name();
}
