// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_CGAL_ENERGY_TAGS_H
#define ARAP_CGAL_ENERGY_TAGS_H

/// \file Energies/CGAL_energy_tags.h
/// \brief The correspondence between CGAL's `Deformation_algorithm_tag` and the package's energy tags.
///
/// A header of its own because CGAL declares the enum in `CGAL/Surface_mesh_deformation.h`, its whole
/// deformation package: only code ported from it pays for including it.

#include <ARAP/Energies/Surface_energy_tags.h>

#include <CGAL/Surface_mesh_deformation.h>

namespace ARAP {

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

#endif // ARAP_CGAL_ENERGY_TAGS_H
