// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// Volume ARAP: tetrahedral cotangent weights, the four volume energies, the TetrahedralMesh models
// (Tetrahedral_mesh_3, Triangulation_3 and its derived classes, C3T3, a minimal archetype), the
// TetGen bridge and the surface-through-volume deformation.

#include <ARAP/C3T3_as_tetrahedral_mesh.h>
#include <ARAP/IO/Botsch08.h>
#include <ARAP/Tetrahedral_mesh_3.h>
#include <ARAP/Triangulation_3_as_tetrahedral_mesh.h>
#include <ARAP/Volume_deformation_3.h>
#include <ARAP/Volume_energy_builders.h>
#include <ARAP/deform_surface_through_volume.h>
#include <ARAP/tetrahedralize.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/boost/graph/generators.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Surface;
typedef ARAP::Tetrahedral_mesh_3<Point> Tet_mesh;
typedef CGAL::Delaunay_triangulation_3<K> Delaunay;
typedef CGAL::Triangulation_3<K, Delaunay::Triangulation_data_structure> Plain_triangulation;
typedef CGAL::Labeled_mesh_domain_3<K> Domain;
typedef CGAL::Mesh_triangulation_3<Domain>::type Mesh_triangulation;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Mesh_triangulation> C3t3;

Eigen::Vector3d vec(const Point& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }
Point pt(const Eigen::Vector3d& v) { return Point(v.x(), v.y(), v.z()); }

// The unit cube's corners and `n` random points inside: a Delaunay tetrahedralization of them has
// interior vertices and no co-spherical ambiguity.
std::vector<Point> cube_points(int n, unsigned seed)
{
  std::vector<Point> points;
  for(int c = 0; c < 8; ++c)
    points.emplace_back(c & 1, (c >> 1) & 1, (c >> 2) & 1);
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.02, 0.98);
  for(int i = 0; i < n; ++i)
    points.emplace_back(u(gen), u(gen), u(gen));
  return points;
}

// The finite cells of a triangulation as a Tetrahedral_mesh_3, vertices numbered by the
// triangulation's own index map.
template <class Triangulation>
Tet_mesh to_tet_mesh(const Triangulation& tr)
{
  Tet_mesh mesh;
  const auto index = get(ARAP::tet_vertex_index, tr);
  const auto points = get(ARAP::tet_vertex_point, tr);
  mesh.points().resize(ARAP::num_vertices(tr));
  for(auto v : ARAP::vertices(tr))
    mesh.points()[get(index, v)] = get(points, v);
  for(auto c : ARAP::cells(tr))
    mesh.add_cell(get(index, ARAP::vertex(c, 0, tr)), get(index, ARAP::vertex(c, 1, tr)),
                  get(index, ARAP::vertex(c, 2, tr)), get(index, ARAP::vertex(c, 3, tr)));
  return mesh;
}

// The Tet_region of a whole mesh: every vertex a cell.
ARAP::Tet_region whole_region(const Tet_mesh& mesh, const std::vector<Eigen::Vector3d>& rest)
{
  ARAP::Tet_region region;
  region.num_points = mesh.number_of_vertices();
  region.rest = &rest;
  for(const auto& c : mesh.cells())
    region.tets.push_back({{std::uint32_t(c[0]), std::uint32_t(c[1]), std::uint32_t(c[2]), std::uint32_t(c[3])}});
  region.num_vertex_cells = mesh.number_of_vertices();
  std::vector<std::vector<std::uint32_t>> around(mesh.number_of_vertices());
  for(std::size_t t = 0; t < region.tets.size(); ++t)
    for(std::uint32_t v : region.tets[t])
      around[v].push_back(std::uint32_t(t));
  region.incident_offsets.assign(1, 0);
  for(const auto& a : around)
  {
    region.incident.insert(region.incident.end(), a.begin(), a.end());
    region.incident_offsets.push_back(region.incident.size());
  }
  return region;
}

// The interior dihedral angle of tetrahedron p at edge (k, l), from the two faces (k, l, i) and
// (k, l, j): an independent route to the cotangent weight of edge (i, j).
double dihedral_cotangent(const Eigen::Vector3d& pi, const Eigen::Vector3d& pj, const Eigen::Vector3d& pk,
                          const Eigen::Vector3d& pl)
{
  const Eigen::Vector3d e = (pl - pk).normalized();
  Eigen::Vector3d a = pi - pk, b = pj - pk;
  a -= a.dot(e) * e;
  b -= b.dot(e) * e;
  const double cos_theta = a.dot(b) / (a.norm() * b.norm());
  const double sin_theta = a.cross(b).norm() / (a.norm() * b.norm());
  return cos_theta / sin_theta;
}

