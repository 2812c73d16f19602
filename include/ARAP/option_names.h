// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_OPTION_NAMES_H
#define ARAP_OPTION_NAMES_H

/// \file option_names.h
/// \brief The names of the solver's enumerated options, as the command-line tool and the Python
/// module spell them (`--accelerate anderson`, `acceleration="anderson"`).

#include <ARAP/Solver_options.h>

#include <string>
#include <utility>
#include <vector>

namespace ARAP {

/// \brief A name for each value of an option's enumeration.
/// \tparam Enum `Acceleration`, `Smooth_rotation_update` or `Negative_weights`.
template <class Enum>
using Option_names = std::vector<std::pair<std::string, Enum>>;

/// \brief The names of the accelerations: `automatic`, `anderson`, `lbfgs`, `newton`, `none`.
/// \return the table, in the order help texts list it.
inline const Option_names<Acceleration>& acceleration_names()
{
  static const Option_names<Acceleration> names = {{"automatic", Acceleration::automatic},
                                                   {"anderson", Acceleration::anderson},
                                                   {"lbfgs", Acceleration::lbfgs},
                                                   {"newton", Acceleration::newton},
                                                   {"none", Acceleration::none}};
  return names;
}

/// \brief The names of the smooth-rotation update orders: `jacobi`, `gauss-seidel`.
/// \return the table.
inline const Option_names<Smooth_rotation_update>& smooth_rotation_update_names()
{
  static const Option_names<Smooth_rotation_update> names = {{"jacobi", Smooth_rotation_update::jacobi},
                                                             {"gauss-seidel", Smooth_rotation_update::gauss_seidel}};
  return names;
}

/// \brief The names of the negative-weight modes: `keep`, `clamp`.
/// \return the table.
inline const Option_names<Negative_weights>& negative_weights_names()
{
  static const Option_names<Negative_weights> names = {{"keep", Negative_weights::keep},
                                                       {"clamp", Negative_weights::clamp}};
  return names;
}

} // namespace ARAP

#endif // ARAP_OPTION_NAMES_H
