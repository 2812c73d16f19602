// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_SURFACE_THROUGH_VOLUME_H
#define ARAP_DEFORM_SURFACE_THROUGH_VOLUME_H

/// \file deform_surface_through_volume.h
/// \brief One call: a closed surface deformed as the boundary of an as-rigid-as-possible volume. Needs
/// TetGen (link `ARAP::TetGen_support`).

#include <ARAP/deform_surface_through_mesher.h>
#include <ARAP/tetrahedralize.h>

#include <CGAL/Named_function_parameters.h>

namespace ARAP {

/// \ingroup PkgARAPRef
/// \brief Deforms the closed triangle surface `surface` in place as the boundary of its inside.
///
/// TetGen tetrahedralizes the inside (surface vertices are tetrahedral vertices, nothing is added on
/// the surface by default), `Volume_deformation_3` deforms the volume, the surface vertices take the
/// positions of their tetrahedral vertices.
/// It is `deform_surface_through_mesher()` with `Tetgen_mesher`; `deform_surface_through_mesh_3()`
/// does the same with CGAL's Mesh_3, without TetGen (see @ref volume "the volume page", section The
/// mesher, for what each means for a program's licence).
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
/// surface energies, see @ref volume "the volume page"); deform open surfaces with `deform_surface()`.
///
/// \tparam EnergyTag `Tet_spokes_tag`, `Tet_spokes_and_rims_tag` (default), `Tet_elements_tag` or
/// `Tet_SR_ARAP_tag`.
/// \tparam TriangleMesh the surface's type, as `tetrahedralize()` takes it: a model of CGAL's
/// `FaceListGraph` with triangle faces, e.g. `CGAL::Surface_mesh`.
/// \tparam VertexRange a range of vertex descriptors of `TriangleMesh`.
/// \tparam ControlRange a range of vertex descriptors of `TriangleMesh`.
/// \tparam PointRange a range of points with `p[0]`, `p[1]`, `p[2]` convertible by `CGAL::to_double`.
/// \tparam NamedParameters a sequence of named parameters (deduced).
/// \param surface the closed surface, deformed in place through its vertex point map.
/// \param roi the free surface vertices.
/// \param controls the control surface vertices.
/// \param targets the target of each control vertex, in the order of `controls`.
/// \param np optional named parameters:
/// | name | type | default | meaning |
/// |---|---|---|---|
/// | `CGAL::parameters::vertex_point_map` | read-write property map vertex -> point (a point type constructible from three doubles) | `get(CGAL::vertex_point, surface)` | the surface's positions, read by TetGen and written back |
/// | `CGAL::parameters::vertex_index_map` | readable map vertex -> `std::size_t` in `[0, num_vertices(surface))` | the mesh's, initialized if needed | surface vertex `v` is tetrahedral vertex `get(vertex_index_map, v)` |
/// | `ARAP::parameters::radius_edge_ratio`, `maximum_volume`, `preserve_surface`, `tetgen_quiet`, `tetgen_switches` | | as `tetrahedralize()` | the TetGen switches |
/// | `CGAL::parameters::number_of_iterations` | `unsigned` | 5 | the maximum number of local-global rounds |
/// | `ARAP::parameters::tolerance` | `double` | 1e-4 | stop when the relative energy change is below it; 0: run every round |
/// | `ARAP::parameters::sr_alpha` | `double` | 0.02 | weight of the rotation smoothness term (`Tet_SR_ARAP_tag` only) |
/// | `ARAP::parameters::threads` | `unsigned` | 0 (every core) | threads of the local step; the result does not depend on it |
/// | `ARAP::parameters::smooth_rotation_update` | `Smooth_rotation_update` | `jacobi` | tet SR-ARAP's update order |
/// | `ARAP::parameters::acceleration` | `Acceleration` | `none` | plain, Anderson-accelerated, L-BFGS or Newton iteration |
/// | `ARAP::parameters::negative_weights` | `Negative_weights` | `keep` | keep or clamp negative term weights (obtuse dihedral angles) |
/// | `ARAP::parameters::record_energy` | `bool` | true | fill `Through_volume_report::energy_trace` (about a local step per round) |
/// | `ARAP::parameters::progress` | `Progress_callback` | none | called after every round |
///
/// \returns the sizes of the tetrahedral mesh, the TetGen switches, the time spent, the factorization,
/// and the rounds, convergence and energy trace of the iteration.
/// \throws Tetrahedralization_error if the surface cannot be tetrahedralized (open, self-intersecting,
/// non-triangle, ...), Deformation_error if the volume cannot be deformed, std::invalid_argument if
/// `controls` and `targets` differ in length. `surface` is unchanged on any failure.
template <class EnergyTag = Tet_spokes_and_rims_tag, class TriangleMesh, class VertexRange, class ControlRange,
          class PointRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Through_volume_report deform_surface_through_volume(TriangleMesh& surface, const VertexRange& roi,
                                                    const ControlRange& controls, const PointRange& targets,
                                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  return deform_surface_through_mesher<EnergyTag>(surface, roi, controls, targets, Tetgen_mesher(), np);
}

} // namespace ARAP

#endif // ARAP_DEFORM_SURFACE_THROUGH_VOLUME_H
