// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The volume driver: the closed surface deformed as the boundary of its inside, which TetGen
// (ARAP::deform_surface_through_volume) or CGAL's Mesh_3 (--mesher cgal,
// ARAP::deform_surface_through_mesh_3) tetrahedralizes, with the tag of --energy, or through its
// alpha wrap. The meshing runs once, in a child process (mesh_in_child(), child_meshing.h), so that a
// crash in it ends the child, not the tool (without TetGen, Mesh_3 runs in process).

#include "child_meshing.h"
#include "progress.h"
#include "report.h"
#include "run.h"

// The Mesh_3 path needs no TetGen: a build without it deforms through the volume with --mesher cgal.
#include <ARAP/Meshing/mesh_3_tetrahedralize.h>
#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_3.h>
#include <ARAP/Energies/Volume_energy_tags.h>
#include <ARAP/deform_surface_through_volume.h>
#if defined(ARAP_TETGEN_ENABLED)
#include <ARAP/deform_surface_through_wrap.h>
#include <ARAP/Meshing/tetrahedralize.h>
#endif

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

#include <string>
#include <utility>
#include <vector>

namespace arap_tool {

namespace {

// TetGen's library prints with printf on standard output, which the tool keeps for --help: while it
// runs, file descriptor 1 goes to standard error (to /dev/null with --quiet).
class Stdout_to_stderr
{
public:
  explicit Stdout_to_stderr(bool discard)
  {
    std::cout.flush();
    std::fflush(stdout);
    m_saved = ::dup(STDOUT_FILENO);
    const int target = discard ? ::open("/dev/null", O_WRONLY | O_CLOEXEC) : ::dup(STDERR_FILENO);
    if(m_saved >= 0 && target >= 0)
      ::dup2(target, STDOUT_FILENO);
    if(target >= 0)
      ::close(target);
  }
  ~Stdout_to_stderr()
  {
    std::fflush(stdout);
    if(m_saved >= 0)
    {
      ::dup2(m_saved, STDOUT_FILENO);
      ::close(m_saved);
    }
  }
  Stdout_to_stderr(const Stdout_to_stderr&) = delete;
  Stdout_to_stderr& operator=(const Stdout_to_stderr&) = delete;

private:
  int m_saved = -1;
};

// The named parameters of every volume path but the mesher's, from the options.
auto deformation_parameters(const Options& o, Progress_display& progress)
{
  return ARAP::parameters::record_energy(
    !o.stats.empty(),
    ARAP::parameters::progress(
      ARAP::Progress_callback(progress.callback()),
      ARAP::parameters::threads(
        o.threads,
        ARAP::parameters::sr_alpha(
          o.alpha,
          ARAP::parameters::smooth_rotation_update(
            o.sr_update,
            ARAP::parameters::acceleration(
              o.accelerate,
              ARAP::parameters::negative_weights(
                o.negative_weights,
                ARAP::parameters::converge_to(
                  o.converge_to,
                  ARAP::parameters::tolerance(o.tolerance,
                                              CGAL::parameters::number_of_iterations(o.iterations))))))))));
}

// The named parameters of the volume paths: TetGen's switches too when TetGen is there.
auto volume_parameters(const Options& o, Progress_display& progress)
{
#if defined(ARAP_TETGEN_ENABLED)
  return ARAP::parameters::tetgen_switches(o.tetgen, deformation_parameters(o, progress));
#else
  return deformation_parameters(o, progress);
#endif
}

// The handle energies of the selection (--soft-handles: every handle soft, --point-handles: points of
// faces, which are points of the solid) added to `np`, and `f` called with the result, with
// --rigidity's weights per surface vertex (the library carries them to the solid's cells) or without
// them (nothing scaled). Empty soft weights and points are the plain run.
template <class NamedParameters, class F>
void with_handle_parameters(const Options& o, const Surface_input& in, std::size_t controls, const NamedParameters& np,
                            const F& f)
{
  const auto handles = ARAP::parameters::point_handles(
    in.point_handles,
    ARAP::parameters::soft_controls(o.soft_handles > 0 ? std::vector<double>(controls, o.soft_handles) : std::vector<double>(),
                                    np));
  if(in.rigidity.empty())
    f(handles);
  else
    f(ARAP::parameters::cell_weight_map(CGAL::make_property_map(in.rigidity), handles));
}

// Thrown by deform_through_volume() when TetGen cannot mesh the surface as it is but its alpha wrap can
// stand in for it: why, for the notice.
struct Needs_wrap
{
  std::string why;
};

// The selection as the through-volume functions take it: the ROI vertices, the controls and their
// targets, by vertex index, in the vertex and point types of the mesh they are given.
template <class VertexIndex, class TargetPoint>
void split_selection(const Surface_input& in, std::vector<VertexIndex>& roi, std::vector<VertexIndex>& controls,
                     std::vector<TargetPoint>& targets)
{
  for(std::size_t i = 0; i < in.status.size(); ++i)
  {
    const VertexIndex v(static_cast<typename VertexIndex::size_type>(i));
    if(in.status[i] == ARAP::IO::Selection_status::roi)
      roi.push_back(v);
    else if(in.status[i] == ARAP::IO::Selection_status::control)
    {
      controls.push_back(v);
      const Point t = in.target(i);
      targets.push_back(TargetPoint(t.x(), t.y(), t.z()));
    }
  }
}

// The surface deformed as the boundary of its inside: TetGen or Mesh_3 (--mesher) tetrahedralizes it
// (surface vertex i is tetrahedral vertex i), the surface statuses apply to the surface vertices,
// every interior vertex is free. Only TetGen's failures fall back on the wrap, which TetGen meshes.
template <class EnergyTag>
Deformation_result deform_through_volume(const Options& o, Surface_input& in)
{
  // The self-intersection check before TetGen needs exact predicates: with Simple_cartesian's,
  // near-coplanar faces (the bundled cylinder's) read as intersecting. Same vertices, same order.
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Exact_point;
  typedef CGAL::Surface_mesh<Exact_point> Exact_mesh;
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
      o.quiet(), false, [&](Meshing_result& m) {
        m.meshing = mesh_3 ? ARAP::Mesh_3_mesher()(surface, m.volume, meshing_np)
                           : ARAP::Tetgen_mesher()(surface, m.volume, meshing_np);
      });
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

