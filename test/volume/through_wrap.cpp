// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// ARAP::deform_surface_through_wrap on surfaces ARAP::tetrahedralize refuses: an open disk, two
// overlapping spheres, a box of quads, two tetrahedra touching at a vertex. Every input vertex must
// be a tetrahedral vertex, so controls land exactly on target and fixed vertices stay exactly put.
#include "volume/volume_support.h"

#include <ARAP/deform_surface_through_wrap.h>

#include <CGAL/boost/graph/generators.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace arap_tet_test;

namespace {

typedef Surface::Vertex_index V;

struct Wrap_problem
{
  Surface surface;
  std::vector<V> roi, controls;
  std::vector<Point> targets;
};

// The vertices with x below `fix_below` fixed, above `move_above` controls lifted by `lift` in z,
// the others free.
Wrap_problem roles(Surface s, double fix_below, double move_above, double lift)
{
  Wrap_problem p;
  p.surface = std::move(s);
  for(V v : vertices(p.surface))
  {
    const Point& q = p.surface.point(v);
    if(q.x() < fix_below)
      continue;
    p.roi.push_back(v);
    if(q.x() > move_above)
    {
      p.controls.push_back(v);
      p.targets.push_back(Point(q.x(), q.y(), q.z() + lift));
    }
  }
  return p;
}

template <class Tag = ARAP::Tet_elements_tag>
ARAP::Through_wrap_report deform_and_check(Wrap_problem& p)
{
  const Surface rest = p.surface;
  const ARAP::Through_wrap_report r = ARAP::deform_surface_through_wrap<Tag>(
    p.surface, p.roi, p.controls, p.targets, ARAP::parameters::tolerance(0.0, CGAL::parameters::number_of_iterations(15u)));
  EXPECT_EQ(num_vertices(p.surface), num_vertices(rest));
  EXPECT_EQ(num_faces(p.surface), num_faces(rest));
  for(std::size_t k = 0; k < p.controls.size(); ++k)
    EXPECT_EQ(p.surface.point(p.controls[k]), p.targets[k]) << "control " << std::size_t(p.controls[k]);
  // 0 fixed, 1 free, 2 control
  std::vector<char> free(num_vertices(rest), 0);
  for(V v : p.roi)
    free[std::size_t(v)] = 1;
  for(V v : p.controls)
    free[std::size_t(v)] = 2;
  std::size_t moved = 0, free_count = 0;
  for(V v : vertices(rest))
  {
    const Point& q = p.surface.point(v);
    EXPECT_TRUE(std::isfinite(q.x()) && std::isfinite(q.y()) && std::isfinite(q.z()));
    if(!free[std::size_t(v)])
      EXPECT_EQ(q, rest.point(v)) << "fixed vertex " << std::size_t(v) << " moved";
    else if(free[std::size_t(v)] == 1)
    {
      ++free_count;
      moved += CGAL::squared_distance(q, rest.point(v)) > 1e-12 ? 1 : 0;
    }
  }
  if(free_count > 0)
  {
    EXPECT_GT(moved, 0u) << "no free vertex followed the controls";
  }
  // The plain local-global iteration never raises the energy (up to rounding).
  const std::vector<double>& e = r.run.energy_trace;
  EXPECT_FALSE(e.empty());
  for(std::size_t k = 1; k < e.size(); ++k)
    EXPECT_LE(e[k], e[k - 1] * (1 + 1e-9)) << "round " << k;
  EXPECT_GT(r.wrap.wrap_faces, 0u);
  EXPECT_GE(r.meshing.vertices, r.wrap.wrap_vertices + num_vertices(rest) / 2);
  return r;
}

Surface open_disk()
{
  Surface s;
  const int n = 9;
  std::vector<V> grid;
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
    {
      const double x = -1 + 2.0 * i / (n - 1), y = -1 + 2.0 * j / (n - 1);
      grid.push_back(s.add_vertex(Point(x, y, 0.05 * (x * x + y * y))));
    }
  for(int j = 0; j + 1 < n; ++j)
    for(int i = 0; i + 1 < n; ++i)
    {
      s.add_face(grid[std::size_t(j * n + i)], grid[std::size_t(j * n + i + 1)], grid[std::size_t((j + 1) * n + i + 1)]);
      s.add_face(grid[std::size_t(j * n + i)], grid[std::size_t((j + 1) * n + i + 1)], grid[std::size_t((j + 1) * n + i)]);
    }
  return s;
}

Surface sphere(const Point& center, double radius)
{
  Surface s;
  CGAL::make_icosahedron(s, center, radius);
  return s;
}

} // namespace

