// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_STUDIO_STUDIO_MESH_DATA_H
#define ARAP_STUDIO_STUDIO_MESH_DATA_H

// What Loaded_mesh holds behind its pointer: the meshes as arap_deform reads them. Only
// mesh_input.cpp, live_deformation.cpp and solid_meshing.cpp include it.

#include "studio_mesh.h"

#include "input.h"
#include "tet_mesh_files.h"

#include <memory>
#include <optional>
#include <string>

namespace arap_studio {

struct Wrap_solid; // solid_meshing.h

struct Mesh_data
{
  arap_tool::Mesh surface;       // a surface file
  arap_tool::Mesh_repair repair; // how its faces were made a mesh
  arap_tool::Tet_mesh tet;       // a tetrahedral mesh file
  // The tetrahedral mesh of a closed surface's inside, made once per mesher (the deformation thread
  // alone touches it), at the rest positions.
  std::string volume_mesher;
  std::optional<arap_tool::Tet_mesh> volume;
  // The solid of the alpha wrap of an open or polygon surface (the tet-* energies as arap_deform
  // deforms such a surface), made once (solid_meshing.cpp; a shared pointer, so that the wrap's
  // headers stay there).
  std::shared_ptr<Wrap_solid> wrap;
};

} // namespace arap_studio

#endif // ARAP_STUDIO_STUDIO_MESH_DATA_H
