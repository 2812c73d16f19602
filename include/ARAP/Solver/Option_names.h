// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_OPTION_NAMES_H
#define ARAP_OPTION_NAMES_H

/// \file Solver/Option_names.h
/// \brief The names of the solver's enumerated options, as the command-line tool and the Python
/// module spell them (`--accelerate anderson`, `acceleration="anderson"`).

#include <ARAP/Solver/Solver_options.h>

#include <string>
#include <utility>
#include <vector>

namespace ARAP {

/// \brief A name for each value of an option's enumeration.
/// \tparam Enum `Acceleration`, `Smooth_rotation_update`, `Negative_weights`, `Unconstrained_parts` or `Edge_weights`.
template <class Enum>
using Option_names = std::vector<std::pair<std::string, Enum>>;

/// \brief The value named `name` in `names`.
/// \tparam Enum the option's enumeration.
/// \param names the table of the option's names.
/// \param name the name looked up.
/// \return a pointer to it, or null when no value has that name.
template <class Enum>
const Enum* find_option(const Option_names<Enum>& names, const std::string& name)
{
  for(const auto& entry : names)
    if(entry.first == name)
      return &entry.second;
  return nullptr;
}

/// \brief The name of `value` in `names`, "unknown" if it has none.
/// \tparam Enum the option's enumeration.
/// \param names the table of the option's names.
/// \param value the value named.
/// \return its name.
template <class Enum>
std::string option_name(const Option_names<Enum>& names, Enum value)
{
  for(const auto& entry : names)
    if(entry.second == value)
      return entry.first;
  return "unknown";
}

/// \brief The names of `names`, separated by ", ", for messages.
/// \tparam Enum the option's enumeration.
/// \param names the table of the option's names.
/// \return the names in the table's order.
template <class Enum>
std::string option_list(const Option_names<Enum>& names)
{
  std::string list;
  for(const auto& entry : names)
    list += (list.empty() ? "" : ", ") + entry.first;
  return list;
}

/// \brief The names of the accelerations: `automatic`, `anderson`, `lbfgs`, `newton`, `newton-krylov`, `none`.
/// \return the table, in the order help texts list it.
inline const Option_names<Acceleration>& acceleration_names()
{
  static const Option_names<Acceleration> names = {{"automatic", Acceleration::automatic},
                                                   {"anderson", Acceleration::anderson},
                                                   {"lbfgs", Acceleration::lbfgs},
                                                   {"newton", Acceleration::newton},
                                                   {"newton-krylov", Acceleration::newton_krylov},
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

/// \brief The names of the `Unconstrained_parts` values, as the tool's `--unconstrained-parts` spells
/// them: `keep`, `fail`.
/// \return the table.
inline const Option_names<Unconstrained_parts>& unconstrained_parts_names()
{
  static const Option_names<Unconstrained_parts> names = {{"keep", Unconstrained_parts::keep},
                                                          {"fail", Unconstrained_parts::fail}};
  return names;
}

} // namespace ARAP

#endif // ARAP_OPTION_NAMES_H
