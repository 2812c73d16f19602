// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The Mesh_3 mesher (ARAP::mesh_3_tetrahedralize) and the deformation through its volume
// (ARAP::deform_surface_through_mesh_3), with each volume energy, against the TetGen path.
#include "volume/volume_support.h"
#include "support/energy_types.h"

#include <ARAP/deform_surface_through_volume.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/boost/graph/generators.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

using namespace arap_tet_test;

namespace {

double m3_diagonal(const Surface& s)
{
  const CGAL::Bbox_3 b = CGAL::Polygon_mesh_processing::bbox(s);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

// What every Mesh_3 mesh must be: the surface's vertices first and bitwise, each in a tetrahedron,
// every tetrahedron positively oriented (exactly), the tetrahedra filling the inside.
void expect_sound_mesh(const Surface& surface, const Tet_mesh& mesh, const ARAP::Mesh_3_report& r)
{
  ASSERT_EQ(r.surface_vertices, num_vertices(surface));
  ASSERT_EQ(r.vertices, mesh.number_of_vertices());
  ASSERT_EQ(r.cells, mesh.number_of_cells());
  EXPECT_EQ(r.mesher, "cgal");
  for(auto v : vertices(surface))
    ASSERT_EQ(mesh.point(std::size_t(v)), surface.point(v)) << "surface vertex " << std::size_t(v);
  std::vector<char> in_cell(mesh.number_of_vertices(), 0);
  for(const auto& c : mesh.cells())
  {
    ASSERT_EQ(CGAL::orientation(mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2]), mesh.point(c[3])), CGAL::POSITIVE);
    for(std::size_t v : c)
      in_cell[v] = 1;
  }
  for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
    EXPECT_TRUE(in_cell[v]) << "vertex " << v << " is in no tetrahedron";
  EXPECT_NEAR(tet_mesh_volume(mesh), r.mesh_volume, 1e-12 * r.surface_volume);
  EXPECT_NEAR(r.mesh_volume, r.surface_volume, 1e-3 * r.surface_volume);
}

} // namespace

TEST(Mesh_3_tetrahedralize, cactus_and_cylinder)
{
  for(const std::string name : {"cactus", "cylinder"})
  {
    SCOPED_TRACE(name);
    const Surface surface = read_surface(name);
    Tet_mesh mesh;
    const ARAP::Mesh_3_report r = ARAP::mesh_3_tetrahedralize(surface, mesh);
    expect_sound_mesh(surface, mesh, r);
    EXPECT_GT(r.vertices, r.surface_vertices);
    EXPECT_GT(r.mesh_3_vertices, 0u);
    std::cerr << name << ": Mesh_3 " << r.vertices << " vertices, " << r.cells << " tets in " << r.seconds
              << " s (make_mesh_3 " << r.mesh_3_seconds << " s), cell size " << r.cell_size << ", volume "
              << r.mesh_volume << " of " << r.surface_volume << " (" << r.mesh_volume / r.surface_volume - 1 << ")\n";
    // Deterministic: the same surface gives the same mesh.
    Tet_mesh again;
    ARAP::mesh_3_tetrahedralize(surface, again);
    EXPECT_EQ(again.points(), mesh.points());
    EXPECT_EQ(again.cells(), mesh.cells());
  }
}

TEST(Mesh_3_tetrahedralize, sizes_and_coarse_surfaces)
{
  // A finer cell size gives more interior vertices.
  const Surface cactus = read_surface("cactus");
  Tet_mesh coarse, fine;
  const ARAP::Mesh_3_report c = ARAP::mesh_3_tetrahedralize(cactus, coarse);
  const ARAP::Mesh_3_report f =
    ARAP::mesh_3_tetrahedralize(cactus, fine, ARAP::parameters::mesh_3_cell_size(c.cell_size / 2));
  expect_sound_mesh(cactus, fine, f);
  EXPECT_DOUBLE_EQ(f.cell_size, c.cell_size / 2);
  EXPECT_DOUBLE_EQ(f.facet_distance, f.cell_size / 10);
  EXPECT_GT(f.vertices, c.vertices);
  // The cube and an icosahedron: Mesh_3 adds few or no interior vertices, the surface is meshed all the same.
  Surface icosahedron;
  CGAL::make_icosahedron(icosahedron, Point(0, 0, 0), 1.0);
  for(const Surface& s : {unit_cube(), icosahedron})
  {
    Tet_mesh mesh;
    expect_sound_mesh(s, mesh, ARAP::mesh_3_tetrahedralize(s, mesh));
  }
}

