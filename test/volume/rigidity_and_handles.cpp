// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The seed's whole energy through the volume: rigidity weights of a surface carried to its solid,
// soft controls and points of faces through deform_surface_through_volume(), and soft points in
// tetrahedra on Volume_deformation_3. A small rounded bar (Loop-subdivided box, TetGen) keeps each
// run to milliseconds.
#include "volume/volume_support.h"
#include "support/energy_types.h"
#include "support/one_ring_residual.h"

#include <ARAP/IO/Point_handle_file.h>
#include <ARAP/Volume_deformation_3.h>
#include <ARAP/deform_surface_through_volume.h>

#include <CGAL/subdivision_method_3.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

using namespace arap_tet_test;

namespace {

// A bar of length 3 along x, rounded by Loop subdivision (386 vertices); the vertices with x below
// 0.6 fixed, those above 2.4 handles pulled up by 0.8, the rest free.
struct Bar
{
  Surface surface;
  std::vector<Surface::Vertex_index> roi, controls;
  std::vector<Point> targets;
};

const Bar& bar()
{
  static const Bar b = [] {
    Bar made;
    made.surface = unit_cube();
    for(auto v : vertices(made.surface))
    {
      const Point& p = made.surface.point(v);
      made.surface.point(v) = Point(3 * p.x(), p.y(), p.z());
    }
    CGAL::Subdivision_method_3::Loop_subdivision(made.surface, CGAL::parameters::number_of_iterations(3));
    for(auto v : vertices(made.surface))
    {
      const Point& p = made.surface.point(v);
      if(p.x() > 2.4)
      {
        made.controls.push_back(v);
        made.targets.push_back(Point(p.x(), p.y(), p.z() + 0.8));
      }
      else if(p.x() > 0.6)
        made.roi.push_back(v);
    }
    return made;
  }();
  return b;
}

std::vector<Point> positions_of(const Surface& s)
{
  std::vector<Point> p;
  for(auto v : vertices(s))
    p.push_back(s.point(v));
  return p;
}

template <class Tag, class NamedParameters>
std::vector<Point> through_volume(const NamedParameters& np, Surface* out = nullptr)
{
  Surface s = bar().surface;
  ARAP::deform_surface_through_volume<Tag>(s, bar().roi, bar().controls, bar().targets, np);
  if(out)
    *out = s;
  return positions_of(s);
}

double max_distance(const std::vector<Point>& a, const std::vector<Point>& b)
{
  double d = 0;
  for(std::size_t i = 0; i < a.size(); ++i)
    d = (std::max)(d, (vec(a[i]) - vec(b[i])).norm());
  return d;
}

} // namespace

template <class Tag>
class Handles_through_volume : public ::testing::Test
{};
typedef arap_test::Energy_types<ARAP::Volume_energies> Handles_through_volume_energies;
TYPED_TEST_SUITE(Handles_through_volume, Handles_through_volume_energies);

// A weight of 1 on every surface vertex reaches every cell of the solid as 1 (the inside's by the
// nearest surface vertex, a tetrahedron's as the mean of its corners'): the result is the run
// without weights, bit for bit.
TYPED_TEST(Handles_through_volume, uniform_rigidity_equals_no_weights_to_the_bit)
{
  const auto rounds = ARAP::parameters::tolerance(0.0, CGAL::parameters::number_of_iterations(8u));
  std::vector<double> ones(num_vertices(bar().surface), 1.0);
  const std::vector<Point> plain = through_volume<TypeParam>(rounds);
  const std::vector<Point> uniform =
    through_volume<TypeParam>(ARAP::parameters::cell_weight_map(CGAL::make_property_map(ones), rounds));
  EXPECT_EQ(max_distance(plain, uniform), 0.0) << TypeParam::name();
  for(std::size_t i = 0; i < plain.size(); ++i)
    ASSERT_TRUE(plain[i] == uniform[i]) << TypeParam::name() << " vertex " << i;
}

