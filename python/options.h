// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_PYTHON_OPTIONS_H
#define ARAP_PYTHON_OPTIONS_H

// The keyword arguments shared by the module's functions and classes, parsed from the names the
// command-line tool uses: the energies' from their tags, the others from ARAP/Solver/Option_names.h.

#include <ARAP/Energies/Energy_list.h>
#include <ARAP/Solver/Solver_options.h>
#include <ARAP/Solver/Option_names.h>

#include <pybind11/pybind11.h>

#include <string>
#include <utility>

namespace arap_python {

struct Options
{
  std::string energy;
  double alpha = ARAP::default_sr_alpha;
  unsigned threads = 0;
  ARAP::Smooth_rotation_update sr_update = ARAP::Smooth_rotation_update::jacobi;
  ARAP::Negative_weights negative_weights = ARAP::Negative_weights::keep;
};

// The value named `name` in `names`; ValueError listing the names otherwise.
template <class Enum>
Enum parse_choice(const ARAP::Option_names<Enum>& names, const std::string& name, const char* argument)
{
  if(const Enum* value = ARAP::find_option(names, name))
    return *value;
  throw pybind11::value_error(std::string(argument) + " '" + name + "' is not one of " + ARAP::option_list(names));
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
// reads --tolerance and --converge-to: ARAP::stopping_rule() of ARAP::to_the_answer_policy.
typedef ARAP::Run_policy Stop_rule;

// The stopping rule from the keywords (None: not given), checked: ValueError unless finite and
// non-negative.
Stop_rule make_stop_rule(const pybind11::object& tolerance, const pybind11::object& converge_to);

// The options from the keyword arguments, checked.
Options make_options(const std::string& energy, double alpha, unsigned threads, const std::string& sr_update,
                     const std::string& negative_weights);

} // namespace arap_python

#endif // ARAP_PYTHON_OPTIONS_H
