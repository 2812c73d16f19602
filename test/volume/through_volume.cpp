// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// ARAP::deform_surface_through_volume on the closed Botsch08 models, with each volume energy: the
// surface tetrahedralized (TetGen), deformed through the volume, and written back.
#include "volume/volume_support.h"
#include "support/energy_types.h"

#include <ARAP/IO/Botsch08.h>
#include <ARAP/deform_surface_through_volume.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

using namespace arap_tet_test;

template <class Tag>
class Through_volume : public ::testing::Test
{};
typedef arap_test::Energy_types<ARAP::Volume_energies> Through_volume_energies;
TYPED_TEST_SUITE(Through_volume, Through_volume_energies);

namespace {

template <class Tag>
void deform_botsch(const std::string& name)
{
  Botsch_problem b = botsch(name);
  const Surface rest = b.surface;
  const ARAP::Through_volume_report report = ARAP::deform_surface_through_volume<Tag>(
    b.surface, b.roi, b.controls, b.targets,
    ARAP::parameters::tolerance(1e-4, CGAL::parameters::number_of_iterations(2000)));
  SCOPED_TRACE(name + " " + Tag::name());
  EXPECT_GT(report.meshing.vertices, num_vertices(b.surface));
  EXPECT_GT(report.meshing.cells, report.meshing.vertices);
  EXPECT_TRUE(report.run.converged) << report.run.iterations << " iterations, last energies "
                                << ::testing::PrintToString(std::vector<double>(
                                     report.run.energy_trace.end() - (std::min)(std::size_t(6), report.run.energy_trace.size()),
                                     report.run.energy_trace.end()));
  std::cerr << name << " " << Tag::name() << ": " << report.meshing.vertices << " vertices, " << report.meshing.cells << " tets, "
            << report.run.iterations << " iterations, tetgen " << report.meshing.seconds << " s, deform "
            << report.deform_seconds << " s\n";
  EXPECT_EQ(report.run.energy_trace.size(), report.run.iterations);
  for(std::size_t k = 0; k < b.controls.size(); ++k)
    EXPECT_LT((vec(b.surface.point(b.controls[k])) - vec(b.targets[k])).norm(), 1e-12);
  for(auto v : b.fixed)
    EXPECT_EQ(b.surface.point(v), rest.point(v));
  // The free part of the ROI follows the handles: it moves, and stays within the span of the move.
  double max_move = 0, max_handle_move = 0;
  for(auto v : b.roi)
  {
    ASSERT_TRUE(vec(b.surface.point(v)).allFinite());
    max_move = (std::max)(max_move, (vec(b.surface.point(v)) - vec(rest.point(v))).norm());
  }
  for(auto v : b.controls)
    max_handle_move = (std::max)(max_handle_move, (vec(b.surface.point(v)) - vec(rest.point(v))).norm());
  EXPECT_GT(max_move, 0.1 * max_handle_move);
  EXPECT_LT(max_move, 1.5 * max_handle_move);
}

} // namespace

TYPED_TEST(Through_volume, botsch_cactus) { deform_botsch<TypeParam>("cactus"); }
TYPED_TEST(Through_volume, botsch_cylinder) { deform_botsch<TypeParam>("cylinder"); }

// The two halves (tetrahedralize(), then deform_surface_in_volume()) give what the whole gives, bit
// for bit: the tool meshes in a child process and deforms with the second half.
TEST(Through_volume_halves, give_the_whole_bitwise)
{
  Botsch_problem whole = botsch("cylinder");
  Botsch_problem halves = whole;
  const auto np = ARAP::parameters::tolerance(0.0, CGAL::parameters::number_of_iterations(3u));
  const ARAP::Through_volume_report a = ARAP::deform_surface_through_volume<ARAP::Tet_elements_tag>(
    whole.surface, whole.roi, whole.controls, whole.targets, np);
  // The mesh type the second half takes (the library's own, of doubles).
  ARAP::Tetrahedral_mesh_3<CGAL::Simple_cartesian<double>::Point_3> volume;
  const ARAP::Tetrahedralization_report meshing = ARAP::tetrahedralize(halves.surface, volume, np);
  const ARAP::Through_volume_report b = ARAP::deform_surface_in_volume<ARAP::Tet_elements_tag>(
    halves.surface, volume, meshing, halves.roi, halves.controls, halves.targets, np);
  for(auto v : vertices(whole.surface))
    EXPECT_EQ(halves.surface.point(v), whole.surface.point(v)) << "vertex " << std::size_t(v);
  EXPECT_EQ(b.run.energy_trace, a.run.energy_trace);
  EXPECT_EQ(b.meshing.cells, a.meshing.cells);

  // A mesh of another surface (its surface vertices are not this one's) is refused, nothing moved.
  const Surface rest = halves.surface;
  ARAP::Tetrahedralization_report other = meshing;
  other.surface_vertices = meshing.surface_vertices - 1;
  EXPECT_THROW(ARAP::deform_surface_in_volume(halves.surface, volume, other, halves.roi, halves.controls, halves.targets),
               std::invalid_argument);
  for(auto v : vertices(rest))
    EXPECT_EQ(halves.surface.point(v), rest.point(v));
}
