// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_FRONT_RUN_H
#define ARAP_DEFORM_FRONT_RUN_H

// What the drivers with a front of their own (run_surface.cpp: Surface_deformation_3, run_tet_mesh.cpp:
// Volume_deformation_3) do with it, written once: the options, the selection as ROI and handles,
// preprocessing and its notes, the targets and the iterations.

#include "progress.h"
#include "report.h"

#include <ARAP/Energies/Edge_weights.h>

#include <CGAL/property_map.h>

#include <boost/property_map/function_property_map.hpp>

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace arap_tool {

// The front on `mesh`, in `made`, with the options it takes at construction. Without --rigidity it
// takes no weight map at all: nothing is scaled; with it, the weights are keyed by the index of the
// front's rotation cells (vertex or tetrahedron descriptors, which are indices for both meshes).
// `original` (surface meshes only; empty: none) maps each vertex to the file's vertex it copies
// (Mesh_repair).
template <class Deformation, class TheMesh>
Deformation& make_front(const Options& o, TheMesh& mesh, const std::vector<double>& rigidity,
                        std::optional<Deformation>& made, const std::vector<std::size_t>& original = {})
{
  // The volume front ignores `weights` (the tool refuses --weights with a tet-* energy).
  const auto np = ARAP::parameters::weights(
    o.weights, ARAP::parameters::threads(o.threads, ARAP::parameters::smooth_rotation_update(
                                                      o.sr_update, ARAP::parameters::sr_alpha(o.alpha))));
  auto emplace = [&](const auto& parameters) {
    if(rigidity.empty())
      made.emplace(mesh, parameters);
    else
      made.emplace(mesh, ARAP::parameters::cell_weight_map(CGAL::make_property_map(rigidity), parameters));
  };
  if constexpr(std::is_same<TheMesh, Mesh>::value)
    if(!original.empty())
    {
      auto copy_of = [&original](Vertex v) { return Vertex(static_cast<Mesh::size_type>(original[v.idx()])); };
      emplace(ARAP::parameters::vertex_copy_map(boost::make_function_property_map<Vertex>(copy_of), np));
      return *made;
    }
  emplace(np);
  return *made;
}

// The options of the command line that the front takes, and the selection: every vertex of status 1
// or 2 in the ROI, those of status 2 handles (soft with --soft-handles). `vertex_of(i)` is vertex i's
// descriptor. \return the indices of the handles.
template <class Deformation, class VertexOf>
std::vector<std::size_t> set_up_front(const Options& o, Deformation& deformation, const Selection_input& in,
                                      const VertexOf& vertex_of)
{
  deformation.set_acceleration(o.accelerate);
  deformation.set_converge_to(o.converge_to);
  deformation.set_negative_weights(o.negative_weights);
  deformation.set_unconstrained_parts(o.unconstrained_parts);
  std::vector<std::size_t> controls;
  for(std::size_t i = 0; i < in.status.size(); ++i)
    if(in.status[i] != ARAP::IO::Selection_status::fixed)
      deformation.insert_roi_vertex(vertex_of(i));
  for(std::size_t i = 0; i < in.status.size(); ++i)
    if(in.status[i] == ARAP::IO::Selection_status::control)
    {
      controls.push_back(i);
      if(o.soft_handles > 0)
        deformation.insert_soft_control_vertex(vertex_of(i), o.soft_handles);
      else
        deformation.insert_control_vertex(vertex_of(i));
    }
  return controls;
}

// Preprocesses (then `after_preprocess(result)` adds what only its front knows, and its notes), puts
// the handles on their targets and runs the iterations. `context` starts the failure messages.
// \throws Tool_error (exit_deform).
template <class Deformation, class VertexOf, class AfterPreprocess>
Deformation_result preprocess_and_deform(const Options& o, Deformation& deformation, const Selection_input& in,
                                         const std::vector<std::size_t>& controls, const VertexOf& vertex_of,
                                         const std::string& context, const AfterPreprocess& after_preprocess)
{
  auto failure = [&](const char* stage) {
    const ARAP::Deformation_report& r = deformation.last_report();
    std::string message = context + stage + " failed (" + ARAP::to_string(r.status) + "): " + r.message;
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
  after_preprocess(result);
  result.kept_parts = deformation.kept_parts();
  result.kept_part_vertices = deformation.kept_part_vertices();
  if(result.kept_parts > 0)
    notice(o, "note: " + std::to_string(result.kept_parts) + " part(s) of the region, " +
                std::to_string(result.kept_part_vertices) +
                " vertices in all, have no fixed or handle vertex and stay where they are "
                "(--unconstrained-parts fail refuses them)");

  for(std::size_t i : controls)
    deformation.set_target_position(vertex_of(i), in.target(i));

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

} // namespace arap_tool

#endif // ARAP_DEFORM_FRONT_RUN_H