TEST(Through_wrap, tetrahedralize_refuses_the_test_surfaces)
{
  Tet_mesh mesh;
  EXPECT_THROW(ARAP::tetrahedralize(open_disk(), mesh), ARAP::Tetrahedralization_error);
}

TEST(Through_wrap, open_disk)
{
  Wrap_problem p = roles(open_disk(), -0.7, 0.7, 0.3);
  const ARAP::Through_wrap_report r = deform_and_check(p);
  EXPECT_EQ(r.unconstrained_parts, 0u);
  // The documented defaults: alpha the bounding box diagonal over 20, the offset alpha over 30.
  const double diagonal = std::sqrt(4.0 + 4.0 + 0.1 * 0.1);
  EXPECT_NEAR(r.wrap.alpha, diagonal / 20, 1e-12);
  EXPECT_NEAR(r.wrap.offset, r.wrap.alpha / 30, 1e-12);
}

TEST(Through_wrap, open_disk_spokes_and_rims)
{
  Wrap_problem p = roles(open_disk(), -0.7, 0.7, 0.2);
  deform_and_check<ARAP::Tet_spokes_and_rims_tag>(p);
}

TEST(Through_wrap, two_overlapping_spheres)
{
  Surface s = sphere(Point(0, 0, 0), 1);
  Surface other = sphere(Point(1.2, 0, 0), 1);
  CGAL::copy_face_graph(other, s);
  Tet_mesh mesh;
  try
  {
    ARAP::tetrahedralize(s, mesh);
    ADD_FAILURE() << "tetrahedralize meshed two overlapping spheres";
  }
  catch(const ARAP::Tetrahedralization_error& e)
  {
    EXPECT_EQ(e.reason(), ARAP::Tetrahedralization_error::self_intersecting);
  }
  Wrap_problem p = roles(std::move(s), -0.5, 1.8, 0.3);
  ASSERT_FALSE(p.controls.empty());
  deform_and_check(p);
}

TEST(Through_wrap, quad_box)
{
  // A 3 x 1 x 1 box of 14 quads: 16 vertices, the 8 at x = 1 and x = 2 free.
  Surface box;
  std::vector<V> ring[4];
  for(int i = 0; i < 4; ++i)
    for(const auto& yz : {std::pair<int, int>{0, 0}, {1, 0}, {1, 1}, {0, 1}})
      ring[i].push_back(box.add_vertex(Point(i, yz.first, yz.second)));
  for(int i = 0; i < 3; ++i)
    for(std::size_t k = 0; k < 4; ++k)
      box.add_face(ring[i][k], ring[i][(k + 1) % 4], ring[i + 1][(k + 1) % 4], ring[i + 1][k]);
  box.add_face(ring[0][3], ring[0][2], ring[0][1], ring[0][0]);
  box.add_face(ring[3][0], ring[3][1], ring[3][2], ring[3][3]);
  ASSERT_TRUE(CGAL::is_closed(box));
  Tet_mesh mesh;
  try
  {
    ARAP::tetrahedralize(box, mesh);
    ADD_FAILURE() << "tetrahedralize meshed quads";
  }
  catch(const ARAP::Tetrahedralization_error& e)
  {
    EXPECT_EQ(e.reason(), ARAP::Tetrahedralization_error::not_triangle_mesh);
  }
  Wrap_problem p = roles(std::move(box), 0.5, 2.5, 0.5);
  deform_and_check(p);
}

