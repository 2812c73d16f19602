// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_OPTIONS_H
#define ARAP_DEFORM_OPTIONS_H

// The command line of arap_deform: what it sets, and its parsing (options.cpp).

#include "energies.h"
#include "tool.h"

#include <ARAP/Energies/Edge_weights.h>
#include <ARAP/Solver/Solver_options.h>

#include <optional>
#include <string>

namespace arap_tool {

// The switches of ARAP::tetrahedralize() when --tetgen is not given (what the manual documents).
inline const char* const default_tetgen_switches = "pzJYq2Q";

struct Options
{
  std::string mesh;
  std::string selection;
  std::string transform;
  std::string targets; // --targets: a target per handle vertex (instead of --def); empty: none
  std::string energy = ARAP::Default_surface_energy::name();
  unsigned iterations = ARAP::to_the_answer_policy.iterations;
  double tolerance = ARAP::to_the_answer_policy.tolerance;
  double alpha = ARAP::default_sr_alpha;
  ARAP::Smooth_rotation_update sr_update = ARAP::Smooth_rotation_update::jacobi;
  ARAP::Acceleration accelerate = ARAP::to_the_answer_policy.acceleration;
  // The distance rule: ARAP::stopping_rule() of the options given (--tolerance alone turns it off).
  double converge_to = ARAP::to_the_answer_policy.converge_to;
  ARAP::Negative_weights negative_weights = ARAP::Negative_weights::keep;
  // Unlike the library class, the tool keeps the parts nothing holds (with a notice).
  ARAP::Unconstrained_parts unconstrained_parts = ARAP::Unconstrained_parts::keep;
  ARAP::Edge_weights weights = ARAP::Edge_weights::cotangent;
  std::string tetgen; // empty: ARAP::tetrahedralize()'s default switches
  std::string mesher = "tetgen"; // --mesher: "tetgen" (ARAP::tetrahedralize) or "cgal" (ARAP::mesh_3_tetrahedralize)
  bool wrap = false;       // --wrap: through the alpha wrap even if the surface could be meshed as it is
  double wrap_alpha = 0;   // --wrap-alpha; 0: ARAP::parameters::wrap_alpha's default
  double wrap_offset = 0;  // --wrap-offset; 0: ARAP::parameters::wrap_offset's default
  unsigned threads = 0;
  std::string out;
  std::string stats;
  std::string rigidity;      // --rigidity: a weight per vertex; empty: 1 everywhere
  double soft_handles = 0;   // --soft-handles: the weight of the soft handles; 0: hard handles
  std::string point_handles; // --point-handles: soft control points on faces; empty: none
  Verbosity verbosity = Verbosity::normal;

  // MESH is a tetrahedral mesh file (.mesh, .node/.ele, .vtk, .vtu), deformed as it is.
  bool tet_input = false;

  bool energy_given = false;
  bool alpha_given = false;
  bool tolerance_given = false;
  bool converge_to_given = false;
  bool sr_update_given = false;
  bool tetgen_given = false;
  bool mesher_given = false;
  bool weights_given = false;
  bool mesh_given = false;
  bool selection_given = false;
  bool transform_given = false;
  bool targets_given = false;

  const Energy_info& energy_info() const { return *find_energy(energy); }
  bool quiet() const { return verbosity == Verbosity::quiet; }
};

// The option values as the command line and the statistics spell them.
std::string name_of(ARAP::Acceleration a);
std::string name_of(ARAP::Smooth_rotation_update u);
std::string name_of(ARAP::Negative_weights w);
std::string name_of(ARAP::Unconstrained_parts u);
std::string name_of(ARAP::Edge_weights w);

// Parses the command line into `o`; returns the exit code when the program must stop here (help,
// usage error, which it has printed).
std::optional<int> parse_command_line(int argc, char** argv, Options& o);

// Whether `path` names a tetrahedral mesh file by its extension (.mesh, .node, .ele, .vtk, .vtu).
bool is_tetrahedral_mesh_file(const std::string& path);

// The other file of a TetGen pair (.node <-> .ele), or empty if `path` is neither.
std::string tetgen_companion_of(const std::string& path);

// Checks what depends on several options and fills in the defaults that depend on others.
// \throws Tool_error (exit_usage).
void complete_options(Options& o);

} // namespace arap_tool

#endif // ARAP_DEFORM_OPTIONS_H
