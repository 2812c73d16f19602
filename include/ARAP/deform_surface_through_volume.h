// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_SURFACE_THROUGH_VOLUME_H
#define ARAP_DEFORM_SURFACE_THROUGH_VOLUME_H

/// \file deform_surface_through_volume.h
/// \brief A closed surface deformed as the boundary of an as-rigid-as-possible volume, in one call:
/// `deform_surface_through_mesher()` with any mesher, and its two shorthands,
/// `deform_surface_through_volume()` (TetGen: link `ARAP::TetGen_support`) and
/// `deform_surface_through_mesh_3()` (CGAL's Mesh_3: `ARAP::ARAP` is enough).

#include <ARAP/parameters.h>
#include <ARAP/Deformation_status.h>
#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_3.h>
#include <ARAP/Meshing/Tetrahedralization_error.h>
#include <ARAP/Meshing/mesh_3_tetrahedralize.h>
#ifdef ARAP_TETGEN_ENABLED
#include <ARAP/Meshing/tetrahedralize.h>
#endif
#include <ARAP/Volume_deformation_3.h>
#include <ARAP/Fronts/internal/Solid_handles.h>
#include <ARAP/Fronts/internal/Soft_handles.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <iterator>
#include <limits>
#include <optional>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace ARAP {

/// \brief What `deform_surface_through_volume()`, `deform_surface_through_mesh_3()` or
/// `deform_surface_through_mesher()` did: the tetrahedral mesh it made, the time it took, and the
/// iteration's outcome.
struct Through_volume_report
{
  Tetrahedralization_report meshing; ///< the tetrahedral mesh the mesher made: which mesher, its sizes, parameters and time
  double preprocess_seconds = 0;     ///< wall time building and factoring the volume's system
  double deform_seconds = 0;         ///< wall time in preprocessing and iterations
  std::string factorization;         ///< the sparse factorization the solver chose
  Weight_summary weights;            ///< the negative term weights of the volume energy, and how many were clamped
  /// the iteration: rounds, convergence, fallbacks, Newton rounds and the volume energy after each
  /// round (empty if `record_energy(false)`)
  Run_report run;
};

namespace internal {

// The volume part of deform_surface_through_volume() and deform_surface_through_wrap(): `volume`
// deformed with `free_vertices` free, `control_vertices` going to `targets` (same order), any other
// vertex fixed, with the rigidity, soft controls and soft points of `handles`; fills `report` but for
// `meshing`. \throws Deformation_error, `volume` then unchanged in the caller's eyes (it is the
// caller's own copy).
template <class EnergyTag, class Tet_mesh, class PointRange, class NamedParameters>
void deform_tet_mesh(Tet_mesh& volume, const std::vector<std::size_t>& free_vertices,
                     const std::vector<std::size_t>& control_vertices, const PointRange& targets,
                     const NamedParameters& np, Through_volume_report& report,
                     const Solid_handles& handles = Solid_handles())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename Tet_mesh::Point_3 Tet_point;
  typedef Volume_deformation_3<Tet_mesh, EnergyTag> Deformation;
  const auto start = std::chrono::steady_clock::now();
  // The named parameters go to the volume as they are, but for the point map, which is the
  // tetrahedral mesh's own, and the rigidity weights, which are the solid's cells' (the first match
  // in a pack wins).
  const auto volume_np = np.vertex_point_map(get(tet_vertex_point, volume));
  std::vector<double> cell_rigidity;
  std::optional<Deformation> made;
  if constexpr(has_parameter<NamedParameters, internal_np::cell_weight_map_t>())
  {
    if(EnergyTag::cells == Rotation_cells::tetrahedra)
    {
      // A tetrahedron is as stiff as its corners on average: ones stay ones to the bit.
      cell_rigidity.reserve(volume.number_of_cells());
      for(const auto& c : volume.cells())
        cell_rigidity.push_back(0.25 * (((handles.vertex_rigidity[c[0]] + handles.vertex_rigidity[c[1]]) +
                                         handles.vertex_rigidity[c[2]]) + handles.vertex_rigidity[c[3]]));
    }
    else
      cell_rigidity = handles.vertex_rigidity;
    made.emplace(volume, ARAP::parameters::cell_weight_map(CGAL::make_property_map(cell_rigidity), volume_np));
  }
  else
    made.emplace(volume, volume_np);
  Deformation& deformation = *made;
  for(std::size_t v : free_vertices)
    deformation.insert_roi_vertex(v);
  for(std::size_t k = 0; k < control_vertices.size(); ++k)
    if(handles.soft_controls.empty())
      deformation.insert_control_vertex(control_vertices[k]);
    else
      deformation.insert_soft_control_vertex(control_vertices[k], handles.soft_controls[k]);
  for(const Solid_handles::Point& p : handles.points)
  {
    const std::size_t k =
      p.vertex.empty()
        ? deformation.insert_soft_control_point(p.cell, {p.b[0], p.b[1], p.b[2], p.b[3]}, p.weight)
        : deformation.insert_soft_control_point({p.vertex[0], p.vertex[1], p.vertex[2]}, {p.b[0], p.b[1], p.b[2]},
                                                p.weight);
    deformation.set_soft_point_target(k, Tet_point(p.target.x(), p.target.y(), p.target.z()));
  }
  if(!deformation.preprocess())
    throw Deformation_error(deformation.last_report());
  report.preprocess_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.factorization = deformation.solver().factorization();
  report.weights = deformation.solver().weights();
  auto t = std::begin(targets);
  for(auto c = control_vertices.begin(); c != control_vertices.end(); ++c, ++t)
    deformation.set_target_position(*c, Tet_point(CGAL::to_double((*t)[0]), CGAL::to_double((*t)[1]), CGAL::to_double((*t)[2])));
  const unsigned iterations = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), cgal_deform_policy.iterations);
  const double tolerance = choose_parameter(get_parameter(np, internal_np::tolerance), cgal_deform_policy.tolerance);
  deformation.set_record_energy(choose_parameter(get_parameter(np, internal_np::record_energy), true));
  deformation.set_progress(choose_parameter(get_parameter(np, internal_np::progress), Progress_callback()));
  if(!deformation.deform(iterations, tolerance))
    throw Deformation_error(deformation.last_report());
  report.deform_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.run = deformation.last_run();
}
} // namespace internal

