// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The tetrahedral mesh driver: a tetrahedral MESH file deformed as it is (no TetGen) by
// ARAP::Volume_deformation_3 with the tag of --energy, its selection by the file's vertex order.

#include "front_run.h"
#include "run.h"
#include "tet_mesh_files.h"

#include <ARAP/Volume_deformation_3.h>
#include <ARAP/Energies/Volume_energy_tags.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <optional>
#include <string>
#include <vector>

namespace arap_tool {

namespace {

// The tetrahedra whose orientation the deformation changed (inverted, or flattened to zero volume),
// by exact predicates on their rest and deformed corners: the energies do not forbid it, and the
// written mesh is then no longer a valid one.
std::size_t inverted_tetrahedra(const Tet_mesh& mesh, const std::vector<Point>& rest)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Exact_point;
  auto orientation = [&](const Tet_mesh::Cell& c, auto&& point) {
    auto p = [&](std::size_t k) {
      const Point& q = point(c[k]);
      return Exact_point(q.x(), q.y(), q.z());
    };
    return CGAL::orientation(p(0), p(1), p(2), p(3));
  };
  std::size_t inverted = 0;
  for(const Tet_mesh::Cell& c : mesh.cells())
    if(orientation(c, [&](std::size_t v) -> const Point& { return mesh.point(v); }) !=
       orientation(c, [&](std::size_t v) -> const Point& { return rest[v]; }))
      ++inverted;
  return inverted;
}

template <class EnergyTag>
Deformation_result deform_tet_mesh(const Options& o, Tet_input& in)
{
  typedef ARAP::Volume_deformation_3<Tet_mesh, EnergyTag> Deformation;
  std::optional<Deformation> made;
  Deformation& deformation = make_front(o, in.mesh, in.rigidity, made);
  auto vertex_of = [](std::size_t i) { return i; };
  const std::vector<std::size_t> controls = set_up_front(o, deformation, in, vertex_of);
  for(const ARAP::IO::Tet_point_handle& h : in.point_handles)
  {
    const std::size_t k = deformation.insert_soft_control_point(h.tet, h.b, h.weight);
    deformation.set_soft_point_target(k, Point(h.target[0], h.target[1], h.target[2]));
  }
  Deformation_result result = preprocess_and_deform(o, deformation, in, controls, vertex_of,
                                                    o.mesh + ": --energy " + o.energy + ": ", [](Deformation_result&) {});
  Tetrahedralization tet;
  tet.vertices = in.mesh.number_of_vertices();
  tet.tets = in.mesh.number_of_cells();
  tet.path = "tet-mesh-file";
  tet.inverted_tetrahedra = inverted_tetrahedra(in.mesh, in.rest);
  if(tet.inverted_tetrahedra > 0)
    notice(o, "note: the deformation inverted " + std::to_string(tet.inverted_tetrahedra) + " of " +
                std::to_string(tet.tets) + " tetrahedra (their orientation flipped or their volume vanished); "
                "the mesh written has them so: move the handles less far, or give the region more room");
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
