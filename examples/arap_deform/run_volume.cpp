// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The volume driver: the closed surface deformed as the boundary of its inside, which TetGen
// (ARAP::deform_surface_through_volume) or CGAL's Mesh_3 (--mesher cgal,
// ARAP::deform_surface_through_mesh_3) tetrahedralizes, with the tag of --energy, or through its
// alpha wrap (run_wrap.cpp). The meshing runs once, in a child process (mesh_in_child(),
// child_meshing.h), so that a crash in it ends the child, not the tool (without TetGen, Mesh_3 runs in
// process).

#include "child_meshing.h"
#include "energies.h"
#include "meshers.h"
#include "progress.h"
#include "report.h"
#include "run.h"
#include "volume_run.h"

#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_3.h>
#include <ARAP/Energies/Volume_energy_tags.h>
#include <ARAP/deform_surface_through_volume.h>
// The Mesh_3 path needs no TetGen: a build without it deforms through the volume with --mesher cgal,
// meshing in process.
#if !defined(ARAP_TETGEN_ENABLED)
#include <ARAP/Meshing/mesh_3_tetrahedralize.h>
#endif

#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace arap_tool {

namespace {

// Thrown by deform_through_volume() when TetGen cannot mesh the surface as it is but its alpha wrap can
// stand in for it: why, for the notice.
struct Needs_wrap
{
  std::string why;
};

// The surface deformed as the boundary of its inside: TetGen or Mesh_3 (--mesher) tetrahedralizes it
// (surface vertex i is tetrahedral vertex i), the surface statuses apply to the surface vertices,
// every interior vertex is free. Only TetGen's failures fall back on the wrap, which TetGen meshes.
template <class EnergyTag>
Deformation_result deform_through_volume(const Options& o, Surface_input& in)
{
  // The surface with exact predicates (Exact_mesh): same vertices, same order.
  typedef Exact_mesh::Point Exact_point;
  typedef Exact_mesh::Vertex_index Exact_vertex;
  Exact_mesh surface;
  surface.reserve(num_vertices(in.mesh), num_edges(in.mesh), num_faces(in.mesh));
  for(Vertex v : vertices(in.mesh))
    surface.add_vertex(Exact_point(in.mesh.point(v).x(), in.mesh.point(v).y(), in.mesh.point(v).z()));
  for(Mesh::Face_index f : faces(in.mesh))
  {
    std::vector<Exact_vertex> corners;
    for(Vertex v : CGAL::vertices_around_face(in.mesh.halfedge(f), in.mesh))
      corners.push_back(Exact_vertex(static_cast<Exact_mesh::size_type>(std::size_t(v))));
    if(surface.add_face(corners) == Exact_mesh::null_face())
      throw Tool_error{exit_internal, "cannot copy face " + std::to_string(std::size_t(f)) + " of " + o.mesh};
  }

  std::vector<Exact_vertex> roi, controls;
  std::vector<Exact_point> targets;
  split_selection(in, roi, controls, targets);

  Progress_display progress(o.verbosity, o.iterations);
  const auto meshing_np = volume_parameters(o, progress);

  const bool mesh_3 = o.mesher == "cgal";
  const std::string mesher = mesh_3 ? "Mesh_3" : "TetGen";
  notice(o, mesh_3 ? std::string("tetrahedralizing the inside with CGAL's Mesh_3")
                   : "tetrahedralizing the inside with TetGen (switches " +
                       (o.tetgen.empty() ? std::string(default_tetgen_switches) : o.tetgen) + ")");
  const std::string context = o.mesh + ": --energy " + o.energy + ": ";
  ARAP::Through_volume_report report;
  double meshing_peak_mb = 0;
  try
  {
    Stdout_to_stderr redirect(o.quiet());
#if defined(ARAP_TETGEN_ENABLED)
    Meshing_result meshed = mesh_in_child(
      context, mesher,
      mesh_3 ? "try --mesher tetgen, or a surface energy" : "try --wrap, other --tetgen switches, or a surface energy",
      o.quiet(), false, [&](Meshing_result& m) { m.meshing = mesh_the_inside(surface, m.volume, o.mesher, o.tetgen); });
    meshing_peak_mb = meshed.peak_memory_mb;
    with_handle_parameters(o, in, controls.size(), meshing_np, [&](const auto& np) {
      report = ARAP::deform_surface_in_volume<EnergyTag>(surface, std::move(meshed.volume), meshed.meshing, roi,
                                                         controls, targets, np);
    });
#else
    with_handle_parameters(o, in, controls.size(), meshing_np, [&](const auto& np) {
      report = ARAP::deform_surface_through_mesh_3<EnergyTag>(surface, roi, controls, targets, np);
    });
#endif
    progress.finish();
  }
  catch(const std::invalid_argument& e)
  {
    throw Tool_error{exit_input, context + e.what()};
  }
  catch(const ARAP::Tetrahedralization_error& e)
  {
    typedef ARAP::Tetrahedralization_error Error;
    std::string message = e.what();
    for(const std::string prefix : {"tetrahedralize: ", "mesh_3_tetrahedralize: "})
      if(message.compare(0, prefix.size(), prefix) == 0)
        message.erase(0, prefix.size());
    // What the wrap repairs: anything about the surface's shape, and TetGen's failures on it. The
    // wrap is meshed by TetGen: with --mesher cgal the surface must be meshable as it is.
    const bool shape = e.reason() != Error::non_finite && e.reason() != Error::invalid_switches &&
                       !(e.reason() == Error::too_small && num_faces(in.mesh) == 0);
    if(shape && !mesh_3)
      throw Needs_wrap{message.substr(0, message.find(';'))};
#if defined(ARAP_TETGEN_ENABLED)
    if(shape && mesh_3 && e.reason() != Error::mesh_3_failed)
      message += "; --mesher tetgen deforms such a surface through its alpha wrap";
#endif
    // A surface that bounds no volume is an invalid input; one the mesher cannot mesh (or not with
    // these switches) is a deformation that cannot be computed.
    const bool bad_surface = e.reason() != Error::tetgen_failed && e.reason() != Error::mesh_3_failed;
    if(e.reason() == Error::not_closed)
    {
      const std::string library_hint = " or deform it with ARAP::Surface_deformation_3";
      const std::size_t at = message.find(library_hint);
      if(at != std::string::npos)
        message.erase(at, library_hint.size());
      message += "; a surface energy (" + energy_names_of(ARAP::Energy_family::surface) + ") deforms open surfaces";
    }
    if(!bad_surface && o.tetgen_given)
      message += "; try other --tetgen switches";
    throw Tool_error{bad_surface ? exit_input : exit_deform, context + "cannot tetrahedralize the inside: " + message};
  }
  catch(const ARAP::Deformation_error& e)
  {
    std::string message = std::string("deformation through the volume failed (") + ARAP::to_string(e.status()) +
                          "): " + e.what();
    // The wrap leaves a part without a constraint in place, or says there is none at all.
    if(e.status() == ARAP::Deformation_status::unconstrained_region && !mesh_3)
      throw Needs_wrap{"a part of the solid has no fixed or control vertex"};
    throw Tool_error{exit_deform, context + message};
  }

  for(Vertex v : vertices(in.mesh))
  {
    const Exact_point& p = surface.point(Exact_vertex(static_cast<Exact_mesh::size_type>(std::size_t(v))));
    in.mesh.point(v) = Point(p.x(), p.y(), p.z());
  }

  Deformation_result result = result_of(o, report);
  const ARAP::Tetrahedralization_report& meshing = report.meshing;
  result.tetrahedralization = Tetrahedralization{meshing.vertices, meshing.cells, meshing.switches, meshing.seconds};
  result.tetrahedralization->mesher = meshing.mesher;
  result.tetrahedralization->peak_memory_mb = (std::max)(meshing_peak_mb, peak_memory_mb());
  notice(o, mesher + ": " + std::to_string(meshing.vertices) + " vertices (" +
              std::to_string(meshing.vertices - in.rest.size()) + " inside), " + std::to_string(meshing.cells) +
              " tetrahedra in " + std::to_string(meshing.seconds) + " s; preprocess " +
              std::to_string(result.preprocess_seconds) + " s (" + result.factorization + ")");
  return result;
}

} // namespace