TEST(Mesh_3_tetrahedralize, bad_input)
{
  typedef ARAP::Tetrahedralization_error Error;
  Surface open = unit_cube();
  CGAL::Euler::remove_face(halfedge(*faces(open).begin(), open), open);
  Tet_mesh mesh;
  mesh.add_vertex(Point(1, 2, 3));
  try
  {
    ARAP::mesh_3_tetrahedralize(open, mesh);
    ADD_FAILURE() << "an open surface was meshed";
  }
  catch(const Error& e)
  {
    EXPECT_EQ(e.reason(), Error::not_closed);
    EXPECT_EQ(std::string(e.what()).rfind("mesh_3_tetrahedralize: the surface is not closed", 0), 0u) << e.what();
  }
  EXPECT_EQ(mesh.number_of_vertices(), 1u) << "the output changed on failure";
  EXPECT_THROW(ARAP::mesh_3_tetrahedralize(unit_cube(), mesh, ARAP::parameters::mesh_3_cell_size(-1)),
               std::invalid_argument);
  EXPECT_THROW(ARAP::mesh_3_tetrahedralize(unit_cube(), mesh, ARAP::parameters::mesh_3_facet_distance(NAN)),
               std::invalid_argument);
  EXPECT_EQ(mesh.number_of_vertices(), 1u);
}

template <class Tag>
class Through_mesh_3 : public ::testing::Test
{};
typedef arap_test::Energy_types<ARAP::Volume_energies> Through_mesh_3_energies;
TYPED_TEST_SUITE(Through_mesh_3, Through_mesh_3_energies);

// The cactus through Mesh_3's volume: handles on target, fixed vertices in place, the solid moved
// (the free vertices follow), the plain iteration's energy never rising; then, converged, close to
// the same problem through TetGen's volume.
TYPED_TEST(Through_mesh_3, botsch_cactus)
{
  Botsch_problem b = botsch("cactus");
  const Surface rest = b.surface;
  const double diagonal = m3_diagonal(rest);
  const ARAP::Through_volume_report plain = ARAP::deform_surface_through_mesh_3<TypeParam>(
    b.surface, b.roi, b.controls, b.targets, ARAP::parameters::tolerance(0.0, CGAL::parameters::number_of_iterations(20u)));
  EXPECT_EQ(plain.meshing.mesher, "cgal");
  EXPECT_GT(plain.meshing.vertices, num_vertices(rest));
  for(std::size_t k = 0; k < b.controls.size(); ++k)
    EXPECT_LT((vec(b.surface.point(b.controls[k])) - vec(b.targets[k])).norm(), 1e-9 * diagonal);
  for(auto v : b.fixed)
    EXPECT_EQ(b.surface.point(v), rest.point(v));
  double max_move = 0;
  for(auto v : vertices(b.surface))
  {
    ASSERT_TRUE(vec(b.surface.point(v)).allFinite());
    if(std::find(b.controls.begin(), b.controls.end(), v) == b.controls.end())
      max_move = (std::max)(max_move, (vec(b.surface.point(v)) - vec(rest.point(v))).norm());
  }
  EXPECT_GT(max_move, 0.01 * diagonal) << "the free vertices did not follow the handles";
  const std::vector<double>& e = plain.run.energy_trace;
  ASSERT_EQ(e.size(), 20u);
  // The tet cotangent Laplacian is positive semi-definite (a sum of per-tetrahedron stiffness
  // matrices), so Cholesky factors it and each step of the plain iteration is a minimum.
  EXPECT_EQ(plain.factorization.find("lu"), std::string::npos) << plain.factorization;
  for(std::size_t k = 1; k < e.size(); ++k)
    EXPECT_LE(e[k], e[k - 1] * (1 + 1e-9)) << "round " << k;

  // Converged through both meshers: the same problem on two discretizations of one solid. Tet
  // spokes with negative summed weights is not bounded below and goes where each mesh's obtuse angles
  // let it (the volume page): compared with its weights clamped, where it has a minimum.
  Botsch_problem m = botsch("cactus"), t = botsch("cactus");
  const bool spokes = std::is_same<TypeParam, ARAP::Tet_spokes_tag>::value;
  const auto np = ARAP::parameters::negative_weights(
    spokes ? ARAP::Negative_weights::clamp : ARAP::Negative_weights::keep,
    ARAP::parameters::tolerance(1e-4, CGAL::parameters::number_of_iterations(2000u)));
  const ARAP::Through_volume_report rm = ARAP::deform_surface_through_mesh_3<TypeParam>(m.surface, m.roi, m.controls, m.targets, np);
  const ARAP::Through_volume_report rt = ARAP::deform_surface_through_volume<TypeParam>(t.surface, t.roi, t.controls, t.targets, np);
  EXPECT_TRUE(rm.run.converged);
  EXPECT_TRUE(rt.run.converged);
  double gap = 0, moved = 0;
  for(auto v : vertices(rest))
  {
    gap = (std::max)(gap, (vec(m.surface.point(v)) - vec(t.surface.point(v))).norm());
    moved = (std::max)(moved, (vec(t.surface.point(v)) - vec(rest.point(v))).norm());
  }
  std::cerr << TypeParam::name() << ": Mesh_3 " << rm.meshing.cells << " tets, " << rm.run.iterations
            << " rounds; TetGen " << rt.meshing.cells << " tets, " << rt.run.iterations
            << " rounds; largest vertex gap " << gap / diagonal << " of the diagonal, largest move "
            << moved / diagonal << "\n";
  EXPECT_LT(gap, 0.05 * moved);
}
