// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_ENERGY_TAGS_H
#define ARAP_ENERGY_TAGS_H

/// \file energy_tags.h
/// \brief Tags selecting the ARAP energy, and their correspondence with CGAL's `Deformation_algorithm_tag`.

#include <CGAL/Surface_mesh_deformation.h>

namespace ARAP {

/// Spokes: one rotation per vertex, fitted to its one-ring edges (Sorkine & Alexa 2007); CGAL's ORIGINAL_ARAP.
struct Spokes_tag
{
  /// \brief The energy's name, as the command-line tool's `--energy` option spells it.
  /// \return `"spokes"`.
  static constexpr const char* name() { return "spokes"; }
};

/// \brief Spokes and rims: one rotation per vertex, fitted to every edge of every incident triangle
/// (Chao et al. 2010); CGAL's SPOKES_AND_RIMS.
struct Spokes_and_rims_tag
{
  /// \brief The energy's name, as the command-line tool's `--energy` option spells it.
  /// \return `"spokes-and-rims"`.
  static constexpr const char* name() { return "spokes-and-rims"; }
};

/// \brief Smooth rotations (Levi & Gotsman 2015): spokes plus `alpha * area * sum |R_i - R_j|^2` over
/// neighbouring cells, as CGAL's SRE_ARAP.
struct SR_ARAP_tag
{
  /// \brief The energy's name, as the command-line tool's `--energy` option spells it.
  /// \return `"sr-arap"`.
  static constexpr const char* name() { return "sr-arap"; }
};

/// \brief The tag of a CGAL `Deformation_algorithm_tag`: `Energy_tag_of<CGAL::ORIGINAL_ARAP>::type` is
/// `Spokes_tag`.
///
/// For code ported from `CGAL::Surface_mesh_deformation<TM, VIM, HIM, tag>`: the same energy is
/// `Surface_deformation_3<TM, typename Energy_tag_of<tag>::type>`. Only the three specializations
/// below are defined.
/// \tparam tag `CGAL::ORIGINAL_ARAP`, `CGAL::SPOKES_AND_RIMS` or `CGAL::SRE_ARAP`.
template <CGAL::Deformation_algorithm_tag tag>
struct Energy_tag_of;
/// \brief CGAL's `ORIGINAL_ARAP` is `Spokes_tag`.
template <>
struct Energy_tag_of<CGAL::ORIGINAL_ARAP>
{
  typedef Spokes_tag type; ///< `Spokes_tag`
};
/// \brief CGAL's `SPOKES_AND_RIMS` is `Spokes_and_rims_tag`.
template <>
struct Energy_tag_of<CGAL::SPOKES_AND_RIMS>
{
  typedef Spokes_and_rims_tag type; ///< `Spokes_and_rims_tag`
};
/// \brief CGAL's `SRE_ARAP` is `SR_ARAP_tag`.
template <>
struct Energy_tag_of<CGAL::SRE_ARAP>
{
  typedef SR_ARAP_tag type; ///< `SR_ARAP_tag`
};

} // namespace ARAP

#endif // ARAP_ENERGY_TAGS_H