TEST(Through_wrap, tetrahedra_touching_at_a_vertex)
{
  // A bow tie: two tetrahedra whose apexes are two vertices at one position, which share a
  // tetrahedral vertex.
  Surface s;
  CGAL::make_tetrahedron(Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0.3, 0.3, 1), s);
  Surface other;
  CGAL::make_tetrahedron(Point(0.3, 0.3, 1), Point(1, 0, 2), Point(0, 1, 2), Point(0, 0, 2), other);
  CGAL::copy_face_graph(other, s);
  Tet_mesh volume;
  std::vector<std::size_t> vertex_of;
  ARAP::wrap_and_tetrahedralize(s, volume, vertex_of);
  ASSERT_EQ(vertex_of.size(), 8u);
  std::size_t shared = 0;
  for(std::size_t i = 0; i < 8; ++i)
  {
    ASSERT_NE(vertex_of[i], std::size_t(-1)) << "TetGen declined vertex " << i;
    EXPECT_EQ(volume.point(vertex_of[i]), s.point(V(static_cast<Surface::size_type>(i))));
    for(std::size_t j = i + 1; j < 8; ++j)
      shared += vertex_of[i] == vertex_of[j] ? 1 : 0;
  }
  EXPECT_EQ(shared, 1u);
  // The lower base fixed, the upper base moved, the apexes free.
  Wrap_problem p;
  p.surface = std::move(s);
  for(V v : vertices(p.surface))
    if(p.surface.point(v).z() > 1.5)
    {
      p.controls.push_back(v);
      p.targets.push_back(Point(p.surface.point(v).x() + 0.3, p.surface.point(v).y(), p.surface.point(v).z()));
    }
    else if(p.surface.point(v).z() > 0.5)
      p.roi.push_back(v);
  for(V v : p.controls)
    p.roi.push_back(v);
  deform_and_check(p);
}

TEST(Through_wrap, part_without_constraint_stays)
{
  Surface s = sphere(Point(0, 0, 0), 1);
  CGAL::copy_face_graph(sphere(Point(5, 0, 0), 1), s);
  Wrap_problem p;
  p.surface = s;
  for(V v : vertices(s))
  {
    const Point& q = s.point(v);
    if(q.x() > -0.5) // the far sphere is free: nothing holds it
      p.roi.push_back(v);
    if(q.x() > 0.9 && q.x() < 3)
    {
      p.controls.push_back(v);
      p.targets.push_back(Point(q.x() + 0.2, q.y(), q.z()));
    }
  }
  const ARAP::Through_wrap_report r = ARAP::deform_surface_through_wrap<ARAP::Tet_elements_tag>(
    p.surface, p.roi, p.controls, p.targets, CGAL::parameters::number_of_iterations(5));
  EXPECT_EQ(r.unconstrained_parts, 1u);
  for(V v : vertices(s))
    if(s.point(v).x() > 3)
    {
      EXPECT_EQ(p.surface.point(v), s.point(v));
    }
  for(std::size_t k = 0; k < p.controls.size(); ++k)
    EXPECT_EQ(p.surface.point(p.controls[k]), p.targets[k]);
}

TEST(Through_wrap, bad_parameters)
{
  Wrap_problem p = roles(open_disk(), -0.7, 0.7, 0.3);
  const Surface rest = p.surface;
  EXPECT_THROW(ARAP::deform_surface_through_wrap(p.surface, p.roi, p.controls, p.targets, ARAP::parameters::wrap_alpha(-1)),
               std::invalid_argument);
  std::vector<Point> short_targets(p.targets.begin(), p.targets.end() - 1);
  EXPECT_THROW(ARAP::deform_surface_through_wrap(p.surface, p.roi, p.controls, short_targets), std::invalid_argument);
  for(V v : vertices(rest))
    EXPECT_EQ(p.surface.point(v), rest.point(v));
}

// A coordinate beyond max_wrap_coordinate is refused before CGAL's alpha wrap runs (its
// circumcenters would overflow and GMP end the process), the surface left as it was.
TEST(Through_wrap, a_coordinate_too_large_for_the_wrap_is_refused)
{
  Wrap_problem p = roles(open_disk(), -0.7, 0.7, 0.3);
  Surface& s = p.surface;
  const V far = *vertices(s).begin();
  s.point(far) = Point(s.point(far).x(), -2 * ARAP::max_wrap_coordinate, s.point(far).z());
  const Surface rest = s;
  try
  {
    ARAP::deform_surface_through_wrap(s, p.roi, p.controls, p.targets);
    ADD_FAILURE() << "no error";
  }
  catch(const ARAP::Tetrahedralization_error& e)
  {
    EXPECT_EQ(e.reason(), ARAP::Tetrahedralization_error::out_of_range) << e.what();
  }
  for(V v : vertices(rest))
    EXPECT_EQ(s.point(v), rest.point(v));
}