std::string data(const std::string& name) { return std::string(ARAP_DATA_DIR) + "/botsch08/" + name; }

Surface read_surface(const std::string& name)
{
  Surface sm;
  std::ifstream in(data(name + ".off"));
  if(!(in >> sm))
    throw std::runtime_error("cannot read " + data(name + ".off"));
  return sm;
}

Surface unit_cube()
{
  Surface cube;
  CGAL::make_hexahedron(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(0, 1, 1), Point(0, 0, 1),
                        Point(1, 0, 1), Point(1, 1, 1), cube);
  CGAL::Polygon_mesh_processing::triangulate_faces(cube);
  return cube;
}

double tet_mesh_volume(const Tet_mesh& mesh)
{
  return ARAP::tetrahedral_mesh_volume(mesh, get(ARAP::tet_vertex_point, mesh));
}

// A quality tetrahedralization of the unit cube. Random Delaunay meshes are full of slivers, whose
// negative cotangent weights can make the Laplacian indefinite: then the global step is a saddle
// point, not a minimum, and neither monotone energy nor convergence to the rigid motion holds.
Tet_mesh quality_cube(double max_volume)
{
  Tet_mesh mesh;
  ARAP::tetrahedralize(unit_cube(), mesh,
                       ARAP::parameters::maximum_volume(max_volume, ARAP::parameters::preserve_surface(false)));
  return mesh;
}

} // namespace

// ---------------------------------------------------------------------------------------------------
// Cotangent weights

TEST(TetCotangentWeights, RegularTetrahedron)
{
  // Edge a = 2 sqrt(2); dihedral angle arccos(1/3), cot = 1/(2 sqrt 2): w = a cot / 6 = 1/6.
  const Eigen::Vector3d p0(1, 1, 1), p1(1, -1, -1), p2(-1, 1, -1), p3(-1, -1, 1);
  std::array<double, 6> w;
  double volume = 0;
  ASSERT_TRUE(ARAP::tet_cotangent_weights(p0, p1, p2, p3, w, &volume));
  EXPECT_NEAR(volume, 8.0 / 3.0, 1e-14);
  for(double x : w)
    EXPECT_NEAR(x, 1.0 / 6.0, 1e-15);
  // The weights have the unit of a length.
  ASSERT_TRUE(ARAP::tet_cotangent_weights(3 * p0, 3 * p1, 3 * p2, 3 * p3, w));
  for(double x : w)
    EXPECT_NEAR(x, 0.5, 1e-14);
}

TEST(TetCotangentWeights, MatchDihedralAngleFormula)
{
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<std::array<Eigen::Vector3d, 4>> tets;
  // A flat tetrahedron has obtuse dihedral angles, hence negative weights.
  tets.push_back({{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0.3, 0.3, 0.05)}});
  for(int k = 0; k < 20; ++k)
    tets.push_back({{Eigen::Vector3d(u(gen), u(gen), u(gen)), Eigen::Vector3d(u(gen), u(gen), u(gen)),
                     Eigen::Vector3d(u(gen), u(gen), u(gen)), Eigen::Vector3d(u(gen), u(gen), u(gen))}});
  double most_negative = 0;
  for(const auto& p : tets)
  {
    std::array<double, 6> w;
    ASSERT_TRUE(ARAP::tet_cotangent_weights(p[0], p[1], p[2], p[3], w));
    for(int e = 0; e < 6; ++e)
    {
      const int i = ARAP::tet_edge_vertices[e][0], j = ARAP::tet_edge_vertices[e][1];
      int kl[2], n = 0;
      for(int m = 0; m < 4; ++m)
        if(m != i && m != j)
          kl[n++] = m;
      const double expected =
        (p[std::size_t(kl[1])] - p[std::size_t(kl[0])]).norm() *
        dihedral_cotangent(p[std::size_t(i)], p[std::size_t(j)], p[std::size_t(kl[0])], p[std::size_t(kl[1])]) / 6;
      EXPECT_NEAR(w[std::size_t(e)], expected, 1e-10 * (1 + std::abs(expected)));
      most_negative = (std::min)(most_negative, w[std::size_t(e)]);
    }
  }
  EXPECT_LT(most_negative, 0);
  for(int a = 0; a < 4; ++a)
    for(int b = 0; b < 4; ++b)
      if(a != b)
      {
        const int e = ARAP::tet_edge_index(a, b);
        EXPECT_TRUE((ARAP::tet_edge_vertices[e][0] == (std::min)(a, b)) && (ARAP::tet_edge_vertices[e][1] == (std::max)(a, b)));
      }
}

