// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_SURFACE_H
#define ARAP_DEFORM_SURFACE_H

/// \file deform_surface.h
/// One call, one deformation: for a user who does not need the stateful `Surface_deformation_3`.

#include <ARAP/Surface_deformation_3.h>

#include <iterator>
#include <stdexcept>

namespace ARAP {

/// \ingroup PkgARAPRef
/// Deforms `tm` in place: the vertices of `roi` are free, those of `controls` go to `targets` (same
/// order and length), the vertices around the ROI stay fixed.
///
/// \tparam EnergyTag `Spokes_tag`, `Spokes_and_rims_tag` (default) or `SR_ARAP_tag`.
/// \param np the named parameters of the `Surface_deformation_3` constructor, plus
/// | name | type | default |
/// |---|---|---|
/// | `CGAL::parameters::number_of_iterations` | `unsigned` | 5 |
/// | `ARAP::parameters::tolerance` | `double` | 1e-4 |
/// \returns what the iteration did.
/// \throws Deformation_error if the input cannot be deformed (empty ROI, non-finite coordinates,
/// non-triangle or degenerate faces, a free region with no constraint, ...); `tm` is then unchanged.
template <class EnergyTag = Spokes_and_rims_tag, class TriangleMesh, class VertexRange, class ControlRange,
          class PointRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Run_report deform_surface(TriangleMesh& tm, const VertexRange& roi, const ControlRange& controls,
                          const PointRange& targets, const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::type Vpm;
  Surface_deformation_3<TriangleMesh, EnergyTag, Vpm> deformation(tm, np);
  if(std::distance(std::begin(controls), std::end(controls)) != std::distance(std::begin(targets), std::end(targets)))
    throw std::invalid_argument("deform_surface: controls and targets differ in length");
  deformation.insert_roi_vertices(std::begin(roi), std::end(roi));
  deformation.insert_control_vertices(std::begin(controls), std::end(controls));
  if(!deformation.preprocess())
    throw Deformation_error(deformation.last_report());
  auto t = std::begin(targets);
  for(auto c = std::begin(controls); c != std::end(controls); ++c, ++t)
    deformation.set_target_position(*c, *t);
  const unsigned iterations =
    CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::number_of_iterations), 5u);
  const double tolerance =
    CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::tolerance), 1e-4);
  if(!deformation.deform(iterations, tolerance))
    throw Deformation_error(deformation.last_report());
  return deformation.last_run();
}

} // namespace ARAP

#endif // ARAP_DEFORM_SURFACE_H
