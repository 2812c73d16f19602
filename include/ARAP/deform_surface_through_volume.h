// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_SURFACE_THROUGH_VOLUME_H
#define ARAP_DEFORM_SURFACE_THROUGH_VOLUME_H

/// \file deform_surface_through_volume.h
/// One call: a closed surface deformed as the boundary of an as-rigid-as-possible volume. Needs
/// TetGen (link `ARAP::TetGen_support`).

#include <ARAP/parameters.h>
#include <ARAP/Deformation_status.h>
#include <ARAP/Tetrahedral_mesh_3.h>
#include <ARAP/Volume_deformation_3.h>
#include <ARAP/tetrahedralize.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <chrono>
#include <cstddef>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace ARAP {

namespace internal_np {
enum progress_t { progress };
enum record_energy_t { record_energy };
} // namespace internal_np

/// Called after every local-global round with its number and the energy after it (NaN when the
/// energy was not computed), as `Volume_deformation_3::set_progress()`.
typedef std::function<void(unsigned iteration, double energy)> Progress_callback;

namespace parameters {


/// Progress of `deform_surface_through_volume()`: called after every round (none by default).
ARAP_NAMED_PARAMETER(progress, Progress_callback)
/// Whether `deform_surface_through_volume()` evaluates the energy after every round for
/// `Through_volume_report::energy_trace` (default true; costs about a local step per round).
ARAP_NAMED_PARAMETER(record_energy, bool)


} // namespace parameters

/// What `deform_surface_through_volume()` did.
struct Through_volume_report
{
  std::size_t tet_vertices = 0;     ///< vertices of the tetrahedral mesh, surface ones first
  std::size_t tets = 0;             ///< its tetrahedra
  std::string tetgen_switches;      ///< the switches TetGen ran with
  double tetgen_seconds = 0;        ///< wall time in TetGen
  double deform_seconds = 0;        ///< wall time in preprocessing and iterations
  double preprocess_seconds = 0;    ///< the part of `deform_seconds` spent building and factoring
  std::string factorization;        ///< the sparse factorization the solver chose
  unsigned iterations = 0;          ///< local-global rounds run
  bool converged = false;           ///< the relative-energy stopping rule was met
  unsigned fallbacks = 0;           ///< Anderson rounds that fell back to the plain step (`Run_report::fallbacks`)
  std::vector<double> energy_trace; ///< volume energy after each round (empty if `record_energy(false)`)
};

