// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The models of TetrahedralMesh give Volume_deformation_3 the same result: Tetrahedral_mesh_3,
// Delaunay_triangulation_3 and its base Triangulation_3, Mesh_complex_3_in_triangulation_3 (only the
// cells in the complex), and an archetype with nothing but what the concept asks.
#include "volume/volume_support.h"

#include <ARAP/Tetrahedral_mesh/C3T3_as_tetrahedral_mesh.h>
#include <ARAP/Tetrahedral_mesh/Triangulation_3_as_tetrahedral_mesh.h>
#include <ARAP/Volume_deformation_3.h>

#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_triangulation_3.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <array>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

using namespace arap_tet_test;

namespace {

typedef CGAL::Triangulation_3<K, Delaunay::Triangulation_data_structure> Plain_triangulation;
typedef CGAL::Labeled_mesh_domain_3<K> Domain;
typedef CGAL::Mesh_triangulation_3<Domain>::type Mesh_triangulation;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Mesh_triangulation> C3t3;


// Deforms `tm` with the vertices left of x = 0.55 in the ROI and those left of x = 0.15 pulled and
// turned; returns the final position of every vertex keyed by its rest position.
template <class TetrahedralMesh>
std::map<std::array<double, 3>, Eigen::Vector3d> deform_model(TetrahedralMesh& tm)
{
  const auto vpm = get(ARAP::tet_vertex_point, tm);
  std::set<typename ARAP::Tetrahedral_mesh_traits<TetrahedralMesh>::vertex_descriptor> in_cells;
  for(auto c : ARAP::cells(tm))
    for(int i = 0; i < 4; ++i)
      in_cells.insert(ARAP::vertex(c, i, tm));
  std::vector<std::pair<std::array<double, 3>, typename ARAP::Tetrahedral_mesh_traits<TetrahedralMesh>::vertex_descriptor>> all;
  ARAP::Volume_deformation_3<TetrahedralMesh, ARAP::Tet_spokes_and_rims_tag> deformation(tm);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for(auto v : ARAP::vertices(tm))
  {
    const auto p = get(vpm, v);
    all.push_back({{{p.x(), p.y(), p.z()}}, v});
    if(p.x() < 0.55 && in_cells.count(v))
      deformation.insert_roi_vertex(v);
    if(p.x() < 0.15 && in_cells.count(v))
      deformation.insert_control_vertex(v);
  }
  if(!deformation.preprocess())
    throw std::runtime_error(deformation.last_report().message);
  for(auto v : ARAP::vertices(tm))
    if(deformation.is_control_vertex(v))
      deformation.set_target_position(v, pt(R * vec(get(vpm, v)) + Eigen::Vector3d(0.1, 0.2, -0.1)));
  if(!deformation.deform(30, 0))
    throw std::runtime_error(deformation.last_report().message);
  std::map<std::array<double, 3>, Eigen::Vector3d> result;
  for(const auto& [key, v] : all)
    result[key] = vec(get(vpm, v));
  return result;
}

void expect_same(const std::map<std::array<double, 3>, Eigen::Vector3d>& a,
                 const std::map<std::array<double, 3>, Eigen::Vector3d>& b, const char* what)
{
  ASSERT_EQ(a.size(), b.size()) << what;
  double worst = 0;
  std::size_t moved = 0;
  for(const auto& [key, p] : a)
  {
    auto it = b.find(key);
    ASSERT_TRUE(it != b.end()) << what;
    worst = (std::max)(worst, (p - it->second).norm());
    moved += (p - Eigen::Vector3d(key[0], key[1], key[2])).norm() > 1e-3 ? 1 : 0;
  }
  EXPECT_LT(worst, 1e-10) << what;
  EXPECT_GT(moved, 10u) << what;
}

// A model of TetrahedralMesh with nothing but what the concept asks: the archetype.
struct Archetype_point
{
  double c[3];
  Archetype_point(double x, double y, double z) : c{x, y, z} {}
  double operator[](int i) const { return c[i]; }
};
struct Archetype_vertex
{
  int i = -1;
  bool operator==(const Archetype_vertex& o) const { return i == o.i; }
};
struct Archetype_cell
{
  int i = -1;
};
struct Archetype_mesh
{
  std::vector<Archetype_point> points;
  std::vector<std::array<int, 4>> tets;
};
struct Archetype_point_map
{
  typedef Archetype_vertex key_type;
  typedef Archetype_point value_type;
  typedef Archetype_point reference;
  typedef boost::read_write_property_map_tag category;
  Archetype_mesh* mesh;
  friend Archetype_point get(const Archetype_point_map& m, Archetype_vertex v) { return m.mesh->points[std::size_t(v.i)]; }
  friend void put(const Archetype_point_map& m, Archetype_vertex v, const Archetype_point& p) { m.mesh->points[std::size_t(v.i)] = p; }
};
struct Archetype_index_map
{
  typedef Archetype_vertex key_type;
  typedef std::size_t value_type;
  typedef std::size_t reference;
  typedef boost::readable_property_map_tag category;
  friend std::size_t get(const Archetype_index_map&, Archetype_vertex v) { return std::size_t(v.i); }
};

} // namespace

