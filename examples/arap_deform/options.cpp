// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The command line of arap_deform: CLI11 parses and checks every value (numbers, ranges, the enum
// choices from one table each, the energies from their tags) and words the errors; what is left here
// depends on several options at once.

#include "options.h"

#include <ARAP/Solver/Option_names.h>
#include <ARAP/Meshing/tetgen_switches.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <system_error>
#include <utility>
#include <vector>

#ifndef ARAP_DATA_DIR
// Built outside the project's CMake: look for the bundled data relative to the working directory.
#define ARAP_DATA_DIR "data"
#endif

namespace arap_tool {

namespace {

namespace fs = std::filesystem;

template <class Enum>
using Choices = ARAP::Option_names<Enum>;

const Choices<ARAP::Acceleration>& accelerations = ARAP::acceleration_names();
const Choices<ARAP::Smooth_rotation_update>& updates = ARAP::smooth_rotation_update_names();
const Choices<ARAP::Negative_weights>& weight_modes = ARAP::negative_weights_names();
const Choices<ARAP::Unconstrained_parts>& part_modes = ARAP::unconstrained_parts_names();
const Choices<ARAP::Edge_weights>& edge_weights = ARAP::edge_weights_names();

// An enum option: CLI::IsMember checks the name (its message lists the valid ones), then the value
// is the table's.
template <class Enum>
CLI::Option* add_choice(CLI::App& app, const std::string& name, Enum& value, const Choices<Enum>& choices,
                        const std::string& help, const char* type)
{
  return app
    .add_option_function<std::string>(
      name,
      [&value, &choices](const std::string& text) {
        if(const Enum* v = ARAP::find_option(choices, text))
          value = *v;
      },
      help)
    ->check(CLI::IsMember(choices))
    ->default_str(ARAP::option_name(choices, value))
    ->type_name(type);
}

// A finite number >= 0: CLI::NonNegativeNumber lets NaN through and words its range with 300 digits.
const CLI::Validator finite_non_negative(
  [](std::string& text) {
    double v = 0;
    if(!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) || v < 0)
      return "Value " + text + " is not a finite number >= 0";
    return std::string();
  },
  "FINITE >= 0", "finite non-negative number");

const CLI::Validator finite_positive(
  [](std::string& text) {
    double v = 0;
    if(!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) || !(v > 0))
      return "Value " + text + " is not a finite number > 0";
    return std::string();
  },
  "FINITE > 0", "finite positive number");

std::string usage_footer()
{
  std::size_t width = 0;
  for(const Energy_info& e : energies())
    width = (std::max)(width, e.name.size());
  std::string energies_help = "\nEnergies (--energy):\n";
  for(const Energy_info& e : energies())
    energies_help += "  " + e.name + std::string(width + 2 - e.name.size(), ' ') + e.summary +
                     (e.family == ARAP::Energy_family::volume ? " (through the volume)" : "") + "\n";
  return energies_help + R"(
Defaults: MESH is the bundled cactus; --sel and --def are MESH with the extension
replaced by .sel and .def; --out is <MESH's name without extension>_deformed.off in
the current directory. The handle (status 2) vertices go to the .def transform of
their rest positions (or each to its line of --targets), the other ROI (status 1)
vertices are free, the rest is fixed.

The tet-* energies deform the closed surface as the boundary of its inside, which
TetGen (AGPL; --tetgen replaces its switches) or, with --mesher cgal, CGAL's Mesh_3
(GPL) tetrahedralizes; interior vertices are free.
A tetrahedral MESH (.mesh, .node/.ele, .vtk, .vtu) is deformed as it is by the
tet-* energies (default )" + std::string(ARAP::Default_volume_energy::name()) + R"(), its .sel over all its vertices; --out
writes it as .mesh, .node, .vtk, .vtu, or its boundary as .off, .obj, .ply, .stl.

Progress: on a terminal, one line updated in place; otherwise a line at the first
iteration, then every tenth of --iterations or every 5 s; --verbose prints every
iteration, --quiet only errors.

Exit status: 0 success, 2 usage error, 3 unreadable or invalid input file (also an
open or self-intersecting surface for tet-*), 4 deformation failed (empty ROI,
degenerate triangle, unconstrained region, TetGen cannot mesh the inside...),
5 output not writable, 1 internal error. On failure no output file is changed.
See doc/arap_deform.md for the full manual.)";
}

