// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_PYTHON_OPTIONS_H
#define ARAP_PYTHON_OPTIONS_H

// The keyword arguments shared by the module's functions and classes, parsed from the names the
// command-line tool uses: the energies' from their tags, the others from ARAP/option_names.h.

#include <ARAP/Energy_list.h>
#include <ARAP/Solver_options.h>
#include <ARAP/option_names.h>

#include <pybind11/pybind11.h>

#include <string>
#include <utility>

namespace arap_python {

struct Options
{
  std::string energy;
  double alpha = 0.02;
  unsigned threads = 0;
  ARAP::Smooth_rotation_update sr_update = ARAP::Smooth_rotation_update::jacobi;
  ARAP::Negative_weights negative_weights = ARAP::Negative_weights::keep;
};

// The value named `name` in `names`; ValueError listing the names otherwise.
template <class Enum>
Enum parse_choice(const ARAP::Option_names<Enum>& names, const std::string& name, const char* argument)
{
  std::string list;
  for(const auto& [n, v] : names)
  {
    if(n == name)
      return v;
    list += (list.empty() ? "" : ", ") + n;
  }
  throw pybind11::value_error(std::string(argument) + " '" + name + "' is not one of " + list);
}

// The name of `value` in `names`.
template <class Enum>
std::string choice_name(const ARAP::Option_names<Enum>& names, Enum value)
{
  for(const auto& [n, v] : names)
    if(v == value)
      return n;
  return "unknown";
}

// The names of the energies of `List`, for messages and docstrings.
template <class List>
std::string energy_names(List list)
{
  std::string names;
  ARAP::for_each_energy(list, [&names](auto tag) { names += (names.empty() ? "" : ", ") + std::string(tag.name()); });
  return names;
}

// ARAP::with_energy(), with a ValueError listing the names when none matches.
template <class List, class F>
void dispatch_energy(List list, const std::string& name, F&& f)
{
  if(!ARAP::with_energy(list, name, std::forward<F>(f)))
    throw pybind11::value_error("energy '" + name + "' is not one of " + energy_names(list));
}

// The stopping rule of one deformation, from the keywords tolerance and converge_to as arap_deform
// reads --tolerance and --converge-to: neither given (None), the distance rule at
// ARAP::recommended_converge_to; tolerance alone, CGAL's relative-energy rule (converge_to 0);
// converge_to given, the distance rule at it (0: tolerance's rule).
struct Stop_rule
{
  double tolerance = 1e-6;
  double converge_to = ARAP::recommended_converge_to;
};

// The stopping rule from the keywords (None: not given), checked: ValueError unless finite and
// non-negative.
Stop_rule make_stop_rule(const pybind11::object& tolerance, const pybind11::object& converge_to);

// The options from the keyword arguments, checked.
Options make_options(const std::string& energy, double alpha, unsigned threads, const std::string& sr_update,
                     const std::string& negative_weights);

} // namespace arap_python

#endif // ARAP_PYTHON_OPTIONS_H
