// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_MESH_3_TETRAHEDRALIZE_H
#define ARAP_MESH_3_TETRAHEDRALIZE_H

/// \file Meshing/mesh_3_tetrahedralize.h
/// \brief The Mesh_3 bridge: a closed triangle surface in, a `Tetrahedral_mesh_3` of its inside out,
/// with surface vertex i as tetrahedral vertex i, made with CGAL's Mesh_3 (GPL, like the rest of CGAL)
/// and no TetGen: usable with `ARAP::ARAP` alone.

#include <ARAP/parameters.h>
#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_3.h>
#include <ARAP/Meshing/Tetrahedralization_error.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polyhedral_mesh_domain_3.h>
#include <CGAL/Random.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/make_mesh_3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ARAP {

/// \brief What `mesh_3_tetrahedralize()` did, beyond what every mesher reports.
struct Mesh_3_report : Tetrahedralization_report
{
  double cell_size = 0;               ///< Mesh_3's cell and facet size used
  double facet_distance = 0;          ///< Mesh_3's facet distance used
  double clearance = 0;               ///< Mesh_3 vertices closer than this to the surface were left out
  std::size_t mesh_3_vertices = 0;    ///< vertices of Mesh_3's complex, boundary ones included
  std::size_t mesh_3_cells = 0;       ///< tetrahedra of Mesh_3's complex
  std::size_t near_surface = 0;       ///< Mesh_3 interior vertices left out for being within `clearance`
  double mesh_3_seconds = 0;          ///< wall time of `CGAL::make_mesh_3` (in `seconds` too)
  double surface_volume = 0;          ///< volume enclosed by the surface
  double mesh_volume = 0;             ///< total volume of the tetrahedra
};

