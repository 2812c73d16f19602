// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "report.h"

#include "bindings.h"

#include <pybind11/stl.h>

#include <cmath>
#include <limits>

namespace arap_python {

namespace py = pybind11;

namespace {

double final_energy(const Report& r)
{
  return r.energy_trace.empty() ? std::numeric_limits<double>::quiet_NaN() : r.energy_trace.back();
}

// As arap_deform's stats: the final energy's two parts, the handles' and the cells' (rigidity, with
// the smoothness).
double final_handle_energy(const Report& r)
{
  return r.handle_trace.empty() ? std::numeric_limits<double>::quiet_NaN() : r.handle_trace.back();
}

double final_rigidity_energy(const Report& r)
{
  return r.energy_trace.empty() ? std::numeric_limits<double>::quiet_NaN() : r.energy_trace.back() - r.handle_trace.back();
}

double seconds_per_iteration(const Report& r)
{
  return r.iterations > 0 ? r.deform_seconds / r.iterations : std::numeric_limits<double>::quiet_NaN();
}

// As arap_deform's stats: which rule the run was asked to stop on.
const char* stopping_rule(const Report& r)
{
  return r.converge_to > 0 ? "distance" : "energy";
}

py::dict as_dict(const Report& r)
{
  py::dict d;
  d["energy"] = r.energy;
  d["accelerate"] = r.accelerate;
  d["max_iterations"] = r.max_iterations;
  d["tolerance"] = r.tolerance;
  d["converge_to"] = r.converge_to;
  d["stopping_rule"] = stopping_rule(r);
  d["iterations"] = r.iterations;
  d["converged"] = r.converged;
  d["stop_reason"] = ARAP::to_string(r.stop);
  d["estimated_distance"] = r.estimated_distance;
  d["gradient_norm"] = r.gradient_norm;
  d["fallbacks"] = r.fallbacks;
  d["newton_rounds"] = r.newton_rounds;
  d["newton_krylov_rounds"] = r.newton_krylov_rounds;
  d["cg_iterations"] = r.cg_iterations;
  d["hessian_products"] = r.hessian_products;
  d["factorization"] = r.factorization;
  d["weight_terms"] = r.weights.terms;
  d["negative_weight_terms"] = r.weights.negative;
  d["clamped_weight_terms"] = r.weights.clamped;
  d["most_negative_weight"] = r.weights.most_negative;
  d["tet_vertices"] = py::cast(r.tet_vertices);
  d["tets"] = py::cast(r.tets);
  d["tetgen_switches"] = py::cast(r.tetgen_switches);
  d["tetgen_seconds"] = py::cast(r.tetgen_seconds);
  d["preprocess_seconds"] = r.preprocess_seconds;
  d["deform_seconds"] = r.deform_seconds;
  d["seconds_per_iteration"] = seconds_per_iteration(r);
  d["final_energy"] = final_energy(r);
  d["final_handle_energy"] = final_handle_energy(r);
  d["final_rigidity_energy"] = final_rigidity_energy(r);
  d["energy_trace"] = r.energy_trace;
  d["handle_trace"] = r.handle_trace;
  return d;
}

} // namespace

void bind_report(py::module_& m)
{
  py::class_<Report>(m, "Report",
                     "What a deformation did. The attributes are the keys of arap_deform's --stats JSON "
                     "(doc/arap_deform.md) that apply to one run; as_dict() gives them all.")
    .def_readonly("energy", &Report::energy, "the energy's name")
    .def_readonly("accelerate", &Report::accelerate, "the acceleration requested")
    .def_readonly("max_iterations", &Report::max_iterations, "the round limit given")
    .def_readonly("tolerance", &Report::tolerance, "the relative energy change of CGAL's rule")
    .def_readonly("converge_to", &Report::converge_to,
                  "the distance rule's bound over the bounding-box diagonal (0: CGAL's rule instead)")
    .def_property_readonly("stopping_rule", &stopping_rule, "'distance' or 'energy': the rule the run was asked for")
    .def_readonly("iterations", &Report::iterations, "local-global rounds run")
    .def_readonly("converged", &Report::converged, "whether the stopping rule asked for held")
    .def_property_readonly(
      "stop_reason", [](const Report& r) { return std::string(ARAP::to_string(r.stop)); },
      "why the rounds stopped: budget, energy_rule, distance_rule, failed or interrupted")
    .def_readonly("estimated_distance", &Report::estimated_distance,
                  "the estimated distance to the minimum over the bounding-box diagonal at the end")
    .def_readonly("gradient_norm", &Report::gradient_norm,
                  "the last fixed-point residual's largest point length over the diagonal (NaN: not computed)")
    .def_readonly("fallbacks", &Report::fallbacks, "accelerated rounds rejected for the plain one")
    .def_readonly("newton_rounds", &Report::newton_rounds, "rounds that took a Newton step")
    .def_readonly("newton_krylov_rounds", &Report::newton_krylov_rounds,
                  "rounds that took a truncated Newton step (conjugate gradients)")
    .def_readonly("cg_iterations", &Report::cg_iterations, "conjugate-gradient steps of those rounds")
    .def_readonly("hessian_products", &Report::hessian_products, "Hessian-vector products of those rounds")
    .def_readonly("factorization", &Report::factorization, "the sparse factorization used")
    .def_property_readonly("weight_terms", [](const Report& r) { return r.weights.terms; })
    .def_property_readonly("negative_weight_terms", [](const Report& r) { return r.weights.negative; })
    .def_property_readonly("clamped_weight_terms", [](const Report& r) { return r.weights.clamped; })
    .def_property_readonly("most_negative_weight", [](const Report& r) { return r.weights.most_negative; })
    .def_readonly("tet_vertices", &Report::tet_vertices, "vertices of the tetrahedral mesh (through a volume), else None")
    .def_readonly("tets", &Report::tets, "tetrahedra (through a volume), else None")
    .def_readonly("tetgen_switches", &Report::tetgen_switches, "TetGen's switches (through a volume), else None")
    .def_readonly("tetgen_seconds", &Report::tetgen_seconds, "wall time in TetGen (through a volume), else None")
    .def_readonly("preprocess_seconds", &Report::preprocess_seconds, "wall time building and factoring the system")
    .def_readonly("deform_seconds", &Report::deform_seconds, "wall time of the iteration")
    .def_property_readonly("seconds_per_iteration", &seconds_per_iteration)
    .def_property_readonly("final_energy", &final_energy, "the last entry of energy_trace, NaN if it is empty")
    .def_readonly("energy_trace", &Report::energy_trace,
                  "the energy after each round, when recorded (record_energy=True), else empty")
    .def_property_readonly("final_handle_energy", &final_handle_energy,
                           "the handle energies' part of final_energy (soft controls and points; 0 without them), "
                           "NaN if the energy was not recorded")
    .def_property_readonly("final_rigidity_energy", &final_rigidity_energy,
                           "the cells' part of final_energy (the rigidity energy, with the smoothness), NaN if the "
                           "energy was not recorded")
    .def_readonly("handle_trace", &Report::handle_trace,
                  "the handle energies' part of energy_trace after each round, when recorded")
    .def("as_dict", &as_dict, "the report as a dict")
    .def("__repr__", [](const Report& r) {
      return "<arap.Report energy=" + r.energy + " iterations=" + std::to_string(r.iterations) +
             " converged=" + (r.converged ? "True" : "False") + " stop_reason=" + ARAP::to_string(r.stop) +
             " deform_seconds=" + std::to_string(r.deform_seconds) +
             ">";
    });
}

} // namespace arap_python
