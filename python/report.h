// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_PYTHON_REPORT_H
#define ARAP_PYTHON_REPORT_H

// What a deformation did, under the names of arap_deform's statistics (doc/arap_deform.md).

#include "options.h"

#include <ARAP/Solver/Solver_options.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace arap_python {

struct Report
{
  std::string energy;
  std::string accelerate;
  unsigned max_iterations = 0;
  double tolerance = 0;
  double converge_to = 0;
  unsigned iterations = 0;
  bool converged = false;
  ARAP::Stop_reason stop = ARAP::Stop_reason::budget;
  double estimated_distance = 0;
  double gradient_norm = 0;
  unsigned fallbacks = 0;
  unsigned newton_rounds = 0;
  unsigned newton_krylov_rounds = 0;
  unsigned cg_iterations = 0;
  unsigned hessian_products = 0;
  std::string factorization;
  ARAP::Weight_summary weights;
  double preprocess_seconds = 0;
  double deform_seconds = 0;
  std::vector<double> energy_trace;
  std::vector<double> handle_trace; // the handle energies' part of energy_trace (soft controls and points)
  // Through a volume only.
  std::optional<std::size_t> tet_vertices, tets;
  std::optional<std::string> tetgen_switches;
  std::optional<double> tetgen_seconds;

  void set_rule(const Stop_rule& rule)
  {
    tolerance = rule.tolerance;
    converge_to = rule.converge_to;
  }
  void set_run(const ARAP::Run_report& run)
  {
    iterations = run.iterations;
    converged = run.converged;
    stop = run.stop;
    estimated_distance = run.estimated_distance;
    gradient_norm = run.gradient_norm;
    fallbacks = run.fallbacks;
    newton_rounds = run.newton_rounds;
    newton_krylov_rounds = run.newton_krylov_rounds;
    cg_iterations = run.cg_iterations;
    hessian_products = run.hessian_products;
    energy_trace = run.energy_trace;
    handle_trace = run.handle_trace;
  }
};


} // namespace arap_python

#endif // ARAP_PYTHON_REPORT_H
