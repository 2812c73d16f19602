// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_SURFACE_THROUGH_WRAP_H
#define ARAP_DEFORM_SURFACE_THROUGH_WRAP_H

/// \file deform_surface_through_wrap.h
/// \brief Any surface (open, self-intersecting, in several parts, with polygon faces) deformed through
/// the solid its alpha wrap encloses: CGAL's 3D alpha wrapping gives a closed surface around it, TetGen
/// meshes that surface's inside with the input's vertices as tetrahedral vertices. Needs
/// TetGen (link `ARAP::TetGen_support`).

#include <ARAP/deform_surface_through_volume.h>
#include <ARAP/parameters.h>
#include <ARAP/Tetrahedral_mesh_3.h>
#include <ARAP/Tetrahedralization_error.h>
#include <ARAP/Volume_energy_builders.h>
#include <ARAP/tetrahedralize.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/alpha_wrap_3.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace ARAP {

namespace internal_np {
enum wrap_alpha_t { wrap_alpha };
enum wrap_offset_t { wrap_offset };
} // namespace internal_np

namespace parameters {


/// \brief The alpha of the alpha wrap (`CGAL::alpha_wrap_3()`), in the surface's units. Default 0:
/// the diagonal of the surface's bounding box divided by 20.
///
/// The wrap does not enter cavities narrower than about alpha: a smaller alpha follows the surface
/// more closely (more wrap faces, more tetrahedra, longer runs), a larger one glues nearby parts
/// into one solid, which then deform together.
/// Read by `wrap_and_tetrahedralize()` and `deform_surface_through_wrap()`.
/// \param v the alpha, greater than 0, or 0 for the default.
/// \return a named-parameter pack holding `v`.
ARAP_NAMED_PARAMETER(wrap_alpha, double)

/// \brief The offset of the alpha wrap: its distance from the surface, in the surface's units. Default
/// 0: alpha divided by 30 (CGAL's default ratio; the bounding box diagonal over 600 with the default alpha).
///
/// Every input vertex lies inside the wrap by about the offset; a very small offset makes thin
/// tetrahedra between the input vertices and the wrap.
/// Read by `wrap_and_tetrahedralize()` and `deform_surface_through_wrap()`.
/// \param v the offset, greater than 0, or 0 for the default.
/// \return a named-parameter pack holding `v`.
ARAP_NAMED_PARAMETER(wrap_offset, double)

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<double, internal_np::wrap_alpha_t, CGAL::Named_function_parameters<T, Tag, Base> > wrap_alpha(double v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `wrap_alpha` to the named-parameter pack `np`: `wrap_alpha(v, np)` is `np` plus `wrap_alpha(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v the alpha; see the single-argument overload.
/// \param np the parameters `wrap_alpha` is added to.
/// \return the pack of `np`'s parameters and `wrap_alpha`.

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<double, internal_np::wrap_offset_t, CGAL::Named_function_parameters<T, Tag, Base> > wrap_offset(double v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `wrap_offset` to the named-parameter pack `np`: `wrap_offset(v, np)` is `np` plus `wrap_offset(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v the offset; see the single-argument overload.
/// \param np the parameters `wrap_offset` is added to.
/// \return the pack of `np`'s parameters and `wrap_offset`.


} // namespace parameters

/// \brief An input vertex TetGen did not insert, as a combination of the tetrahedron that contains it.
struct Wrap_embedding
{
  std::size_t input_vertex = 0;          ///< the vertex index in the input surface
  std::array<std::size_t, 4> tet{};      ///< the containing tetrahedron's vertices
  std::array<double, 4> weights{};       ///< its barycentric coordinates there (sum 1)
};

/// \brief The largest coordinate magnitude `wrap_and_tetrahedralize()` accepts. The alpha wrap's
/// circumcenters are computed from products of up to four coordinates in interval arithmetic; beyond
/// this they overflow to infinity, which CGAL's exact fallback cannot convert (GMP then raises
/// SIGFPE and ends the process). A surface beyond it is refused with `Tetrahedralization_error::out_of_range`.
constexpr double max_wrap_coordinate = 1e50;

/// \brief What `wrap_and_tetrahedralize()` did: the wrap and the tetrahedral mesh of its inside.
struct Wrap_report
{
  double alpha = 0;                ///< the alpha used
  double offset = 0;               ///< the offset used
  std::size_t wrap_vertices = 0;   ///< vertices of the wrap: tetrahedral vertices 0 .. wrap_vertices-1
  std::size_t wrap_faces = 0;      ///< triangles of the wrap
  double wrap_seconds = 0;         ///< wall time of the alpha wrap
  Tetrahedralization_report meshing; ///< TetGen's run on the wrap, with the input's vertices inserted
  /// the input vertices TetGen did not keep (closer to another vertex than it resolves), embedded
  /// instead; their `vertex_of` is `std::size_t(-1)`
  std::vector<Wrap_embedding> embedded;
  /// tetrahedra of TetGen's output too flat for the energies (coplanar corners, or a volume
  /// `tet_cotangent_weights()` calls degenerate), left out of the mesh
  std::size_t flat_cells = 0;
  /// the input vertices in no face and outside the wrap (which encloses faces only): neither
  /// tetrahedral vertices nor embedded (`vertex_of` `std::size_t(-1)`)
  std::vector<std::size_t> isolated;
};

/// \ingroup PkgARAPRef
/// \brief Tetrahedralizes the solid enclosed by the alpha wrap of `surface`, with every vertex of
/// `surface` a vertex of the tetrahedral mesh.
///
/// For a surface `tetrahedralize()` refuses (open, self-intersecting, in several parts, with polygon
/// faces, non-manifold): `CGAL::alpha_wrap_3()` wraps its faces (polygons split into fans of triangles)
/// into a closed, manifold surface free of self-intersections at distance `offset` outside it; TetGen
/// meshes the wrap's inside with the input's distinct positions as extra input points (on no facet,
/// so inside the solid). TetGen copies their coordinates exactly, so nothing is interpolated: vertex `v` of `surface` is
/// tetrahedral vertex `vertex_of[get(vertex_index_map, v)]`, at the same position. Vertices at the
/// same position share a tetrahedral vertex. A point TetGen does not keep (merged with a vertex
/// closer than its tolerance) is embedded instead, by
/// their barycentric coordinates in the tetrahedron that contains them (`Wrap_report::embedded`,
/// `vertex_of` `std::size_t(-1)`). The wrap encloses faces only: a vertex in no face that is also in no
/// tetrahedron is listed in `Wrap_report::isolated`, its `vertex_of` `std::size_t(-1)`.
///
/// \tparam PolygonMesh a model of CGAL's `FaceListGraph` and `VertexListGraph`, e.g. `CGAL::Surface_mesh`.
/// \tparam Point the tetrahedral mesh's point type, constructible from three `double`s.
/// \tparam NamedParameters a sequence of named parameters (deduced).
/// \param surface the surface; only read.
/// \param out receives the tetrahedral mesh, the wrap's vertices first; unchanged if an exception is thrown.
/// \param vertex_of receives, per vertex index of `surface`, its tetrahedral vertex.
/// \param np optional named parameters: `CGAL::parameters::vertex_point_map` and `vertex_index_map`
/// (as `tetrahedralize()`), `ARAP::parameters::wrap_alpha`, `wrap_offset`, and TetGen's
/// `radius_edge_ratio`, `maximum_volume`, `preserve_surface`, `tetgen_quiet`, `tetgen_switches` (as
/// `tetrahedralize()`, applied to the wrap).
/// \return the alpha and offset used, the wrap's size and time, TetGen's report.
/// \throws Tetrahedralization_error with reason `too_small` (no face), `non_finite`, `out_of_range` (a coordinate beyond `max_wrap_coordinate`), `invalid_switches`,
/// `tetgen_failed`, or `surface_changed` if an input vertex of a face is in no tetrahedron (it names it);
/// std::invalid_argument for a negative or non-finite alpha or offset.
template <class PolygonMesh, class Point, class NamedParameters = CGAL::parameters::Default_named_parameters>
Wrap_report wrap_and_tetrahedralize(const PolygonMesh& surface, Tetrahedral_mesh_3<Point>& out,
                                    std::vector<std::size_t>& vertex_of,
                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef Tetrahedralization_error Error;
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Epick_point;

  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, surface));
  const auto vim = CGAL::get_initialized_vertex_index_map(surface, np);
  const std::size_t n = static_cast<std::size_t>(num_vertices(surface));
  if(n == 0 || faces(surface).empty())
    throw Error(Error::too_small, "wrap_and_tetrahedralize: the surface has " + std::to_string(n) + " vertices and " +
                                    std::to_string(faces(surface).size()) + " faces; there is nothing to wrap");

