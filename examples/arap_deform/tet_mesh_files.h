// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_TET_MESH_FILES_H
#define ARAP_DEFORM_TET_MESH_FILES_H

// A tetrahedral mesh file as arap_deform reads and writes it (tet_mesh_files.cpp): the mesh, read and
// checked by ARAP/IO/Tetrahedral_mesh_file.h, with its selection; the output files in --out's format,
// or its boundary surface.

#include "input.h"
#include "options.h"
#include "output.h"

#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_3.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace arap_tool {

typedef ARAP::Tetrahedral_mesh_3<Point> Tet_mesh;

struct Tet_input : Selection_input
{
  Tet_mesh mesh;
  std::size_t boundary_faces = 0; // triangles in one tetrahedron only
  std::vector<ARAP::IO::Tet_point_handle> point_handles; // --point-handles: points of tetrahedra
};

// The tetrahedral mesh file at `path` (.mesh, .node with its .ele or .ele with its .node, .vtk,
// .vtu), checked by the readers of ARAP/IO/Tetrahedral_mesh_file.h; also what arap_studio reads.
// \throws Tool_error (exit_input).
Tet_mesh read_tet_mesh(const std::string& path);

// Checks the output locations, reads the tetrahedral MESH (and its .ele or .node), its selection,
// transform, rigidity weights (one per rotation cell: per vertex, or per tetrahedron for element
// cells) and points of tetrahedra (--point-handles), and says what it read. \throws Tool_error (exit_input for a bad file).
Tet_input read_checked_tet_input(const Options& o);

// The boundary triangles of `mesh` (those of one tetrahedron only), oriented outwards for a mesh of
// one orientation (check_tetrahedral_mesh() ensures it), in tetrahedron order.
std::vector<std::array<std::size_t, 3>> boundary_triangles(const Tet_mesh& mesh);

// The files --out names for `mesh`: one (.mesh, .vtk, .vtu, or the boundary surface for .off, .obj,
// .ply, .stl) or two (.node and its .ele).
std::vector<Output_file> tet_mesh_output_files(const Options& o, const Tet_mesh& mesh);

} // namespace arap_tool

#endif // ARAP_DEFORM_TET_MESH_FILES_H