TEST(TetCotangentWeights, LaplacianVanishesOnLinearFunctionsAtInteriorVertices)
{
  Delaunay dt;
  const std::vector<Point> points = cube_points(300, 11);
  dt.insert(points.begin(), points.end());
  const Tet_mesh mesh = to_tet_mesh(dt);
  std::vector<Eigen::Vector3d> rest;
  for(const Point& p : mesh.points())
    rest.push_back(vec(p));
  std::set<std::size_t> hull;
  {
    const auto index = get(ARAP::tet_vertex_index, dt);
    std::vector<Delaunay::Vertex_handle> on_hull;
    dt.adjacent_vertices(dt.infinite_vertex(), std::back_inserter(on_hull));
    for(auto v : on_hull)
      hull.insert(get(index, v));
  }
  ARAP::Energy_terms terms;
  ASSERT_TRUE(bool(ARAP::build_tet_energy<ARAP::Tet_spokes_tag>(whole_region(mesh, rest), 0, 0, terms)));
  // A linear function f(p) = A p + b: L f = A (L p) at every vertex, so checking L p = 0 suffices.
  const Eigen::Matrix3d A = (Eigen::Matrix3d() << 1, 2, -1, 0.5, -3, 2, 4, 1, 1).finished();
  const Eigen::Vector3d b(0.3, -2, 5);
  std::size_t interior = 0;
  for(std::size_t c = 0; c < terms.num_cells(); ++c)
  {
    if(hull.count(c))
      continue;
    ++interior;
    Eigen::Vector3d lf = Eigen::Vector3d::Zero();
    double scale = 0;
    for(std::size_t k = terms.cell_offsets[c]; k < terms.cell_offsets[c + 1]; ++k)
    {
      const auto& e = terms.edges[k];
      ASSERT_EQ(e.i, c);
      const Eigen::Vector3d d = (A * rest[e.j] + b) - (A * rest[e.i] + b);
      lf += e.w * d;
      scale += std::abs(e.w) * d.norm();
    }
    EXPECT_LT(lf.norm(), 1e-11 * scale) << "interior vertex " << c;
  }
  EXPECT_GT(interior, 200u);
  // At a hull vertex the sum is the boundary term, not zero: the check above is not vacuous.
  const std::size_t h = *hull.begin();
  Eigen::Vector3d lp = Eigen::Vector3d::Zero();
  for(std::size_t k = terms.cell_offsets[h]; k < terms.cell_offsets[h + 1]; ++k)
    lp += terms.edges[k].w * (rest[terms.edges[k].j] - rest[terms.edges[k].i]);
  EXPECT_GT(lp.norm(), 1e-3);
}

// ---------------------------------------------------------------------------------------------------
// The four energies on one mesh

template <class Tag>
class VolumeEnergy : public ::testing::Test
{};
typedef ::testing::Types<ARAP::Tet_spokes_tag, ARAP::Tet_spokes_and_rims_tag, ARAP::Tet_elements_tag, ARAP::Tet_SR_ARAP_tag>
  All_energies;
TYPED_TEST_SUITE(VolumeEnergy, All_energies);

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
TYPED_TEST(VolumeEnergy, RigidMotionOfAllConstraintsIsFollowedByEveryVertex)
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
TYPED_TEST(VolumeEnergy, NegativeWeightsAreReportedAndClamped)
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
TYPED_TEST(VolumeEnergy, UniformScaleGivesTheScaledResult)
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