// The middle third of the bar 100 times stiffer: its own residual falls, as on the surface.
TEST(Handles_through_volume_rigidity, a_stiff_region_keeps_its_shape_better)
{
  const Surface& rest = bar().surface;
  std::vector<double> w(num_vertices(rest), 1.0), ones = w;
  std::vector<Surface::Vertex_index> stiff;
  for(auto v : vertices(rest))
    if(rest.point(v).x() > 1.2 && rest.point(v).x() < 1.8)
    {
      w[std::size_t(v)] = 100;
      stiff.push_back(v);
    }
  ASSERT_FALSE(stiff.empty());
  const auto run = ARAP::parameters::acceleration(ARAP::Acceleration::anderson,
                                                  ARAP::parameters::tolerance(1e-8, CGAL::parameters::number_of_iterations(300u)));
  Surface uniform, weighted;
  through_volume<ARAP::Tet_spokes_and_rims_tag>(ARAP::parameters::cell_weight_map(CGAL::make_property_map(ones), run), &uniform);
  through_volume<ARAP::Tet_spokes_and_rims_tag>(ARAP::parameters::cell_weight_map(CGAL::make_property_map(w), run), &weighted);
  const double a = arap_test::one_ring_residual(rest, uniform, stiff), b = arap_test::one_ring_residual(rest, weighted, stiff);
  std::printf("stiff middle's own residual through the volume: uniform %.3e, weight 100 %.3e\n", a, b);
  EXPECT_LT(b, 0.5 * a);
}

// Soft controls through the volume approach the hard result at first order in 1/weight.
TEST(Handles_through_volume_soft, growing_weights_converge_to_the_hard_result)
{
  const auto run = ARAP::parameters::acceleration(ARAP::Acceleration::anderson,
                                                  ARAP::parameters::tolerance(1e-10, CGAL::parameters::number_of_iterations(400u)));
  const std::vector<Point> hard = through_volume<ARAP::Tet_elements_tag>(run);
  std::vector<double> deviation;
  for(double weight : {1.0, 10.0, 100.0})
  {
    deviation.push_back(max_distance(
      through_volume<ARAP::Tet_elements_tag>(ARAP::parameters::soft_controls(std::vector<double>(bar().controls.size(), weight), run)),
      hard));
    std::printf("soft controls of weight %g through the volume: %.3e from the hard result\n", weight, deviation.back());
  }
  EXPECT_GT(deviation[0], 1e-3);
  for(std::size_t k = 1; k < deviation.size(); ++k)
  {
    EXPECT_LT(deviation[k], deviation[k - 1] / 4) << "weight 10^" << k;
    EXPECT_GT(deviation[k], deviation[k - 1] / 40) << "weight 10^" << k;
  }
}

// A point in a tetrahedron at one of its corners is a soft control vertex there, to the bit; and a
// point on a face of the surface at one of its corners, through the volume, is the point on the
// solid's triangle there.
TEST(Handles_through_volume_points, a_point_at_a_tetrahedron_s_vertex_equals_a_soft_vertex_handle)
{
  const Tet_mesh base = quality_cube(0.01);
  typedef ARAP::Volume_deformation_3<Tet_mesh, ARAP::Tet_spokes_and_rims_tag> Deformation;
  const std::size_t c = base.number_of_cells() / 2;
  auto run = [&](int corner, int kind) {
    Tet_mesh mesh = base;
    Deformation d(mesh);
    for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
    {
      if(base.point(v).x() < 0.05)
        d.insert_control_vertex(v);
      else
        d.insert_roi_vertex(v);
    }
    const std::size_t v = base.cells()[c][std::size_t(corner)];
    const Point target = pt(vec(base.point(v)) + Eigen::Vector3d(0.1, 0.2, -0.1));
    if(kind == 0)
    {
      d.insert_soft_control_vertex(v, 3.0);
      d.set_target_position(v, target);
    }
    else if(kind == 1)
    {
      std::array<double, 4> b{0, 0, 0, 0};
      b[std::size_t(corner)] = 1;
      d.set_soft_point_target(d.insert_soft_control_point(c, b, 3.0), target);
    }
    else
    {
      const auto& cell = base.cells()[c];
      const std::size_t a = cell[std::size_t(corner)], u = cell[std::size_t(corner + 1) % 4], w = cell[std::size_t(corner + 2) % 4];
      d.set_soft_point_target(d.insert_soft_control_point(std::array<std::size_t, 3>{u, a, w}, {0.0, 1.0, 0.0}, 3.0), target);
    }
    EXPECT_TRUE(d.deform(10, 0)) << d.last_report().message;
    return mesh.points();
  };
  for(int corner : {0, 3})
  {
    const std::vector<Point> vertex = run(corner, 0), in_cell = run(corner, 1), on_triangle = run(corner, 2);
    EXPECT_GT(max_distance(vertex, base.points()), 1e-3);
    for(std::size_t i = 0; i < vertex.size(); ++i)
    {
      ASSERT_TRUE(vertex[i] == in_cell[i]) << "corner " << corner << " vertex " << i;
      ASSERT_TRUE(vertex[i] == on_triangle[i]) << "corner " << corner << " vertex " << i;
    }
  }
  // A point inside the tetrahedron pulls its four corners, and moves towards its target.
  Tet_mesh mesh = base;
  Deformation d(mesh);
  for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
    base.point(v).x() < 0.05 ? void(d.insert_control_vertex(v)) : void(d.insert_roi_vertex(v));
  const std::array<double, 4> b{0.1, 0.2, 0.3, 0.4};
  Eigen::Vector3d at_rest = Eigen::Vector3d::Zero();
  for(int k = 0; k < 4; ++k)
    at_rest += b[std::size_t(k)] * vec(base.point(base.cells()[c][std::size_t(k)]));
  const Eigen::Vector3d target = at_rest + Eigen::Vector3d(0, 0, 0.3);
  d.set_soft_point_target(d.insert_soft_control_point(c, b, 10.0), pt(target));
  ASSERT_TRUE(d.deform(30, 0)) << d.last_report().message;
  Eigen::Vector3d at = Eigen::Vector3d::Zero();
  for(int k = 0; k < 4; ++k)
    at += b[std::size_t(k)] * vec(mesh.point(base.cells()[c][std::size_t(k)]));
  EXPECT_LT((at - target).norm(), 0.5 * (at_rest - target).norm());
  EXPECT_THROW(d.insert_soft_control_point(c, {0.5, 0.5, 0.5, 0.0}, 1.0), std::invalid_argument);
  EXPECT_THROW(d.insert_soft_control_point(c, b, 0.0), std::invalid_argument);
  EXPECT_THROW(d.insert_soft_control_point(std::array<std::size_t, 3>{1, 1, 2}, {0.2, 0.3, 0.5}, 1.0), std::invalid_argument);
}