/// \ingroup PkgARAPRef
/// Deforms the closed triangle surface `surface` in place as the boundary of its inside: TetGen
/// tetrahedralizes the inside (surface vertices are tetrahedral vertices, nothing is added on the
/// surface by default), `Volume_deformation_3` deforms the volume, the surface vertices take the
/// positions of their tetrahedral vertices.
///
/// Roles, with the conventions of `deform_surface()`: a surface vertex of `roi` is free, of
/// `controls` goes to its target of `targets` (same order and length), any other surface vertex keeps
/// its position (fixed if it shares a tetrahedron with the ROI, untouched otherwise: the same thing
/// for positions). Every interior vertex is free, whatever the surface vertices near it: there is no
/// surface-to-interior rule to guess, and an interior vertex in a region bounded by fixed surface
/// vertices stays in place anyway, since fitting its fixed neighbours is what costs no energy. The
/// price is that the whole volume is solved even for a small ROI.
///
/// \tparam EnergyTag `Tet_spokes_tag`, `Tet_spokes_and_rims_tag` (default), `Tet_elements_tag` or
/// `Tet_SR_ARAP_tag`.
/// \param np the surface's `CGAL::parameters::vertex_point_map` and `vertex_index_map`, the TetGen
/// parameters of `tetrahedralize()`, and
/// | name | type | default |
/// |---|---|---|
/// | `CGAL::parameters::number_of_iterations` | `unsigned` | 5 |
/// | `ARAP::parameters::tolerance` | `double` | 1e-4 |
/// | `ARAP::parameters::sr_alpha` | `double` | 0.02 |
/// | `ARAP::parameters::threads` | `unsigned` | 0 (every core) |
/// | `ARAP::parameters::smooth_rotation_update` | `Smooth_rotation_update` | `jacobi` |
/// | `ARAP::parameters::acceleration` | `Acceleration` | `none` |
/// | `ARAP::parameters::record_energy` | `bool` | true |
/// | `ARAP::parameters::progress` | `Progress_callback` | none |
/// \throws Tetrahedralization_error if the surface cannot be tetrahedralized (open, self-intersecting,
/// non-triangle, ...), Deformation_error if the volume cannot be deformed, std::invalid_argument if
/// `controls` and `targets` differ in length. `surface` is unchanged on any failure.
template <class EnergyTag = Tet_spokes_and_rims_tag, class TriangleMesh, class VertexRange, class ControlRange,
          class PointRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Through_volume_report deform_surface_through_volume(TriangleMesh& surface, const VertexRange& roi,
                                                    const ControlRange& controls, const PointRange& targets,
                                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef CGAL::Simple_cartesian<double>::Point_3 Tet_point;
  typedef Tetrahedral_mesh_3<Tet_point> Tet_mesh;

  if(std::distance(std::begin(controls), std::end(controls)) != std::distance(std::begin(targets), std::end(targets)))
    throw std::invalid_argument("deform_surface_through_volume: controls and targets differ in length");
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_property_map(CGAL::vertex_point, surface));
  const auto vim = CGAL::get_initialized_vertex_index_map(surface, np);
  typedef typename boost::property_traits<decltype(vpm)>::value_type Surface_point;

  Tet_mesh volume;
  const Tetrahedralization_report meshing = tetrahedralize(surface, volume, np);

  Through_volume_report report;
  report.tet_vertices = meshing.vertices;
  report.tets = meshing.cells;
  report.tetgen_switches = meshing.switches;
  report.tetgen_seconds = meshing.seconds;

  const auto start = std::chrono::steady_clock::now();
  Volume_deformation_3<Tet_mesh, EnergyTag> deformation(
    volume,
    parameters::threads(
      choose_parameter(get_parameter(np, internal_np::threads), 0u),
      parameters::sr_alpha(
        choose_parameter(get_parameter(np, internal_np::sr_alpha), 0.02),
        parameters::smooth_rotation_update(
          choose_parameter(get_parameter(np, internal_np::smooth_rotation_update), Smooth_rotation_update::jacobi),
          parameters::acceleration(choose_parameter(get_parameter(np, internal_np::acceleration), Acceleration::none))))));
  for(auto v : roi)
    deformation.insert_roi_vertex(static_cast<std::size_t>(get(vim, v)));
  for(std::size_t i = meshing.surface_vertices; i < volume.number_of_vertices(); ++i)
    deformation.insert_roi_vertex(i);
  for(auto v : controls)
    deformation.insert_control_vertex(static_cast<std::size_t>(get(vim, v)));
  if(!deformation.preprocess())
    throw Deformation_error(deformation.last_report());
  report.preprocess_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.factorization = deformation.solver().factorization();
  auto t = std::begin(targets);
  for(auto c = std::begin(controls); c != std::end(controls); ++c, ++t)
    deformation.set_target_position(static_cast<std::size_t>(get(vim, *c)),
                                    Tet_point(CGAL::to_double((*t)[0]), CGAL::to_double((*t)[1]), CGAL::to_double((*t)[2])));
  const unsigned iterations = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 5u);
  const double tolerance = choose_parameter(get_parameter(np, internal_np::tolerance), 1e-4);
  deformation.set_record_energy(choose_parameter(get_parameter(np, internal_np::record_energy), true));
  deformation.set_progress(choose_parameter(get_parameter(np, internal_np::progress), Progress_callback()));
  if(!deformation.deform(iterations, tolerance))
    throw Deformation_error(deformation.last_report());
  report.deform_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.iterations = deformation.last_run().iterations;
  report.converged = deformation.last_run().converged;
  report.fallbacks = deformation.last_run().fallbacks;
  report.energy_trace = deformation.last_run().energy_trace;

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

} // namespace ARAP

#endif // ARAP_DEFORM_SURFACE_THROUGH_VOLUME_H
