// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_TETGEN_SWITCHES_H
#define ARAP_TETGEN_SWITCHES_H

/// \file Meshing/tetgen_switches.h
/// The check `tetrahedralize()` runs on a TetGen switch string before TetGen sees it. It needs no
/// TetGen, so that a program can validate a user's switches (a command-line option, say) up front.

#include <cctype>
#include <cstdlib>
#include <string>

namespace ARAP {

/// \ingroup PkgARAPRef
/// \brief Why TetGen switches cannot tetrahedralize a surface for `tetrahedralize()`, or an empty
/// string if they can.
///
/// TetGen 1.5's library ends the process or never returns on some switch strings: `h`, `H`, `?` and
/// `v` print and exit, a zero volume bound (`a0`) fails an assertion (SIGABRT), a radius-edge bound
/// below 1 (`q0.5`) may not terminate. Other switches do not produce a tetrahedral mesh of the
/// surface's inside with its vertices first: `r` and `R` refine or coarsen an existing mesh, `d`
/// only detects intersections, `c` meshes the convex hull, `m` and `i` read extra input files, `w`
/// makes a weighted Delaunay mesh, `o` second-order elements, and `g` and `k` write files of their own.
/// This function refuses all of them, and switches without `p` (tetrahedralize a surface).
///
/// \param switches TetGen's switches, as in `ARAP::parameters::tetgen_switches` (no leading `-`).
/// \return the problem in one sentence that quotes the switches, or an empty string.
inline std::string tetgen_switches_problem(const std::string& switches)
{
  const std::string quoted = "TetGen switches \"" + switches + "\": ";
  if(switches.empty())
    return quoted + "empty; they must include 'p' (tetrahedralize a surface), e.g. pzJYq2Q";
  static const char* const forbidden = "rRdcmiwogkhH?v";
  for(std::size_t k = 0; k < switches.size(); ++k)
  {
    const char s = switches[k];
    if(std::isspace(static_cast<unsigned char>(s)))
      return quoted + "one string of switches without spaces, e.g. pzJYq2Q";
    if(std::string(forbidden).find(s) != std::string::npos)
      return quoted + "switch '" + std::string(1, s) +
             "' cannot be used here (r, R, d, c, m, i, w, o, g, k, h and v do not tetrahedralize the surface "
             "into a mesh that keeps its vertices, or end the program)";
    const bool has_number =
      k + 1 < switches.size() && (std::isdigit(static_cast<unsigned char>(switches[k + 1])) || switches[k + 1] == '.');
    if(s == 'a' && has_number && !(std::strtod(switches.c_str() + k + 1, nullptr) > 0))
      return quoted + "the maximum volume after 'a' must be greater than 0";
    if(s == 'q' && has_number && !(std::strtod(switches.c_str() + k + 1, nullptr) >= 1))
      return quoted + "the radius-edge ratio after 'q' must be at least 1";
  }
  if(switches.find('p') == std::string::npos)
    return quoted + "they must include 'p' (tetrahedralize a surface), e.g. pzJYq2Q";
  return std::string();
}

} // namespace ARAP

#endif // ARAP_TETGEN_SWITCHES_H
