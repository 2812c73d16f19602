// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_CHILD_MESHING_H
#define ARAP_DEFORM_CHILD_MESHING_H

// TetGen and the alpha wrap, run once, in a forked child process: TetGen can crash on inputs no
// check up front catches, and a signal cannot be caught in process. In the child a crash ends only
// the child, and the tool stops with exit 4 before writing anything. The child sends what it made
// (the tetrahedral mesh, the reports, the wrap's vertex mapping, its peak memory) or the exception
// it met back through a pipe, in the binary format of child_meshing.cpp; the parent deforms that
// mesh, so the result is the in-process one bit for bit.

namespace arap_tool {
// The calling process's maximum resident set so far, in MiB (0 if the system does not say).
double peak_memory_mb();
} // namespace arap_tool

#if defined(ARAP_TETGEN_ENABLED)
#include "tet_mesh_files.h"

#include <ARAP/Meshing/Tetrahedralization_error.h>
#include <ARAP/Meshing/Wrap_report.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace arap_tool {

// What a meshing run made: for the surface path `volume` and `meshing`; for the wrap path also
// `vertex_of` and `wrap` (whose `meshing` is TetGen's run on the wrap).
struct Meshing_result
{
  bool through_wrap = false;
  Tet_mesh volume;
  ARAP::Tetrahedralization_report meshing;
  std::vector<std::size_t> vertex_of;
  ARAP::Wrap_report wrap;
  // The maximum resident set of the process that meshed, in MiB (0 in process: the caller's own
  // getrusage() then covers it).
  double peak_memory_mb = 0;
};

// Runs `meshing` (which fills the result, `through_wrap` already set) in a forked child and returns
// what it made. An exception the child met is thrown again here, of the same type and message
// (ARAP::Tetrahedralization_error with its reason and code, std::invalid_argument, std::bad_alloc;
// any other std::exception as std::runtime_error). Standard output is discarded in the child with
// `quiet`, else it goes to standard error (TetGen prints with printf; the tool keeps standard output
// for --help).
// \throws Tool_error: exit 4 if the child crashed or sent an incomplete or malformed result
// (`context` + `what` + why + `hint`); exit 1 if no process can be started.
Meshing_result mesh_in_child(const std::string& context, const std::string& what, const std::string& hint, bool quiet,
                             bool through_wrap, const std::function<void(Meshing_result&)>& meshing);

// The message of a result as the child sends it, and back (for the tests: test/tool/child_meshing.cpp).
// decode_meshing_result() throws the exception a message of one carries, and Malformed_result
// (what is wrong) for a message that is short, of another version or path, or damaged.
struct Malformed_result
{
  std::string why;
};
std::string encode_meshing_result(const Meshing_result& m);
Meshing_result decode_meshing_result(const std::string& bytes, bool through_wrap);

// Makes mesh_in_child() run `meshing` in the calling process instead, for the fuzz target
// (test/fuzz/fuzz_arap_deform.cpp): libFuzzer sees neither the coverage nor the crashes of a child.
void set_meshing_in_process(bool in_process);

} // namespace arap_tool

#endif // ARAP_TETGEN_ENABLED
#endif // ARAP_DEFORM_CHILD_MESHING_H
