// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The surface driver: ARAP::Surface_deformation_3 with the tag of --energy.

#include "front_run.h"
#include "run.h"

#include <ARAP/Energies/Edge_weights.h>
#include <ARAP/Surface_deformation_3.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace arap_tool {

namespace {

template <class EnergyTag>
Deformation_result deform_with(const Options& o, Surface_input& in)
{
  typedef ARAP::Surface_deformation_3<Mesh, EnergyTag> Deformation;
  std::optional<Deformation> made;
  Deformation& deformation = make_front(o, in.mesh, in.rigidity, made, in.repair.original);
  auto vertex_of = [](std::size_t i) { return Vertex(static_cast<Mesh::size_type>(i)); };
  const std::vector<std::size_t> controls = set_up_front(o, deformation, in, vertex_of);
  for(const ARAP::IO::Point_handle& h : in.point_handles)
  {
    const Mesh::Face_index f(static_cast<Mesh::size_type>(h.face));
    if(in.mesh.degree(f) != 3)
      throw Tool_error{exit_input, o.point_handles + ": face " + std::to_string(h.face) +
                                     " is not a triangle; point handles lie on triangle faces"};
    const std::size_t k =
      deformation.insert_soft_control_point(Mesh::Face_index(static_cast<Mesh::size_type>(h.face)), h.b, h.weight);
    deformation.set_soft_point_target(k, Point(h.target[0], h.target[1], h.target[2]));
  }
  return preprocess_and_deform(o, deformation, in, controls, vertex_of, std::string(), [&](Deformation_result& result) {
    result.intrinsic_flips = deformation.number_of_intrinsic_flips();
    if(o.weights == ARAP::Edge_weights::intrinsic_delaunay)
      notice(o, "intrinsic Delaunay weights: " + std::to_string(deformation.number_of_non_delaunay_edges()) +
                  " edge(s) of the mesh were not Delaunay, " + std::to_string(result.intrinsic_flips) + " flip(s)");
    result.degenerate_faces = deformation.number_of_degenerate_faces();
    if(result.degenerate_faces > 0)
      notice(o, "note: " + std::to_string(result.degenerate_faces) +
                  " triangle(s) of the region have zero area and contribute no energy");
  });
}

} // namespace

int run_surface(const Options& o)
{
  Surface_input in = read_checked_input(o);
  Deformation_result result;
  if(!with_energy(ARAP::Surface_energies(), o.energy,
                  [&](auto tag) { result = deform_with<decltype(tag)>(o, in); }))
    throw Tool_error{exit_internal, "energy '" + o.energy + "' is not a surface energy"};
  finish(o, in, std::move(result));
  return exit_success;
}

} // namespace arap_tool
