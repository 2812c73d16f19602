// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_PYTHON_BINDINGS_H
#define ARAP_PYTHON_BINDINGS_H

// The parts of the module arap, one file each; module.cpp puts them together.

#include <pybind11/pybind11.h>

namespace arap_python {

void bind_report(pybind11::module_& m);   // report.cpp: arap.Report
void bind_surface(pybind11::module_& m);  // surface.cpp: arap.SurfaceDeformation, arap.deform
void bind_volume(pybind11::module_& m);   // volume.cpp: arap.VolumeDeformation, arap.tetrahedralize, arap.deform_through_volume
void bind_readers(pybind11::module_& m);  // readers.cpp: arap.read_selection, arap.read_transform

} // namespace arap_python

#endif // ARAP_PYTHON_BINDINGS_H