/// \ingroup PkgARAPRef
/// \brief The second half of `deform_surface_through_mesher()` (and so of
/// `deform_surface_through_volume()` and `deform_surface_through_mesh_3()`): deforms `surface` in
/// place through `volume`, the tetrahedral mesh a mesher made of its inside, for instance in another
/// process (the `arap_deform` tool meshes in a child process, which a crash of the mesher cannot take
/// down).
///
/// Given the mesh and the report of `mesher(surface, volume, np)`, the result is the same as
/// `deform_surface_through_mesher(surface, roi, controls, targets, mesher, np)`, bit for bit.
///
/// \tparam EnergyTag,TriangleMesh,VertexRange,ControlRange,PointRange,NamedParameters as for
/// `deform_surface_through_mesher()`.
/// \param surface the closed surface, deformed in place through its vertex point map.
/// \param volume the tetrahedral mesh of its inside: surface vertex `v` is tetrahedral vertex
/// `get(vertex_index_map, v)`, the others are interior vertices.
/// \param meshing the report of the mesher run that made `volume`.
/// \param roi the free surface vertices.
/// \param controls the control surface vertices.
/// \param targets the target of each control vertex, in the order of `controls`.
/// \param np the named parameters of `deform_surface_through_mesher()`; the mesher's are not read.
/// \returns as `deform_surface_through_mesher()`, with `meshing` as given.
/// \throws Deformation_error if the volume cannot be deformed, std::invalid_argument if `controls` and
/// `targets` differ in length or `volume` does not have the surface's vertices first
/// (`meshing.surface_vertices` is not `num_vertices(surface)`, or `volume` has fewer vertices).
/// `surface` is unchanged on any failure.
template <class EnergyTag = Default_volume_energy, class TriangleMesh, class VertexRange, class ControlRange,
          class PointRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Through_volume_report deform_surface_in_volume(TriangleMesh& surface,
                                               Tetrahedral_mesh_3<CGAL::Simple_cartesian<double>::Point_3> volume,
                                               const Tetrahedralization_report& meshing, const VertexRange& roi,
                                               const ControlRange& controls, const PointRange& targets,
                                               const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef CGAL::Simple_cartesian<double>::Point_3 Tet_point;

  if(std::distance(std::begin(controls), std::end(controls)) != std::distance(std::begin(targets), std::end(targets)))
    throw std::invalid_argument("deform_surface_in_volume: controls and targets differ in length");
  const std::size_t n = static_cast<std::size_t>(num_vertices(surface));
  if(meshing.surface_vertices != n || volume.number_of_vertices() < n)
    throw std::invalid_argument("deform_surface_in_volume: the tetrahedral mesh (" +
                                std::to_string(volume.number_of_vertices()) + " vertices, " +
                                std::to_string(meshing.surface_vertices) + " of a surface) is not of this surface (" +
                                std::to_string(n) + " vertices); pass what the mesher made of it");
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_property_map(CGAL::vertex_point, surface));
  const auto vim = CGAL::get_initialized_vertex_index_map(surface, np);
  typedef typename boost::property_traits<decltype(vpm)>::value_type Surface_point;

  Through_volume_report report;
  report.meshing = meshing;

  std::vector<std::size_t> free_vertices, control_vertices;
  for(auto v : roi)
    free_vertices.push_back(static_cast<std::size_t>(get(vim, v)));
  for(std::size_t i = meshing.surface_vertices; i < volume.number_of_vertices(); ++i)
    free_vertices.push_back(i);
  for(auto v : controls)
    control_vertices.push_back(static_cast<std::size_t>(get(vim, v)));

  // Surface vertex i is tetrahedral vertex i: its weight, its soft control and its faces' points are
  // the solid's as they are; the inside's vertices take their weights by the rule of
  // solid_vertex_weights().
  internal::Solid_handles handles;
  const char* function = "deform_surface_in_volume";
  handles.soft_controls = internal::soft_control_weights(np, control_vertices.size(), function);
  handles.points = internal::surface_points(surface, vim, np, function);
  if(std::vector<double> w = internal::surface_rigidity(surface, vim, np); !w.empty())
  {
    w.resize(volume.number_of_vertices(), std::numeric_limits<double>::quiet_NaN());
    handles.vertex_rigidity = internal::solid_vertex_weights(volume, std::move(w));
  }
  internal::deform_tet_mesh<EnergyTag>(volume, free_vertices, control_vertices, targets, np, report, handles);

  // Nothing can fail from here on: the surface changes only once the deformation has succeeded.
  auto write_back = [&](auto v) {
    const Tet_point& p = volume.point(static_cast<std::size_t>(get(vim, v)));
    put(vpm, v, Surface_point(p.x(), p.y(), p.z()));
  };
  for(auto v : roi)
    write_back(v);
  for(auto v : controls)
    write_back(v);
  return report;
}

