// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_SURFACE_THROUGH_MESH_3_H
#define ARAP_DEFORM_SURFACE_THROUGH_MESH_3_H

/// \file deform_surface_through_mesh_3.h
/// \brief One call: a closed surface deformed as the boundary of an as-rigid-as-possible volume that
/// CGAL's Mesh_3 meshes; no TetGen (`ARAP::ARAP` is enough).

#include <ARAP/deform_surface_through_mesher.h>
#include <ARAP/mesh_3_tetrahedralize.h>

#include <CGAL/Named_function_parameters.h>

namespace ARAP {

/// \ingroup PkgARAPRef
/// \brief Deforms the closed triangle surface `surface` in place as the boundary of its inside, which
/// `mesh_3_tetrahedralize()` meshes: `deform_surface_through_volume()` with CGAL's Mesh_3 in place of
/// TetGen.
///
/// Everything but the mesher is `deform_surface_through_volume()`'s: roles, named parameters (the
/// mesher's are `ARAP::parameters::mesh_3_cell_size` and `mesh_3_facet_distance` instead of TetGen's),
/// report and guarantees. The surface's vertices are vertices of the tetrahedral mesh, so controls
/// land exactly on their targets and fixed vertices stay exactly in place, and both hold the solid.
///
/// \tparam EnergyTag `Tet_spokes_tag`, `Tet_spokes_and_rims_tag` (default), `Tet_elements_tag` or
/// `Tet_SR_ARAP_tag`.
/// \tparam TriangleMesh the surface's type, as `mesh_3_tetrahedralize()` takes it, e.g. `CGAL::Surface_mesh`.
/// \tparam VertexRange a range of vertex descriptors of `TriangleMesh`.
/// \tparam ControlRange a range of vertex descriptors of `TriangleMesh`.
/// \tparam PointRange a range of points with `p[0]`, `p[1]`, `p[2]` convertible by `CGAL::to_double`.
/// \tparam NamedParameters a sequence of named parameters (deduced).
/// \param surface the closed surface, deformed in place through its vertex point map.
/// \param roi the free surface vertices.
/// \param controls the control surface vertices.
/// \param targets the target of each control vertex, in the order of `controls`.
/// \param np the named parameters of `deform_surface_through_volume()` and of `mesh_3_tetrahedralize()`.
/// \returns the mesh's report (`meshing.mesher` is "cgal"), the time spent, the factorization, and the
/// rounds, convergence and energy trace of the iteration.
/// \throws Tetrahedralization_error as `mesh_3_tetrahedralize()`, Deformation_error if the volume
/// cannot be deformed, std::invalid_argument if `controls` and `targets` differ in length or a Mesh_3
/// parameter is negative. `surface` is unchanged on any failure.
template <class EnergyTag = Tet_spokes_and_rims_tag, class TriangleMesh, class VertexRange, class ControlRange,
          class PointRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Through_volume_report deform_surface_through_mesh_3(TriangleMesh& surface, const VertexRange& roi,
                                                    const ControlRange& controls, const PointRange& targets,
                                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  return deform_surface_through_mesher<EnergyTag>(surface, roi, controls, targets, Mesh_3_mesher(), np);
}

} // namespace ARAP

#endif // ARAP_DEFORM_SURFACE_THROUGH_MESH_3_H
