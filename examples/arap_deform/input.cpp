// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// Reading the input of arap_deform: CGAL::IO reads the mesh as a polygon soup; before it, the strict
// checks of check_off.h and check_ply_obj.h catch what CGAL's readers let through, crash on or
// allocate for; after it, one check of the soup refuses what the deformation cannot use.

#include "input.h"

#include "check_ply_obj.h"
#include "output.h"
#include "report.h"

#include <ARAP/IO/Polygon_soup_repair.h>
#include <ARAP/IO/Weight_file.h>

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <system_error>

namespace arap_tool {

namespace {

namespace fs = std::filesystem;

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
// order (the selection refers to them by position), every face a triangle (or, when `triangles_only`
// is empty, a polygon) of distinct vertices. \return whether the faces need a repair to be a mesh
// (a vertex where separate sheets of faces meet, an edge of more than two faces or between faces of
// opposite orientations).
bool check_soup(const std::string& path, const std::vector<Point>& points,
                const std::vector<std::vector<std::size_t>>& polygons, const std::string& triangles_only)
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
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    const std::vector<std::size_t>& face = polygons[f];
    if(face.size() < 3)
      throw input_error(path + ": face " + std::to_string(f) + " has " + std::to_string(face.size()) +
                        " vertices; a face needs at least three");
    if(face.size() != 3 && !triangles_only.empty())
      throw input_error(path + ": face " + std::to_string(f) + " has " + std::to_string(face.size()) +
                        " vertices; " + triangles_only + ": triangulate it first "
                        "(e.g. CGAL::Polygon_mesh_processing::triangulate_faces)");
    for(std::size_t k = 0; k < face.size(); ++k)
      if(face[k] >= points.size())
        throw input_error(path + ": face " + std::to_string(f) + " refers to vertex " + std::to_string(face[k]) +
                          ", but the mesh has " + std::to_string(points.size()) + " vertices");
    std::vector<std::size_t> sorted = face;
    std::sort(sorted.begin(), sorted.end());
    if(std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    {
      std::string listed;
      for(std::size_t v : face)
        listed += (listed.empty() ? "" : " ") + std::to_string(v);
      throw input_error(path + ": face " + std::to_string(f) + " uses a vertex twice (" + listed + ")");
    }
  }
  return !CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons);
}

// Makes the faces a mesh as CGAL repairs a soup (ARAP::IO::repair_polygon_soup(), which the Python
// module calls too); the file's faces are kept for the output.
void repair_soup(std::vector<Point>& points, std::vector<std::vector<std::size_t>>& polygons, Mesh_repair& repair)
{
  repair.faces = polygons;
  const ARAP::IO::Soup_repair r = ARAP::IO::repair_polygon_soup(points, polygons);
  repair.file_vertices = r.input_vertices;
  repair.original = r.original;
  repair.reoriented_faces = r.reoriented_faces;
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

} // namespace

Mesh read_mesh(const std::string& path, std::vector<Point>& points, Mesh_repair& repair,
               const std::string& triangles_only)
{
  check_readable(path, "mesh");
  const std::string ext = lower_extension(path);
  if(ext != ".off" && ext != ".obj" && ext != ".ply" && ext != ".stl")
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
  repair = Mesh_repair();
  if(check_soup(path, points, polygons, triangles_only))
    repair_soup(points, polygons, repair);

  Mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if(num_vertices(mesh) != points.size() || num_faces(mesh) != polygons.size())
    throw input_error(path + ": the faces do not form a valid surface (" + std::to_string(num_faces(mesh)) + " of " +
                      std::to_string(polygons.size()) + " faces could be connected); repair the mesh first");
  return mesh;
}

