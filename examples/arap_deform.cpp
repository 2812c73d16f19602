// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// arap_deform: as-rigid-as-possible deformation of a triangle mesh from the command line, with the
// selection (.sel) and handle transform (.def) files of the Botsch & Sorkine 2008 benchmark.
// The manual is doc/arap_deform.md; run `arap_deform --help` for a summary.

#include "arap_deform_io.h"

#include <ARAP/IO/Botsch08.h>
#include <ARAP/Surface_deformation_3.h>
#include <ARAP/tetgen_switches.h>
#if defined(ARAP_TETGEN_ENABLED)
#include <ARAP/deform_surface_through_volume.h>
#include <ARAP/volume_energy_tags.h>
#endif

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OBJ.h>
#include <CGAL/boost/graph/IO/STL.h>

#include <CLI/CLI.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <new>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#ifndef ARAP_DATA_DIR
// Built outside the project's CMake: look for the bundled data relative to the working directory.
#define ARAP_DATA_DIR "data"
#endif
#ifndef ARAP_VERSION
#define ARAP_VERSION "unknown"
#endif

namespace {

namespace fs = std::filesystem;

typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;

enum Exit_code
{
  exit_success = 0,
  exit_internal = 1, // a bug or the system ran out of memory
  exit_usage = 2,    // the command line is wrong
  exit_input = 3,    // an input file cannot be read or is not a valid triangle mesh / selection / transform
  exit_deform = 4,   // the inputs are valid but the deformation cannot be computed from them
  exit_output = 5    // an output file cannot be written
};

// Every failure travels as one exception to main(), which prints it once with its exit code.
struct Tool_error
{
  int code;
  std::string message;
};

const char* const program = "arap_deform";

enum class Energy_family
{
  surface,
  volume
};

struct Energy_choice
{
  const char* name;
  Energy_family family;
  bool smooth_rotations; // takes --alpha and --sr-update
};

// The switches of ARAP::tetrahedralize() when --tetgen is not given (what the manual documents).
const char* const default_tetgen_switches = "pzJYq2Q";

const Energy_choice energy_choices[] = {
  {"spokes", Energy_family::surface, false},
  {"spokes-and-rims", Energy_family::surface, false},
  {"sr-arap", Energy_family::surface, true},
  {"tet-spokes", Energy_family::volume, false},
  {"tet-spokes-and-rims", Energy_family::volume, false},
  {"tet-elements", Energy_family::volume, false},
  {"tet-sr-arap", Energy_family::volume, true},
};

std::string energy_names()
{
  std::string names;
  for(const Energy_choice& e : energy_choices)
    names += std::string(names.empty() ? "" : ", ") + e.name;
  return names;
}

const Energy_choice* find_energy(const std::string& name)
{
  for(const Energy_choice& e : energy_choices)
    if(name == e.name)
      return &e;
  return nullptr;
}

struct Options
{
  std::string mesh;
  std::string selection;
  std::string transform;
  std::string energy = "spokes-and-rims";
  unsigned iterations = 1000;
  double tolerance = 1e-6;
  double alpha = 0.02;
  std::string sr_update = "jacobi";
  std::string accelerate = "anderson";
  std::string negative_weights = "keep";
  std::string tetgen; // empty: ARAP::tetrahedralize()'s default switches
  unsigned threads = 0;

  // As typed: parsed by complete_options(), whose messages say what a valid value is.
  std::string iterations_text = "1000";
  std::string tolerance_text = "1e-6";
  std::string alpha_text = "0.02";
  std::string threads_text = "0";
  std::string out;
  std::string stats;
  bool quiet = false;

