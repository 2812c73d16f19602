// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_EDGE_WEIGHTS_H
#define ARAP_EDGE_WEIGHTS_H

/// \file Energies/Edge_weights.h
/// \brief Which weights the surface energies use (cotangent, intrinsic Delaunay, uniform) and their
/// names; the named parameter that chooses them, `ARAP::parameters::weights`, is in parameters.h.

#include <ARAP/Solver/Option_names.h>


namespace ARAP {

/// \brief The weights of the surface energies (`Spokes_tag`, `Spokes_and_rims_tag`, `SR_ARAP_tag`),
/// chosen at run time with `ARAP::parameters::weights` (@ref robustness).
enum class Edge_weights
{
  /// the energy's default weight calculator, `EnergyTag::Default_weights` (CGAL's cotangent
  /// weights): the default, CGAL-equal
  cotangent,
  /// the cotangent weights of the intrinsic Delaunay triangulation of the mesh (Bobenko and
  /// Springborn 2007): the mesh's edges flipped on their lengths until Delaunay, the mesh itself never
  /// changed; the spokes' weights are non-negative on every mesh, and equal to the cotangent weights
  /// where the mesh is already Delaunay
  intrinsic_delaunay,
  /// every halfedge weighs 1 (`Uniform_weight`), whatever the geometry
  uniform
};

/// \brief The names of the `Edge_weights` values, as the tool's `--weights` spells them:
/// `cotangent`, `intrinsic-delaunay`, `uniform`.
/// \return the table.
inline const Option_names<Edge_weights>& edge_weights_names()
{
  static const Option_names<Edge_weights> names = {{"cotangent", Edge_weights::cotangent},
                                                   {"intrinsic-delaunay", Edge_weights::intrinsic_delaunay},
                                                   {"uniform", Edge_weights::uniform}};
  return names;
}

} // namespace ARAP

#endif // ARAP_EDGE_WEIGHTS_H
