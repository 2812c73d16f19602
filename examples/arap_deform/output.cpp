// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "output.h"

#include "atomic_output.h"

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/boost/graph/IO/OBJ.h>
#include <CGAL/boost/graph/IO/STL.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>
#include <system_error>

#include <unistd.h>

namespace arap_tool {

namespace {

namespace fs = std::filesystem;

// Formatted in memory, then written by Atomic_output: the temporary file has no mesh extension
// for CGAL::IO::write_polygon_mesh to dispatch on, and write(2) reports a full disk reliably.
// ASCII in every format, so that coordinates keep all 17 significant digits (binary STL has floats).
// `data` is a mesh, or points and faces.
template <class... Data>
std::string formatted(const std::string& path, const char* what, const Data&... data)
{
  std::ostringstream os;
  const auto np = CGAL::parameters::stream_precision(std::numeric_limits<double>::max_digits10);
  const std::string ext = lower_extension(path);
  bool ok = false;
  if(ext == ".off")
    ok = CGAL::IO::write_OFF(os, data..., np);
  else if(ext == ".obj")
    ok = CGAL::IO::write_OBJ(os, data..., np);
  else if(ext == ".ply")
    ok = CGAL::IO::write_PLY(os, data..., np);
  else if(ext == ".stl")
    ok = CGAL::IO::write_STL(os, data..., np);
  if(!ok)
    throw Tool_error{exit_output, std::string("cannot format ") + what + " for " + path};
  return os.str();
}

} // namespace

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

void write_files(const std::vector<Output_file>& files)
{
  try
  {
    std::vector<std::optional<Atomic_output>> outputs(files.size());
    for(std::size_t i = 0; i < files.size(); ++i)
    {
      outputs[i].emplace(files[i].path);
      outputs[i]->write(files[i].text);
      outputs[i]->finish();
    }
    for(std::optional<Atomic_output>& out : outputs)
      out->commit();
  }
  catch(const Write_error& e)
  {
    throw Tool_error{exit_output, e.what()};
  }
}

std::string mesh_text(const Mesh& mesh, const std::string& path)
{
  return formatted(path, "the deformed mesh", mesh);
}

std::string polygon_soup_text(const std::vector<Point>& points, const std::vector<std::vector<std::size_t>>& faces,
                              const std::string& path)
{
  return formatted(path, "the deformed mesh", points, faces);
}

std::string polygon_soup_text(const std::vector<Point>& points, const std::vector<std::array<std::size_t, 3>>& triangles,
                              const std::string& path)
{
  return formatted(path, "the deformed boundary surface", points, triangles);
}

void write_outputs(const Options& o, const std::string& mesh_text, const Stats* stats)
{
  std::vector<Output_file> files{{o.out, mesh_text}};
  if(stats)
    files.push_back({o.stats, json_text(*stats)});
  write_files(files);
}

} // namespace arap_tool