namespace {

Surface_input read_surface_input(const Options& o)
{
  const auto start = std::chrono::steady_clock::now();
  Surface_input in;
  // Polygon faces deform with the surface energies and through the volume (by the alpha wrap), and are
  // written back as they are (but to STL).
  std::string triangles_only;
  if(lower_extension(o.out) == ".stl")
    triangles_only = "--out " + o.out + " is STL, which stores triangles only (.off, .obj and .ply keep the polygon "
                     "faces)";
  in.mesh = read_mesh(o.mesh, in.rest, in.repair, triangles_only);

  if(!in.repair.repaired())
    read_selection_files(o, in, in.rest.size(), "vertices");
  else
  {
    // The files give the file's vertices; a copy has its original's status, weight and position.
    const Mesh_repair& r = in.repair;
    in.rest.resize(r.file_vertices);
    read_selection_files(o, in, r.file_vertices, "vertices");
    for(std::size_t v = r.file_vertices; v < r.original.size(); ++v)
    {
      in.rest.push_back(in.rest[r.original[v]]);
      in.status.push_back(in.status[r.original[v]]);
      if(!in.targets.empty())
        in.targets.push_back(in.targets[r.original[v]]);
      if(!in.rigidity.empty())
        in.rigidity.push_back(in.rigidity[r.original[v]]);
    }
    notice(o, "note: " + o.mesh + ": the faces are not a mesh as they are; " +
                (r.reoriented_faces ? std::to_string(r.reoriented_faces) + " face(s) turned to agree with their neighbours" : std::string()) +
                (r.reoriented_faces && r.copies() ? ", " : "") +
                (r.copies() ? std::to_string(r.copies()) + " copies of vertices where separate sheets of faces meet, " +
                                "each copy sharing its vertex's position" : std::string()) +
                " (the output keeps the file's faces)");
  }
  try
  {
    if(!o.point_handles.empty())
      in.point_handles = ARAP::IO::read_point_handles(o.point_handles, std::size_t(num_faces(in.mesh)));
  }
  catch(const ARAP::IO::Format_error& e)
  {
    throw input_error(e.what());
  }
  in.read_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return in;
}

} // namespace

namespace {

// The --targets file for the selection read into `in`: exactly the handle vertices, each once.
// \throws ARAP::IO::Format_error.
void read_targets(const std::string& path, Selection_input& in)
{
  const std::vector<ARAP::IO::Vertex_target> listed = ARAP::IO::read_vertex_targets(path, in.status.size());
  std::vector<char> has(in.status.size(), 0);
  in.targets.assign(in.status.size(), Point(0, 0, 0));
  for(const ARAP::IO::Vertex_target& t : listed)
  {
    if(in.status[t.vertex] != ARAP::IO::Selection_status::control)
      throw ARAP::IO::Format_error(path + ": vertex " + std::to_string(t.vertex) +
                                   " has a target, and the selection makes it no handle (status " +
                                   std::to_string(int(in.status[t.vertex])) + ", not 2)");
    has[t.vertex] = 1;
    in.targets[t.vertex] = Point(t.target[0], t.target[1], t.target[2]);
  }
  std::size_t missing = 0, first = 0;
  for(std::size_t v = 0; v < in.status.size(); ++v)
    if(in.status[v] == ARAP::IO::Selection_status::control && !has[v] && missing++ == 0)
      first = v;
  if(missing > 0)
    throw ARAP::IO::Format_error(path + ": " + std::to_string(missing) + " handle vertices have no target, vertex " +
                                 std::to_string(first) + " the first; list every handle (status 2) once");
}

} // namespace

void read_selection_files(const Options& o, Selection_input& in, std::size_t cells, const std::string& cells_what)
{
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
    if(o.targets_given)
      read_targets(o.targets, in);
    else
      in.transform = ARAP::IO::read_transform(o.transform);
  }
  catch(const ARAP::IO::Format_error& e)
  {
    throw input_error(e.what() + (o.targets_given ? std::string() : defaulted(o.transform_given, "--def")));
  }
  try
  {
    if(!o.rigidity.empty())
      in.rigidity = ARAP::IO::read_vertex_weights(o.rigidity, cells);
  }
  catch(const ARAP::IO::Format_error& e)
  {
    std::string message = e.what();
    // The reader counts vertices; element cells are tetrahedra.
    if(cells_what != "vertices")
      for(std::size_t at; (at = message.find("vertices")) != std::string::npos;)
        message.replace(at, 8, cells_what);
    throw input_error(message);
  }
  for(ARAP::IO::Selection_status s : in.status)
  {
    in.roi += s != ARAP::IO::Selection_status::fixed;
    in.control += s == ARAP::IO::Selection_status::control;
  }
}

void say_what_is_read(const Options& o, const Selection_input& in, const std::string& mesh_summary)
{
  if(in.control == 0)
    notice(o, "note: " + o.selection + " has no handle (status 2) vertex; the region of interest stays at rest");
  notice(o, o.mesh + ": " + mesh_summary + "; region of interest " + std::to_string(in.roi) + " vertices, " +
              std::to_string(in.control) + " handles; energy " + o.energy + acceleration_notice(o));
}

Surface_input read_checked_input(const Options& o)
{
  check_output_location(o.out, "--out");
  if(!o.stats.empty())
    check_output_location(o.stats, "--stats");
  Surface_input in = read_surface_input(o);
  say_what_is_read(o, in, std::to_string(in.repair.repaired() ? in.repair.file_vertices : in.rest.size()) +
                            " vertices, " + std::to_string(num_faces(in.mesh)) + " faces");
  return in;
}

} // namespace arap_tool
