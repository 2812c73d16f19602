// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The TetGen bridge (ARAP/Meshing/tetrahedralize.h): the surface kept and the inside filled, exact
// self-intersection checks on inexact kernels, switches and parameters, and clear errors, without a
// crash, on every input TetGen cannot take.
#include "volume/volume_support.h"

#include <ARAP/Energies/Volume_energy_builders.h>
#include <ARAP/deform_surface_through_volume.h>
#include <ARAP/Meshing/tetgen_switches.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <vector>

using namespace arap_tet_test;

TEST(Tetrahedralize, keeps_surface_vertices_and_fills_the_inside)
{
  const Surface cactus = read_surface("cactus");
  Tet_mesh mesh;
  const ARAP::Tetrahedralization_report report = ARAP::tetrahedralize(cactus, mesh);
  ASSERT_EQ(report.surface_vertices, num_vertices(cactus));
  EXPECT_GT(mesh.number_of_vertices(), num_vertices(cactus)); // quality needs interior Steiner points
  EXPECT_EQ(report.cells, mesh.number_of_cells());
  for(auto v : vertices(cactus))
    EXPECT_EQ(mesh.point(std::size_t(v)), cactus.point(v)) << "surface vertex " << std::size_t(v);
  // The tetrahedra fill exactly the inside of the surface.
  const double inside = CGAL::Polygon_mesh_processing::volume(cactus);
  EXPECT_NEAR(tet_mesh_volume(mesh), std::abs(inside), 1e-9 * std::abs(inside));
  // With the surface preserved (-Y), every surface triangle is a face of a tetrahedron.
  std::set<std::array<std::size_t, 3>> tet_faces;
  for(const auto& c : mesh.cells())
    for(int skip = 0; skip < 4; ++skip)
    {
      std::array<std::size_t, 3> f;
      int n = 0;
      for(int k = 0; k < 4; ++k)
        if(k != skip)
          f[std::size_t(n++)] = c[std::size_t(k)];
      std::sort(f.begin(), f.end());
      tet_faces.insert(f);
    }
  for(auto f : faces(cactus))
  {
    std::array<std::size_t, 3> t;
    int n = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, cactus), cactus))
      t[std::size_t(n++)] = std::size_t(v);
    std::sort(t.begin(), t.end());
    EXPECT_TRUE(tet_faces.count(t)) << "surface face " << std::size_t(f);
  }
}

// The self-intersection check runs with exact predicates whatever the surface's kernel: with the
// inexact Simple_cartesian<double> the closed Botsch08 cylinder used to be refused.
TEST(Tetrahedralize, inexact_kernel_surface_is_not_falsely_self_intersecting)
{
  typedef CGAL::Simple_cartesian<double>::Point_3 Inexact_point;
  CGAL::Surface_mesh<Inexact_point> cylinder;
  std::ifstream in(std::string(ARAP_DATA_DIR) + "/botsch08/cylinder.off");
  ASSERT_TRUE(CGAL::IO::read_OFF(in, cylinder));
  ARAP::Tetrahedral_mesh_3<Inexact_point> mesh;
  const ARAP::Tetrahedralization_report report = ARAP::tetrahedralize(cylinder, mesh);
  EXPECT_EQ(report.surface_vertices, num_vertices(cylinder));
  EXPECT_GT(mesh.number_of_cells(), 0u);
}

TEST(Tetrahedralize, switches_and_parameters)
{
  const Surface cube = unit_cube();
  Tet_mesh coarse, fine, raw;
  // Preserving the surface (-Y), TetGen 1.5 inserts no interior point that would encroach on a
  // surface triangle, so a two-triangle-per-side cube gets at most a point for boundary recovery.
  const auto coarse_report = ARAP::tetrahedralize(cube, coarse);
  EXPECT_EQ(coarse_report.switches, "pzJYq2Q");
  EXPECT_LE(coarse.number_of_vertices(), 9u);
  const auto report =
    ARAP::tetrahedralize(cube, fine, ARAP::parameters::maximum_volume(0.001, ARAP::parameters::preserve_surface(false)));
  EXPECT_EQ(report.switches, "pzJq2a0.001Q");
  EXPECT_GT(fine.number_of_cells(), 1000u);
  EXPECT_NEAR(tet_mesh_volume(fine), 1.0, 1e-12);
  double largest = 0;
  for(const auto& c : fine.cells())
  {
    std::array<double, 6> w;
    double volume = 0;
    EXPECT_TRUE(ARAP::tet_cotangent_weights(vec(fine.point(c[0])), vec(fine.point(c[1])), vec(fine.point(c[2])),
                                            vec(fine.point(c[3])), w, &volume));
    largest = (std::max)(largest, volume);
  }
  // TetGen's final optimization (flips, smoothing) may overshoot the bound a little.
  EXPECT_LT(largest, 0.0015);
  ARAP::tetrahedralize(cube, raw, ARAP::parameters::tetgen_switches(std::string("pzQ")));
  EXPECT_NEAR(tet_mesh_volume(raw), 1.0, 1e-12);
  for(auto v : vertices(cube))
  {
    EXPECT_EQ(fine.point(std::size_t(v)), cube.point(v));
    EXPECT_EQ(raw.point(std::size_t(v)), cube.point(v));
  }
}