// Two spellings of one file (relative and absolute, through symbolic or hard links).
bool same_file(const std::string& a, const std::string& b)
{
  std::error_code ec;
  if(fs::exists(a, ec) && fs::exists(b, ec))
    return fs::equivalent(a, b, ec);
  const fs::path ca = fs::weakly_canonical(a, ec);
  if(ec)
    return a == b;
  const fs::path cb = fs::weakly_canonical(b, ec);
  if(ec)
    return a == b;
  return ca == cb;
}

} // namespace

std::string lower_extension(const std::string& path)
{
  std::string ext = fs::path(path).extension().string();
  for(char& c : ext)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

bool is_tetrahedral_mesh_file(const std::string& path)
{
  const std::string ext = lower_extension(path);
  return ext == ".mesh" || ext == ".node" || ext == ".ele" || ext == ".vtk" || ext == ".vtu";
}

std::string tetgen_companion_of(const std::string& path)
{
  const std::string ext = lower_extension(path);
  if(ext != ".node" && ext != ".ele")
    return std::string();
  return fs::path(path).replace_extension(ext == ".node" ? ".ele" : ".node").string();
}

std::string name_of(ARAP::Acceleration a) { return ARAP::option_name(accelerations, a); }
std::string name_of(ARAP::Smooth_rotation_update u) { return ARAP::option_name(updates, u); }
std::string name_of(ARAP::Negative_weights w) { return ARAP::option_name(weight_modes, w); }
std::string name_of(ARAP::Unconstrained_parts u) { return ARAP::option_name(part_modes, u); }
std::string name_of(ARAP::Edge_weights w) { return ARAP::option_name(edge_weights, w); }

void notice(const Options& o, const std::string& text)
{
  if(!o.quiet())
    std::cerr << program << ": " << text << std::endl;
}

std::optional<int> parse_command_line(int argc, char** argv, Options& o)
{
  CLI::App app("As-rigid-as-possible deformation of a surface mesh (OFF, OBJ, PLY, STL) or a tetrahedral mesh "
               "(MEDIT .mesh, TetGen .node/.ele, VTK .vtk/.vtu).",
               program);
  app.footer(usage_footer());
  app.get_formatter()->column_width(34);

  const std::string smooth = smooth_energy_names();
  // The inputs are checked when read, not with CLI::ExistingFile: a missing input file is exit 3,
  // not a usage error.
  app.add_option("MESH", o.mesh,
                 "input mesh: a surface (.off, .obj, .ply or .stl; polygon faces deform with the surface energies) or a "
                 "tetrahedral mesh (.mesh, .node with its .ele, .vtk, .vtu), deformed as it is by the tet-* energies")
    ->type_name("FILE");
  app.add_option("--sel", o.selection, "vertex selection: 0 fixed, 1 region of interest, 2 handle")->type_name("FILE");
  CLI::Option* def = app.add_option("--def", o.transform, "4x4 affine handle transform")->type_name("FILE");
  app.add_option("--targets", o.targets,
                 "a target per handle vertex instead of --def, one 'vertex x y z' line each (several handle groups "
                 "moved differently)")
    ->type_name("FILE")
    ->excludes(def);
  app.add_option("--energy", o.energy, "the energy to minimise (the list below)")
    ->check(CLI::IsMember(energy_names()))
    ->type_name("NAME")
    ->capture_default_str();
  app.add_option("--iterations", o.iterations, "at most N local-global iterations")
    ->check(CLI::Range(0u, std::numeric_limits<unsigned>::max()))
    ->type_name("N")
    ->capture_default_str();
  app.add_option("--tolerance", o.tolerance,
                 "stop when the relative energy change is below T (CGAL's rule; given alone it replaces the "
                 "default --converge-to); 0 runs all N")
    ->check(finite_non_negative)
    ->type_name("T")
    ->capture_default_str();
  app.add_option("--converge-to", o.converge_to,
                 "stop when the estimated distance to the minimum is below D of the bounding-box diagonal "
                 "(default without --tolerance); 0: --tolerance's rule")
    ->check(finite_non_negative)
    ->type_name("D")
    ->capture_default_str();
  app.add_option("--alpha", o.alpha, "rotation smoothness weight of " + smooth)
    ->check(finite_non_negative)
    ->type_name("A")
    ->capture_default_str();
  add_choice(app, "--sr-update", o.sr_update, updates, "rotation update of " + smooth + " (gauss-seidel: CGAL's)",
             "MODE");
  add_choice(app, "--negative-weights", o.negative_weights, weight_modes,
             "keep (the cotangent weights as CGAL has them) or clamp (negative term weights become 0)", "MODE");
  add_choice(app, "--weights", o.weights, edge_weights,
             "the surface energies' weights: cotangent (CGAL's), intrinsic-delaunay (the cotangent weights of the "
             "intrinsic Delaunay triangulation, non-negative edge weights on obtuse triangles) or uniform",
             "WEIGHTS");
  add_choice(app, "--unconstrained-parts", o.unconstrained_parts, part_modes,
             "keep (hold in place, with a notice) or fail (exit 4, as CGAL) a part of the region that no fixed "
             "or handle vertex holds (surface energies)",
             "MODE");
  add_choice(app, "--accelerate", o.accelerate, accelerations,
             "automatic (newton-krylov, or anderson for " + smooth + "), anderson, lbfgs, newton (L-BFGS, then "
             "Newton near the minimum, each Newton round a factorization), newton-krylov (truncated Newton by "
             "conjugate gradients, no factorization beyond the Laplacian's), or none for the plain iteration "
             "(equal to CGAL's); " + smooth + " run anderson for lbfgs, newton and newton-krylov",
             "METHOD");
  app.add_option("--tetgen", o.tetgen, std::string("TetGen switches for the tet-* energies (default ") +
                                         default_tetgen_switches + ")")
    ->type_name("SWITCHES");
  app.add_option("--mesher", o.mesher,
                 "tet-* energies: the mesher of the surface's inside, tetgen (AGPL) or cgal (CGAL's Mesh_3, GPL; closed "
                 "surfaces only, no alpha wrap)")
    ->check(CLI::IsMember({"tetgen", "cgal"}))
    ->type_name("MESHER")
    ->capture_default_str();
  app.add_flag("--wrap", o.wrap,
               "tet-* energies: deform through the solid of the surface's alpha wrap, as is done anyway when "
               "TetGen cannot mesh the surface as it is (open, self-intersecting, several parts)");
  app.add_option("--wrap-alpha", o.wrap_alpha,
                 "alpha of the wrap, in the mesh's units; 0: the bounding box diagonal / 20")
    ->check(CLI::NonNegativeNumber)
    ->type_name("LENGTH");
  app.add_option("--wrap-offset", o.wrap_offset,
                 "distance of the wrap from the surface, in the mesh's units; 0: alpha / 30")
    ->check(CLI::NonNegativeNumber)
    ->type_name("LENGTH");
  // More threads than this only adds scheduling overhead and is almost certainly a typo.
  app.add_option("--threads", o.threads, "threads of the local step, 0 = every core")
    ->check(CLI::Range(0u, 1024u))
    ->type_name("K")
    ->capture_default_str();
  app.add_option("--rigidity", o.rigidity,
                 "rigidity weight of each rotation cell: one number >= 0 per vertex, as --sel (through the volume, the "
                 "inside takes the nearest surface vertex's; a tetrahedral MESH with tet-elements: one per tetrahedron)")
    ->type_name("FILE");
  app.add_option("--soft-handles", o.soft_handles,
                 "make the handles (status 2) soft, pulling with weight W (1: as hard as the cells hold)")
    ->check(finite_positive)
    ->type_name("W");
  app.add_option("--point-handles", o.point_handles,
                 "soft handles at points of faces: lines 'face b0 b1 b2 x y z weight' (a tetrahedral MESH: points of "
                 "tetrahedra, 'tet b0 b1 b2 b3 x y z weight')")
    ->type_name("FILE");
  app.add_option("--out", o.out,
                 "deformed mesh; the extension chooses the format (a tetrahedral MESH: .mesh, .node, .vtk, .vtu, or "
                 ".off, .obj, .ply, .stl for its boundary surface)")
    ->type_name("FILE");
  app.add_option("--stats", o.stats, "write timings, iterations and energies as JSON")->type_name("FILE.json");
  CLI::Option* quiet = app.add_flag_callback(
    "--quiet", [&o] { o.verbosity = Verbosity::quiet; }, "no progress or notices on stderr (errors are still printed)");
  app.add_flag_callback("--verbose", [&o] { o.verbosity = Verbosity::verbose; }, "one progress line per iteration")
    ->excludes(quiet);

  try
  {
    app.parse(argc, argv);
  }
  catch(const CLI::CallForHelp&)
  {
    std::cout << app.help();
    return exit_success;
  }
  catch(const CLI::ParseError& e)
  {
    std::cerr << program << ": error: " << e.what() << "\n"
              << "Run '" << program << " --help' for usage." << std::endl;
    return exit_usage;
  }
  o.mesh_given = app.count("MESH") > 0;
  o.energy_given = app.count("--energy") > 0;
  o.selection_given = app.count("--sel") > 0;
  o.transform_given = app.count("--def") > 0;
  o.targets_given = app.count("--targets") > 0;
  o.alpha_given = app.count("--alpha") > 0;
  o.tolerance_given = app.count("--tolerance") > 0;
  o.converge_to_given = app.count("--converge-to") > 0;
  const ARAP::Run_policy rule = ARAP::stopping_rule(o.tolerance_given ? &o.tolerance : nullptr,
                                                    o.converge_to_given ? &o.converge_to : nullptr);
  o.tolerance = rule.tolerance;
  o.converge_to = rule.converge_to;
  o.sr_update_given = app.count("--sr-update") > 0;
  o.weights_given = app.count("--weights") > 0;
  o.tetgen_given = app.count("--tetgen") > 0;
  o.mesher_given = app.count("--mesher") > 0;
  return std::nullopt;
}

void complete_options(Options& o)
{
  auto usage = [](const std::string& m) { return Tool_error{exit_usage, m}; };
  if(!o.mesh_given)
    o.mesh = std::string(ARAP_DATA_DIR) + "/botsch08/cactus.off";
  if(o.mesh.empty())
    throw usage("the MESH argument is empty");
  o.tet_input = is_tetrahedral_mesh_file(o.mesh);
  if(o.tet_input)
  {
    if(!o.energy_given)
      o.energy = ARAP::Default_volume_energy::name();
    else if(o.energy_info().family != ARAP::Energy_family::volume)
      throw usage("MESH " + o.mesh + " is a tetrahedral mesh, and --energy " + o.energy +
                  " deforms surfaces; choose a volume energy (" + energy_names_of(ARAP::Energy_family::volume) +
                  "), or give the surface (.off, .obj, .ply, .stl) instead");
  }
  if(!o.selection_given)
    o.selection = fs::path(o.mesh).replace_extension(".sel").string();
  if(!o.transform_given && !o.targets_given)
    o.transform = fs::path(o.mesh).replace_extension(".def").string();
  if(o.targets_given && o.targets.empty())
    throw usage("--targets names no file");
  if(o.out.empty())
  {
    const std::string ext = lower_extension(o.mesh);
    o.out = fs::path(o.mesh).stem().string() + "_deformed" + (!o.tet_input ? ".off" : ext == ".ele" ? ".node" : ext);
  }

  const std::string ext = lower_extension(o.out);
  const bool surface_out = ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl";
  if(is_tetrahedral_mesh_file(o.out) && !o.tet_input)
    throw usage("--out " + o.out + ": a tetrahedral mesh is written only from a tetrahedral MESH (.mesh, .node, "
                ".vtk, .vtu); for a surface use .off, .obj, .ply or .stl");
  if(ext == ".ele")
    throw usage("--out " + o.out + ": name the TetGen output by its .node; the .ele is written beside it");
  if(!surface_out && !is_tetrahedral_mesh_file(o.out))
    throw usage("--out " + o.out + ": unsupported extension '" + fs::path(o.out).extension().string() + "'; use " +
                (o.tet_input ? ".mesh, .node, .vtk, .vtu (or .off, .obj, .ply, .stl for the boundary surface)"
                             : ".off, .obj, .ply or .stl"));
  // The files read and written, a TetGen pair counting as both of its files.
  std::vector<std::string> inputs{o.mesh, o.selection, o.targets_given ? o.targets : o.transform}, outputs{o.out};
  if(!tetgen_companion_of(o.mesh).empty())
    inputs.push_back(tetgen_companion_of(o.mesh));
  if(!tetgen_companion_of(o.out).empty())
    outputs.push_back(tetgen_companion_of(o.out));
  for(const std::string& input : inputs)
  {
    for(const std::string& output : outputs)
      if(same_file(output, input))
        throw usage("--out " + o.out + " is the input file " + input + "; arap_deform never overwrites its inputs");
    if(!o.stats.empty() && same_file(o.stats, input))
      throw usage("--stats " + o.stats + " is the input file " + input + "; arap_deform never overwrites its inputs");
  }
  for(const std::string& output : outputs)
    if(!o.stats.empty() && same_file(o.stats, output))
      throw usage("--stats and --out name the same file " + output);

  if(o.energy_info().family == ARAP::Energy_family::volume && !o.tet_input && o.weights_given)
    throw usage("--weights applies to the surface energies only: the tet-* energies have the tetrahedra's cotangent "
                "weights; choose a surface --energy");
  for(const std::string* input : {&o.rigidity, &o.point_handles})
    if(!input->empty())
      for(const std::string& output : outputs)
        if(same_file(output, *input) || (!o.stats.empty() && same_file(o.stats, *input)))
          throw usage("an output file is the input file " + *input + "; arap_deform never overwrites its inputs");

  if(!o.energy_info().smooth_rotations)
  {
    const std::string smooth = smooth_energy_names();
    if(o.alpha_given)
      notice(o, "note: --alpha only affects --energy " + smooth + "; ignored");
    if(o.sr_update_given)
      notice(o, "note: --sr-update only affects --energy " + smooth + "; ignored");
  }
  if(o.tetgen_given)
  {
    if(!o.tetgen.empty() && o.tetgen[0] == '-')
      o.tetgen.erase(0, 1); // as typed for the tetgen program
    if(o.tetgen.empty())
      throw usage(std::string("--tetgen needs TetGen's switches, e.g. ") + default_tetgen_switches);
    // Refused before anything is read: some switches end TetGen's process or never return.
    if(const std::string problem = ARAP::tetgen_switches_problem(o.tetgen); !problem.empty())
      throw usage("--tetgen: " + problem);
    if(o.energy_info().family != ARAP::Energy_family::volume)
      notice(o, "note: --tetgen only affects the tet-* energies; ignored");
    else if(o.tet_input)
      notice(o, "note: --tetgen: a tetrahedral MESH is deformed as it is, TetGen does not run; ignored");
  }
  if(o.mesher == "cgal" && o.energy_info().family == ARAP::Energy_family::volume && !o.tet_input)
  {
    // The wrap and --tetgen are TetGen's: with them TetGen would run after all.
    if(o.wrap || o.wrap_alpha > 0 || o.wrap_offset > 0)
      throw usage("--mesher cgal meshes a closed surface's inside with Mesh_3; --wrap, --wrap-alpha and --wrap-offset "
                  "mesh the alpha wrap with TetGen: use --mesher tetgen for them");
    if(o.tetgen_given)
      throw usage("--tetgen gives TetGen's switches, and --mesher cgal does not run TetGen; drop one of them");
  }
  if(o.mesher_given && o.energy_info().family != ARAP::Energy_family::volume)
    notice(o, "note: --mesher only affects the tet-* energies; ignored");
  else if(o.mesher_given && o.tet_input)
    notice(o, "note: --mesher: a tetrahedral MESH is deformed as it is, nothing is meshed; ignored");
  if((o.wrap || o.wrap_alpha > 0 || o.wrap_offset > 0) && o.energy_info().family != ARAP::Energy_family::volume)
    notice(o, "note: --wrap, --wrap-alpha and --wrap-offset only affect the tet-* energies; ignored");
  else if((o.wrap || o.wrap_alpha > 0 || o.wrap_offset > 0) && o.tet_input)
    notice(o, "note: --wrap, --wrap-alpha and --wrap-offset: a tetrahedral MESH is deformed as it is; ignored");
}

} // namespace arap_tool