TYPED_TEST(VolumeEnergy, HandlesOnTargetAndOutsideUntouched)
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
class MonotoneEnergy : public ::testing::Test
{};
typedef ::testing::Types<ARAP::Tet_spokes_tag, ARAP::Tet_spokes_and_rims_tag, ARAP::Tet_elements_tag> Plain_energies;
TYPED_TEST_SUITE(MonotoneEnergy, Plain_energies);

// Each global step minimizes the energy over the free positions and each local step over every
// rotation: the energy can only fall (up to round-off). Smooth rotations with a Jacobi update have no
// such guarantee, hence the three plain energies only.
TYPED_TEST(MonotoneEnergy, NeverRisesInLocalGlobalIterations)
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

// ---------------------------------------------------------------------------------------------------
// Models of TetrahedralMesh

namespace {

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

TEST(TetrahedralMeshModels, IndexedTriangulationDerivedAndC3t3GiveTheSameResult)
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

TEST(TetrahedralMeshModels, C3t3UsesOnlyTheCellsInTheComplex)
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

// ---------------------------------------------------------------------------------------------------
// Bad input to the deformation

TEST(VolumeDeformationErrors, DegenerateTetrahedron)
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

TEST(VolumeDeformationErrors, NonFiniteCoordinate)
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

TEST(VolumeDeformationErrors, UnconstrainedRegionAndEmptyRoi)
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
TEST(VolumeDeformationErrors, StrongGuaranteeOnEveryFailurePath)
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

// ---------------------------------------------------------------------------------------------------
// TetGen


TEST(Tetrahedralize, KeepsSurfaceVerticesAndFillsTheInside)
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
TEST(Tetrahedralize, InexactKernelSurfaceIsNotFalselySelfIntersecting)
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

TEST(Tetrahedralize, SwitchesAndParameters)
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

TEST(Tetrahedralize, BadInputGivesAClearErrorAndNoCrash)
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

// ---------------------------------------------------------------------------------------------------
// Botsch08 closed models through the volume

namespace {

struct Botsch_problem
{
  Surface surface;
  std::vector<Surface::Vertex_index> roi, controls, fixed;
  std::vector<Point> targets;
};

Botsch_problem botsch(const std::string& name)
{
  Botsch_problem b;
  b.surface = read_surface(name);
  const auto status = ARAP::IO::read_selection(data(name + ".sel"), num_vertices(b.surface));
  const Eigen::Matrix4d M = ARAP::IO::read_transform(data(name + ".def"));
  for(auto v : vertices(b.surface))
  {
    const auto s = status[std::size_t(v)];
    if(s == ARAP::IO::Selection_status::fixed)
      b.fixed.push_back(v);
    else
      b.roi.push_back(v);
    if(s == ARAP::IO::Selection_status::control)
    {
      b.controls.push_back(v);
      const Eigen::Vector4d p = M * vec(b.surface.point(v)).homogeneous();
      b.targets.push_back(pt(p.head<3>()));
    }
  }
  return b;
}

template <class Tag>
void deform_botsch(const std::string& name)
{
  Botsch_problem b = botsch(name);
  const Surface rest = b.surface;
  const ARAP::Through_volume_report report = ARAP::deform_surface_through_volume<Tag>(
    b.surface, b.roi, b.controls, b.targets,
    ARAP::parameters::tolerance(1e-4, CGAL::parameters::number_of_iterations(2000)));
  SCOPED_TRACE(name + " " + Tag::name());
  EXPECT_GT(report.tet_vertices, num_vertices(b.surface));
  EXPECT_GT(report.tets, report.tet_vertices);
  EXPECT_TRUE(report.converged) << report.iterations << " iterations, last energies "
                                << ::testing::PrintToString(std::vector<double>(
                                     report.energy_trace.end() - (std::min)(std::size_t(6), report.energy_trace.size()),
                                     report.energy_trace.end()));
  std::cerr << name << " " << Tag::name() << ": " << report.tet_vertices << " vertices, " << report.tets << " tets, "
            << report.iterations << " iterations, tetgen " << report.tetgen_seconds << " s, deform "
            << report.deform_seconds << " s\n";
  EXPECT_EQ(report.energy_trace.size(), report.iterations);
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

TYPED_TEST(VolumeEnergy, BotschCactusThroughTheVolume) { deform_botsch<TypeParam>("cactus"); }
TYPED_TEST(VolumeEnergy, BotschCylinderThroughTheVolume) { deform_botsch<TypeParam>("cylinder"); }