/// \ingroup PkgARAPRef
/// \brief Deforms the closed triangle surface `surface` in place as the boundary of its inside, which
/// `mesher` tetrahedralizes: the common part of `deform_surface_through_volume()` (TetGen) and
/// `deform_surface_through_mesh_3()` (CGAL's Mesh_3), for a mesher of your own too.
///
/// `mesher(surface, volume, np)` fills `volume`, a `Tetrahedral_mesh_3` of `CGAL::Simple_cartesian<double>`
/// points, with surface vertex `v` as tetrahedral vertex `get(vertex_index_map, v)` at the surface's
/// position, the interior vertices after them, and returns a `Tetrahedralization_report`; it throws
/// `Tetrahedralization_error` when it cannot. `Tetgen_mesher` and `Mesh_3_mesher` are such meshers.
/// It is `mesher(surface, volume, np)`, then `deform_surface_in_volume()`.
/// `Volume_deformation_3` then deforms the volume, and the surface vertices take the positions of
/// their tetrahedral vertices: controls land exactly on their targets, fixed vertices stay exactly in
/// place, and both hold the solid.
///
/// Roles, with the conventions of `deform_surface()`: a surface vertex of `roi` is free, of
/// `controls` goes to its target of `targets` (same order and length), any other surface vertex keeps
/// its position (fixed if it shares a tetrahedron with the ROI, untouched otherwise: the same thing
/// for positions). Every interior vertex is free, whatever the surface vertices near it: there is no
/// surface-to-interior rule to guess, and an interior vertex in a region bounded by fixed surface
/// vertices stays in place anyway, since fitting its fixed neighbours is what costs no energy. The
/// price is that the whole volume is solved even for a small ROI.
///
/// Use it for a closed surface that should behave as a solid (it keeps its volume better than the
/// surface energies, see @ref volume "the volume page"); deform open surfaces with `deform_surface()`,
/// and any surface at all through its alpha wrap with `deform_surface_through_wrap()`.
///
/// \tparam EnergyTag `Tet_spokes_tag`, `Tet_spokes_and_rims_tag` (default), `Tet_elements_tag` or
/// `Tet_SR_ARAP_tag`.
/// \tparam TriangleMesh the surface's type, as the mesher takes it, e.g. `CGAL::Surface_mesh`.
/// \tparam VertexRange a range of vertex descriptors of `TriangleMesh`.
/// \tparam ControlRange a range of vertex descriptors of `TriangleMesh`.
/// \tparam PointRange a range of points with `p[0]`, `p[1]`, `p[2]` convertible by `CGAL::to_double`.
/// \tparam Mesher a callable as described above, e.g. `Tetgen_mesher` or `Mesh_3_mesher`.
/// \tparam NamedParameters a sequence of named parameters (deduced).
/// \param surface the closed surface, deformed in place through its vertex point map.
/// \param roi the free surface vertices.
/// \param controls the control surface vertices.
/// \param targets the target of each control vertex, in the order of `controls`.
/// \param mesher the mesher of the inside.
/// \param np optional named parameters, passed on whole to the mesher too:
/// | name | type | default | meaning |
/// |---|---|---|---|
/// | `CGAL::parameters::vertex_point_map` | read-write property map vertex -> point (a point type constructible from three doubles) | `get(CGAL::vertex_point, surface)` | the surface's positions, read by the mesher and written back |
/// | `CGAL::parameters::vertex_index_map` | readable map vertex -> `std::size_t` in `[0, num_vertices(surface))` | the mesh's, initialized if needed | surface vertex `v` is tetrahedral vertex `get(vertex_index_map, v)` |
/// | the mesher's own | | as the mesher | passed on to it: TetGen's (`radius_edge_ratio`, `maximum_volume`, `preserve_surface`, `tetgen_quiet`, `tetgen_switches`, as `tetrahedralize()`) or Mesh_3's (`mesh_3_cell_size`, `mesh_3_facet_distance`, as `mesh_3_tetrahedralize()`) |
/// | `CGAL::parameters::number_of_iterations` | `unsigned` | 5 | the maximum number of local-global rounds |
/// | `ARAP::parameters::tolerance` | `double` | 1e-4 | stop when the relative energy change is below it; 0: run every round |
/// | `ARAP::parameters::sr_alpha` | `double` | 0.02 | weight of the rotation smoothness term (`Tet_SR_ARAP_tag` only) |
/// | `ARAP::parameters::threads` | `unsigned` | 0 (every core) | threads of the local step; the result does not depend on it |
/// | `ARAP::parameters::smooth_rotation_update` | `Smooth_rotation_update` | `jacobi` | tet SR-ARAP's update order |
/// | `ARAP::parameters::acceleration` | `Acceleration` | `none` | plain, Anderson-accelerated, L-BFGS or Newton iteration |
/// | `ARAP::parameters::negative_weights` | `Negative_weights` | `keep` | keep or clamp negative term weights (obtuse dihedral angles) |
/// | `ARAP::parameters::cell_weight_map` | readable map vertex -> `double` | 1 everywhere (nothing scaled) | the rigidity weight of each surface vertex: the solid's vertex cells at the surface take it, an inside vertex takes that of the surface vertex nearest to it along the solid's edges, a tetrahedron (`Tet_elements_tag`) the mean of its four vertices' (@ref rigidity_and_handles) |
/// | `ARAP::parameters::soft_controls` | `std::vector<double>` | empty: hard controls | one weight per control vertex, making its vertex of the solid a soft control vertex (`insert_soft_control_vertex()`) |
/// | `ARAP::parameters::point_handles` | a range of `IO::Point_handle` | none | soft control points on triangle faces of the surface (faces by `face_index_map`), which are points of the solid (`Volume_deformation_3::insert_soft_control_point()` on the face's three vertices) |
/// | `ARAP::parameters::record_energy` | `bool` | true | fill `Through_volume_report::energy_trace` (about a local step per round) |
/// | `ARAP::parameters::progress` | `Progress_callback` | none | called after every round |
/// \returns the mesher's report, the time spent, the factorization, and the rounds, convergence and
/// energy trace of the iteration.
/// \throws Tetrahedralization_error from the mesher, Deformation_error if the volume cannot be
/// deformed (a negative or non-finite rigidity weight too), std::invalid_argument if `controls` and
/// `targets` differ in length, `soft_controls` does not give one positive finite weight per control,
/// or a point handle is not on a triangle face or not as `IO::Point_handle` says. `surface` is unchanged
/// on any failure.
template <class EnergyTag = Default_volume_energy, class TriangleMesh, class VertexRange, class ControlRange,
          class PointRange, class Mesher, class NamedParameters = CGAL::parameters::Default_named_parameters>
