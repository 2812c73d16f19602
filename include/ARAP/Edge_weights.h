// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_EDGE_WEIGHTS_H
#define ARAP_EDGE_WEIGHTS_H

/// \file Edge_weights.h
/// \brief Which weights the surface energies use (cotangent, intrinsic Delaunay, uniform), their
/// names and the named parameter that chooses them.

#include <ARAP/option_names.h>
#include <ARAP/parameters.h>

#include <CGAL/Named_function_parameters.h>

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

namespace internal_np {
enum weights_t { weights };
} // namespace internal_np

namespace parameters {

/// \brief The weights of a surface energy: cotangent (the default), intrinsic Delaunay or uniform.
///
/// Read by the constructor of `Surface_deformation_3`; anything but `Edge_weights::cotangent` needs
/// the energy's default weight calculator.
/// \param v the weights.
/// \return a named-parameter pack holding `v`, to pass as is or to extend with CGAL's member
/// functions or another named parameter.
ARAP_NAMED_PARAMETER(weights, Edge_weights)

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<Edge_weights, internal_np::weights_t, CGAL::Named_function_parameters<T, Tag, Base> > weights(Edge_weights v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `weights` to the named-parameter pack `np`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v the weights; see the single-argument overload.
/// \param np the parameters `weights` is added to.
/// \return the pack of `np`'s parameters and `weights`.

} // namespace parameters

} // namespace ARAP

#endif // ARAP_EDGE_WEIGHTS_H