namespace ARAP {
template <>
struct Tetrahedral_mesh_traits<Archetype_mesh>
{
  typedef Archetype_vertex vertex_descriptor;
  typedef Archetype_cell cell_descriptor;
  typedef std::vector<Archetype_vertex> Vertex_range;
  typedef std::vector<Archetype_cell> Cell_range;
  typedef Archetype_point_map Vertex_point_map;
  typedef Archetype_index_map Vertex_index_map;
  static Vertex_range vertices(const Archetype_mesh& m)
  {
    Vertex_range r(m.points.size());
    for(std::size_t i = 0; i < r.size(); ++i)
      r[i].i = int(i);
    return r;
  }
  static Cell_range cells(const Archetype_mesh& m)
  {
    Cell_range r(m.tets.size());
    for(std::size_t i = 0; i < r.size(); ++i)
      r[i].i = int(i);
    return r;
  }
  static std::size_t num_vertices(const Archetype_mesh& m) { return m.points.size(); }
  static std::size_t num_cells(const Archetype_mesh& m) { return m.tets.size(); }
  static vertex_descriptor vertex(cell_descriptor c, int i, const Archetype_mesh& m)
  {
    return Archetype_vertex{m.tets[std::size_t(c.i)][std::size_t(i)]};
  }
  static Vertex_point_map vertex_point_map(const Archetype_mesh& m) { return {const_cast<Archetype_mesh*>(&m)}; }
  static Vertex_index_map vertex_index_map(const Archetype_mesh&) { return {}; }
};
} // namespace ARAP

TEST(Tetrahedral_mesh_models, indexed_triangulation_derived_and_c3t3_give_the_same_result)
{
  const std::vector<Point> points = cube_points(150, 21);
  Delaunay dt;
  dt.insert(points.begin(), points.end());
  Plain_triangulation plain(dt); // the same cells, seen through the base class
  Tet_mesh indexed = to_tet_mesh(dt);
  C3t3 c3t3;
  for(const Point& p : points)
    c3t3.triangulation().insert(Mesh_triangulation::Point(p, 0));
  for(auto c : c3t3.triangulation().finite_cell_handles())
    c3t3.add_to_complex(c, 1);
  ASSERT_EQ(ARAP::num_cells(c3t3), ARAP::num_cells(dt));
  ASSERT_EQ(ARAP::num_cells(indexed), ARAP::num_cells(dt));
  ASSERT_EQ(ARAP::num_cells(plain), ARAP::num_cells(dt));
  ASSERT_EQ(ARAP::num_vertices(c3t3), points.size());

  const auto reference = deform_model(indexed);
  expect_same(reference, deform_model(dt), "Delaunay_triangulation_3");
  expect_same(reference, deform_model(plain), "Triangulation_3");
  expect_same(reference, deform_model(c3t3), "Mesh_complex_3_in_triangulation_3");

  // The archetype, on the same tetrahedra.
  Archetype_mesh archetype;
  Tet_mesh again = to_tet_mesh(dt);
  for(const Point& p : again.points())
    archetype.points.emplace_back(p.x(), p.y(), p.z());
  for(const auto& c : again.cells())
    archetype.tets.push_back({{int(c[0]), int(c[1]), int(c[2]), int(c[3])}});
  ARAP::Volume_deformation_3<Archetype_mesh, ARAP::Tet_spokes_tag> arche(archetype);
  ARAP::Volume_deformation_3<Tet_mesh, ARAP::Tet_spokes_tag> indexed_def(again);
  for(std::size_t v = 0; v < again.number_of_vertices(); ++v)
  {
    if(again.point(v).x() < 0.5)
    {
      arche.insert_roi_vertex(Archetype_vertex{int(v)});
      indexed_def.insert_roi_vertex(v);
    }
    if(again.point(v).x() < 0.1)
    {
      arche.insert_control_vertex(Archetype_vertex{int(v)});
      indexed_def.insert_control_vertex(v);
      arche.translate(Archetype_vertex{int(v)}, Eigen::Vector3d(0, 0, 0.3));
      indexed_def.translate(v, Eigen::Vector3d(0, 0, 0.3));
    }
  }
  ASSERT_TRUE(arche.deform(20, 0)) << arche.last_report().message;
  ASSERT_TRUE(indexed_def.deform(20, 0));
  for(std::size_t v = 0; v < again.number_of_vertices(); ++v)
    for(int k = 0; k < 3; ++k)
      EXPECT_EQ(archetype.points[v][k], again.point(v)[k]);
}

TEST(Tetrahedral_mesh_models, c3t3_uses_only_the_cells_in_the_complex)
{
  const std::vector<Point> points = cube_points(150, 22);
  C3t3 c3t3;
  for(const Point& p : points)
    c3t3.triangulation().insert(Mesh_triangulation::Point(p, 0));
  Tet_mesh subset;
  const auto index = get(ARAP::tet_vertex_index, c3t3);
  subset.points().resize(ARAP::num_vertices(c3t3));
  for(auto v : ARAP::vertices(c3t3))
    subset.points()[get(index, v)] = v->point().point();
  std::size_t left_out = 0;
  for(auto c : c3t3.triangulation().finite_cell_handles())
  {
    const Point centroid = CGAL::centroid(c->vertex(0)->point().point(), c->vertex(1)->point().point(),
                                          c->vertex(2)->point().point(), c->vertex(3)->point().point());
    if(centroid.x() < 0.7)
    {
      c3t3.add_to_complex(c, 1);
      subset.add_cell(get(index, c->vertex(0)), get(index, c->vertex(1)), get(index, c->vertex(2)), get(index, c->vertex(3)));
    }
    else
      ++left_out;
  }
  ASSERT_GT(left_out, 50u);
  ASSERT_EQ(ARAP::num_cells(c3t3), subset.number_of_cells());
  expect_same(deform_model(subset), deform_model(c3t3), "C3T3 with part of the cells in the complex");
}