Through_volume_report deform_surface_through_mesher(TriangleMesh& surface, const VertexRange& roi,
                                                    const ControlRange& controls, const PointRange& targets,
                                                    const Mesher& mesher,
                                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  if(std::distance(std::begin(controls), std::end(controls)) != std::distance(std::begin(targets), std::end(targets)))
    throw std::invalid_argument("deform_surface_through_mesher: controls and targets differ in length");
  Tetrahedral_mesh_3<CGAL::Simple_cartesian<double>::Point_3> volume;
  const Tetrahedralization_report meshing = mesher(surface, volume, np);
  return deform_surface_in_volume<EnergyTag>(surface, std::move(volume), meshing, roi, controls, targets, np);
}

/// \ingroup PkgARAPRef
/// \brief `deform_surface_through_mesher()` with TetGen (`Tetgen_mesher`, `tetrahedralize()`): the
/// surface's vertices are tetrahedral vertices and TetGen adds nothing on the surface by default.
///
/// Needs TetGen, which is AGPL: link `ARAP::TetGen_support` (see @ref volume "the volume page",
/// section The mesher, for what each mesher means for a program's licence).
/// \tparam EnergyTag,TriangleMesh,VertexRange,ControlRange,PointRange,NamedParameters as for
/// `deform_surface_through_mesher()`.
/// \param surface,roi,controls,targets as for `deform_surface_through_mesher()`.
/// \param np its named parameters, with TetGen's switches (`radius_edge_ratio`, `maximum_volume`,
/// `preserve_surface`, `tetgen_quiet`, `tetgen_switches`).
/// \returns and \throws as `deform_surface_through_mesher()`; `Tetrahedralization_error` as
/// `tetrahedralize()` (open, self-intersecting, non-triangle surface, ...).
template <class EnergyTag = Default_volume_energy, class TriangleMesh, class VertexRange, class ControlRange,
          class PointRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Through_volume_report deform_surface_through_volume(TriangleMesh& surface, const VertexRange& roi,
                                                    const ControlRange& controls, const PointRange& targets,
                                                    const NamedParameters& np = CGAL::parameters::default_values())
{
#ifdef ARAP_TETGEN_ENABLED
  return deform_surface_through_mesher<EnergyTag>(surface, roi, controls, targets, Tetgen_mesher(), np);
#else
  static_assert(sizeof(EnergyTag) == 0,
                "deform_surface_through_volume() needs TetGen: link the target with ARAP::TetGen_support "
                "(which defines ARAP_TETGEN_ENABLED), or call deform_surface_through_mesh_3() (CGAL's Mesh_3)");
  return {};
#endif
}

