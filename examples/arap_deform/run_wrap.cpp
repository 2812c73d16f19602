// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The volume driver's second path: the surface deformed through the solid of its alpha wrap, which
// TetGen meshes (in a child process, as run_volume.cpp's), for surfaces TetGen cannot mesh as they are
// and for --wrap.

#include "volume_run.h"

#if defined(ARAP_TETGEN_ENABLED)
#include "child_meshing.h"
#include "energies.h"
#include "meshers.h"
#include "report.h"

#include <ARAP/deform_surface_through_wrap.h>

#include <algorithm>
#include <string>
#include <utility>

namespace arap_tool {

namespace {

// The surface deformed through the solid of its alpha wrap (ARAP::deform_surface_through_wrap): every
// mesh vertex is a tetrahedral vertex, the selection applies to them, the wrap's and interior
// vertices are free.
template <class EnergyTag>
Deformation_result deform_through_wrap_with(const Options& o, Surface_input& in)
{
  std::vector<Vertex> roi, controls;
  std::vector<Point> targets;
  split_selection(in, roi, controls, targets);
  Progress_display progress(o.verbosity, o.iterations);
  const auto np = ARAP::parameters::wrap_alpha(o.wrap_alpha, ARAP::parameters::wrap_offset(o.wrap_offset, volume_parameters(o, progress)));
  const std::string context = o.mesh + ": --energy " + o.energy + " through the alpha wrap: ";
  // The mesh is deformed in place only on success; a copy keeps `in` whole if anything throws.
  Mesh deformed = in.mesh;
  ARAP::Through_wrap_report report;
  double meshing_peak_mb = 0;
  try
  {
    Stdout_to_stderr redirect(o.quiet());
    Meshing_result meshed =
      mesh_in_child(context, "the alpha wrap or TetGen",
                    "try other --wrap-alpha, --wrap-offset or --tetgen switches, or a surface energy", o.quiet(), true,
                    [&](Meshing_result& m) {
                      m.wrap = wrap_and_mesh(deformed, m.volume, m.vertex_of, o.wrap_alpha, o.wrap_offset, o.tetgen);
                    });
    meshing_peak_mb = meshed.peak_memory_mb;
    with_handle_parameters(o, in, controls.size(), np, [&](const auto& handle_np) {
      report = ARAP::deform_surface_in_wrap<EnergyTag>(deformed, std::move(meshed.volume), meshed.vertex_of,
                                                       meshed.wrap, roi, controls, targets, handle_np);
    });
    progress.finish();
  }
  catch(const ARAP::Tetrahedralization_error& e)
  {
    throw Tool_error{exit_deform, context + "cannot tetrahedralize the wrap: " + e.what()};
  }
  catch(const ARAP::Deformation_error& e)
  {
    throw Tool_error{exit_deform, context + "deformation through the volume failed (" + ARAP::to_string(e.status()) +
                                    "): " + e.what() +
                                    (e.status() == ARAP::Deformation_status::unconstrained_region
                                       ? " (vertex numbers are the wrapped solid's; no vertex is fixed or a control)"
                                       : "")};
  }
  catch(const std::invalid_argument& e)
  {
    throw Tool_error{exit_input, context + e.what()};
  }
  in.mesh = std::move(deformed);

  Deformation_result result = result_of(o, report);
  const ARAP::Wrap_report& w = report.wrap;
  Tetrahedralization tet{w.meshing.vertices, w.meshing.cells, w.meshing.switches, w.meshing.seconds};
  tet.path = "wrap";
  tet.wrap_alpha = w.alpha;
  tet.wrap_offset = w.offset;
  tet.wrap_vertices = w.wrap_vertices;
  tet.wrap_faces = w.wrap_faces;
  tet.wrap_seconds = w.wrap_seconds;
  tet.unconstrained_parts = report.unconstrained_parts;
  tet.embedded_vertices = w.embedded.size();
  tet.peak_memory_mb = (std::max)(meshing_peak_mb, peak_memory_mb());
  result.tetrahedralization = tet;
  notice(o, "alpha wrap (alpha " + std::to_string(w.alpha) + ", offset " + std::to_string(w.offset) + "): " +
              std::to_string(w.wrap_vertices) + " vertices, " + std::to_string(w.wrap_faces) + " faces in " +
              std::to_string(w.wrap_seconds) + " s; TetGen: " + std::to_string(w.meshing.vertices) + " vertices, " +
              std::to_string(w.meshing.cells) + " tetrahedra in " + std::to_string(w.meshing.seconds) +
              " s; preprocess " + std::to_string(result.preprocess_seconds) + " s (" + result.factorization + ")");
  if(!w.embedded.empty())
    notice(o, "note: TetGen did not insert " + std::to_string(w.embedded.size()) +
                " mesh vertices (too close to others for it); they follow their tetrahedra");
  if(!w.isolated.empty())
    notice(o, "note: " + std::to_string(w.isolated.size()) +
                " mesh vertices are in no face and outside the wrap; they stay in place (a handle goes to its target)");
  if(report.unconstrained_parts > 0)
    notice(o, "note: " + std::to_string(report.unconstrained_parts) +
                " part(s) of the wrapped solid have no fixed or control vertex and stay in place");
  return result;
}
} // namespace

Deformation_result deform_through_wrap(const Options& o, Surface_input& in)
{
  Deformation_result result;
  if(!with_energy(ARAP::Volume_energies(), o.energy,
                  [&](auto tag) { result = deform_through_wrap_with<decltype(tag)>(o, in); }))
    throw Tool_error{exit_internal, "energy '" + o.energy + "' is not a volume energy"};
  return result;
}

} // namespace arap_tool
#endif
