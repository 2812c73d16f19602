// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_REPORT_H
#define ARAP_DEFORM_REPORT_H

// What one deformation did, whatever the energy, and what the tool says about it: the notes
// (report.cpp), the statistics and the summary (stats.cpp).

#include "input.h"
#include "json_text.h"
#include "options.h"

#include <ARAP/Solver/Solver_options.h>

#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace arap_tool {

// The tetrahedral mesh the tet-* energies deform.
struct Tetrahedralization
{
  std::size_t vertices = 0;
  std::size_t tets = 0;
  std::string switches;
  double seconds = 0;
  // The mesher of the inside: "tetgen" (switches: TetGen's) or "cgal" (Mesh_3; switches: its
  // criteria); the wrap is always meshed by TetGen.
  std::string mesher = "tetgen";
  // The solid: "surface" (the input's inside), "wrap" (the inside of its alpha wrap, below) or
  // "tet-mesh-file" (the input itself, a tetrahedral mesh: no meshing, switches and seconds unused).
  std::string path = "surface";
  double wrap_alpha = 0;
  double wrap_offset = 0;
  std::size_t wrap_vertices = 0;
  std::size_t wrap_faces = 0;
  double wrap_seconds = 0;
  std::size_t unconstrained_parts = 0; // parts of the wrapped solid left in place
  std::size_t embedded_vertices = 0;   // mesh vertices TetGen did not insert, embedded in a tetrahedron
  double peak_memory_mb = 0;           // the process's peak resident memory after meshing
  // tetrahedra of a tetrahedral mesh file whose orientation the deformation changed (not counted on
  // the other paths, whose tetrahedral mesh is not written)
  std::size_t inverted_tetrahedra = 0;
};

struct Deformation_result
{
  ARAP::Run_report run; // the solver's: iterations, convergence, fallbacks, Newton rounds, energy trace
  double preprocess_seconds = 0;
  double deform_seconds = 0;
  std::string factorization;
  ARAP::Weight_summary weights;
  std::size_t intrinsic_flips = 0;                  // edges the intrinsic Delaunay triangulation flipped
  std::size_t degenerate_faces = 0;                 // zero-area triangles, which contribute no energy
  std::size_t vertex_copies = 0, reoriented_faces = 0; // how a file's faces were made a mesh (Mesh_repair)
  std::size_t kept_parts = 0, kept_part_vertices = 0; // parts no fixed or handle vertex holds, kept in place
  std::optional<Tetrahedralization> tetrahedralization; // unset for the surface energies
};

inline double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The method that runs: energies with smooth rotations run Anderson for L-BFGS and Newton, whose
// gradient needs rotations with a closed-form minimiser.
ARAP::Acceleration acceleration_run(const Options& o);

// ", Anderson acceleration" and the like, for the line that says what is deformed.
std::string acceleration_notice(const Options& o);

// Negative weights are legitimate (obtuse angles) but can fold the result: the user should know.
void report_weights(const Options& o, const Deformation_result& r);

// Measures the result (`current`, vertex i moved from in.rest[i]), has `write` write the outputs (with
// the statistics for --stats, null without) and prints the summary. `current` holds the file's
// vertices, which the stats count: in.rest may hold more (a repaired surface's copies, after them).
// `faces` is the stats' face count.
void finish_deformation(const Options& o, const Selection_input& in, const std::vector<Point>& current,
                        std::size_t faces, const Deformation_result& r, const std::function<void(const Stats*)>& write);

// finish_deformation() for a surface: --out is the deformed surface.
// `r` is taken by value: the repair's counts are added to it.
void finish(const Options& o, const Surface_input& in, Deformation_result r);

} // namespace arap_tool

#endif // ARAP_DEFORM_REPORT_H
