// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_PYTHON_SESSION_BINDING_H
#define ARAP_PYTHON_SESSION_BINDING_H

// The methods SurfaceDeformation and VolumeDeformation share: argument checks first (so that a bad
// call raises ValueError and changes nothing), then the session. One call at a time per object:
// the solve runs without the GIL, and a second thread calling into the same object meanwhile gets
// a RuntimeError rather than a data race.

#include "arrays.h"
#include "session.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace arap_python {

namespace py = pybind11;

struct Session_handle
{
  std::unique_ptr<Session> session;
  bool busy = false;

  // The session, marked busy for the scope of the returned guard (taken with the GIL held).
  class Use
  {
  public:
    explicit Use(Session_handle& h) : m_h(h)
    {
      if(h.busy)
        throw std::runtime_error("the deformation object is in use by another thread; wait for its call to return");
      h.busy = true;
    }
    ~Use() { m_h.busy = false; }
    Use(const Use&) = delete;
    Use& operator=(const Use&) = delete;
    Session* operator->() const { return m_h.session.get(); }
    Session& operator*() const { return *m_h.session; }

  private:
    Session_handle& m_h;
  };
};

// The rotation of `rotation`: a unit quaternion (w, x, y, z) or a 3x3 rotation matrix.
Eigen::Quaterniond rotation_argument(py::handle rotation);
// A 3-vector argument.
Eigen::Vector3d vector_argument(py::handle v, const char* name);
// The checked index array `indices` of control vertices of `s`.
Checked_array control_indices(Session& s, py::handle indices);
// The acceleration named `name`.
ARAP::Acceleration acceleration_argument(const std::string& name);
// Rigidity weights, `rows` finite non-negative numbers (None: empty, nothing scaled).
std::vector<double> rigidity_argument(py::handle weights, std::size_t rows, const char* name);
// `rows` positive finite weights of soft controls or points; a number gives every row that weight.
Checked_array weight_argument(py::handle weights, std::size_t rows, const char* name);
// Barycentric coordinates, shape (rows, corners), finite, each row summing to 1 within 1e-9.
Checked_array barycentric_argument(py::handle b, std::size_t rows, std::size_t corners, const char* name);
// The soft points of the one-off functions' keywords (point_faces or point_tets, point_barycentric,
// point_targets, point_weights): none when the elements are None, else all four are needed.
void insert_point_arguments(Session& s, py::handle elements, py::handle barycentric, py::handle targets,
                            py::handle weights, const char* elements_name);
// The soft points of (elements, barycentric, weights, targets), all checked before the session
// changes: the elements must be in range and hold a point. Returns the new points' indices.
py::array_t<std::int64_t> insert_points(Session& s, py::handle elements, py::handle barycentric, py::handle weights,
                                        py::handle targets, const char* elements_name,
                                        const char* barycentric_name = "barycentric",
                                        const char* weights_name = "weights", const char* targets_name = "targets");

