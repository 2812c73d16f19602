// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The tetrahedral mesh driver: a tetrahedral MESH file deformed as it is (no TetGen) by
// ARAP::Volume_deformation_3 with the tag of --energy, its selection by the file's vertex order.

#include "front_run.h"
#include "run.h"
#include "tet_mesh_files.h"

#include <ARAP/Volume_deformation_3.h>
#include <ARAP/volume_energy_tags.h>

#include <optional>
#include <string>
#include <vector>

namespace arap_tool {

namespace {

template <class EnergyTag>
Deformation_result deform_tet_mesh(const Options& o, Tet_input& in)
{
  typedef ARAP::Volume_deformation_3<Tet_mesh, EnergyTag> Deformation;
  std::optional<Deformation> made;
  Deformation& deformation = make_front(o, in.mesh, in.rigidity, made);
  auto vertex_of = [](std::size_t i) { return i; };
  const std::vector<std::size_t> controls = set_up_front(o, deformation, in, vertex_of);
  Deformation_result result = preprocess_and_deform(o, deformation, in, controls, vertex_of,
                                                    o.mesh + ": --energy " + o.energy + ": ", [](Deformation_result&) {});
  Tetrahedralization tet;
  tet.vertices = in.mesh.number_of_vertices();
  tet.tets = in.mesh.number_of_cells();
  tet.path = "tet-mesh-file";
  result.tetrahedralization = tet;
  return result;
}

} // namespace

int run_tet_mesh(const Options& o)
{
  Tet_input in = read_checked_tet_input(o);
  Deformation_result result;
  if(!with_energy(ARAP::Volume_energies(), o.energy,
                  [&](auto tag) { result = deform_tet_mesh<decltype(tag)>(o, in); }))
    throw Tool_error{exit_internal, "energy '" + o.energy + "' is not a volume energy"};
  finish_deformation(o, in, in.mesh.points(), in.boundary_faces, result,
                     [&](const Stats* stats) {
                       std::vector<Output_file> files = tet_mesh_output_files(o, in.mesh);
                       if(stats)
                         files.push_back({o.stats, json_text(*stats)});
                       write_files(files);
                     });
  return exit_success;
}

} // namespace arap_tool
