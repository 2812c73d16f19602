// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The surface driver: ARAP::Surface_deformation_3 with the tag of --energy.

#include "progress.h"
#include "report.h"
#include "run.h"

#include <ARAP/Surface_deformation_3.h>

#include <CGAL/property_map.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace arap_tool {

namespace {

template <class EnergyTag>
Deformation_result deform_with(const Options& o, Surface_input& in)
{
  typedef ARAP::Surface_deformation_3<Mesh, EnergyTag> Deformation;
  const auto np = ARAP::parameters::weights(
    o.weights, ARAP::parameters::threads(o.threads, ARAP::parameters::smooth_rotation_update(
                                                      o.sr_update, ARAP::parameters::sr_alpha(o.alpha))));
  // Without --rigidity the deformation takes no weight map at all: nothing is scaled.
  std::optional<Deformation> made;
  if(in.rigidity.empty())
    made.emplace(in.mesh, np);
  else
    made.emplace(in.mesh, ARAP::parameters::cell_weight_map(CGAL::make_property_map(in.rigidity), np));
  Deformation& deformation = *made;
  deformation.set_acceleration(o.accelerate);
  deformation.set_converge_to(o.converge_to);
  deformation.set_negative_weights(o.negative_weights);
  deformation.set_unconstrained_parts(o.unconstrained_parts);
  std::vector<Vertex> controls;
  for(std::size_t i = 0; i < in.status.size(); ++i)
    if(in.status[i] != ARAP::IO::Selection_status::fixed)
      deformation.insert_roi_vertex(Vertex(static_cast<Mesh::size_type>(i)));
  for(std::size_t i = 0; i < in.status.size(); ++i)
    if(in.status[i] == ARAP::IO::Selection_status::control)
    {
      controls.push_back(Vertex(static_cast<Mesh::size_type>(i)));
      if(o.soft_handles > 0)
        deformation.insert_soft_control_vertex(controls.back(), o.soft_handles);
      else
        deformation.insert_control_vertex(controls.back());
    }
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

  auto failure = [&deformation, &o](const char* stage) {
    const ARAP::Deformation_report& r = deformation.last_report();
    std::string message = std::string(stage) + " failed (" + ARAP::to_string(r.status) + "): " + r.message;
    if(r.status == ARAP::Deformation_status::empty_roi)
      message += " (" + o.selection + " gives no vertex the status 1 or 2)";
    return Tool_error{exit_deform, message};
  };

  Deformation_result result;
  auto start = std::chrono::steady_clock::now();
  if(!deformation.preprocess())
    throw failure("preprocessing");
  result.preprocess_seconds = seconds_since(start);
  result.factorization = deformation.solver().factorization();
  result.weights = deformation.solver().weights();
  notice(o, "preprocess " + std::to_string(result.preprocess_seconds) + " s (" + result.factorization + ")");
  report_weights(o, result);
  result.intrinsic_flips = deformation.number_of_intrinsic_flips();
  if(o.weights == ARAP::Edge_weights::intrinsic_delaunay)
    notice(o, "intrinsic Delaunay weights: " + std::to_string(deformation.number_of_non_delaunay_edges()) +
                " edge(s) of the mesh were not Delaunay, " + std::to_string(result.intrinsic_flips) + " flip(s)");
  result.degenerate_faces = deformation.number_of_degenerate_faces();
  result.kept_parts = deformation.kept_parts();
  result.kept_part_vertices = deformation.kept_part_vertices();
  if(result.degenerate_faces > 0)
    notice(o, "note: " + std::to_string(result.degenerate_faces) +
                " triangle(s) of the region have zero area and contribute no energy");
  if(result.kept_parts > 0)
    notice(o, "note: " + std::to_string(result.kept_parts) + " part(s) of the region, " +
                std::to_string(result.kept_part_vertices) +
                " vertices in all, have no fixed or handle vertex and stay where they are "
                "(--unconstrained-parts fail refuses them)");

  for(Vertex v : controls)
    deformation.set_target_position(v, in.target(std::size_t(v)));

  deformation.set_record_energy(!o.stats.empty());
  Progress_display progress(o.verbosity, o.iterations);
  deformation.set_progress(progress.callback());

  start = std::chrono::steady_clock::now();
  const bool deformed = deformation.deform(o.iterations, o.tolerance);
  progress.finish();
  if(!deformed)
    throw failure("deformation");
  result.deform_seconds = seconds_since(start);
  result.run = deformation.last_run();
  return result;
}

} // namespace

int run_surface(const Options& o)
{
  Surface_input in = read_checked_input(o);
  Deformation_result result;
  if(!with_energy(ARAP::Surface_energies(), o.energy,
                  [&](auto tag) { result = deform_with<decltype(tag)>(o, in); }))
    throw Tool_error{exit_internal, "energy '" + o.energy + "' is not a surface energy"};
  finish(o, in, result);
  return exit_success;
}

} // namespace arap_tool
