// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_VOLUME_ENERGY_TAGS_H
#define ARAP_VOLUME_ENERGY_TAGS_H

/// \file volume_energy_tags.h
/// \brief Tags selecting the ARAP energy of `Volume_deformation_3`. Formulas: @ref volume "the volume page".

namespace ARAP {

/// \brief One rotation per vertex, fitted to the edges at the vertex, each weighted by the tetrahedral
/// cotangent weight summed over the tetrahedra around the edge.
struct Tet_spokes_tag
{
  /// \brief The energy's name, as the command-line tool's `--energy` option spells it.
  /// \return `"tet-spokes"`.
  static constexpr const char* name() { return "tet-spokes"; }
};

/// \brief One rotation per vertex, fitted to every edge of every tetrahedron around the vertex, each with
/// that tetrahedron's cotangent weight (Chao et al. 2010 in volume).
struct Tet_spokes_and_rims_tag
{
  /// \brief The energy's name, as the command-line tool's `--energy` option spells it.
  /// \return `"tet-spokes-and-rims"`.
  static constexpr const char* name() { return "tet-spokes-and-rims"; }
};

/// One rotation per tetrahedron, fitted to its six edges with its cotangent weights.
struct Tet_elements_tag
{
  /// \brief The energy's name, as the command-line tool's `--energy` option spells it.
  /// \return `"tet-elements"`.
  static constexpr const char* name() { return "tet-elements"; }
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
};

} // namespace ARAP

#endif // ARAP_VOLUME_ENERGY_TAGS_H
