// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "meshers.h"

#if defined(ARAP_TETGEN_ENABLED)
#include <ARAP/Meshing/alpha_wrap_tetrahedralize.h>
#include <ARAP/Meshing/mesh_3_tetrahedralize.h>
#include <ARAP/Meshing/tetrahedralize.h>
#include <ARAP/parameters.h>

namespace arap_tool {

ARAP::Tetrahedralization_report mesh_the_inside(const Exact_mesh& surface, Tet_mesh& out, const std::string& mesher,
                                                const std::string& tetgen_switches)
{
  if(mesher == "cgal")
    return ARAP::mesh_3_tetrahedralize(surface, out);
  return ARAP::tetrahedralize(surface, out, ARAP::parameters::tetgen_switches(tetgen_switches));
}

ARAP::Wrap_report wrap_and_mesh(const Mesh& surface, Tet_mesh& out, std::vector<std::size_t>& vertex_of, double alpha,
                                double offset, const std::string& tetgen_switches)
{
  return ARAP::wrap_and_tetrahedralize(
    surface, out, vertex_of,
    ARAP::parameters::wrap_alpha(alpha, ARAP::parameters::wrap_offset(offset, ARAP::parameters::tetgen_switches(tetgen_switches))));
}

} // namespace arap_tool
#endif