  bool alpha_given = false;
  bool sr_update_given = false;
  bool tetgen_given = false;
  bool mesh_given = false;
  bool selection_given = false;
  bool transform_given = false;
};

void notice(const Options& o, const std::string& text)
{
  if(!o.quiet)
    std::cerr << program << ": " << text << std::endl;
}

std::string lower_extension(const std::string& path)
{
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

bool is_mesh_extension(const std::string& ext)
{
  return ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl";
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

const char* const usage_footer = R"(
Defaults: MESH is the bundled cactus; --sel and --def are MESH with the extension
replaced by .sel and .def; --out is <MESH's name without extension>_deformed.off in
the current directory. The handle (status 2) vertices go to the .def transform of
their rest positions, the other ROI (status 1) vertices are free, the rest is fixed.

The tet-* energies deform the closed surface as the boundary of its inside, which
TetGen tetrahedralizes (--tetgen replaces its switches); interior vertices are free.

Exit status: 0 success, 2 usage error, 3 unreadable or invalid input file (also an
open or self-intersecting surface for tet-*), 4 deformation failed (empty ROI,
degenerate triangle, unconstrained region, TetGen cannot mesh the inside...),
5 output not writable, 1 internal error. On failure no output file is changed.
See doc/arap_deform.md for the full manual.)";

// Returns the exit code when the program must stop here (help, usage error).
std::optional<int> parse_command_line(int argc, char** argv, Options& o)
{
  CLI::App app("As-rigid-as-possible deformation of a triangle mesh (OFF, OBJ, PLY, STL).", program);
  app.footer(usage_footer);
  app.get_formatter()->column_width(34);

  app.add_option("MESH", o.mesh, "input triangle mesh: .off, .obj, .ply or .stl")->type_name("FILE");
  app.add_option("--sel", o.selection, "vertex selection: 0 fixed, 1 region of interest, 2 handle")->type_name("FILE");
  app.add_option("--def", o.transform, "4x4 affine handle transform")->type_name("FILE");
  app.add_option("--energy", o.energy,
                 "spokes, spokes-and-rims, sr-arap; through the volume (TetGen): tet-spokes, tet-spokes-and-rims, "
                 "tet-elements, tet-sr-arap")
    ->type_name("NAME")
    ->capture_default_str();
  app.add_option("--iterations", o.iterations_text, "at most N local-global iterations")
    ->type_name("N")
    ->capture_default_str();
  app.add_option("--tolerance", o.tolerance_text, "stop when the relative energy change is below T; 0 runs all N")
    ->type_name("T")
    ->capture_default_str();
  app.add_option("--alpha", o.alpha_text, "rotation smoothness weight of sr-arap and tet-sr-arap")
    ->type_name("A")
    ->capture_default_str();
  app.add_option("--sr-update", o.sr_update, "(tet-)sr-arap rotation update: jacobi or gauss-seidel (CGAL's)")
    ->type_name("MODE")
    ->capture_default_str();
  app.add_option("--negative-weights", o.negative_weights,
                 "keep (the cotangent weights as CGAL has them) or clamp (negative term weights become 0)")
    ->type_name("MODE")
    ->capture_default_str();
  app.add_option("--accelerate", o.accelerate,
                 "anderson, lbfgs, newton (L-BFGS, then Newton near the minimum), or none for the plain "
                 "iteration (equal to CGAL's); sr-arap and tet-sr-arap run anderson for lbfgs and newton")
    ->type_name("METHOD")
    ->capture_default_str();
  app.add_option("--tetgen", o.tetgen, std::string("TetGen switches for the tet-* energies (default ") +
                                         default_tetgen_switches + ")")
    ->type_name("SWITCHES");
  app.add_option("--threads", o.threads_text, "threads of the local step, 0 = every core")
    ->type_name("K")
    ->capture_default_str();
  app.add_option("--out", o.out, "deformed mesh; the extension chooses the format")->type_name("FILE");
  app.add_option("--stats", o.stats, "write timings, iterations and energies as JSON")->type_name("FILE.json");
  app.add_flag("--quiet", o.quiet, "no progress or notices on stderr (errors are still printed)");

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
  o.selection_given = app.count("--sel") > 0;
  o.transform_given = app.count("--def") > 0;
  o.alpha_given = app.count("--alpha") > 0;
  o.sr_update_given = app.count("--sr-update") > 0;
  o.tetgen_given = app.count("--tetgen") > 0;
  return std::nullopt;
}

unsigned parse_whole_number(const std::string& text, const char* option, unsigned max)
{
  const std::string expected =
    std::string(option) + " needs a whole number from 0 to " + std::to_string(max) + ", not '" + text + "'";
  if(text.empty() || text.size() > 10 || text.find_first_not_of("0123456789") != std::string::npos)
    throw Tool_error{exit_usage, expected};
  const unsigned long long v = std::stoull(text);
  if(v > max)
    throw Tool_error{exit_usage, expected};
  return static_cast<unsigned>(v);
}

double parse_non_negative(const std::string& text, const char* option)
{
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if(text.empty() || end != text.c_str() + text.size() || !std::isfinite(v) || v < 0)
    throw Tool_error{exit_usage, std::string(option) + " needs a finite number >= 0, not '" + text + "'"};
  return v;
}

// Checks the values CLI11 cannot, and fills in the defaults that depend on other options.
void complete_options(Options& o)
{
  auto usage = [](const std::string& m) { return Tool_error{exit_usage, m}; };
  if(!find_energy(o.energy))
    throw usage("unknown energy '" + o.energy + "'; valid energies: " + energy_names());
  o.iterations = parse_whole_number(o.iterations_text, "--iterations", std::numeric_limits<unsigned>::max());
  // More threads than this only adds scheduling overhead and is almost certainly a typo.
  o.threads = parse_whole_number(o.threads_text, "--threads", 1024);
  o.tolerance = parse_non_negative(o.tolerance_text, "--tolerance");
  o.alpha = parse_non_negative(o.alpha_text, "--alpha");
  if(o.sr_update != "jacobi" && o.sr_update != "gauss-seidel")
    throw usage("unknown --sr-update '" + o.sr_update + "'; valid: jacobi, gauss-seidel");
  if(o.accelerate != "none" && o.accelerate != "anderson" && o.accelerate != "lbfgs" && o.accelerate != "newton")
    throw usage("unknown --accelerate '" + o.accelerate + "'; valid: anderson, lbfgs, newton, none");
  if(o.negative_weights != "keep" && o.negative_weights != "clamp")
    throw usage("unknown --negative-weights '" + o.negative_weights + "'; valid: keep, clamp");

  if(!o.mesh_given)
    o.mesh = std::string(ARAP_DATA_DIR) + "/botsch08/cactus.off";
  if(o.mesh.empty())
    throw usage("the MESH argument is empty");
  if(!o.selection_given)
    o.selection = fs::path(o.mesh).replace_extension(".sel").string();
  if(!o.transform_given)
    o.transform = fs::path(o.mesh).replace_extension(".def").string();
  if(o.out.empty())
    o.out = fs::path(o.mesh).stem().string() + "_deformed.off";

  if(!is_mesh_extension(lower_extension(o.out)))
    throw usage("--out " + o.out + ": unsupported extension '" + fs::path(o.out).extension().string() +
                "'; use .off, .obj, .ply or .stl");
  for(const std::string* input : {&o.mesh, &o.selection, &o.transform})
  {
    if(same_file(o.out, *input))
      throw usage("--out " + o.out + " is the input file " + *input + "; arap_deform never overwrites its inputs");
    if(!o.stats.empty() && same_file(o.stats, *input))
      throw usage("--stats " + o.stats + " is the input file " + *input + "; arap_deform never overwrites its inputs");
  }
  if(!o.stats.empty() && same_file(o.stats, o.out))
    throw usage("--stats and --out name the same file " + o.out);

  if(!find_energy(o.energy)->smooth_rotations)
  {
    if(o.alpha_given)
      notice(o, "note: --alpha only affects --energy sr-arap and tet-sr-arap; ignored");
    if(o.sr_update_given)
      notice(o, "note: --sr-update only affects --energy sr-arap and tet-sr-arap; ignored");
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
    if(find_energy(o.energy)->family != Energy_family::volume)
      notice(o, "note: --tetgen only affects the tet-* energies; ignored");
  }
}

// An output that cannot be created fails in a second rather than after the deformation.
void check_output_location(const std::string& path, const char* option)
{
  std::error_code ec;
  if(fs::is_directory(path, ec))
    throw Tool_error{exit_output, std::string(option) + " " + path + " is a directory"};
  const fs::path dir = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
  if(!fs::is_directory(dir, ec))
    throw Tool_error{exit_output, std::string(option) + " " + path + ": directory " + dir.string() + " does not exist"};
  if(::access(dir.c_str(), W_OK) != 0)
    throw Tool_error{exit_output, std::string(option) + " " + path + ": cannot write in directory " + dir.string() +
                                    ": " + std::strerror(errno)};
}

// ---------------------------------------------------------------------------------------------
// Input

struct Surface_input
{
  Mesh mesh;
  std::vector<Point> rest;
  std::vector<ARAP::IO::Selection_status> status;
  Eigen::Matrix4d transform;
  std::size_t roi = 0;
  std::size_t control = 0;
  double read_seconds = 0;
};

Tool_error input_error(const std::string& m)
{
  return Tool_error{exit_input, m};
}

void check_readable(const std::string& path, const std::string& what)
{
  std::error_code ec;
  if(!fs::exists(path, ec))
    throw input_error("cannot open " + what + " " + path + ": no such file");
  if(fs::is_directory(path, ec))
    throw input_error("cannot open " + what + " " + path + ": it is a directory");
  std::ifstream in(path);
  if(!in)
    throw input_error("cannot open " + what + " " + path + ": " + std::strerror(errno));
}

// A soup CGAL read without complaint can still be unusable: its vertices must stay in the file's
// order (the selection refers to them by position), every face a triangle, every edge manifold.
void check_soup(const std::string& path, const std::vector<Point>& points,
                const std::vector<std::vector<std::size_t>>& polygons)
{
  if(points.empty())
    throw input_error(path + ": the mesh has no vertex");
  if(polygons.empty())
    throw input_error(path + ": the mesh has no face");
  for(std::size_t i = 0; i < points.size(); ++i)
    if(!std::isfinite(points[i].x()) || !std::isfinite(points[i].y()) || !std::isfinite(points[i].z()))
    {
      std::ostringstream m;
      m << path << ": vertex " << i << " has a non-finite coordinate (" << points[i] << ")";
      throw input_error(m.str());
    }
  std::vector<std::array<std::size_t, 3>> directed_edges; // source, target, face
  directed_edges.reserve(3 * polygons.size());
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    const std::vector<std::size_t>& face = polygons[f];
    if(face.size() != 3)
      throw input_error(path + ": face " + std::to_string(f) + " has " + std::to_string(face.size()) +
                        " vertices; arap_deform needs a triangle mesh: triangulate it first "
                        "(e.g. CGAL::Polygon_mesh_processing::triangulate_faces)");
    for(std::size_t k = 0; k < 3; ++k)
      if(face[k] >= points.size())
        throw input_error(path + ": face " + std::to_string(f) + " refers to vertex " + std::to_string(face[k]) +
                          ", but the mesh has " + std::to_string(points.size()) + " vertices");
    if(face[0] == face[1] || face[1] == face[2] || face[0] == face[2])
      throw input_error(path + ": face " + std::to_string(f) + " uses a vertex twice (" + std::to_string(face[0]) +
                        " " + std::to_string(face[1]) + " " + std::to_string(face[2]) + ")");
    for(std::size_t k = 0; k < 3; ++k)
      directed_edges.push_back({face[k], face[(k + 1) % 3], f});
  }
  // A directed edge in two faces: three or more faces on an edge, or two with opposite orientations.
  std::sort(directed_edges.begin(), directed_edges.end());
  for(std::size_t k = 1; k < directed_edges.size(); ++k)
  {
    const std::array<std::size_t, 3>& a = directed_edges[k - 1];
    const std::array<std::size_t, 3>& b = directed_edges[k];
    if(a[0] == b[0] && a[1] == b[1])
      throw input_error(path + ": faces " + std::to_string(a[2]) + " and " + std::to_string(b[2]) +
                        " both contain the edge " + std::to_string(a[0]) + " -> " + std::to_string(a[1]) +
                        ": the edge has more than two faces or its faces are inconsistently oriented");
  }
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
    throw input_error(path + ": the faces do not form a manifold surface (a vertex where separate sheets of "
                             "faces meet); repair the mesh first");
}

template <class Checker>
arap_tool::Off_check check_text(const std::string& path, const Checker& checker)
{
  std::ifstream in(path, std::ios::binary);
  const arap_tool::Off_check check = checker(in);
  if(check.result == arap_tool::Off_check::malformed)
    throw input_error(path + ":" + (check.line ? std::to_string(check.line) + ":" : std::string()) + " " +
                      check.problem);
  return check;
}

// CGAL's readers explain a failure, if at all, on std::cerr (and chat on std::cout): the explanation
// belongs in our message, the chat nowhere.
class Capture_stream
{
public:
  explicit Capture_stream(std::ostream& os) : m_stream(os), m_previous(os.rdbuf(m_text.rdbuf())) {}
  ~Capture_stream() { m_stream.rdbuf(m_previous); }
  Capture_stream(const Capture_stream&) = delete;
  Capture_stream& operator=(const Capture_stream&) = delete;

