// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_ALPHA_WRAP_TETRAHEDRALIZE_H
#define ARAP_ALPHA_WRAP_TETRAHEDRALIZE_H

/// \file Meshing/alpha_wrap_tetrahedralize.h
/// \brief The solid of any surface (open, self-intersecting, in several parts, with polygon faces):
/// CGAL's 3D alpha wrapping gives a closed surface around it, TetGen meshes that surface's inside
/// with the input's vertices as tetrahedral vertices (`wrap_and_tetrahedralize()`). Needs TetGen
/// (link `ARAP::TetGen_support`).

#include <ARAP/Energies/Volume_energy_builders.h>
#include <ARAP/parameters.h>
#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_3.h>
#include <ARAP/Meshing/Tetrahedralization_error.h>
#include <ARAP/Meshing/Wrap_report.h>
#include <ARAP/Meshing/tetrahedralize.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/alpha_wrap_3.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace ARAP {

/// \brief The largest coordinate magnitude `wrap_and_tetrahedralize()` accepts. The alpha wrap's
/// circumcenters are computed from products of up to four coordinates in interval arithmetic; beyond
/// this they overflow to infinity, which CGAL's exact fallback cannot convert (GMP then raises
/// SIGFPE and ends the process). A surface beyond it is refused with `Tetrahedralization_error::out_of_range`.
constexpr double max_wrap_coordinate = 1e50;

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

} // namespace ARAP

#endif // ARAP_ALPHA_WRAP_TETRAHEDRALIZE_H