// Bad handle input through the volume is a clear error, and the surface stays as it was.
TEST(Handles_through_volume_errors, bad_weights_and_points)
{
  const auto rounds = CGAL::parameters::number_of_iterations(2u);
  auto expect_untouched = [](const Surface& s) { EXPECT_EQ(max_distance(positions_of(s), positions_of(bar().surface)), 0.0); };
  for(double bad : {-1.0, std::numeric_limits<double>::quiet_NaN()})
  {
    std::vector<double> w(num_vertices(bar().surface), 1.0);
    w[std::size_t(bar().roi.front())] = bad;
    Surface s = bar().surface;
    try
    {
      ARAP::deform_surface_through_volume(s, bar().roi, bar().controls, bar().targets,
                                          ARAP::parameters::cell_weight_map(CGAL::make_property_map(w), rounds));
      ADD_FAILURE() << "a rigidity weight of " << bad << " was taken";
    }
    catch(const ARAP::Deformation_error& e)
    {
      EXPECT_NE(std::string(e.what()).find("rigidity weight of surface vertex"), std::string::npos) << e.what();
    }
    expect_untouched(s);
  }
  Surface s = bar().surface;
  EXPECT_THROW(ARAP::deform_surface_through_volume(s, bar().roi, bar().controls, bar().targets,
                                                   ARAP::parameters::soft_controls(std::vector<double>(2, 1.0), rounds)),
               std::invalid_argument);
  EXPECT_THROW(ARAP::deform_surface_through_volume(s, bar().roi, bar().controls, bar().targets,
                                                   ARAP::parameters::soft_controls(std::vector<double>(bar().controls.size(), -1.0), rounds)),
               std::invalid_argument);
  for(const ARAP::IO::Point_handle& bad :
      {ARAP::IO::Point_handle{num_faces(s), {1, 0, 0}, {0, 0, 0}, 1}, ARAP::IO::Point_handle{0, {0.5, 0.6, 0}, {0, 0, 0}, 1},
       ARAP::IO::Point_handle{0, {1, 0, 0}, {0, 0, 0}, 0}})
    EXPECT_THROW(ARAP::deform_surface_through_volume(s, bar().roi, bar().controls, bar().targets,
                                                     ARAP::parameters::point_handles(std::vector<ARAP::IO::Point_handle>{bad}, rounds)),
                 std::invalid_argument);
  expect_untouched(s);
}