template <class Handle>
void add_session_methods(py::class_<Handle>& c)
{
  c.def(
     "insert_roi",
     [](Handle& h, py::handle indices) {
       typename Handle::Use s(h);
       const Checked_array a = Checked_array(indices, "indices").indices(s->num_vertices());
       s->insert_roi(a);
     },
     py::arg("indices"), "Adds vertices to the region of interest (free unless they are controls).")
    .def(
      "insert_controls",
      [](Handle& h, py::handle indices) {
        typename Handle::Use s(h);
        const Checked_array a = Checked_array(indices, "indices").indices(s->num_vertices());
        s->insert_controls(a);
      },
      py::arg("indices"), "Adds control vertices (they join the region of interest).")
    .def(
      "insert_soft_controls",
      [](Handle& h, py::handle indices, py::handle weights) {
        typename Handle::Use s(h);
        const Checked_array a = Checked_array(indices, "indices").indices(s->num_vertices());
        const Checked_array w = weight_argument(weights, a.rows(), "weights");
        s->insert_soft_controls(a, w);
      },
      py::arg("indices"), py::arg("weights"),
      "Adds soft control vertices (they join the region of interest): each is pulled towards its target with the "
      "handle term weight * s * |q - target|^2 instead of being pinned (s: the mean diagonal of the cells' "
      "Laplacian, so that 1 pulls as hard as the cells hold). weights: (len(indices),) positive, or one number. "
      "set_targets(), translate() and rotate() move their targets; a new weight refactors, a new target does not.")
    .def(
      "insert_points",
      [](Handle& h, py::handle elements, py::handle barycentric, py::handle weights, py::handle targets) {
        typename Handle::Use s(h);
        return insert_points(*s, elements, barycentric, weights, targets, "elements");
      },
      py::arg("elements"), py::arg("barycentric"), py::arg("weights"), py::arg("targets") = py::none(),
      "Adds soft control points: the point of each element (a face of a SurfaceDeformation, a tetrahedron of a "
      "VolumeDeformation) with barycentric coordinates barycentric ((k, 3) or (k, 4), rows summing to 1 within "
      "1e-9, for the element's vertices in the order of F or T), pulled towards its target with weight * s as a "
      "soft control. targets: (k, 3), or None for where the points are. Returns the points' indices (int64), "
      "for set_point_targets().")
    .def(
      "set_point_targets",
      [](Handle& h, py::handle points, py::handle positions) {
        typename Handle::Use s(h);
        const Checked_array a = Checked_array(points, "points").indices(s->num_points());
        const Checked_array p = Checked_array(positions, "positions").points(a.rows());
        s->set_point_targets(a, p);
      },
      py::arg("points"), py::arg("positions"),
      "Moves the targets of soft control points (indices from insert_points()): positions is (len(points), 3). "
      "No new factorization.")
    .def_property_readonly(
      "num_points", [](Handle& h) { return h.session->num_points(); }, "The number of soft control points.")
    .def(
      "preprocess",
      [](Handle& h) {
        typename Handle::Use s(h);
        return s->preprocess();
      },
      "Builds and factors the system (deform() does it when needed). Raises ValueError on an input that "
      "cannot be deformed (empty region, non-triangle or degenerate face, unconstrained region).")
    .def(
      "set_targets",
      [](Handle& h, py::handle indices, py::handle positions) {
        typename Handle::Use s(h);
        const Checked_array a = control_indices(*s, indices);
        const Checked_array p = Checked_array(positions, "positions").points(a.rows());
        s->set_targets(a, p);
      },
      py::arg("indices"), py::arg("positions"),
      "Sets the targets of control vertices, hard or soft: positions is (len(indices), 3).")
    .def(
      "translate",
      [](Handle& h, py::handle indices, py::handle vector) {
        typename Handle::Use s(h);
        const Checked_array a = control_indices(*s, indices);
        s->translate(a, vector_argument(vector, "vector"));
      },
      py::arg("indices"), py::arg("vector"), "Moves the targets of control vertices by vector.")
    .def(
      "rotate",
      [](Handle& h, py::handle indices, py::handle rotation, py::handle center, py::handle translation) {
        typename Handle::Use s(h);
        const Checked_array a = control_indices(*s, indices);
        const Eigen::Quaterniond q = rotation_argument(rotation);
        const Eigen::Vector3d c = vector_argument(center, "center");
        const Eigen::Vector3d t = translation.is_none() ? Eigen::Vector3d::Zero() : vector_argument(translation, "translation");
        s->rotate(a, c, q);
        if(!translation.is_none())
          s->translate(a, t);
      },
      py::arg("indices"), py::arg("rotation"), py::arg("center") = py::make_tuple(0.0, 0.0, 0.0),
      py::arg("translation") = py::none(),
      "Rotates the targets of control vertices about center (rotation: a unit quaternion (w, x, y, z) or a "
      "3x3 rotation matrix), then translates them.")
    .def(
      "deform",
      [](Handle& h, unsigned iterations, const py::object& tolerance, const py::object& converge_to,
         const std::string& acceleration, bool record_energy) {
        const Stop_rule rule = make_stop_rule(tolerance, converge_to);
        const ARAP::Acceleration a = acceleration_argument(acceleration);
        typename Handle::Use s(h);
        return s->deform(iterations, rule, a, record_energy);
      },
      py::arg("iterations") = ARAP::to_the_answer_policy.iterations, py::arg("tolerance") = py::none(), py::kw_only(),
      py::arg("converge_to") = py::none(), py::arg("acceleration") = ARAP::option_name(ARAP::acceleration_names(), ARAP::to_the_answer_policy.acceleration), py::arg("record_energy") = false,
      "Deforms towards the targets from the last solution, releasing the GIL; returns a Report. The stopping "
      "rule is arap_deform's: without tolerance and converge_to, the distance rule at 1e-4 of the diagonal; "
      "tolerance alone, CGAL's relative-energy rule. Raises RuntimeError (state unchanged) if the iteration "
      "fails.")
    .def_property_readonly(
      "positions",
      [](Handle& h) {
        typename Handle::Use s(h);
        py::array_t<double> out({py::ssize_t(s->num_vertices()), py::ssize_t(3)});
        s->copy_positions(out.mutable_data());
        return out;
      },
      "The current positions, (n, 3) float64: a new array (a copy) at each access.")
    .def(
      "reset",
      [](Handle& h) {
        typename Handle::Use s(h);
        s->reset();
      },
      "Puts the region of interest back to its rest positions, targets included; keeps the factorization.")
    .def(
      "overwrite_initial_geometry",
      [](Handle& h) {
        typename Handle::Use s(h);
        s->overwrite_initial_geometry();
      },
      "Makes the current positions the rest positions (the next deform() preprocesses again).")
    .def_property_readonly("num_vertices", [](Handle& h) { return h.session->num_vertices(); });
}

} // namespace arap_python

#endif // ARAP_PYTHON_SESSION_BINDING_H
