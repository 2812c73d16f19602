// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The end of a run: the statistics record (keys in the order doc/arap_deform.md documents), the
// outputs, and the summary line.

#include "output.h"
#include "report.h"

#include <ARAP/Solver/internal/parallel.h>

#include <CGAL/Bbox_3.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <vector>

#ifndef ARAP_VERSION
#define ARAP_VERSION "unknown"
#endif

namespace arap_tool {

namespace {

Stats make_stats(const Options& o, const Selection_input& in, std::size_t vertices, std::size_t faces,
                 const Deformation_result& r, double max_displacement, double diagonal)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool smooth = o.energy_info().smooth_rotations;
  const ARAP::Run_report& run = r.run;
  const std::optional<Tetrahedralization>& tet = r.tetrahedralization;
  // Keys the other energies do not use are null rather than absent: scripts read one schema.
  auto or_null = [](bool given, auto value) { return given ? Stats(value) : Stats(nullptr); };
  Stats s = Stats::object();
  s["tool"] = program;
  s["version"] = ARAP_VERSION;
  s["mesh"] = o.mesh;
  s["selection"] = o.selection;
  s["transform"] = or_null(!o.targets_given, o.transform);
  s["targets"] = or_null(o.targets_given, o.targets);
  s["output"] = o.out;
  s["vertices"] = vertices;
  s["faces"] = faces;
  s["roi_vertices"] = in.roi;
  s["control_vertices"] = in.control;
  s["free_vertices"] = in.roi - in.control;
  s["energy"] = o.energy;
  s["alpha"] = or_null(smooth, o.alpha);
  s["sr_update"] = or_null(smooth, name_of(o.sr_update));
  s["accelerate"] = name_of(acceleration_run(o));
  s["accelerate_requested"] = name_of(o.accelerate);
  s["fallbacks"] = run.fallbacks;
  s["newton_rounds"] = run.newton_rounds;
  s["newton_krylov_rounds"] = run.newton_krylov_rounds;
  s["cg_iterations"] = run.cg_iterations;
  s["hessian_products"] = run.hessian_products;
  s["threads"] = o.threads;
#if defined(ARAP_HAS_TBB)
  s["threads_used"] = o.threads == 0 ? ARAP::internal::default_thread_count() : o.threads;
#else
  s["threads_used"] = 1;
#endif
  s["max_iterations"] = o.iterations;
  // Which rule the run was asked to stop on: the distance rule reads converge_to, CGAL's the tolerance.
  s["tolerance"] = o.tolerance;
  s["converge_to"] = o.converge_to;
  s["stopping_rule"] = o.converge_to > 0 ? "distance" : "energy";
  s["iterations"] = run.iterations;
  s["converged"] = run.converged;
  s["stop_reason"] = ARAP::to_string(run.stop);
  s["estimated_distance"] = run.estimated_distance;
  s["gradient_norm"] = run.gradient_norm;
  s["factorization"] = r.factorization;
  s["negative_weights"] = name_of(o.negative_weights);
  s["weight_terms"] = r.weights.terms;
  s["negative_weight_terms"] = r.weights.negative;
  s["clamped_weight_terms"] = r.weights.clamped;
  s["weights"] = name_of(o.weights);
  s["intrinsic_flips"] = r.intrinsic_flips;
  s["degenerate_faces"] = r.degenerate_faces;
  s["vertex_copies"] = r.vertex_copies;
  s["reoriented_faces"] = r.reoriented_faces;
  s["kept_parts"] = r.kept_parts;
  s["kept_part_vertices"] = r.kept_part_vertices;
  s["most_negative_weight"] = r.weights.most_negative;
  s["tet_vertices"] = or_null(bool(tet), tet ? tet->vertices : 0);
  s["tets"] = or_null(bool(tet), tet ? tet->tets : 0);
  // A tetrahedral mesh file is deformed as it is: no meshing ran.
  const bool meshed = tet && tet->path != "tet-mesh-file";
  const bool tetgen = meshed && tet->mesher == "tetgen", mesh_3 = meshed && tet->mesher == "cgal";
  s["mesher"] = or_null(meshed, meshed ? tet->mesher : std::string());
  s["tetgen_switches"] = or_null(tetgen, tetgen ? tet->switches : std::string());
  s["tetgen_seconds"] = or_null(tetgen, tetgen ? tet->seconds : 0.0);
  s["mesh_3_criteria"] = or_null(mesh_3, mesh_3 ? tet->switches : std::string());
  s["mesh_3_seconds"] = or_null(mesh_3, mesh_3 ? tet->seconds : 0.0);
  const bool wrapped = tet && tet->path == "wrap";
  s["volume_path"] = or_null(bool(tet), tet ? tet->path : std::string());
  s["wrap_alpha"] = or_null(wrapped, wrapped ? tet->wrap_alpha : 0.0);
  s["wrap_offset"] = or_null(wrapped, wrapped ? tet->wrap_offset : 0.0);
  s["wrap_vertices"] = or_null(wrapped, wrapped ? tet->wrap_vertices : 0);
  s["wrap_faces"] = or_null(wrapped, wrapped ? tet->wrap_faces : 0);
  s["wrap_seconds"] = or_null(wrapped, wrapped ? tet->wrap_seconds : 0.0);
  s["unconstrained_parts"] = or_null(wrapped, wrapped ? tet->unconstrained_parts : 0);
  s["wrap_embedded_vertices"] = or_null(wrapped, wrapped ? tet->embedded_vertices : 0);
  s["meshing_peak_memory_mb"] = or_null(meshed, meshed ? tet->peak_memory_mb : 0.0);
  s["inverted_tetrahedra"] = or_null(tet && !meshed, tet && !meshed ? tet->inverted_tetrahedra : 0);
  s["read_seconds"] = in.read_seconds;
  s["preprocess_seconds"] = r.preprocess_seconds;
  s["deform_seconds"] = r.deform_seconds;
  s["seconds_per_iteration"] = run.iterations > 0 ? r.deform_seconds / run.iterations : nan;
  s["final_energy"] = run.energy_trace.empty() ? nan : run.energy_trace.back();
  // The final energy's two parts: the cells' (rigidity, with the smoothness) and the soft handles'.
  s["final_handle_energy"] = run.handle_trace.empty() ? nan : run.handle_trace.back();
  s["final_rigidity_energy"] = run.energy_trace.empty() ? nan : run.energy_trace.back() - run.handle_trace.back();
  s["rigidity"] = or_null(!o.rigidity.empty(), o.rigidity);
  s["soft_handles"] = or_null(o.soft_handles > 0, o.soft_handles);
  s["point_handles"] = or_null(!o.point_handles.empty(), o.point_handles);
  s["max_displacement"] = max_displacement;
  s["bbox_diagonal"] = diagonal;
  s["energy_trace"] = run.energy_trace;
  s["handle_trace"] = run.handle_trace;
  s["distance_trace"] = run.distance_trace;
  s["gradient_trace"] = run.gradient_trace;
  return s;
}

// Why the run stopped, for the summary line: "converged" only when the rule asked for held.
std::string stop_summary(const Options& o, const ARAP::Run_report& run)
{
  std::ostringstream m;
  switch(run.stop)
  {
    case ARAP::Stop_reason::distance_rule:
      m << "converged: estimated distance to the minimum " << run.estimated_distance << " of the diagonal";
      break;
    case ARAP::Stop_reason::energy_rule:
      m << "converged by the relative-energy rule; estimated distance to the minimum " << run.estimated_distance
        << " of the diagonal";
      break;
    case ARAP::Stop_reason::budget:
    case ARAP::Stop_reason::failed:
    case ARAP::Stop_reason::interrupted: // the tool sets no interrupt
      if(o.converge_to > 0 || o.tolerance > 0)
        m << "iteration limit reached, ";
      m << "estimated distance to the minimum " << run.estimated_distance << " of the diagonal";
      break;
  }
  return m.str();
}

} // namespace

