// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "options.h"

#include <CLI/CLI.hpp>

#include <iostream>

namespace arap_studio {

std::optional<int> parse_studio_options(int argc, char** argv, Studio_options& o)
{
  CLI::App app("ARAP Studio: deform a mesh in the browser, on the ARAP library. The first line on standard output is "
               "the page's address with its access token; see doc/studio.md.",
               "arap_studio");
  app.add_option("MESH", o.mesh, "the mesh, any file arap_deform reads (default: the bundled cactus)")->type_name("FILE");
  app.add_option("--sel", o.selection, "a starting selection (.sel: 0 fixed, 1 region of interest, 2 control)")
    ->type_name("FILE");
  app.add_option("--def", o.transform, "the transform of the selection's controls (.def)")->type_name("FILE");
  app.add_option("--energy", o.energy, "the starting energy (arap_deform --help lists them)")->type_name("NAME");
  app.add_option("--port", o.port, "the port; 0 picks a free one")->check(CLI::Range(0u, 65535u))->capture_default_str();
  app.add_option("--host", o.host, "the address to listen on (anything but loopback: with a warning)")
    ->capture_default_str();
  app.add_option("--out-dir", o.out_dir, "the one folder saved files go to")->type_name("DIR")->capture_default_str();
  app.add_option("--web-dir", o.web_dir, "the page's files (default: the source tree's examples/arap_studio/web)")
    ->type_name("DIR");
  app.add_flag("--quiet", o.quiet, "no notices on standard error");
  try
  {
    app.parse(argc, argv);
  }
  catch(const CLI::CallForHelp&)
  {
    std::cout << app.help();
    return 0;
  }
  catch(const CLI::ParseError& e)
  {
    std::cerr << "arap_studio: error: " << e.what() << "\nRun 'arap_studio --help' for usage." << std::endl;
    return 2;
  }
  if(!o.transform.empty() && o.selection.empty())
  {
    std::cerr << "arap_studio: error: --def moves the controls of a --sel: give both" << std::endl;
    return 2;
  }
  return std::nullopt;
}

} // namespace arap_studio