  std::vector<Epick_point> points(n);
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  bool first = true;
  for(auto v : vertices(surface))
  {
    const std::size_t i = static_cast<std::size_t>(get(vim, v));
    const auto& p = get(vpm, v);
    const double c[3] = {CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2])};
    for(int k = 0; k < 3; ++k)
    {
      if(!std::isfinite(c[k]))
        throw Error(Error::non_finite, "wrap_and_tetrahedralize: vertex " + std::to_string(i) +
                                         " has a non-finite coordinate; fix the surface");
      if(std::abs(c[k]) > max_wrap_coordinate)
      {
        std::ostringstream m;
        m << "wrap_and_tetrahedralize: vertex " << i << " has the coordinate " << c[k] << ", beyond "
          << max_wrap_coordinate << " in magnitude, where the alpha wrap's circumcenters overflow; "
          << "scale or translate the surface first";
        throw Error(Error::out_of_range, m.str());
      }
      lo[k] = first ? c[k] : (std::min)(lo[k], c[k]);
      hi[k] = first ? c[k] : (std::max)(hi[k], c[k]);
    }
    first = false;
    points[i] = Epick_point(c[0], c[1], c[2]);
  }
  const double diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                    (hi[2] - lo[2]) * (hi[2] - lo[2]));
  if(!(diagonal > 0))
    throw Error(Error::too_small, "wrap_and_tetrahedralize: every vertex is at the same position; there is no solid to wrap");
  const double given_alpha = choose_parameter(get_parameter(np, internal_np::wrap_alpha), 0.0);
  const double given_offset = choose_parameter(get_parameter(np, internal_np::wrap_offset), 0.0);
  internal::check_optional_lengths(given_alpha, given_offset, "wrap_and_tetrahedralize", "the wrap's alpha and offset");
  Wrap_report report;
  report.alpha = given_alpha > 0 ? given_alpha : diagonal / 20;
  report.offset = given_offset > 0 ? given_offset : report.alpha / 30;

  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<char> in_a_face(n, 0);
  for(auto f : faces(surface))
  {
    std::vector<std::size_t> corners;
    for(auto v : CGAL::vertices_around_face(halfedge(f, surface), surface))
    {
      corners.push_back(static_cast<std::size_t>(get(vim, v)));
      in_a_face[corners.back()] = 1;
    }
    for(std::size_t k = 1; k + 1 < corners.size(); ++k)
      triangles.push_back({corners[0], corners[k], corners[k + 1]});
  }

  CGAL::Surface_mesh<Epick_point> wrap;
  const auto wrap_start = std::chrono::steady_clock::now();
  CGAL::alpha_wrap_3(points, triangles, report.alpha, report.offset, wrap);
  report.wrap_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wrap_start).count();
  report.wrap_vertices = num_vertices(wrap);
  report.wrap_faces = num_faces(wrap);

  // The input's distinct positions, inserted once each.
  std::map<std::array<double, 3>, std::size_t> distinct;
  std::vector<std::size_t> position_of(n);
  std::vector<double> added;
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::array<double, 3> c{points[i].x(), points[i].y(), points[i].z()};
    const auto inserted = distinct.emplace(c, distinct.size());
    if(inserted.second)
      added.insert(added.end(), c.begin(), c.end());
    position_of[i] = inserted.first->second;
  }

  // TetGen's parameters only: the surface's point and index maps do not apply to the wrap.
  const auto tetgen_np = parameters::tetgen_switches(
    choose_parameter(get_parameter(np, internal_np::tetgen_switches), std::string()),
    parameters::radius_edge_ratio(
      choose_parameter(get_parameter(np, internal_np::radius_edge_ratio), 2.0),
      parameters::maximum_volume(
        choose_parameter(get_parameter(np, internal_np::maximum_volume), 0.0),
        parameters::preserve_surface(choose_parameter(get_parameter(np, internal_np::preserve_surface), true),
                                     parameters::tetgen_quiet(choose_parameter(get_parameter(np, internal_np::tetgen_quiet), true))))));
  Tetrahedral_mesh_3<Point> mesh;
  std::vector<std::ptrdiff_t> added_index;
  report.meshing = internal::tetrahedralize_with_points(wrap, mesh, tetgen_np, added, added_index);
  // A tetrahedron too flat for the energies' cotangent weights (tet_cotangent_weights(), the test
  // the energies apply, on the same doubles in the same order) has next to no volume and so next to
  // no energy, but no usable rest shape either, which the energies refuse: TetGen leaves such
  // slivers between the inserted input points of a flat surface. It is dropped instead; exactly
  // coplanar corners (CGAL's predicate) are dropped whatever the rounding.
  auto epick = [&](std::size_t v) {
    const Point& q = mesh.point(v);
    return Epick_point(CGAL::to_double(q[0]), CGAL::to_double(q[1]), CGAL::to_double(q[2]));
  };
  auto eigen = [&](std::size_t v) {
    const Point& q = mesh.point(v);
    return Eigen::Vector3d(CGAL::to_double(q[0]), CGAL::to_double(q[1]), CGAL::to_double(q[2]));
  };
  const std::size_t before_flat = mesh.cells().size();
  mesh.cells().erase(std::remove_if(mesh.cells().begin(), mesh.cells().end(),
                                    [&](const auto& cell) {
                                      std::array<double, 6> weights;
                                      return CGAL::orientation(epick(cell[0]), epick(cell[1]), epick(cell[2]),
                                                               epick(cell[3])) == CGAL::COPLANAR ||
                                             !tet_cotangent_weights(eigen(cell[0]), eigen(cell[1]), eigen(cell[2]),
                                                                    eigen(cell[3]), weights);
                                    }),
                     mesh.cells().end());
  report.flat_cells = before_flat - mesh.cells().size();
  report.meshing.cells = mesh.cells().size();
  std::vector<std::size_t> result(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    if(added_index[position_of[i]] >= 0)
    {
      result[i] = static_cast<std::size_t>(added_index[position_of[i]]);
      continue;
    }
    // A point TetGen did not keep (merged with another closer than its tolerance): embedded in the
    // tetrahedron containing it, by exact orientation tests.
    result[i] = std::size_t(-1);
    Wrap_embedding e;
    e.input_vertex = i;
    const Epick_point& q = points[i];
    auto volume6 = [](const Epick_point& a, const Epick_point& b, const Epick_point& c, const Epick_point& d) {
      return CGAL::determinant(b.x() - a.x(), b.y() - a.y(), b.z() - a.z(), c.x() - a.x(), c.y() - a.y(), c.z() - a.z(),
                               d.x() - a.x(), d.y() - a.y(), d.z() - a.z());
    };
    bool found = false;
    for(const auto& cell : mesh.cells())
    {
      const Epick_point a = epick(cell[0]), b = epick(cell[1]), c = epick(cell[2]), d = epick(cell[3]);
      const CGAL::Orientation o = CGAL::orientation(a, b, c, d);
      if(o == CGAL::COPLANAR)
        continue;
      if(CGAL::orientation(q, b, c, d) == -o || CGAL::orientation(a, q, c, d) == -o ||
         CGAL::orientation(a, b, q, d) == -o || CGAL::orientation(a, b, c, q) == -o)
        continue;
      const double whole = volume6(a, b, c, d);
      e.tet = cell;
      e.weights = {volume6(q, b, c, d) / whole, volume6(a, q, c, d) / whole, volume6(a, b, q, d) / whole,
                   volume6(a, b, c, q) / whole};
      found = true;
      break;
    }
    if(!found && !in_a_face[i])
    {
      report.isolated.push_back(i);
      continue;
    }
    if(!found)
      throw Error(Error::surface_changed, "wrap_and_tetrahedralize: surface vertex " + std::to_string(i) +
                                            " is in no tetrahedron of the wrap's mesh; pass a larger wrap offset");
    report.embedded.push_back(e);
  }
  out = std::move(mesh);
  vertex_of = std::move(result);
  return report;
}