/// \ingroup PkgARAPRef
/// \brief `deform_surface_through_mesher()` with CGAL's Mesh_3 (`Mesh_3_mesher`,
/// `mesh_3_tetrahedralize()`): no TetGen. The surface's vertices are vertices of the tetrahedral mesh,
/// so controls land exactly on their targets and fixed vertices stay exactly in place.
///
/// \tparam EnergyTag,TriangleMesh,VertexRange,ControlRange,PointRange,NamedParameters as for
/// `deform_surface_through_mesher()`.
/// \param surface,roi,controls,targets as for `deform_surface_through_mesher()`.
/// \param np its named parameters, with Mesh_3's (`mesh_3_cell_size`, `mesh_3_facet_distance`).
/// \returns as `deform_surface_through_mesher()` (`meshing.mesher` is "cgal").
/// \throws as `deform_surface_through_mesher()`; `Tetrahedralization_error` as
/// `mesh_3_tetrahedralize()`, std::invalid_argument if a Mesh_3 parameter is negative.
template <class EnergyTag = Default_volume_energy, class TriangleMesh, class VertexRange, class ControlRange,
          class PointRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Through_volume_report deform_surface_through_mesh_3(TriangleMesh& surface, const VertexRange& roi,
                                                    const ControlRange& controls, const PointRange& targets,
                                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  return deform_surface_through_mesher<EnergyTag>(surface, roi, controls, targets, Mesh_3_mesher(), np);
}

} // namespace ARAP

#endif // ARAP_DEFORM_SURFACE_THROUGH_VOLUME_H