TEST(Tetrahedralize, bad_input_gives_a_clear_error_and_no_crash)
{
  Tet_mesh out;
  out.add_vertex(Point(1, 2, 3));
  auto expect_reason = [&](const Surface& s, ARAP::Tetrahedralization_error::Reason reason, const std::string& word,
                           const std::string& switches = std::string()) {
    try
    {
      ARAP::tetrahedralize(s, out, ARAP::parameters::tetgen_switches(switches));
      ADD_FAILURE() << "no error for " << word;
    }
    catch(const ARAP::Tetrahedralization_error& e)
    {
      EXPECT_EQ(e.reason(), reason) << e.what();
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
    EXPECT_EQ(out.number_of_vertices(), 1u); // untouched
  };
  expect_reason(read_surface("plane"), ARAP::Tetrahedralization_error::not_closed, "not closed");

  Surface two = unit_cube(); // two overlapping cubes in one mesh
  {
    Surface other;
    CGAL::make_hexahedron(Point(0.5, 0.5, 0.5), Point(1.5, 0.5, 0.5), Point(1.5, 1.5, 0.5), Point(0.5, 1.5, 0.5),
                          Point(0.5, 1.5, 1.5), Point(0.5, 0.5, 1.5), Point(1.5, 0.5, 1.5), Point(1.5, 1.5, 1.5), other);
    CGAL::Polygon_mesh_processing::triangulate_faces(other);
    two.join(other);
  }
  expect_reason(two, ARAP::Tetrahedralization_error::self_intersecting, "self-intersects");

  Surface quads;
  CGAL::make_hexahedron(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(0, 1, 1), Point(0, 0, 1),
                        Point(1, 0, 1), Point(1, 1, 1), quads);
  expect_reason(quads, ARAP::Tetrahedralization_error::not_triangle_mesh, "triangulate");

  Surface nan_cube = unit_cube();
  nan_cube.point(*vertices(nan_cube).begin()) = Point(std::numeric_limits<double>::infinity(), 0, 0);
  expect_reason(nan_cube, ARAP::Tetrahedralization_error::non_finite, "non-finite");

  // Found by fuzz_arap_deform: an octahedron with one vertex at 6.7e31. TetGen 1.5 cannot tell
  // unit-length edges apart at that size, fails, and crashed in its clean-up: refused before.
  Surface spike;
  CGAL::make_tetrahedron(Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(6.7e31, 0, 1), spike);
  expect_reason(spike, ARAP::Tetrahedralization_error::below_tolerance, "TetGen's tolerance");
  // Switches TetGen would abort on (a0: assertion), exit on (h, v), loop on (q below 1), or that do
  // not tetrahedralize the surface (r, c, ...): refused before TetGen runs, the process survives.
  expect_reason(unit_cube(), ARAP::Tetrahedralization_error::invalid_switches, "'p'", "zQ");
  expect_reason(unit_cube(), ARAP::Tetrahedralization_error::invalid_switches, "after 'a' must be greater than 0",
                "pa0Q");
  expect_reason(unit_cube(), ARAP::Tetrahedralization_error::invalid_switches, "after 'q' must be at least 1",
                "pq0.5Q");
  for(const char* s : {"prQ", "phQ", "pvQ", "pcQ", "pdQ", "pRQ", "pkQ", "pgQ", "pwQ", "po2Q", "pmQ", "piQ"})
    expect_reason(unit_cube(), ARAP::Tetrahedralization_error::invalid_switches,
                  std::string("switch '") + s[1] + "' cannot be used here", s);
  expect_reason(unit_cube(), ARAP::Tetrahedralization_error::invalid_switches, "without spaces", "p q2Q");
  // Numbers with exponents are numbers, not switches: a1e-3 is a volume bound.
  EXPECT_EQ(ARAP::tetgen_switches_problem("pzJYq1.5a1e-3Q"), "");
  EXPECT_EQ(ARAP::tetgen_switches_problem("pzJYq2Q"), "");

  // Through the volume: the same error, and the surface untouched.
  Surface plane = read_surface("plane");
  const Surface copy = plane;
  std::vector<Surface::Vertex_index> roi(vertices(plane).begin(), vertices(plane).end());
  std::vector<Surface::Vertex_index> controls{roi.front()};
  std::vector<Point> targets{Point(5, 5, 5)};
  EXPECT_THROW(ARAP::deform_surface_through_volume(plane, roi, controls, targets), ARAP::Tetrahedralization_error);
  for(auto v : vertices(plane))
    EXPECT_EQ(plane.point(v), copy.point(v));
}
