// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_MESHERS_H
#define ARAP_DEFORM_MESHERS_H

// The meshers of the tet-* energies, instantiated in one translation unit (meshers.cpp) for all
// their callers: the tool's two volume paths (run_volume.cpp, run_wrap.cpp) and the studio's solids
// (examples/arap_studio/solid_meshing.cpp). CGAL's Mesh_3 and alpha wrap are the costliest templates
// those units instantiate, and each instantiated them again. The functions are TetGen builds' only,
// as child_meshing.h: without TetGen the tool meshes with Mesh_3 in process, through the library.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

namespace arap_tool {
// The surface the inside is meshed from: TetGen's self-intersection check needs exact predicates,
// and with Simple_cartesian's, near-coplanar faces (the bundled cylinder's) read as intersecting.
typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Exact_mesh;
} // namespace arap_tool

#if defined(ARAP_TETGEN_ENABLED)
#include "tet_mesh_files.h"
#include "tool.h"

#include <ARAP/Meshing/Tetrahedralization_error.h>
#include <ARAP/Meshing/Wrap_report.h>

#include <cstddef>
#include <string>
#include <vector>

namespace arap_tool {

// The inside of the closed triangle surface `surface` tetrahedralized into `out`, surface vertex i
// as tetrahedral vertex i: by CGAL's Mesh_3 at its default sizes (`mesher` "cgal",
// ARAP::mesh_3_tetrahedralize()), else by TetGen with `tetgen_switches` (empty: the library's
// default; ARAP::tetrahedralize()).
// \throws what those functions throw (ARAP::Tetrahedralization_error, std::invalid_argument).
ARAP::Tetrahedralization_report mesh_the_inside(const Exact_mesh& surface, Tet_mesh& out, const std::string& mesher,
                                                const std::string& tetgen_switches);

// The solid of `surface`'s alpha wrap meshed by TetGen, as ARAP::wrap_and_tetrahedralize() with
// `alpha` and `offset` (0: the library's choice) and `tetgen_switches` (empty: the default).
// \throws what that function throws.
ARAP::Wrap_report wrap_and_mesh(const Mesh& surface, Tet_mesh& out, std::vector<std::size_t>& vertex_of, double alpha,
                                double offset, const std::string& tetgen_switches);

} // namespace arap_tool

#endif // ARAP_TETGEN_ENABLED
#endif // ARAP_DEFORM_MESHERS_H