  // The first non-empty line, without its "Error: " prefix.
  std::string first_line() const
  {
    std::istringstream lines(m_text.str());
    for(std::string line; std::getline(lines, line);)
    {
      const std::size_t first = line.find_first_not_of(" \t\r");
      if(first == std::string::npos)
        continue;
      line.erase(0, first);
      if(line.compare(0, 7, "Error: ") == 0 || line.compare(0, 7, "error: ") == 0)
        line.erase(0, 7);
      return line;
    }
    return std::string();
  }

private:
  std::ostream& m_stream;
  std::ostringstream m_text;
  std::streambuf* m_previous;
};

Mesh read_mesh(const std::string& path, std::vector<Point>& points)
{
  check_readable(path, "mesh");
  const std::string ext = lower_extension(path);
  if(!is_mesh_extension(ext))
    throw input_error("cannot read mesh " + path + ": unsupported format '" + fs::path(path).extension().string() +
                      "'; use .off, .obj, .ply or .stl");
  // CGAL's readers fail silently on some errors and accept others; the checkers name the problem.
  arap_tool::Off_check check;
  if(ext == ".off")
    check = check_text(path, [](std::istream& in) { return arap_tool::check_ascii_off(in); });
  else if(ext == ".obj")
    check = check_text(path, [](std::istream& in) { return arap_tool::check_obj(in); });
  else if(ext == ".ply")
    check = check_text(path, [](std::istream& in) { return arap_tool::check_ply_header(in); });

  std::vector<std::vector<std::size_t>> polygons;
  bool ok = false;
  std::string explanation;
  {
    Capture_stream capture(std::cerr), chat(std::cout);
    const auto np = CGAL::parameters::verbose(true);
    if(ext == ".off")
      ok = CGAL::IO::read_OFF(path, points, polygons, np);
    else if(ext == ".obj")
      ok = CGAL::IO::read_OBJ(path, points, polygons, np);
    else if(ext == ".ply")
      ok = CGAL::IO::read_PLY(path, points, polygons, np);
    else
      ok = CGAL::IO::read_STL(path, points, polygons, np);
    explanation = capture.first_line();
  }
  if(!ok)
    throw input_error("cannot read mesh " + path + ": not a valid " + ext.substr(1) + " file" +
                      (explanation.empty() ? std::string(" (CGAL's reader rejected it)") : " (" + explanation + ")"));
  if(check.result == arap_tool::Off_check::well_formed &&
     (points.size() != check.vertices || polygons.size() != check.faces))
    throw input_error(path + ": CGAL's reader found " + std::to_string(points.size()) + " vertices and " +
                      std::to_string(polygons.size()) + " faces where the file has " + std::to_string(check.vertices) +
                      " and " + std::to_string(check.faces));
  check_soup(path, points, polygons);

  Mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if(num_vertices(mesh) != points.size() || num_faces(mesh) != polygons.size())
    throw input_error(path + ": the faces do not form a valid surface (" + std::to_string(num_faces(mesh)) + " of " +
                      std::to_string(polygons.size()) + " faces could be connected); repair the mesh first");
  return mesh;
}

Surface_input read_surface_input(const Options& o)
{
  const auto start = std::chrono::steady_clock::now();
  Surface_input in;
  in.mesh = read_mesh(o.mesh, in.rest);

  auto defaulted = [](bool given, const char* option) {
    return given ? std::string() : std::string(" (the default ") + option + " for MESH; pass " + option + " FILE)";
  };
  try
  {
    in.status = ARAP::IO::read_selection(o.selection, in.rest.size());
  }
  catch(const ARAP::IO::Format_error& e)
  {
    throw input_error(e.what() + defaulted(o.selection_given, "--sel"));
  }
  try
  {
    in.transform = ARAP::IO::read_transform(o.transform);
  }
  catch(const ARAP::IO::Format_error& e)
  {
    throw input_error(e.what() + defaulted(o.transform_given, "--def"));
  }
  for(ARAP::IO::Selection_status s : in.status)
  {
    in.roi += s != ARAP::IO::Selection_status::fixed;
    in.control += s == ARAP::IO::Selection_status::control;
  }
  in.read_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return in;
}

// ---------------------------------------------------------------------------------------------
// Output

std::string mesh_text(const Mesh& mesh, const std::string& path)
{
  // Formatted in memory, then written by Atomic_output: the temporary file has no mesh extension
  // for CGAL::IO::write_polygon_mesh to dispatch on, and write(2) reports a full disk reliably.
  // ASCII in every format, so that coordinates keep all 17 significant digits (binary STL has floats).
  std::ostringstream os;
  const auto np = CGAL::parameters::stream_precision(std::numeric_limits<double>::max_digits10);
  const std::string ext = lower_extension(path);
  bool ok = false;
  if(ext == ".off")
    ok = CGAL::IO::write_OFF(os, mesh, np);
  else if(ext == ".obj")
    ok = CGAL::IO::write_OBJ(os, mesh, np);
  else if(ext == ".ply")
    ok = CGAL::IO::write_PLY(os, mesh, np);
  else if(ext == ".stl")
    ok = CGAL::IO::write_STL(os, mesh, np);
  if(!ok)
    throw Tool_error{exit_output, "cannot format the deformed mesh for " + path};
  return os.str();
}

// Both files are complete on disk before either replaces anything, so that a failure leaves both
// old files in place.
void write_outputs(const Options& o, const Mesh& mesh, const arap_tool::Stats* stats)
{
  try
  {
    arap_tool::Atomic_output out(o.out);
    out.write(mesh_text(mesh, o.out));
    out.finish();
    std::optional<arap_tool::Atomic_output> stats_out;
    if(stats)
    {
      stats_out.emplace(o.stats);
      stats_out->write(arap_tool::json_text(*stats));
      stats_out->finish();
    }
    out.commit();
    if(stats_out)
      stats_out->commit();
  }
  catch(const arap_tool::Write_error& e)
  {
    throw Tool_error{exit_output, e.what()};
  }
}

// ---------------------------------------------------------------------------------------------
// Deformation

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// What one deformation did, whatever the energy.
struct Deformation_result
{
  unsigned iterations = 0;
  bool converged = false;
  unsigned fallbacks = 0;
  unsigned newton_rounds = 0;
  std::vector<double> energy_trace;
  double preprocess_seconds = 0;
  double deform_seconds = 0;
  std::string factorization;
  ARAP::Weight_summary weights;
  // The tetrahedral mesh of the tet-* energies (unset for the surface energies).
  std::optional<std::size_t> tet_vertices, tets;
  std::string tetgen_switches;
  double tetgen_seconds = 0;
};

ARAP::Acceleration acceleration(const Options& o)
{
  if(o.accelerate == "anderson")
    return ARAP::Acceleration::anderson;
  if(o.accelerate == "lbfgs")
    return ARAP::Acceleration::lbfgs;
  if(o.accelerate == "newton")
    return ARAP::Acceleration::newton;
  return ARAP::Acceleration::none;
}

// The method that runs: energies with smooth rotations run Anderson for L-BFGS and Newton, whose
// gradient needs rotations with a closed-form minimiser.
std::string acceleration_run(const Options& o)
{
  if((o.accelerate == "lbfgs" || o.accelerate == "newton") && find_energy(o.energy)->smooth_rotations)
    return "anderson";
  return o.accelerate;
}

std::string acceleration_notice(const Options& o)
{
  const std::string run = acceleration_run(o);
  if(run == "none")
    return "";
  std::string notice = run == "anderson" ? ", Anderson acceleration" : run == "lbfgs" ? ", L-BFGS" : ", L-BFGS then Newton";
  if(run != o.accelerate)
    notice += " (--accelerate " + o.accelerate + " needs an energy without smooth rotations)";
  return notice;
}

ARAP::Negative_weights negative_weights(const Options& o)
{
  return o.negative_weights == "clamp" ? ARAP::Negative_weights::clamp : ARAP::Negative_weights::keep;
}

// Negative weights are legitimate (obtuse angles) but can fold the result: the user should know.
void report_weights(const Options& o, const Deformation_result& r)
{
  const ARAP::Weight_summary& w = r.weights;
  if(w.negative == 0)
    return;
  std::ostringstream m;
  m << "note: " << w.negative << " of " << w.terms << " energy terms have a negative cotangent weight (obtuse "
    << (find_energy(o.energy)->family == Energy_family::volume ? "dihedral angles" : "triangles")
    << "; the most negative is " << w.most_negative << "); ";
  if(w.clamped)
    m << "--negative-weights clamp set them to 0";
  else
    m << (find_energy(o.energy)->family == Energy_family::volume ? "kept" : "kept, as CGAL does")
      << "; --negative-weights clamp sets them to 0 if the result folds";
  if(r.factorization == "eigen-sparse-lu")
    m << "; the Laplacian is not positive definite, so sparse LU replaced Cholesky";
  notice(o, m.str());
}

ARAP::Smooth_rotation_update smooth_rotation_update(const Options& o)
{
  return o.sr_update == "gauss-seidel" ? ARAP::Smooth_rotation_update::gauss_seidel
                                       : ARAP::Smooth_rotation_update::jacobi;
}

void print_progress(unsigned iteration, double energy)
{
  std::fflush(stdout); // what TetGen printed (sent to stderr) comes first
  if(std::isfinite(energy))
    std::fprintf(stderr, "iteration %u energy %.6e\n", iteration, energy);
  else
    std::fprintf(stderr, "iteration %u\n", iteration);
}

template <class EnergyTag>
Deformation_result deform_with(const Options& o, Surface_input& in)
{
  typedef ARAP::Surface_deformation_3<Mesh, EnergyTag> Deformation;
  Deformation deformation(
    in.mesh, ARAP::parameters::threads(
               o.threads, ARAP::parameters::smooth_rotation_update(smooth_rotation_update(o),
                                                                   ARAP::parameters::sr_alpha(o.alpha))));
  deformation.set_acceleration(acceleration(o));
  deformation.set_negative_weights(negative_weights(o));
  std::vector<Vertex> controls;
  for(std::size_t i = 0; i < in.status.size(); ++i)
    if(in.status[i] != ARAP::IO::Selection_status::fixed)
      deformation.insert_roi_vertex(Vertex(static_cast<Mesh::size_type>(i)));
  for(std::size_t i = 0; i < in.status.size(); ++i)
    if(in.status[i] == ARAP::IO::Selection_status::control)
    {
      controls.push_back(Vertex(static_cast<Mesh::size_type>(i)));
      deformation.insert_control_vertex(controls.back());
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

  const Eigen::Matrix3d linear = in.transform.topLeftCorner<3, 3>();
  const Eigen::Vector3d shift = in.transform.topRightCorner<3, 1>();
  for(Vertex v : controls)
  {
    const Point& p = in.rest[std::size_t(v)];
    const Eigen::Vector3d t = linear * Eigen::Vector3d(p.x(), p.y(), p.z()) + shift;
    deformation.set_target_position(v, Point(t.x(), t.y(), t.z()));
  }

  deformation.set_record_energy(!o.stats.empty());
  if(!o.quiet)
    deformation.set_progress(print_progress);

  start = std::chrono::steady_clock::now();
  if(!deformation.deform(o.iterations, o.tolerance))
    throw failure("deformation");
  result.deform_seconds = seconds_since(start);
  result.iterations = deformation.last_run().iterations;
  result.converged = deformation.last_run().converged;
  result.fallbacks = deformation.last_run().fallbacks;
  result.newton_rounds = deformation.last_run().newton_rounds;
  result.energy_trace = deformation.last_run().energy_trace;
  return result;
}

arap_tool::Stats make_stats(const Options& o, const Surface_input& in, const Deformation_result& r,
                            double max_displacement, double diagonal)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool smooth = find_energy(o.energy)->smooth_rotations;
  arap_tool::Stats s;
  s.set("tool", program);
  s.set("version", ARAP_VERSION);
  s.set("mesh", o.mesh);
  s.set("selection", o.selection);
  s.set("transform", o.transform);
  s.set("output", o.out);
  s.set("vertices", in.rest.size());
  s.set("faces", std::size_t(num_faces(in.mesh)));
  s.set("roi_vertices", in.roi);
  s.set("control_vertices", in.control);
  s.set("free_vertices", in.roi - in.control);
  s.set("energy", o.energy);
  // Keys the other energies do not use are null rather than absent: scripts read one schema.
  s.set("alpha", smooth ? arap_tool::Stat_value(o.alpha) : arap_tool::Stat_value(nullptr));
  s.set("sr_update", smooth ? arap_tool::Stat_value(o.sr_update) : arap_tool::Stat_value(nullptr));
  s.set("accelerate", acceleration_run(o));
  s.set("accelerate_requested", o.accelerate);
  s.set("fallbacks", r.fallbacks);
  s.set("newton_rounds", r.newton_rounds);
  s.set("threads", o.threads);
#if defined(ARAP_HAS_TBB)
  s.set("threads_used", o.threads == 0 ? ARAP::internal::default_thread_count() : o.threads);
#else
  s.set("threads_used", 1);
#endif
  s.set("max_iterations", o.iterations);
  s.set("tolerance", o.tolerance);
  s.set("iterations", r.iterations);
  s.set("converged", r.converged);
  s.set("factorization", r.factorization);
  s.set("negative_weights", o.negative_weights);
  s.set("weight_terms", r.weights.terms);
  s.set("negative_weight_terms", r.weights.negative);
  s.set("clamped_weight_terms", r.weights.clamped);
  s.set("most_negative_weight", r.weights.most_negative);
  auto count_or_null = [](const std::optional<std::size_t>& n) {
    return n ? arap_tool::Stat_value(static_cast<std::int64_t>(*n)) : arap_tool::Stat_value(nullptr);
  };
  s.set("tet_vertices", count_or_null(r.tet_vertices));
  s.set("tets", count_or_null(r.tets));
  s.set("tetgen_switches", r.tets ? arap_tool::Stat_value(r.tetgen_switches) : arap_tool::Stat_value(nullptr));
  s.set("tetgen_seconds", r.tets ? arap_tool::Stat_value(r.tetgen_seconds) : arap_tool::Stat_value(nullptr));
  s.set("read_seconds", in.read_seconds);
  s.set("preprocess_seconds", r.preprocess_seconds);
  s.set("deform_seconds", r.deform_seconds);
  s.set("seconds_per_iteration", r.iterations > 0 ? r.deform_seconds / r.iterations : nan);
  s.set("final_energy", r.energy_trace.empty() ? nan : r.energy_trace.back());
  s.set("max_displacement", max_displacement);
  s.set("bbox_diagonal", diagonal);
  s.set("energy_trace", r.energy_trace);
  return s;
}

// Measures the result, writes the outputs and tells the user.
void finish(const Options& o, const Surface_input& in, const Deformation_result& r)
{
  double max_displacement = 0;
  CGAL::Bbox_3 box;
  for(Vertex v : vertices(in.mesh))
  {
    const Point& p = in.rest[std::size_t(v)];
    box += p.bbox();
    max_displacement = (std::max)(max_displacement, std::sqrt(CGAL::squared_distance(p, in.mesh.point(v))));
  }
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));

  std::optional<arap_tool::Stats> stats;
  if(!o.stats.empty())
    stats = make_stats(o, in, r, max_displacement, diagonal);
  write_outputs(o, in.mesh, stats ? &*stats : nullptr);

  std::ostringstream summary;
  summary << r.iterations << (r.iterations == 1 ? " iteration" : " iterations") << " in " << r.deform_seconds << " s";
  if(r.converged)
    summary << " (converged)";
  else if(o.tolerance > 0)
    summary << " (iteration limit reached)";
  summary << "; largest displacement " << max_displacement;
  if(diagonal > 0)
    summary << " (" << 100 * max_displacement / diagonal << "% of the bounding-box diagonal)";
  summary << "; wrote " << o.out;
  if(!o.stats.empty())
    summary << " and " << o.stats;
  notice(o, summary.str());
}

