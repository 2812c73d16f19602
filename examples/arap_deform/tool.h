// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_TOOL_H
#define ARAP_DEFORM_TOOL_H

// What every part of arap_deform shares: the exit codes, the one exception that carries a failure
// to main(), the mesh types, and the notices on stderr.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <string>

namespace arap_tool {

typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;

// The exit statuses documented in doc/arap_deform.md.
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

inline const char* const program = "arap_deform";

// How much the tool says on stderr besides errors (--quiet, default, --verbose).
enum class Verbosity
{
  quiet,
  normal,
  verbose
};

struct Options;

// The extension of `path` in lower case, with its dot (".off").
std::string lower_extension(const std::string& path);

// A line on stderr, unless --quiet.
void notice(const Options& o, const std::string& text);

} // namespace arap_tool

#endif // ARAP_DEFORM_TOOL_H