/// \ingroup PkgARAPRef
/// \brief Tetrahedralizes the inside of the closed triangle surface `surface` with CGAL's Mesh_3 into
/// `out`, with every surface vertex a tetrahedral vertex: TetGen's `tetrahedralize()` without TetGen.
///
/// The contract is `tetrahedralize()`'s: surface vertex `v` is tetrahedral vertex
/// `get(vertex_index_map, v)`, with the same coordinates (converted to `double`, bitwise), and the
/// interior vertices follow; the surface is checked the same way first (`Tetrahedralization_error`
/// with the same reasons).
///
/// Mesh_3 (`CGAL::make_mesh_3` on a `CGAL::Polyhedral_mesh_domain_3`) does not keep the input's
/// vertices: its boundary vertices are new points on the surface. So only its interior vertices are
/// taken, those inside the surface (`CGAL::Side_of_triangle_mesh`) and at least `clearance` from it, and
/// the tetrahedra are those of the Delaunay tetrahedralization of the surface's vertices and these
/// interior vertices whose centroid lies inside the surface. Its vertices on the boundary are then the
/// surface's own, so handles and fixed vertices of a deformation are vertices of the solid: they land
/// exactly and hold it. A Delaunay tetrahedralization has no flat tetrahedron (each is positively
/// oriented, by CGAL's exact predicate, which is checked), but it need not have every surface triangle
/// as a face: near the surface the union of the tetrahedra differs from the inside by the
/// tetrahedra crossing it (`Mesh_3_report::mesh_volume` against `surface_volume` measures it).
///
/// Criteria: facet angle 25 degrees, radius-edge ratio 3 (CGAL's usual values), facet and cell
/// size `mesh_3_cell_size` (default: twice the surface's mean edge length), facet distance
/// `mesh_3_facet_distance` (default: a tenth of the cell size); no perturbation or exudation (they
/// improve the complex's own tetrahedra, which are not kept). The clearance is a third of the larger
/// of the cell size and the mean edge length: an interior vertex closer to the surface would make flat
/// tetrahedra with the surface's triangles. Mesh_3 runs with its own random generator of seed 0,
/// so a surface always gives the same mesh.
///
/// \tparam TriangleMesh a model of CGAL's `VertexListGraph`, `HalfedgeListGraph` and `FaceListGraph`,
/// e.g. `CGAL::Surface_mesh`; it is checked to have triangle faces.
/// \tparam Point the point type of the tetrahedral mesh, constructible from three `double`s.
/// \tparam NamedParameters a sequence of named parameters (deduced).
/// \param surface the closed triangle surface; it is only read.
/// \param out receives the tetrahedral mesh, replacing its content; unchanged if an exception is thrown.
/// \param np optional named parameters:
/// | name | type | default | meaning |
/// |---|---|---|---|
/// | `CGAL::parameters::vertex_point_map` | readable map vertex -> point, with `p[0]`, `p[1]`, `p[2]` convertible by `CGAL::to_double` | `get(CGAL::vertex_point, surface)` | the surface's positions |
/// | `CGAL::parameters::vertex_index_map` | readable map vertex -> `std::size_t` in `[0, num_vertices(surface))` | the mesh's, initialized if needed | surface vertex `v` is tetrahedral vertex `get(vertex_index_map, v)` |
/// | `ARAP::parameters::mesh_3_cell_size` | `double` | twice the mean edge length | Mesh_3's cell and facet size |
/// | `ARAP::parameters::mesh_3_facet_distance` | `double` | cell size / 10 | Mesh_3's facet distance |
///
/// \return the sizes and time of `out` (`mesher` "cgal", `switches` the criteria as text), and
/// Mesh_3's own figures.
/// \pre the vertex index map gives the vertices distinct indices in `[0, num_vertices(surface))`.
/// \throws Tetrahedralization_error on an unmeshable surface (the reasons of `tetrahedralize()`
/// before meshing, and `not_manifold`), `surface_changed` if two surface vertices are at one position, `mesh_3_failed`
/// if no tetrahedron is left inside the surface or a surface vertex is in none (a smaller
/// `mesh_3_cell_size` may help); std::invalid_argument for a negative or non-finite size or distance.
/// `out` is then unchanged.
template <class TriangleMesh, class Point, class NamedParameters = CGAL::parameters::Default_named_parameters>
Mesh_3_report mesh_3_tetrahedralize(const TriangleMesh& surface, Tetrahedral_mesh_3<Point>& out,
                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef Tetrahedralization_error Error;
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef K::Point_3 K_point;
  typedef CGAL::Surface_mesh<K_point> Surface;
  typedef CGAL::Polyhedral_mesh_domain_3<Surface, K> Domain;
  typedef typename CGAL::Mesh_triangulation_3<Domain>::type Mesh_triangulation;
  typedef CGAL::Mesh_complex_3_in_triangulation_3<Mesh_triangulation> C3t3;
  typedef CGAL::Mesh_criteria_3<Mesh_triangulation> Criteria;
  typedef CGAL::Side_of_triangle_mesh<Surface, K> Side;
  typedef CGAL::Triangulation_vertex_base_with_info_3<std::size_t, K> Vb;
  typedef CGAL::Triangulation_data_structure_3<Vb> Tds;
  typedef CGAL::Delaunay_triangulation_3<K, Tds> Delaunay;
  const std::string who = "mesh_3_tetrahedralize";

  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, surface));
  const auto vim = CGAL::get_initialized_vertex_index_map(surface, np);
  const std::vector<double> coordinates = internal::checked_closed_surface(surface, vpm, vim, who);
  const std::size_t n = coordinates.size() / 3;
  const double given_size = choose_parameter(get_parameter(np, internal_np::mesh_3_cell_size), 0.0);
  const double given_distance = choose_parameter(get_parameter(np, internal_np::mesh_3_facet_distance), 0.0);
  internal::check_optional_lengths(given_size, given_distance, who, "the cell size and facet distance");

  // The surface with exact-predicate points, vertex i at index i, faces as the input's.
  const auto start = std::chrono::steady_clock::now();
  Surface copy;
  for(std::size_t i = 0; i < n; ++i)
    copy.add_vertex(K_point(coordinates[3 * i], coordinates[3 * i + 1], coordinates[3 * i + 2]));
  double edge_sum = 0;
  std::size_t edge_count = 0;
  for(auto f : faces(surface))
  {
    std::vector<typename Surface::Vertex_index> corners;
    for(auto v : CGAL::vertices_around_face(halfedge(f, surface), surface))
      corners.emplace_back(static_cast<typename Surface::size_type>(get(vim, v)));
    for(std::size_t k = 0; k < 3; ++k)
    {
      edge_sum += std::sqrt(CGAL::squared_distance(copy.point(corners[k]), copy.point(corners[(k + 1) % 3])));
      ++edge_count;
    }
    if(copy.add_face(corners) == Surface::null_face())
      throw Error(Error::not_manifold, who + ": the surface is not a 2-manifold at face " +
                                       std::to_string(corners[0]) + "-" + std::to_string(corners[1]) + "-" +
                                       std::to_string(corners[2]) + " (an edge in more than two faces, or a "
                                       "vertex where two fans of faces meet); repair it first, or mesh it with TetGen");
  }
  const double mean_edge = edge_sum / double(edge_count);

  Mesh_3_report report;
  report.mesher = "cgal";
  report.surface_vertices = n;
  report.cell_size = given_size > 0 ? given_size : 2 * mean_edge;
  report.facet_distance = given_distance > 0 ? given_distance : report.cell_size / 10;
  report.clearance = (std::max)(report.cell_size, mean_edge) / 3;
  {
    std::ostringstream s;
    s << std::setprecision(6) << "facet_angle 25, facet_size " << report.cell_size << ", facet_distance "
      << report.facet_distance << ", cell_radius_edge_ratio 3, cell_size " << report.cell_size;
    report.switches = s.str();
  }

  // Mesh_3, for its interior vertices.
  CGAL::Random random(0);
  const Domain domain(copy, &random);
  namespace mp = CGAL::parameters;
  const Criteria criteria(mp::facet_angle = 25, mp::facet_size = report.cell_size,
                          mp::facet_distance = report.facet_distance, mp::cell_radius_edge_ratio = 3,
                          mp::cell_size = report.cell_size);
  const auto mesh_3_start = std::chrono::steady_clock::now();
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, mp::no_perturb(), mp::no_exude());
  report.mesh_3_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - mesh_3_start).count();
  report.mesh_3_vertices = c3t3.triangulation().number_of_vertices();
  report.mesh_3_cells = static_cast<std::size_t>(c3t3.number_of_cells_in_complex());

  typename Side::AABB_tree tree(faces(copy).first, faces(copy).second, copy);
  tree.accelerate_distance_queries();
  const Side side(tree);
  std::vector<std::pair<K_point, std::size_t>> points;
  points.reserve(n + report.mesh_3_vertices);
  for(std::size_t i = 0; i < n; ++i)
    points.emplace_back(copy.point(typename Surface::Vertex_index(static_cast<typename Surface::size_type>(i))), i);
  for(auto v = c3t3.triangulation().finite_vertices_begin(); v != c3t3.triangulation().finite_vertices_end(); ++v)
  {
    if(v->in_dimension() != 3)
      continue;
    const K_point p = c3t3.triangulation().point(v).point();
    if(side(p) != CGAL::ON_BOUNDED_SIDE)
      continue;
    if(tree.squared_distance(p) < report.clearance * report.clearance)
    {
      ++report.near_surface;
      continue;
    }
    points.emplace_back(p, points.size());
  }

  Delaunay delaunay(points.begin(), points.end());
  if(delaunay.number_of_vertices() != points.size())
    throw Error(Error::surface_changed, who + ": two surface vertices are at one position; merge duplicate points first "
                                              "(e.g. CGAL::Polygon_mesh_processing::merge_duplicate_points_in_polygon_soup)");
  // The tetrahedra inside the surface, by their centroids.
  std::vector<std::array<std::size_t, 4>> kept;
  std::vector<char> used(points.size(), 0);
  if(delaunay.dimension() == 3)
    for(auto c = delaunay.finite_cells_begin(); c != delaunay.finite_cells_end(); ++c)
    {
      const K_point centroid = CGAL::centroid(c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(),
                                              c->vertex(3)->point());
      if(side(centroid) != CGAL::ON_BOUNDED_SIDE)
        continue;
      if(CGAL::orientation(c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(),
                           c->vertex(3)->point()) != CGAL::POSITIVE)
        throw Error(Error::mesh_3_failed, who + ": a Delaunay tetrahedron is flat or inverted; please report this surface");
      std::array<std::size_t, 4> cell;
      for(int k = 0; k < 4; ++k)
        used[cell[std::size_t(k)] = c->vertex(k)->info()] = 1;
      kept.push_back(cell);
    }
  if(kept.empty())
    throw Error(Error::mesh_3_failed, who + ": no tetrahedron lies inside the surface; check its orientation and "
                                            "closedness, or pass a smaller mesh_3_cell_size");
  for(std::size_t i = 0; i < n; ++i)
    if(!used[i])
      throw Error(Error::mesh_3_failed, who + ": surface vertex " + std::to_string(i) +
                                          " is in no tetrahedron inside the surface (it is on a spike or edge "
                                          "thinner than the tetrahedra); pass a smaller mesh_3_cell_size, or mesh with TetGen");

  // The surface's coordinates, bitwise, then the interior vertices the tetrahedra use.
  Tetrahedral_mesh_3<Point> mesh;
  std::vector<std::size_t> index(points.size());
  mesh.points().reserve(points.size());
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    if(i >= n && !used[i])
      continue;
    index[i] = mesh.points().size();
    if(i < n)
      mesh.points().emplace_back(coordinates[3 * i], coordinates[3 * i + 1], coordinates[3 * i + 2]);
    else
      mesh.points().emplace_back(points[i].first.x(), points[i].first.y(), points[i].first.z());
  }
  mesh.cells().reserve(kept.size());
  for(const auto& cell : kept)
  {
    mesh.cells().push_back({index[cell[0]], index[cell[1]], index[cell[2]], index[cell[3]]});
    report.mesh_volume += CGAL::volume(points[cell[0]].first, points[cell[1]].first, points[cell[2]].first,
                                       points[cell[3]].first);
  }
  report.surface_volume = CGAL::Polygon_mesh_processing::volume(copy);
  report.vertices = mesh.number_of_vertices();
  report.cells = mesh.number_of_cells();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out = std::move(mesh);
  return report;
}

/// \brief `mesh_3_tetrahedralize()` as the mesher of `deform_surface_through_mesher()`: what
/// `deform_surface_through_mesh_3()` passes.
struct Mesh_3_mesher
{
  /// \brief Runs `mesh_3_tetrahedralize(surface, out, np)`.
  /// \tparam TriangleMesh,Point,NamedParameters as `mesh_3_tetrahedralize()`'s.
  /// \param surface the closed triangle surface.
  /// \param out receives the tetrahedral mesh, surface vertex `get(vertex_index_map, v)` first.
  /// \param np the named parameters of `mesh_3_tetrahedralize()`.
  /// \return the common part of `mesh_3_tetrahedralize()`'s report.
  template <class TriangleMesh, class Point, class NamedParameters>
  Tetrahedralization_report operator()(const TriangleMesh& surface, Tetrahedral_mesh_3<Point>& out,
                                       const NamedParameters& np) const
  {
    return mesh_3_tetrahedralize(surface, out, np);
  }
};

} // namespace ARAP

#endif // ARAP_MESH_3_TETRAHEDRALIZE_H