/// \brief What `deform_surface_through_wrap()` did: the wrap, the tetrahedral mesh, the iteration.
struct Through_wrap_report : Through_volume_report
{
  Wrap_report wrap; ///< the wrap and TetGen's run (also in `meshing`)
  /// connected parts of the tetrahedral mesh with no fixed or control vertex: left in place, their
  /// input vertices with them (a part without a constraint has no preferred position)
  std::size_t unconstrained_parts = 0;
};

/// \ingroup PkgARAPRef
/// \brief The second half of `deform_surface_through_wrap()`: deforms `surface` in place through
/// `volume`, the tetrahedral mesh that `wrap_and_tetrahedralize()` made of its alpha wrap, for instance
/// in another process (the `arap_deform` tool meshes in a child process, which a crash of TetGen or of
/// the wrap cannot take down).
///
/// Given the mesh, the vertex mapping and the report of `wrap_and_tetrahedralize(surface, volume,
/// vertex_of, np)`, the result is the same as `deform_surface_through_wrap(surface, roi, controls,
/// targets, np)`, bit for bit.
///
/// \tparam EnergyTag,PolygonMesh,VertexRange,ControlRange,PointRange,NamedParameters as for
/// `deform_surface_through_wrap()`.
/// \param surface the surface, deformed in place through its vertex point map.
/// \param volume the tetrahedral mesh of the wrap's inside.
/// \param vertex_of per vertex index of `surface`, its tetrahedral vertex, or `std::size_t(-1)`.
/// \param wrap the report of the `wrap_and_tetrahedralize()` run that made `volume` and `vertex_of`.
/// \param roi the free vertices.
/// \param controls the control vertices.
/// \param targets the target of each control vertex, in the order of `controls`.
/// \param np the named parameters of `deform_surface_through_wrap()`; the wrap's and TetGen's are not read.
/// \return as `deform_surface_through_wrap()`, with `wrap` as given.
/// \throws Deformation_error if the volume cannot be deformed, std::invalid_argument if `controls` and
/// `targets` differ in length, two controls at one position have different targets, or `vertex_of`
/// and `wrap.embedded` do not fit `surface` and `volume` (a size or an index out of range).
/// `surface` is unchanged on any failure.
template <class EnergyTag = Tet_spokes_and_rims_tag, class PolygonMesh, class VertexRange, class ControlRange,
          class PointRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Through_wrap_report deform_surface_in_wrap(PolygonMesh& surface,
                                           Tetrahedral_mesh_3<CGAL::Simple_cartesian<double>::Point_3> volume,
                                           const std::vector<std::size_t>& vertex_of, const Wrap_report& wrap,
                                           const VertexRange& roi, const ControlRange& controls,
                                           const PointRange& targets,
                                           const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef CGAL::Simple_cartesian<double>::Point_3 Tet_point;

  if(std::distance(std::begin(controls), std::end(controls)) != std::distance(std::begin(targets), std::end(targets)))
    throw std::invalid_argument("deform_surface_in_wrap: controls and targets differ in length");
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_property_map(CGAL::vertex_point, surface));
  const auto vim = CGAL::get_initialized_vertex_index_map(surface, np);
  typedef typename boost::property_traits<decltype(vpm)>::value_type Surface_point;

  // The mapping must fit both meshes: every later step indexes with it.
  const std::size_t none = std::size_t(-1);
  const std::size_t m = volume.number_of_vertices();
  const std::size_t n = static_cast<std::size_t>(num_vertices(surface));
  bool fits = vertex_of.size() == n;
  for(std::size_t i = 0; fits && i < n; ++i)
    fits = vertex_of[i] == none || vertex_of[i] < m;
  for(const Wrap_embedding& e : wrap.embedded)
    fits = fits && e.input_vertex < n && vertex_of[e.input_vertex] == none &&
           std::all_of(e.tet.begin(), e.tet.end(), [&](std::size_t v) { return v < m; });
  if(!fits)
    throw std::invalid_argument("deform_surface_in_wrap: the vertex mapping or the embedded vertices do not fit the "
                                "surface (" + std::to_string(n) + " vertices) and the tetrahedral mesh (" +
                                std::to_string(m) + " vertices); pass what wrap_and_tetrahedralize() made of it");

  Through_wrap_report report;
  report.wrap = wrap;
  report.meshing = report.wrap.meshing;

  // Roles per tetrahedral vertex: 0 free (the ROI's, the wrap's and Steiner points), 1 fixed, 2 control.
  std::vector<char> role(m, 0);
  std::vector<char> listed(static_cast<std::size_t>(num_vertices(surface)), 0);
  for(auto v : roi)
    listed[static_cast<std::size_t>(get(vim, v))] = 1;
  for(auto v : controls)
    listed[static_cast<std::size_t>(get(vim, v))] = 1;
  for(auto v : vertices(surface))
    if(!listed[static_cast<std::size_t>(get(vim, v))] && vertex_of[static_cast<std::size_t>(get(vim, v))] != none)
      role[vertex_of[static_cast<std::size_t>(get(vim, v))]] = 1;
  std::vector<std::size_t> control_vertices;
  std::vector<Tet_point> control_targets;
  std::map<std::size_t, std::size_t> control_at;
  std::map<std::size_t, Tet_point> embedded_target; // the controls TetGen did not insert
  auto t = std::begin(targets);
  for(auto c = std::begin(controls); c != std::end(controls); ++c, ++t)
  {
    const std::size_t tv = vertex_of[static_cast<std::size_t>(get(vim, *c))];
    const Tet_point target(CGAL::to_double((*t)[0]), CGAL::to_double((*t)[1]), CGAL::to_double((*t)[2]));
    if(tv == none)
    {
      embedded_target[static_cast<std::size_t>(get(vim, *c))] = target;
      continue;
    }
    const auto seen = control_at.emplace(tv, control_vertices.size());
    if(!seen.second)
    {
      if(!(control_targets[seen.first->second] == target))
        throw std::invalid_argument("deform_surface_through_wrap: two control vertices at one position have different "
                                    "targets (surface vertex " + std::to_string(get(vim, *c)) + ")");
      continue;
    }
    role[tv] = 2;
    control_vertices.push_back(tv);
    control_targets.push_back(target);
  }

  // Connected parts of the tetrahedral mesh (union-find over the cells); a part without a fixed or
  // control vertex stays out of the ROI.
  std::vector<std::size_t> parent(m);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&](std::size_t x) {
    while(parent[x] != x)
      x = parent[x] = parent[parent[x]];
    return x;
  };
  for(const auto& cell : volume.cells())
    for(std::size_t k = 1; k < 4; ++k)
      parent[find(cell[k])] = find(cell[0]);
  std::vector<char> constrained(m, 0), has_free(m, 0);
  for(std::size_t v = 0; v < m; ++v)
    if(role[v] != 0)
      constrained[find(v)] = 1;
  // With no constraint anywhere there is nothing to leave in place: the solver says what is missing.
  const bool any_constrained = std::find(role.begin(), role.end(), char(1)) != role.end() || !control_vertices.empty();
  std::vector<std::size_t> free_vertices;
  for(std::size_t v = 0; v < m; ++v)
    if(role[v] == 0)
    {
      if(constrained[find(v)] || !any_constrained)
        free_vertices.push_back(v);
      else
        has_free[find(v)] = 1;
    }
  for(std::size_t v = 0; v < m; ++v)
    report.unconstrained_parts += (has_free[v] && find(v) == v) ? 1 : 0;

  internal::deform_tet_mesh<EnergyTag>(volume, free_vertices, control_vertices, control_targets, np, report);

  // Nothing can fail from here on: the surface changes only once the deformation has succeeded.
  // An embedded vertex: a control goes to its target, a fixed one stays, a free one follows its
  // tetrahedron.
  std::vector<const Wrap_embedding*> embedding_of(vertex_of.size(), nullptr);
  for(const Wrap_embedding& e : report.wrap.embedded)
    embedding_of[e.input_vertex] = &e;
  std::vector<char> in_roi(vertex_of.size(), 0);
  for(auto v : roi)
    in_roi[static_cast<std::size_t>(get(vim, v))] = 1;
  for(auto v : vertices(surface))
  {
    const std::size_t i = static_cast<std::size_t>(get(vim, v));
    if(vertex_of[i] != none)
    {
      const Tet_point& p = volume.point(vertex_of[i]);
      put(vpm, v, Surface_point(p.x(), p.y(), p.z()));
    }
    else if(embedded_target.count(i))
    {
      const Tet_point& p = embedded_target[i];
      put(vpm, v, Surface_point(p.x(), p.y(), p.z()));
    }
    else if(in_roi[i] && embedding_of[i])
    {
      const Wrap_embedding& e = *embedding_of[i];
      double c[3] = {0, 0, 0};
      for(std::size_t k = 0; k < 4; ++k)
        for(int j = 0; j < 3; ++j)
          c[j] += e.weights[k] * CGAL::to_double(volume.point(e.tet[k])[j]);
      put(vpm, v, Surface_point(c[0], c[1], c[2]));
    }
  }
  return report;
}