Surface_input read_checked_input(const Options& o)
{
  check_output_location(o.out, "--out");
  if(!o.stats.empty())
    check_output_location(o.stats, "--stats");
  Surface_input in = read_surface_input(o);
  if(in.control == 0)
    notice(o, "note: " + o.selection + " has no handle (status 2) vertex; the region of interest stays at rest");
  notice(o, o.mesh + ": " + std::to_string(in.rest.size()) + " vertices, " + std::to_string(num_faces(in.mesh)) +
              " faces; region of interest " + std::to_string(in.roi) + " vertices, " + std::to_string(in.control) +
              " handles; energy " + o.energy + acceleration_notice(o));
  return in;
}

// One dispatch per energy family: each reads what its family needs and runs it.
int deform_with_surface_energy(const Options& o)
{
  Surface_input in = read_checked_input(o);

  Deformation_result result;
  if(o.energy == "spokes")
    result = deform_with<ARAP::Spokes_tag>(o, in);
  else if(o.energy == "sr-arap")
    result = deform_with<ARAP::SR_ARAP_tag>(o, in);
  else
    result = deform_with<ARAP::Spokes_and_rims_tag>(o, in);
  finish(o, in, result);
  return exit_success;
}

#if defined(ARAP_TETGEN_ENABLED)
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

