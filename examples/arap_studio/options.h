// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_STUDIO_OPTIONS_H
#define ARAP_STUDIO_OPTIONS_H

// The command line of arap_studio (doc/studio.md, The executable), parsed by CLI11.

#include <optional>
#include <string>

namespace arap_studio {

struct Studio_options
{
  std::string mesh;       // empty: the bundled cactus
  std::string selection, transform;
  std::string energy;     // empty: the default of the mesh's kind
  unsigned port = 8137;
  std::string host = "127.0.0.1";
  std::string out_dir = "arap_studio_output";
  std::string web_dir;    // empty: the source tree's page
  bool quiet = false;
};

// \return the exit status when the program must stop here (help: 0, usage error: 2, printed).
std::optional<int> parse_studio_options(int argc, char** argv, Studio_options& o);

} // namespace arap_studio

#endif // ARAP_STUDIO_OPTIONS_H
