// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_PARAMETERS_H
#define ARAP_PARAMETERS_H

/// \file parameters.h
/// The package's own named parameters. They combine with CGAL's (`CGAL::parameters::...`): every
/// function below has a second overload that appends to an existing parameter pack, e.g.
/// `ARAP::parameters::tolerance(1e-6, CGAL::parameters::vertex_point_map(vpm))`, and a pack started
/// here takes CGAL's member functions, e.g. `ARAP::parameters::tolerance(1e-6).number_of_iterations(50)`.

#include <ARAP/Local_global_solver.h>

#include <CGAL/Named_function_parameters.h>

namespace ARAP {
namespace internal_np {
enum tolerance_t { tolerance };
enum sr_alpha_t { sr_alpha };
enum threads_t { threads };
enum smooth_rotation_update_t { smooth_rotation_update };
enum acceleration_t { acceleration };
} // namespace internal_np

namespace parameters {

// Defines ARAP::parameters::NAME(value) and NAME(value, pack); the other headers that add named
// parameters (tetrahedralize.h, deform_surface_through_volume.h) use it too.
#define ARAP_NAMED_PARAMETER(NAME, TYPE)                                                                           \
  inline CGAL::Named_function_parameters<TYPE, internal_np::NAME##_t> NAME(TYPE v)                                 \
  {                                                                                                                \
    return CGAL::Named_function_parameters<TYPE, internal_np::NAME##_t>(v);                                        \
  }                                                                                                                \
  template <class T, class Tag, class Base>                                                                        \
  CGAL::Named_function_parameters<TYPE, internal_np::NAME##_t, CGAL::Named_function_parameters<T, Tag, Base>> NAME( \
    TYPE v, const CGAL::Named_function_parameters<T, Tag, Base>& np)                                               \
  {                                                                                                                \
    return CGAL::Named_function_parameters<TYPE, internal_np::NAME##_t, CGAL::Named_function_parameters<T, Tag, Base>>( \
      v, np);                                                                                                      \
  }

/// Relative energy change below which `deform` stops (CGAL's `tolerance`); 0 runs every iteration.
ARAP_NAMED_PARAMETER(tolerance, double)
/// Weight alpha of the rotation smoothness term of SR-ARAP (default 0.02, CGAL's).
ARAP_NAMED_PARAMETER(sr_alpha, double)
/// Threads of the local step: 0 every core (default), 1 sequential. The result does not depend on it.
ARAP_NAMED_PARAMETER(threads, unsigned)
/// Update order of smooth rotations (`Smooth_rotation_update::jacobi` by default).
ARAP_NAMED_PARAMETER(smooth_rotation_update, Smooth_rotation_update)
/// `Acceleration::none` (CGAL's plain iteration, default) or `Acceleration::anderson`.
ARAP_NAMED_PARAMETER(acceleration, Acceleration)


} // namespace parameters
} // namespace ARAP

#endif // ARAP_PARAMETERS_H
