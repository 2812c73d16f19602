// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The solver with the package's closest-rotation traits, instantiated once for the programs that
// link ARAP_compiled_solver (CMakeLists.txt): their units see it declared extern
// (ARAP_COMPILED_SOLVER) and compile none of it. The library stays header-only for everyone else.

#include <ARAP/Solver/Local_global_solver.h>

namespace ARAP {

template class Local_global_solver<Closest_rotation_traits_3>;

} // namespace ARAP