// The surface deformed as the boundary of its inside: TetGen tetrahedralizes it (surface vertex i is
// tetrahedral vertex i), the surface statuses apply to the surface vertices, every interior vertex
// is free.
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
  const Eigen::Matrix3d linear = in.transform.topLeftCorner<3, 3>();
  const Eigen::Vector3d shift = in.transform.topRightCorner<3, 1>();
  for(std::size_t i = 0; i < in.status.size(); ++i)
  {
    const Exact_vertex v(static_cast<Exact_mesh::size_type>(i));
    if(in.status[i] == ARAP::IO::Selection_status::roi)
      roi.push_back(v);
    else if(in.status[i] == ARAP::IO::Selection_status::control)
    {
      controls.push_back(v);
      const Point& p = in.rest[i];
      const Eigen::Vector3d t = linear * Eigen::Vector3d(p.x(), p.y(), p.z()) + shift;
      targets.push_back(Exact_point(t.x(), t.y(), t.z()));
    }
  }

  const auto np = ARAP::parameters::tetgen_switches(
    o.tetgen,
    ARAP::parameters::record_energy(
      !o.stats.empty(),
      ARAP::parameters::progress(
        o.quiet ? ARAP::Progress_callback() : ARAP::Progress_callback(print_progress),
        ARAP::parameters::threads(
          o.threads,
          ARAP::parameters::sr_alpha(
            o.alpha,
            ARAP::parameters::smooth_rotation_update(
              smooth_rotation_update(o),
              ARAP::parameters::acceleration(
                acceleration(o),
                ARAP::parameters::negative_weights(
                  negative_weights(o),
                  ARAP::parameters::tolerance(o.tolerance,
                                              CGAL::parameters::number_of_iterations(o.iterations))))))))));

  notice(o, "tetrahedralizing the inside with TetGen (switches " +
              (o.tetgen.empty() ? std::string(default_tetgen_switches) : o.tetgen) + ")");
  const std::string context = o.mesh + ": --energy " + o.energy + ": ";
  ARAP::Through_volume_report report;
  try
  {
    Stdout_to_stderr redirect(o.quiet);
    report = ARAP::deform_surface_through_volume<EnergyTag>(surface, roi, controls, targets, np);
  }
  catch(const ARAP::Tetrahedralization_error& e)
  {
    typedef ARAP::Tetrahedralization_error Error;
    std::string message = e.what();
    if(message.compare(0, 16, "tetrahedralize: ") == 0)
      message.erase(0, 16);
    // A surface that bounds no volume is an invalid input; one TetGen cannot mesh (or not with
    // these switches) is a deformation that cannot be computed.
    const bool bad_surface = e.reason() != Error::tetgen_failed;
    if(e.reason() == Error::not_closed)
    {
      const std::string library_hint = " or deform it with ARAP::Surface_deformation_3";
      const std::size_t at = message.find(library_hint);
      if(at != std::string::npos)
        message.erase(at, library_hint.size());
      message += "; a surface energy (spokes, spokes-and-rims, sr-arap) deforms open surfaces";
    }
    if(!bad_surface && o.tetgen_given)
      message += "; try other --tetgen switches";
    throw Tool_error{bad_surface ? exit_input : exit_deform, context + "cannot tetrahedralize the inside: " + message};
  }
  catch(const ARAP::Deformation_error& e)
  {
    std::string message = std::string("deformation through the volume failed (") + ARAP::to_string(e.status()) +
                          "): " + e.what();
    if(e.status() == ARAP::Deformation_status::unconstrained_region)
      message += " (vertex numbers from " + std::to_string(in.rest.size()) +
                 " up are interior vertices of the tetrahedral mesh)";
    throw Tool_error{exit_deform, context + message};
  }

  for(Vertex v : vertices(in.mesh))
  {
    const Exact_point& p = surface.point(Exact_vertex(static_cast<Exact_mesh::size_type>(std::size_t(v))));
    in.mesh.point(v) = Point(p.x(), p.y(), p.z());
  }

  Deformation_result result;
  result.iterations = report.iterations;
  result.converged = report.converged;
  result.fallbacks = report.fallbacks;
  result.newton_rounds = report.newton_rounds;
  result.energy_trace = report.energy_trace;
  result.preprocess_seconds = report.preprocess_seconds;
  result.deform_seconds = (std::max)(0.0, report.deform_seconds - report.preprocess_seconds);
  result.factorization = report.factorization;
  result.weights = report.weights;
  report_weights(o, result);
  result.tet_vertices = report.tet_vertices;
  result.tets = report.tets;
  result.tetgen_switches = report.tetgen_switches;
  result.tetgen_seconds = report.tetgen_seconds;
  notice(o, "TetGen: " + std::to_string(report.tet_vertices) + " vertices (" +
              std::to_string(report.tet_vertices - in.rest.size()) + " inside), " + std::to_string(report.tets) +
              " tetrahedra in " + std::to_string(report.tetgen_seconds) + " s; preprocess " +
              std::to_string(result.preprocess_seconds) + " s (" + result.factorization + ")");
  return result;
}
#endif

