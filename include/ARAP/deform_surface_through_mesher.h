// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_SURFACE_THROUGH_MESHER_H
#define ARAP_DEFORM_SURFACE_THROUGH_MESHER_H

/// \file deform_surface_through_mesher.h
/// \brief A closed surface deformed as the boundary of an as-rigid-as-possible volume, meshed by a
/// mesher given as an argument: what the TetGen path (`deform_surface_through_volume()`) and the Mesh_3
/// path (`deform_surface_through_mesh_3()`) share. Includes neither mesher.

#include <ARAP/parameters.h>
#include <ARAP/Deformation_status.h>
#include <ARAP/Tetrahedral_mesh_3.h>
#include <ARAP/Tetrahedralization_error.h>
#include <ARAP/Volume_deformation_3.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <chrono>
#include <cstddef>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ARAP {

namespace internal_np {
enum progress_t { progress };
enum record_energy_t { record_energy };
} // namespace internal_np

/// \brief Called after every local-global round with its number (from 1) and the energy after it, as
/// the function given to `Volume_deformation_3::set_progress()`; the type of `ARAP::parameters::progress`.
typedef std::function<void(unsigned iteration, double energy)> Progress_callback;

namespace parameters {


/// \brief The progress callback of `deform_surface_through_volume()` and its siblings (none by default).
///
/// It is called after every round with its number and the energy after it, e.g. to show progress on a
/// long deformation. A callback makes every round evaluate the energy (about the cost of a local step).
/// \param v the callback.
/// \return a named-parameter pack holding `v`.
ARAP_NAMED_PARAMETER(progress, Progress_callback)
/// \brief Whether `deform_surface_through_volume()` and its siblings record the energy after every round (default true).
///
/// The energies go to `Through_volume_report::energy_trace`; evaluating them costs about a local step
/// per round.
/// \param v false to skip the trace and its cost.
/// \return a named-parameter pack holding `v`.
ARAP_NAMED_PARAMETER(record_energy, bool)

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<Progress_callback, internal_np::progress_t, CGAL::Named_function_parameters<T, Tag, Base> > progress(Progress_callback v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `progress` to the named-parameter pack `np`: `progress(v, np)` is `np` plus `progress(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v the callback; see the single-argument overload.
/// \param np the parameters `progress` is added to.
/// \return the pack of `np`'s parameters and `progress`.

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<bool, internal_np::record_energy_t, CGAL::Named_function_parameters<T, Tag, Base> > record_energy(bool v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `record_energy` to the named-parameter pack `np`: `record_energy(v, np)` is `np` plus
/// `record_energy(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v whether to record the energy; see the single-argument overload.
/// \param np the parameters `record_energy` is added to.
/// \return the pack of `np`'s parameters and `record_energy`.


} // namespace parameters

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
// vertex fixed; fills `report` but for `meshing`. \throws Deformation_error, `volume` then unchanged
// in the caller's eyes (it is the caller's own copy).
template <class EnergyTag, class Tet_mesh, class PointRange, class NamedParameters>
void deform_tet_mesh(Tet_mesh& volume, const std::vector<std::size_t>& free_vertices,
                     const std::vector<std::size_t>& control_vertices, const PointRange& targets,
                     const NamedParameters& np, Through_volume_report& report)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename Tet_mesh::Point_3 Tet_point;
  const auto start = std::chrono::steady_clock::now();
  // The named parameters go to the volume as they are, but for the point map, which is the
  // tetrahedral mesh's own (the first match in a pack wins).
  Volume_deformation_3<Tet_mesh, EnergyTag> deformation(volume, np.vertex_point_map(get(tet_vertex_point, volume)));
  for(std::size_t v : free_vertices)
    deformation.insert_roi_vertex(v);
  for(std::size_t v : control_vertices)
    deformation.insert_control_vertex(v);
  if(!deformation.preprocess())
    throw Deformation_error(deformation.last_report());
  report.preprocess_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.factorization = deformation.solver().factorization();
  report.weights = deformation.solver().weights();
  auto t = std::begin(targets);
  for(auto c = control_vertices.begin(); c != control_vertices.end(); ++c, ++t)
    deformation.set_target_position(*c, Tet_point(CGAL::to_double((*t)[0]), CGAL::to_double((*t)[1]), CGAL::to_double((*t)[2])));
  const unsigned iterations = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 5u);
  const double tolerance = choose_parameter(get_parameter(np, internal_np::tolerance), 1e-4);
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
/// \param np the named parameters of `deform_surface_through_volume()`; the mesher's are not read.
/// \returns as `deform_surface_through_mesher()`, with `meshing` as given.
/// \throws Deformation_error if the volume cannot be deformed, std::invalid_argument if `controls` and
/// `targets` differ in length or `volume` does not have the surface's vertices first
/// (`meshing.surface_vertices` is not `num_vertices(surface)`, or `volume` has fewer vertices).
/// `surface` is unchanged on any failure.
template <class EnergyTag = Tet_spokes_and_rims_tag, class TriangleMesh, class VertexRange, class ControlRange,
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
  internal::deform_tet_mesh<EnergyTag>(volume, free_vertices, control_vertices, targets, np, report);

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
/// for positions). Every interior vertex is free (see `deform_surface_through_volume()`).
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
/// \param np the named parameters of `deform_surface_through_volume()` (but the TetGen ones, which
/// are the mesher's business: `np` is passed on to it whole).
/// \returns the mesher's report, the time spent, the factorization, and the rounds, convergence and
/// energy trace of the iteration.
/// \throws Tetrahedralization_error from the mesher, Deformation_error if the volume cannot be
/// deformed, std::invalid_argument if `controls` and `targets` differ in length. `surface` is
/// unchanged on any failure.
template <class EnergyTag = Tet_spokes_and_rims_tag, class TriangleMesh, class VertexRange, class ControlRange,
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

} // namespace ARAP

#endif // ARAP_DEFORM_SURFACE_THROUGH_MESHER_H
