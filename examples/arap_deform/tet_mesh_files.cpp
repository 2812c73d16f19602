// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "tet_mesh_files.h"

#include <ARAP/IO/Tetrahedral_mesh_file.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

namespace arap_tool {

namespace {

namespace fs = std::filesystem;

std::ifstream open_input(const std::string& path)
{
  std::error_code ec;
  if(!fs::exists(path, ec))
    throw Tool_error{exit_input, "cannot open tetrahedral mesh " + path + ": no such file"};
  if(fs::is_directory(path, ec))
    throw Tool_error{exit_input, "cannot open tetrahedral mesh " + path + ": it is a directory"};
  std::ifstream in(path);
  if(!in)
    throw Tool_error{exit_input, "cannot open tetrahedral mesh " + path + ": " + std::strerror(errno)};
  return in;
}


} // namespace

Tet_mesh read_tet_mesh(const std::string& path)
{
  const std::string ext = lower_extension(path);
  try
  {
    if(ext == ".node" || ext == ".ele")
    {
      const std::string node = ext == ".node" ? path : tetgen_companion_of(path);
      const std::string ele = ext == ".ele" ? path : tetgen_companion_of(path);
      std::ifstream node_in = open_input(node), ele_in = open_input(ele);
      return ARAP::IO::read_TetGen<Point>(node_in, ele_in, node, ele);
    }
    std::ifstream in = open_input(path);
    if(ext == ".mesh")
      return ARAP::IO::read_MEDIT<Point>(in, path);
    if(ext == ".vtk")
      return ARAP::IO::read_VTK<Point>(in, path);
    return ARAP::IO::read_VTU<Point>(in, path);
  }
  catch(const ARAP::IO::Format_error& e)
  {
    throw Tool_error{exit_input, std::string(e.what())};
  }
}

Tet_input read_checked_tet_input(const Options& o)
{
  check_output_location(o.out, "--out");
  if(!tetgen_companion_of(o.out).empty())
    check_output_location(tetgen_companion_of(o.out), "--out");
  if(!o.stats.empty())
    check_output_location(o.stats, "--stats");
  const auto start = std::chrono::steady_clock::now();
  Tet_input in;
  in.mesh = read_tet_mesh(o.mesh);
  in.rest = in.mesh.points();
  bool element_cells = false;
  with_energy(ARAP::Volume_energies(), o.energy,
              [&](auto tag) { element_cells = decltype(tag)::cells == ARAP::Rotation_cells::tetrahedra; });
  read_selection_files(o, in, element_cells ? in.mesh.number_of_cells() : in.mesh.number_of_vertices(),
                       element_cells ? "tetrahedra (--energy " + o.energy + " has a rotation per tetrahedron)"
                                     : "vertices");
  try
  {
    if(!o.point_handles.empty())
      in.point_handles = ARAP::IO::read_tet_point_handles(o.point_handles, in.mesh.number_of_cells());
  }
  catch(const ARAP::IO::Format_error& e)
  {
    throw Tool_error{exit_input, e.what()};
  }
  in.boundary_faces = boundary_triangles(in.mesh).size();
  in.read_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  say_what_is_read(o, in, std::to_string(in.mesh.number_of_vertices()) + " vertices, " +
                            std::to_string(in.mesh.number_of_cells()) + " tetrahedra (" +
                            std::to_string(in.boundary_faces) + " boundary triangles), deformed as it is");
  return in;
}

std::vector<std::array<std::size_t, 3>> boundary_triangles(const Tet_mesh& mesh)
{
  // The faces opposite vertices 3, 2, 1, 0 of a positively oriented tetrahedron, turned outwards.
  static const int corners[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 P;
  auto p = [&](std::size_t v) { return P(mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()); };
  bool flip = false;
  if(mesh.number_of_cells() > 0)
  {
    const auto& c = mesh.cells()[0];
    flip = CGAL::orientation(p(c[0]), p(c[1]), p(c[2]), p(c[3])) == CGAL::NEGATIVE;
  }
  std::map<std::array<std::size_t, 3>, std::size_t> seen; // sorted face -> how often
  std::vector<std::array<std::size_t, 3>> faces;
  faces.reserve(4 * mesh.number_of_cells());
  for(const auto& c : mesh.cells())
    for(const auto& f : corners)
    {
      std::array<std::size_t, 3> face{c[std::size_t(f[0])], c[std::size_t(f[1])], c[std::size_t(f[2])]};
      if(flip)
        std::swap(face[1], face[2]);
      faces.push_back(face);
      std::sort(face.begin(), face.end());
      ++seen[face];
    }
  std::vector<std::array<std::size_t, 3>> boundary;
  for(const auto& face : faces)
  {
    std::array<std::size_t, 3> key = face;
    std::sort(key.begin(), key.end());
    if(seen[key] == 1)
      boundary.push_back(face);
  }
  return boundary;
}

std::vector<Output_file> tet_mesh_output_files(const Options& o, const Tet_mesh& mesh)
{
  const std::string ext = lower_extension(o.out);
  std::ostringstream out;
  if(ext == ".node")
  {
    std::ostringstream ele;
    ARAP::IO::write_TetGen(out, ele, mesh);
    return {{o.out, out.str()}, {tetgen_companion_of(o.out), ele.str()}};
  }
  if(ext == ".mesh")
    ARAP::IO::write_MEDIT(out, mesh);
  else if(ext == ".vtk")
    ARAP::IO::write_VTK(out, mesh);
  else if(ext == ".vtu")
    ARAP::IO::write_VTU(out, mesh);
  else
    return {{o.out, polygon_soup_text(mesh.points(), boundary_triangles(mesh), o.out)}};
  return {{o.out, out.str()}};
}

} // namespace arap_tool