int deform_with_volume_energy(const Options& o)
{
#if defined(ARAP_TETGEN_ENABLED)
  Surface_input in = read_checked_input(o);
  // The interior vertices are free whatever the selection, so check what the surface path would.
  if(in.roi == 0 && CGAL::is_closed(in.mesh))
    throw Tool_error{exit_deform, "preprocessing failed (empty ROI): the region of interest is empty; insert ROI or "
                                  "control vertices first (" + o.selection + " gives no vertex the status 1 or 2)"};
  Deformation_result result;
  if(o.energy == "tet-spokes")
    result = deform_through_volume<ARAP::Tet_spokes_tag>(o, in);
  else if(o.energy == "tet-elements")
    result = deform_through_volume<ARAP::Tet_elements_tag>(o, in);
  else if(o.energy == "tet-sr-arap")
    result = deform_through_volume<ARAP::Tet_SR_ARAP_tag>(o, in);
  else
    result = deform_through_volume<ARAP::Tet_spokes_and_rims_tag>(o, in);
  finish(o, in, result);
  return exit_success;
#else
  throw Tool_error{exit_usage, "energy '" + o.energy +
                                 "' deforms through the volume, but this build has no TetGen support "
                                 "(configure with TetGen installed, e.g. Debian's libtet1.5-dev); "
                                 "use spokes, spokes-and-rims or sr-arap"};
#endif
}

