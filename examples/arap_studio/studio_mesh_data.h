// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_STUDIO_STUDIO_MESH_DATA_H
#define ARAP_STUDIO_STUDIO_MESH_DATA_H

// What Loaded_mesh holds behind its pointer: the meshes as arap_deform reads them. Only
// mesh_input.cpp and live_deformation.cpp include it.

#include "studio_mesh.h"

#include "input.h"
#include "tet_mesh_files.h"

#include <optional>
#include <string>

namespace arap_studio {

struct Mesh_data
{
  arap_tool::Mesh surface;       // a surface file
  arap_tool::Mesh_repair repair; // how its faces were made a mesh
  arap_tool::Tet_mesh tet;       // a tetrahedral mesh file
  // The tetrahedral mesh of a closed surface's inside, made once per mesher (the deformation thread
  // alone touches it), at the rest positions.
  std::string volume_mesher;
  std::optional<arap_tool::Tet_mesh> volume;
};

} // namespace arap_studio

#endif // ARAP_STUDIO_STUDIO_MESH_DATA_H
