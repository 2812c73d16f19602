// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_VOLUME_ENERGY_TAGS_H
#define ARAP_VOLUME_ENERGY_TAGS_H

/// \file Energies/Volume_energy_tags.h
/// \brief The energies of `Volume_deformation_3`: each tag declares its name, cells and smoothness.
/// Formulas: @ref volume "the volume page"; every weight is the tetrahedral cotangent weight of
/// `Volume_energy_builders.h`, which has one cell builder per tag.

#include <ARAP/Energies/Energy_list.h>

namespace ARAP {

/// \brief One rotation per vertex, fitted to the edges at the vertex, each weighted by the tetrahedral
/// cotangent weight summed over the tetrahedra around the edge.
struct Tet_spokes_tag
{
  /// \brief The energy's name, as the command-line tool's `--energy` option spells it.
  /// \return `"tet-spokes"`.
  static constexpr const char* name() { return "tet-spokes"; }
  /// \brief One line for the tool's help.
  /// \return a description of the energy.
  static constexpr const char* summary() { return "one rotation per vertex, fitted to the edges at it"; }
  static constexpr Energy_family family = Energy_family::volume;    ///< a volume energy
  static constexpr Rotation_cells cells = Rotation_cells::vertices; ///< a rotation per vertex
  static constexpr bool smooth_rotations = false;                   ///< no smoothness term
};

/// \brief One rotation per vertex, fitted to every edge of every tetrahedron around the vertex, each with
/// that tetrahedron's cotangent weight (Chao et al. 2010 in volume).
struct Tet_spokes_and_rims_tag
{
  /// \brief The energy's name, as the command-line tool's `--energy` option spells it.
  /// \return `"tet-spokes-and-rims"`.
  static constexpr const char* name() { return "tet-spokes-and-rims"; }
  /// \brief One line for the tool's help.
  /// \return a description of the energy.
  static constexpr const char* summary()
  {
    return "one rotation per vertex, fitted to every edge of its tetrahedra";
  }
  static constexpr Energy_family family = Energy_family::volume;    ///< a volume energy
  static constexpr Rotation_cells cells = Rotation_cells::vertices; ///< a rotation per vertex
  static constexpr bool smooth_rotations = false;                   ///< no smoothness term
};

/// One rotation per tetrahedron, fitted to its six edges with its cotangent weights.
struct Tet_elements_tag
{
  /// \brief The energy's name, as the command-line tool's `--energy` option spells it.
  /// \return `"tet-elements"`.
  static constexpr const char* name() { return "tet-elements"; }
  /// \brief One line for the tool's help.
  /// \return a description of the energy.
  static constexpr const char* summary() { return "one rotation per tetrahedron, fitted to its six edges"; }
  static constexpr Energy_family family = Energy_family::volume;      ///< a volume energy
  static constexpr Rotation_cells cells = Rotation_cells::tetrahedra; ///< a rotation per tetrahedron
  static constexpr bool smooth_rotations = false;                     ///< no smoothness term
};

/// \brief Tet spokes and rims plus rotation smoothness between neighbouring vertex cells, weight
/// `alpha * V / degree` with V the total rest volume.
///
/// Not a published energy: the volume analogue of
/// Levi & Gotsman's SR-ARAP defined by this package.
struct Tet_SR_ARAP_tag
{
  /// \brief The energy's name, as the command-line tool's `--energy` option spells it.
  /// \return `"tet-sr-arap"`.
  static constexpr const char* name() { return "tet-sr-arap"; }
  /// \brief One line for the tool's help.
  /// \return a description of the energy.
  static constexpr const char* summary()
  {
    return "tet-spokes-and-rims plus smoothness between neighbouring rotations";
  }
  static constexpr Energy_family family = Energy_family::volume;    ///< a volume energy
  static constexpr Rotation_cells cells = Rotation_cells::vertices; ///< a rotation per vertex
  static constexpr bool smooth_rotations = true;                    ///< a smoothness term, weighted by alpha
};

/// \brief Every volume energy, in the order the tool lists them.
typedef Energy_list<Tet_spokes_tag, Tet_spokes_and_rims_tag, Tet_elements_tag, Tet_SR_ARAP_tag> Volume_energies;

/// \brief The volume family's default energy: tet spokes and rims. The default `EnergyTag` of
/// `Volume_deformation_3` and of the functions through a volume, and the tool's and the Python
/// module's default `energy` for a tetrahedral mesh or a surface deformed through its volume.
typedef Tet_spokes_and_rims_tag Default_volume_energy;

} // namespace ARAP

#endif // ARAP_VOLUME_ENERGY_TAGS_H
