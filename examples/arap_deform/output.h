// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_OUTPUT_H
#define ARAP_DEFORM_OUTPUT_H

// The output of arap_deform: the deformed mesh and the statistics, both all or nothing (output.cpp).

#include "json_text.h"
#include "options.h"
#include "tool.h"

#include <string>

namespace arap_tool {

// An output that cannot be created fails in a second rather than after the deformation.
// \throws Tool_error (exit_output).
void check_output_location(const std::string& path, const char* option);

// Writes --out (and --stats when `stats` is given); on failure neither file changes.
// \throws Tool_error (exit_output).
void write_outputs(const Options& o, const Mesh& mesh, const Stats* stats);

} // namespace arap_tool

#endif // ARAP_DEFORM_OUTPUT_H