int run_volume(const Options& o)
{
#if !defined(ARAP_TETGEN_ENABLED)
  if(o.mesher != "cgal")
    throw Tool_error{exit_usage, "energy '" + o.energy +
                                   "' deforms through the volume, but this build has no TetGen support "
                                   "(configure with TetGen installed, e.g. Debian's libtet1.5-dev); "
                                   "pass --mesher cgal to mesh with CGAL's Mesh_3, or use " +
                                   energy_names_of(ARAP::Energy_family::surface, " or ")};
#endif
  Surface_input in = read_checked_input(o);
  // The interior vertices are free whatever the selection, so check what the surface path would.
  if(in.roi == 0 && CGAL::is_closed(in.mesh))
    throw Tool_error{exit_deform, "preprocessing failed (empty ROI): the region of interest is empty; insert ROI or "
                                  "control vertices first (" + o.selection + " gives no vertex the status 1 or 2)"};
  Deformation_result result;
  // Copies of a point (Mesh_repair) coincide: TetGen would take them for a self-intersection.
  [[maybe_unused]] const bool copies = in.repair.copies() > 0;
  if(!with_energy(ARAP::Volume_energies(), o.energy, [&](auto tag) {
        // Mesh_3 meshes the surface as it is, or says why not: the wrap is TetGen's.
        if(o.mesher == "cgal")
        {
          result = deform_through_volume<decltype(tag)>(o, in);
          return;
        }
#if defined(ARAP_TETGEN_ENABLED)
        // TetGen meshes the inside of triangles only; the wrap takes polygon faces (fan-split).
        const bool polygon_faces = !CGAL::is_triangle_mesh(in.mesh);
        if(polygon_faces && !o.wrap)
          notice(o, "the surface has polygon faces, which TetGen does not mesh: deforming through its alpha wrap");
        else if(copies && !o.wrap)
          notice(o, "the surface has vertices where separate sheets of faces meet, which TetGen does not mesh: "
                    "deforming through its alpha wrap");
        else if(!o.wrap)
          try
          {
            result = deform_through_volume<decltype(tag)>(o, in);
            return;
          }
          catch(const Needs_wrap& n)
          {
            notice(o, "TetGen cannot mesh the surface as it is (" + n.why + "): deforming through its alpha wrap");
          }
        else
          notice(o, "--wrap: deforming through the surface's alpha wrap");
        result = deform_through_wrap(o, in);
#endif
      }))
    throw Tool_error{exit_internal, "energy '" + o.energy + "' is not a volume energy"};
  finish(o, in, std::move(result));
  return exit_success;
}

} // namespace arap_tool