void finish_deformation(const Options& o, const Selection_input& in, const std::vector<Point>& current,
                        std::size_t faces, const Deformation_result& r, const std::function<void(const Stats*)>& write)
{
  double max_displacement = 0;
  CGAL::Bbox_3 box;
  for(std::size_t v = 0; v < current.size(); ++v)
  {
    const Point& p = in.rest[v];
    box += p.bbox();
    max_displacement = (std::max)(max_displacement, std::sqrt(CGAL::squared_distance(p, current[v])));
  }
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));

  std::optional<Stats> stats;
  if(!o.stats.empty())
    stats = make_stats(o, in, current.size(), faces, r, max_displacement, diagonal);
  write(stats ? &*stats : nullptr);

  const unsigned iterations = r.run.iterations;
  std::ostringstream summary;
  summary << iterations << (iterations == 1 ? " iteration" : " iterations") << " in " << r.deform_seconds << " s";
  summary << " (" << stop_summary(o, r.run) << ")";
  summary << "; largest displacement " << max_displacement;
  if(diagonal > 0)
    summary << " (" << 100 * max_displacement / diagonal << "% of the bounding-box diagonal)";
  summary << "; wrote " << o.out;
  if(!o.stats.empty())
    summary << " and " << o.stats;
  notice(o, summary.str());
}

void finish(const Options& o, const Surface_input& in, Deformation_result r)
{
  // A repaired file is written back with its own vertices and faces; its vertices' copies are where
  // their vertices are.
  const Mesh_repair& repair = in.repair;
  const std::size_t n = repair.repaired() ? repair.file_vertices : std::size_t(num_vertices(in.mesh));
  std::vector<Point> current;
  current.reserve(n);
  for(std::size_t v = 0; v < n; ++v)
    current.push_back(in.mesh.point(Vertex(static_cast<Mesh::size_type>(v))));
  r.vertex_copies = repair.repaired() ? repair.copies() : 0;
  r.reoriented_faces = repair.reoriented_faces;
  finish_deformation(o, in, current, std::size_t(num_faces(in.mesh)), r, [&](const Stats* stats) {
    write_outputs(o, repair.repaired() ? polygon_soup_text(current, repair.faces, o.out) : mesh_text(in.mesh, o.out),
                  stats);
  });
}

} // namespace arap_tool
