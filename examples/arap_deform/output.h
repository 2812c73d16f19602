// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_OUTPUT_H
#define ARAP_DEFORM_OUTPUT_H

// The output of arap_deform: the deformed mesh and the statistics, both all or nothing (output.cpp).

#include "json_text.h"
#include "options.h"
#include "tool.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace arap_tool {

// An output that cannot be created fails in a second rather than after the deformation.
// \throws Tool_error (exit_output).
void check_output_location(const std::string& path, const char* option);

// One output file and its whole text.
struct Output_file
{
  std::string path;
  std::string text;
};

// Writes every file, all or nothing: each is complete on disk before any replaces what was there,
// so that a failure leaves every old file in place. \throws Tool_error (exit_output).
void write_files(const std::vector<Output_file>& files);

// Writes --out, whose text is `mesh_text`, (and --stats when `stats` is given); on failure neither
// file changes. \throws Tool_error (exit_output).
void write_outputs(const Options& o, const std::string& mesh_text, const Stats* stats);

// A mesh in the format of `path`'s extension (.off, .obj, .ply, .stl), 17 significant digits.
// \throws Tool_error (exit_output) if CGAL cannot format it.
std::string mesh_text(const Mesh& mesh, const std::string& path);

// A surface given as points and faces (vertex i is points[i]; unused points are written too), as
// `mesh_text` writes a mesh. \throws Tool_error (exit_output) if CGAL cannot format it.
std::string polygon_soup_text(const std::vector<Point>& points, const std::vector<std::vector<std::size_t>>& faces,
                              const std::string& path);
std::string polygon_soup_text(const std::vector<Point>& points, const std::vector<std::array<std::size_t, 3>>& triangles,
                              const std::string& path);

} // namespace arap_tool

#endif // ARAP_DEFORM_OUTPUT_H
