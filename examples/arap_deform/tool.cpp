// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// arap_deform: as-rigid-as-possible deformation of a triangle mesh from the command line, with the
// selection (.sel) and handle transform (.def) files of the Botsch & Sorkine 2008 benchmark.
// The manual is doc/arap_deform.md; run `arap_deform --help` for a summary. The parts: options
// (command line), input (reading and checking), run_surface and run_volume (the drivers), progress,
// run_tet_mesh and tet_mesh_files (a tetrahedral mesh file, deformed as it is),
// report and stats (notes, statistics, summary), output (all-or-nothing files).

#include "main.h"

#include "options.h"
#include "run.h"

#include <exception>
#include <iostream>
#include <new>
#include <optional>

int arap_deform_main(int argc, char** argv)
{
  using namespace arap_tool;
  Options options;
  try
  {
    if(const std::optional<int> code = parse_command_line(argc, argv, options))
      return *code;
    complete_options(options);
    if(options.tet_input)
      return run_tet_mesh(options);
    return options.energy_info().family == ARAP::Energy_family::volume ? run_volume(options) : run_surface(options);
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
