// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_STUDIO_SOLID_MESHING_H
#define ARAP_STUDIO_SOLID_MESHING_H

// The solids the tet-* energies deform a surface through, made as arap_deform makes them (in a child
// process: a crash of the mesher ends the child, not the server): the inside of a closed surface,
// meshed by TetGen or Mesh_3, and the solid of its alpha wrap, meshed by TetGen. The meshers
// themselves are the tool's, compiled once (arap_deform/meshers.h); these check what they made.

#include "studio_mesh.h"

#include "child_meshing.h"
#include "tet_mesh_files.h"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace arap_studio {

// The tetrahedral mesh of a surface's alpha wrap, at the rest positions (updated by
// overwrite_initial_geometry()), and which tetrahedral vertex each surface vertex is.
struct Wrap_solid
{
  arap_tool::Tet_mesh volume;
  std::vector<std::size_t> vertex_of; // by surface vertex; std::size_t(-1): embedded or isolated
  ARAP::Wrap_report report;
};

// Whether a solid made earlier still starts where the surface rests (`rest`, three coordinates per
// surface vertex): a surface energy's overwrite_initial_geometry() moves the rest without it, and it
// is then made again.
bool at_rest(const arap_tool::Tet_mesh& volume, const std::vector<double>& rest);
bool at_rest(const Wrap_solid& solid, const std::vector<double>& rest);

// The solid of the alpha wrap of `mesh` at `rest`, meshed by TetGen (as arap_deform's
// deform_through_wrap()). \throws Studio_error.
std::shared_ptr<Wrap_solid> wrap_solid(const Loaded_mesh& mesh, const std::vector<double>& rest);

// The tetrahedral mesh of the inside of `mesh` at `rest`, by `mesher` ("cgal": Mesh_3, else TetGen),
// the surface's vertices first. \throws Studio_error.
arap_tool::Tet_mesh mesh_inside(const Loaded_mesh& mesh, const std::vector<double>& rest, const std::string& mesher);

} // namespace arap_studio

#endif // ARAP_STUDIO_SOLID_MESHING_H