// The two halves (wrap_and_tetrahedralize(), then deform_surface_in_wrap()) give what the whole gives,
// bit for bit: the tool meshes in a child process and deforms with the second half.
TEST(Through_wrap, the_two_halves_give_the_whole_bitwise)
{
  Wrap_problem whole = roles(open_disk(), -0.7, 0.7, 0.3);
  Wrap_problem halves = whole;
  const auto np = ARAP::parameters::tolerance(0.0, CGAL::parameters::number_of_iterations(7u));
  const ARAP::Through_wrap_report a =
    ARAP::deform_surface_through_wrap<ARAP::Tet_elements_tag>(whole.surface, whole.roi, whole.controls, whole.targets, np);
  // The mesh type the second half takes (the library's own, of doubles).
  ARAP::Tetrahedral_mesh_3<CGAL::Simple_cartesian<double>::Point_3> volume;
  std::vector<std::size_t> vertex_of;
  const ARAP::Wrap_report wrap = ARAP::wrap_and_tetrahedralize(halves.surface, volume, vertex_of, np);
  const ARAP::Through_wrap_report b = ARAP::deform_surface_in_wrap<ARAP::Tet_elements_tag>(
    halves.surface, volume, vertex_of, wrap, halves.roi, halves.controls, halves.targets, np);
  for(V v : vertices(whole.surface))
    EXPECT_EQ(halves.surface.point(v), whole.surface.point(v)) << "vertex " << std::size_t(v);
  EXPECT_EQ(b.run.energy_trace, a.run.energy_trace);
  EXPECT_EQ(b.meshing.cells, a.meshing.cells);
  EXPECT_EQ(b.wrap.wrap_faces, a.wrap.wrap_faces);

  // A mapping that does not fit the meshes is refused, the surface left as it was.
  const Surface rest = halves.surface;
  std::vector<std::size_t> short_mapping(vertex_of.begin(), vertex_of.end() - 1);
  EXPECT_THROW(ARAP::deform_surface_in_wrap(halves.surface, volume, short_mapping, wrap, halves.roi, halves.controls,
                                            halves.targets),
               std::invalid_argument);
  std::vector<std::size_t> out_of_range = vertex_of;
  out_of_range.front() = volume.number_of_vertices();
  EXPECT_THROW(ARAP::deform_surface_in_wrap(halves.surface, volume, out_of_range, wrap, halves.roi, halves.controls,
                                            halves.targets),
               std::invalid_argument);
  for(V v : vertices(rest))
    EXPECT_EQ(halves.surface.point(v), rest.point(v));
}

// A flat square of two triangles (CGAL's demo mesh `in`): TetGen leaves slivers between its inserted
// vertices, which the energies cannot weight; the wrap drops them (flat_cells) and the square deforms.
TEST(Through_wrap, flat_square)
{
  Surface s;
  const V a = s.add_vertex(Point(0, 0, 0)), b = s.add_vertex(Point(1, 0, 0)), c = s.add_vertex(Point(1, 1, 0)),
          d = s.add_vertex(Point(0, 1, 0));
  s.add_face(a, b, c);
  s.add_face(a, c, d);
  Wrap_problem p;
  p.surface = s;
  // The sweep's selection: the top edge (the handle) turned by 45 degrees about z around its middle
  // and moved by a tenth of the diagonal along x, the bottom edge fixed.
  const double h = std::sqrt(0.5), tx = 0.5 - h * 0.5 + h * 1 + std::sqrt(2.0) / 10, ty = 1 - h * 0.5 - h * 1;
  p.controls = {c, d};
  p.roi = p.controls;
  for(V v : p.controls)
  {
    const Point& q = s.point(v);
    p.targets.push_back(Point(h * q.x() - h * q.y() + tx, h * q.x() + h * q.y() + ty, 0));
  }
  const ARAP::Through_wrap_report r = deform_and_check(p);
  EXPECT_GT(r.wrap.flat_cells, 0u) << "TetGen left no sliver: the test no longer covers the drop";
}