int run(const Options& o)
{
  switch(find_energy(o.energy)->family)
  {
    case Energy_family::surface: return deform_with_surface_energy(o);
    case Energy_family::volume: return deform_with_volume_energy(o);
  }
  return exit_internal;
}

} // namespace

// The whole tool behind one function, so that test/fuzz/fuzz_arap_deform.cpp can run its input path
// in process; it returns the exit status and never calls exit().
int arap_deform_main(int argc, char** argv)
{
  Options options;
  try
  {
    if(const std::optional<int> code = parse_command_line(argc, argv, options))
      return *code;
    complete_options(options);
    return run(options);
  }
  catch(const Tool_error& e)
  {
    std::cerr << program << ": error: " << e.message << std::endl;
    if(e.code == exit_usage)
      std::cerr << "Run '" << program << " --help' for usage." << std::endl;
    return e.code;
  }
  catch(const std::bad_alloc&)
  {
    std::cerr << program << ": error: out of memory" << std::endl;
    return exit_internal;
  }
  catch(const std::exception& e)
  {
    std::cerr << program << ": error: internal error: " << e.what() << std::endl;
    return exit_internal;
  }
}

#if !defined(ARAP_DEFORM_NO_MAIN)
int main(int argc, char** argv)
{
  return arap_deform_main(argc, argv);
}
#endif
