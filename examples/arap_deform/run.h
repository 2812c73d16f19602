// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_RUN_H
#define ARAP_DEFORM_RUN_H

// The drivers of arap_deform, one per energy family and one for tetrahedral mesh files: each reads what its family needs, deforms
// with the tag of --energy, and finishes (writes the outputs, prints the summary).

#include "options.h"

namespace arap_tool {

// The surface energies (run_surface.cpp). \return exit_success. \throws Tool_error.
int run_surface(const Options& o);

// The tet-* energies, through the volume TetGen meshes (run_volume.cpp); a usage error in a build
// without TetGen. \return exit_success. \throws Tool_error.
int run_volume(const Options& o);

// A tetrahedral MESH file, deformed as it is by the tet-* energies (run_tet_mesh.cpp), in any build.
// \return exit_success. \throws Tool_error.
int run_tet_mesh(const Options& o);

} // namespace arap_tool

#endif // ARAP_DEFORM_RUN_H
