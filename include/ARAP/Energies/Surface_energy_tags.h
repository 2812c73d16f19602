// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_ENERGY_TAGS_H
#define ARAP_ENERGY_TAGS_H

/// \file Energies/Surface_energy_tags.h
/// \brief The surface energies: each tag declares its name, cells, smoothness and default weights.
///
/// `build_surface_energy()` has one overload of its cell builder per tag, so a tag it does not know
/// fails to compile. CGAL's `Deformation_algorithm_tag` maps to these tags in `cgal_energy_tags.h`.

#include <ARAP/Energies/Energy_list.h>

#include <CGAL/Weights/cotangent_weights.h>

namespace ARAP {

/// \brief Spokes: one rotation per vertex, fitted to its one-ring edges (Sorkine & Alexa 2007); CGAL's
/// ORIGINAL_ARAP.
struct Spokes_tag
{
  /// \brief The energy's name, as the command-line tool's `--energy` option spells it.
  /// \return `"spokes"`.
  static constexpr const char* name() { return "spokes"; }
  /// \brief One line for the tool's help.
  /// \return a description of the energy.
  static constexpr const char* summary() { return "one rotation per vertex, fitted to its one-ring edges"; }
  static constexpr Energy_family family = Energy_family::surface;   ///< a surface energy
  static constexpr Rotation_cells cells = Rotation_cells::vertices; ///< a rotation per vertex
  static constexpr bool smooth_rotations = false;                   ///< no smoothness term
  /// \brief The default halfedge weights: `CGAL::Weights::Cotangent_weight`, half the sum of the
  /// cotangents of the two angles opposite the halfedge's edge, each clamped below at 0 (one angle on
  /// a border edge), as CGAL's `ORIGINAL_ARAP`.
  /// \tparam TriangleMesh the mesh type.
  template <class TriangleMesh>
  using Default_weights = CGAL::Weights::Cotangent_weight<TriangleMesh>;
};

/// \brief Spokes and rims: one rotation per vertex, fitted to every edge of every incident triangle
/// (Chao et al. 2010); CGAL's SPOKES_AND_RIMS.
struct Spokes_and_rims_tag
{
  /// \brief The energy's name, as the command-line tool's `--energy` option spells it.
  /// \return `"spokes-and-rims"`.
  static constexpr const char* name() { return "spokes-and-rims"; }
  /// \brief One line for the tool's help.
  /// \return a description of the energy.
  static constexpr const char* summary()
  {
    return "one rotation per vertex, fitted to every edge of its triangles";
  }
  static constexpr Energy_family family = Energy_family::surface;   ///< a surface energy
  static constexpr Rotation_cells cells = Rotation_cells::vertices; ///< a rotation per vertex
  static constexpr bool smooth_rotations = false;                   ///< no smoothness term
  /// \brief The default halfedge weights: `CGAL::Weights::Single_cotangent_weight`, the cotangent of
  /// the angle opposite the halfedge in its own triangle, not clamped (negative at an obtuse angle),
  /// 0 for a border halfedge, as CGAL's `SPOKES_AND_RIMS`.
  /// \tparam TriangleMesh the mesh type.
  template <class TriangleMesh>
  using Default_weights = CGAL::Weights::Single_cotangent_weight<TriangleMesh>;
};

/// \brief Smooth rotations (Levi & Gotsman 2015): spokes plus `alpha * area * sum |R_i - R_j|^2` over
/// neighbouring cells, as CGAL's SRE_ARAP.
struct SR_ARAP_tag
{
  /// \brief The energy's name, as the command-line tool's `--energy` option spells it.
  /// \return `"sr-arap"`.
  static constexpr const char* name() { return "sr-arap"; }
  /// \brief One line for the tool's help.
  /// \return a description of the energy.
  static constexpr const char* summary() { return "spokes plus smoothness between neighbouring rotations"; }
  static constexpr Energy_family family = Energy_family::surface;   ///< a surface energy
  static constexpr Rotation_cells cells = Rotation_cells::vertices; ///< a rotation per vertex
  static constexpr bool smooth_rotations = true;                    ///< a smoothness term, weighted by alpha
  /// \brief The default halfedge weights: those of `Spokes_tag`, as CGAL's `SRE_ARAP`.
  /// \tparam TriangleMesh the mesh type.
  template <class TriangleMesh>
  using Default_weights = CGAL::Weights::Cotangent_weight<TriangleMesh>;
};

/// \brief Every surface energy, in the order the tool lists them.
typedef Energy_list<Spokes_tag, Spokes_and_rims_tag, SR_ARAP_tag> Surface_energies;

/// \brief The surface family's default energy: spokes and rims, as CGAL's `Surface_mesh_deformation`.
/// The default `EnergyTag` of `Surface_deformation_3` and `deform_surface()`, and the tool's and the
/// Python module's default `energy`.
typedef Spokes_and_rims_tag Default_surface_energy;

/// \brief The weights CGAL's `Surface_mesh_deformation` uses for an energy: `EnergyTag::Default_weights`.
///
/// `Surface_deformation_traits` takes its `Weight_calculator` from here.
/// \tparam TriangleMesh the mesh type.
/// \tparam EnergyTag a surface energy tag.
template <class TriangleMesh, class EnergyTag>
struct Default_weight_calculator
{
  /// the tag's default weights
  typedef typename EnergyTag::template Default_weights<TriangleMesh> type;
};

} // namespace ARAP

#endif // ARAP_ENERGY_TAGS_H
