// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_SURFACE_THROUGH_WRAP_H
#define ARAP_DEFORM_SURFACE_THROUGH_WRAP_H

/// \file deform_surface_through_wrap.h
/// \brief Any surface (open, self-intersecting, in several parts, with polygon faces) deformed through
/// the solid its alpha wrap encloses (`wrap_and_tetrahedralize()`, Meshing/alpha_wrap_tetrahedralize.h).
/// Needs TetGen (link `ARAP::TetGen_support`).

#include <ARAP/Meshing/alpha_wrap_tetrahedralize.h>
#include <ARAP/deform_surface_through_volume.h>
#include <ARAP/parameters.h>
#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_3.h>
#include <ARAP/Energies/Volume_energy_builders.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace ARAP {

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
template <class EnergyTag = Default_volume_energy, class PolygonMesh, class VertexRange, class ControlRange,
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
  const char* function = "deform_surface_through_wrap";
  const std::vector<double> soft = internal::soft_control_weights(
    np, static_cast<std::size_t>(std::distance(std::begin(controls), std::end(controls))), function);
  internal::Solid_handles handles;
  std::vector<const Wrap_embedding*> embedding_of(vertex_of.size(), nullptr);
  for(const Wrap_embedding& e : wrap.embedded)
    embedding_of[e.input_vertex] = &e;
  // The tetrahedron of an embedded vertex, and its coordinates there in the cell's vertex order.
  auto embedded_point = [&](const Wrap_embedding& e, const Eigen::Vector3d& target, double weight) {
    for(std::size_t c = 0; c < volume.number_of_cells(); ++c)
    {
      const auto& cell = volume.cells()[c];
      internal::Solid_handles::Point p{{}, {}, target, weight, c};
      for(std::size_t k = 0; k < 4; ++k)
        for(std::size_t j = 0; j < 4; ++j)
          if(cell[k] == e.tet[j])
            p.b.push_back(e.weights[j]);
      if(p.b.size() == 4)
        return p;
    }
    throw std::invalid_argument(std::string(function) + ": the tetrahedron of embedded vertex " +
                                std::to_string(e.input_vertex) + " is not one of the mesh's");
  };

  std::vector<std::size_t> control_vertices;
  std::vector<Tet_point> control_targets;
  std::map<std::size_t, std::size_t> control_at;
  std::map<std::size_t, Tet_point> embedded_target; // the hard controls TetGen did not insert
  std::vector<char> soft_embedded(vertex_of.size(), 0); // the soft ones: points of their tetrahedra
  auto t = std::begin(targets);
  std::size_t k = 0;
  for(auto c = std::begin(controls); c != std::end(controls); ++c, ++t, ++k)
  {
    const std::size_t i = static_cast<std::size_t>(get(vim, *c));
    const std::size_t tv = vertex_of[i];
    const Tet_point target(CGAL::to_double((*t)[0]), CGAL::to_double((*t)[1]), CGAL::to_double((*t)[2]));
    if(tv == none)
    {
      if(!soft.empty() && embedding_of[i])
      {
        handles.points.push_back(embedded_point(*embedding_of[i], Eigen::Vector3d(target.x(), target.y(), target.z()), soft[k]));
        soft_embedded[i] = 1;
      }
      else
        embedded_target[i] = target;
      continue;
    }
    const auto seen = control_at.emplace(tv, control_vertices.size());
    if(!seen.second)
    {
      if(!(control_targets[seen.first->second] == target))
        throw std::invalid_argument("deform_surface_through_wrap: two control vertices at one position have different "
                                    "targets (surface vertex " + std::to_string(get(vim, *c)) + ")");
      if(!soft.empty() && handles.soft_controls[seen.first->second] != soft[k])
        throw std::invalid_argument("deform_surface_through_wrap: two control vertices at one position have different "
                                    "soft_controls weights (surface vertex " + std::to_string(get(vim, *c)) + ")");
      continue;
    }
    role[tv] = 2;
    control_vertices.push_back(tv);
    control_targets.push_back(target);
    if(!soft.empty())
      handles.soft_controls.push_back(soft[k]);
  }
  // A point of a face is a point of the solid when the face's vertices are the solid's.
  for(internal::Solid_handles::Point& p : internal::surface_points(surface, vim, np, function))
  {
    for(std::size_t& v : p.vertex)
    {
      if(vertex_of[v] == none)
        throw std::invalid_argument(std::string(function) + ": a point handle is on a face with vertex " +
                                    std::to_string(v) +
                                    ", which TetGen did not insert in the wrap's solid (Wrap_report::embedded); put "
                                    "the point on another face");
      v = vertex_of[v];
    }
    handles.points.push_back(std::move(p));
  }
  // A tetrahedral vertex takes the largest weight of the surface vertices on it.
  if(const std::vector<double> w = internal::surface_rigidity(surface, vim, np); !w.empty())
  {
    std::vector<double> known(m, std::numeric_limits<double>::quiet_NaN());
    for(std::size_t i = 0; i < n; ++i)
      if(vertex_of[i] != none && !(known[vertex_of[i]] >= w[i]))
        known[vertex_of[i]] = w[i];
    handles.vertex_rigidity = internal::solid_vertex_weights(volume, std::move(known));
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

  internal::deform_tet_mesh<EnergyTag>(volume, free_vertices, control_vertices, control_targets, np, report, handles);

  // Nothing can fail from here on: the surface changes only once the deformation has succeeded.
  // An embedded vertex: a hard control goes to its target, a fixed one stays, a free one and a soft
  // control follow their tetrahedron.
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
    else if((in_roi[i] || soft_embedded[i]) && embedding_of[i])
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
/// Through the wrap, `cell_weight_map` gives each tetrahedral vertex the largest weight of the
/// surface vertices on it, and the wrap's and inside vertices that of the nearest one along the
/// solid's edges; a soft control that TetGen did not insert is a soft point of its tetrahedron; a
/// point handle must be on a face whose vertices TetGen inserted.
/// \return the wrap's and TetGen's reports, the iteration's, the number of unconstrained parts.
/// \throws Tetrahedralization_error as `wrap_and_tetrahedralize()`, Deformation_error if the volume
/// cannot be deformed, std::invalid_argument if `controls` and `targets` differ in length or two
/// controls at one position have different targets. `surface` is unchanged on any failure.
template <class EnergyTag = Default_volume_energy, class PolygonMesh, class VertexRange, class ControlRange,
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
