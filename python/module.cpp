// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The Python module arap (doc/python.md).

#include "bindings.h"

#include <ARAP/Energies/Energy_list.h>
#include <ARAP/Energies/Surface_energy_tags.h>
#include <ARAP/Energies/Volume_energy_tags.h>

#include <pybind11/stl.h>

#include <string>
#include <vector>

#ifndef ARAP_VERSION
#define ARAP_VERSION "unknown"
#endif

PYBIND11_MODULE(arap, m)
{
  m.doc() = "As-rigid-as-possible deformation of surfaces and volumes (the ARAP C++ package), from NumPy.";
  m.attr("__version__") = ARAP_VERSION;
  auto names = [](auto list) {
    std::vector<std::string> n;
    ARAP::for_each_energy(list, [&n](auto tag) { n.push_back(tag.name()); });
    return n;
  };
  m.attr("surface_energies") = names(ARAP::Surface_energies());
  m.attr("volume_energies") = names(ARAP::Volume_energies());
#if defined(ARAP_TETGEN_ENABLED)
  m.attr("has_tetgen") = true;
#else
  m.attr("has_tetgen") = false;
#endif
  arap_python::bind_report(m);
  arap_python::bind_surface(m);
  arap_python::bind_volume(m);
  arap_python::bind_readers(m);
}