  Deformation_result result;
  result.run = std::move(report.run);
  result.preprocess_seconds = report.preprocess_seconds;
  result.deform_seconds = (std::max)(0.0, report.deform_seconds - report.preprocess_seconds);
  result.factorization = report.factorization;
  result.weights = report.weights;
  report_weights(o, result);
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

#if defined(ARAP_TETGEN_ENABLED)
// The surface deformed through the solid of its alpha wrap (ARAP::deform_surface_through_wrap): every
// mesh vertex is a tetrahedral vertex, the selection applies to them, the wrap's and interior
// vertices are free.
template <class EnergyTag>
Deformation_result deform_through_wrap(const Options& o, Surface_input& in)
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
                    [&](Meshing_result& m) { m.wrap = ARAP::wrap_and_tetrahedralize(deformed, m.volume, m.vertex_of, np); });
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

  Deformation_result result;
  result.run = std::move(report.run);
  result.preprocess_seconds = report.preprocess_seconds;
  result.deform_seconds = (std::max)(0.0, report.deform_seconds - report.preprocess_seconds);
  result.factorization = report.factorization;
  result.weights = report.weights;
  report_weights(o, result);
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
#endif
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
        result = deform_through_wrap<decltype(tag)>(o, in);
#endif
      }))
    throw Tool_error{exit_internal, "energy '" + o.energy + "' is not a volume energy"};
  finish(o, in, std::move(result));
  return exit_success;
}

} // namespace arap_tool