/// \ingroup PkgARAPRef
/// \brief Deforms `surface` in place through the solid of its alpha wrap: any surface, open,
/// self-intersecting, in several parts, with polygon faces.
///
/// `wrap_and_tetrahedralize()` makes a tetrahedral mesh of which every vertex of `surface` is a
/// vertex (then `deform_surface_in_wrap()`); the volume energy `EnergyTag` deforms it; the surface's vertices take their tetrahedral
/// vertices' positions, its faces and vertex order unchanged. Controls therefore land exactly on
/// their targets and fixed vertices stay exactly in place. The few vertices TetGen declines to insert
/// (`Wrap_report::embedded`) keep that guarantee too (a control is put on its target, a fixed vertex
/// left in place, but neither then holds the solid); a free one follows its tetrahedron linearly.
/// A vertex in no face outside the wrap (`Wrap_report::isolated`): a control goes to its target, any
/// other stays in place.
///
/// Roles as in `deform_surface_through_volume()`: a vertex of `roi` is free, of `controls` goes to its
/// target, any other vertex of `surface` is fixed; the wrap's vertices and TetGen's Steiner points
/// are free. A connected part of the tetrahedral mesh with no fixed or control vertex stays in place
/// (counted in `Through_wrap_report::unconstrained_parts`). Vertices at one position share a
/// tetrahedral vertex: control wins over fixed, fixed over free.
///
/// The solid is not the surface: parts closer than about alpha are glued by the wrap and deform as
/// one, and the solid is thicker than a thin sheet by twice the offset, which makes a sheet bend
/// like a plate rather than like a membrane.
///
/// \tparam EnergyTag `Tet_spokes_tag`, `Tet_spokes_and_rims_tag` (default), `Tet_elements_tag` or `Tet_SR_ARAP_tag`.
/// \tparam PolygonMesh a model of CGAL's `FaceListGraph`, e.g. `CGAL::Surface_mesh`.
/// \tparam VertexRange a range of vertex descriptors of `PolygonMesh`.
/// \tparam ControlRange a range of vertex descriptors of `PolygonMesh`.
/// \tparam PointRange a range of points with `p[0]`, `p[1]`, `p[2]` convertible by `CGAL::to_double`.
/// \tparam NamedParameters a sequence of named parameters (deduced).
/// \param surface the surface, deformed in place through its vertex point map.
/// \param roi the free vertices.
/// \param controls the control vertices.
/// \param targets the target of each control vertex, in the order of `controls`.
/// \param np the named parameters of `deform_surface_through_volume()` and `wrap_alpha`, `wrap_offset`.
/// \return the wrap's and TetGen's reports, the iteration's, the number of unconstrained parts.
/// \throws Tetrahedralization_error as `wrap_and_tetrahedralize()`, Deformation_error if the volume
/// cannot be deformed, std::invalid_argument if `controls` and `targets` differ in length or two
/// controls at one position have different targets. `surface` is unchanged on any failure.
template <class EnergyTag = Tet_spokes_and_rims_tag, class PolygonMesh, class VertexRange, class ControlRange,
          class PointRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Through_wrap_report deform_surface_through_wrap(PolygonMesh& surface, const VertexRange& roi, const ControlRange& controls,
                                                const PointRange& targets,
                                                const NamedParameters& np = CGAL::parameters::default_values())
{
  if(std::distance(std::begin(controls), std::end(controls)) != std::distance(std::begin(targets), std::end(targets)))
    throw std::invalid_argument("deform_surface_through_wrap: controls and targets differ in length");
  Tetrahedral_mesh_3<CGAL::Simple_cartesian<double>::Point_3> volume;
  std::vector<std::size_t> vertex_of;
  const Wrap_report wrap = wrap_and_tetrahedralize(surface, volume, vertex_of, np);
  return deform_surface_in_wrap<EnergyTag>(surface, std::move(volume), vertex_of, wrap, roi, controls, targets, np);
}

} // namespace ARAP

#endif // ARAP_DEFORM_SURFACE_THROUGH_WRAP_H
