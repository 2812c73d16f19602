// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "report.h"

#include <sstream>

namespace arap_tool {

ARAP::Acceleration acceleration_run(const Options& o)
{
  // The library's rule, from the energy's declaration and the bound the run will have.
  return ARAP::acceleration_run(o.accelerate, o.energy_info().smooth_rotations, o.converge_to);
}

std::string acceleration_notice(const Options& o)
{
  const ARAP::Acceleration run = acceleration_run(o);
  std::string notice;
  switch(run)
  {
    case ARAP::Acceleration::none: return notice;
    case ARAP::Acceleration::anderson: notice = ", Anderson acceleration"; break;
    case ARAP::Acceleration::lbfgs: notice = ", L-BFGS"; break;
    case ARAP::Acceleration::newton: notice = ", L-BFGS then Newton"; break;
    case ARAP::Acceleration::newton_krylov: notice = ", truncated Newton (conjugate gradients)"; break;
    case ARAP::Acceleration::automatic: break; // acceleration_run() resolves it
  }
  if(o.accelerate == ARAP::Acceleration::automatic)
    notice += " (--accelerate automatic)";
  else if(run != o.accelerate)
    notice += " (--accelerate " + name_of(o.accelerate) + " needs an energy without smooth rotations)";
  return notice;
}

void report_weights(const Options& o, const Deformation_result& r)
{
  const ARAP::Weight_summary& w = r.weights;
  if(w.negative == 0)
    return;
  const bool volume = o.energy_info().family == ARAP::Energy_family::volume;
  std::ostringstream m;
  m << "note: " << w.negative << " of " << w.terms << " energy terms have a negative cotangent weight (obtuse "
    << (volume ? "dihedral angles" : "triangles") << "; the most negative is " << w.most_negative << "); ";
  if(w.clamped)
    m << "--negative-weights clamp set them to 0";
  else
    m << (volume ? "kept" : "kept, as CGAL does") << "; --negative-weights clamp sets them to 0 if the result folds"
      << (volume || o.weights != ARAP::Edge_weights::cotangent ? "" : ", or try --weights intrinsic-delaunay");
  if(r.factorization == "eigen-sparse-lu")
    m << "; the Laplacian is not positive definite, so sparse LU replaced Cholesky";
  notice(o, m.str());
}

} // namespace arap_tool
