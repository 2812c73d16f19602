// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "session_binding.h"

#include <ARAP/Solver/Option_names.h>

#include <ARAP/Solver/Energy_terms.h>

#include <Eigen/LU>

#include <cmath>
#include <optional>
#include <sstream>

namespace arap_python {

void raise_failure(const ARAP::Deformation_report& r, const char* stage)
{
  const std::string message =
    std::string(stage) + " failed (" + ARAP::to_string(r.status) + "): " + (r.message.empty() ? ARAP::to_string(r.status) : r.message);
  switch(r.status)
  {
    case ARAP::Deformation_status::empty_roi:
    case ARAP::Deformation_status::non_triangle_face:
    case ARAP::Deformation_status::non_finite_input:
    case ARAP::Deformation_status::degenerate_element:
    case ARAP::Deformation_status::unconstrained_region: throw py::value_error(message);
    default: throw std::runtime_error(message);
  }
}

Eigen::Vector3d vector_argument(py::handle v, const char* name)
{
  const Checked_array a = Checked_array(v, name).real_matrix(3, 1);
  return Eigen::Vector3d(a.real(0), a.real(1), a.real(2));
}

Eigen::Quaterniond rotation_argument(py::handle rotation)
{
  const Checked_array a(rotation, "rotation");
  if(a.rows() == 4 && a.cols() == 1)
  {
    Checked_array q = a;
    q.real_matrix(4, 1);
    const Eigen::Quaterniond r(q.real(0), q.real(1), q.real(2), q.real(3));
    if(std::abs(r.norm() - 1) > 1e-6)
      throw py::value_error("rotation is a quaternion of norm " + std::to_string(r.norm()) +
                            "; give a unit quaternion (w, x, y, z)");
    return r;
  }
  if(a.rows() == 3 && a.cols() == 3)
  {
    Checked_array m = a;
    m.real_matrix(3, 3);
    Eigen::Matrix3d r;
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        r(i, j) = m.real(std::size_t(i), std::size_t(j));
    if(!((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6) || !(r.determinant() > 0))
      throw py::value_error("rotation is a 3x3 matrix that is not a rotation (orthogonal, determinant +1)");
    return Eigen::Quaterniond(r);
  }
  throw py::value_error("rotation must be a unit quaternion (w, x, y, z) of shape (4,) or a 3x3 rotation matrix");
}

Checked_array control_indices(Session& s, py::handle indices)
{
  Checked_array a = Checked_array(indices, "indices").indices(s.num_vertices());
  for(std::size_t i = 0; i < a.rows(); ++i)
    if(!s.is_control(a.index(i)))
      throw py::value_error("indices: vertex " + std::to_string(a.index(i)) +
                            " is not a control vertex; insert it with insert_controls() first");
  return a;
}

std::vector<double> rigidity_argument(py::handle weights, std::size_t rows, const char* name)
{
  if(weights.is_none())
    return {};
  const Checked_array a = Checked_array(weights, name).real_matrix(rows, 1);
  std::vector<double> w(rows);
  for(std::size_t i = 0; i < rows; ++i)
  {
    w[i] = a.real(i);
    if(!(w[i] >= 0))
      throw py::value_error(std::string(name) + " has the negative weight " + std::to_string(w[i]) + " at " +
                            std::to_string(i) + "; rigidity weights must be finite and non-negative");
  }
  return w;
}

Checked_array weight_argument(py::handle weights, std::size_t rows, const char* name)
{
  py::object w = py::reinterpret_borrow<py::object>(weights);
  if(py::isinstance<py::float_>(weights) || py::isinstance<py::int_>(weights))
    w = py::module_::import("numpy").attr("full")(rows, weights, "float64");
  Checked_array a = Checked_array(w, name);
  a.real_matrix(rows, 1);
  for(std::size_t i = 0; i < rows; ++i)
    if(!(a.real(i) > 0))
      throw py::value_error(std::string(name) + " has the weight " + std::to_string(a.real(i)) + " at " +
                            std::to_string(i) + "; weights must be positive and finite");
  return a;
}

Checked_array barycentric_argument(py::handle b, std::size_t rows, std::size_t corners, const char* name)
{
  Checked_array a = Checked_array(b, name);
  a.real_matrix(rows, corners);
  for(std::size_t i = 0; i < rows; ++i)
  {
    double sum = 0;
    for(std::size_t k = 0; k < corners; ++k)
      sum += a.real(i, k);
    if(!(std::abs(sum - 1.0) <= ARAP::Soft_constraint::barycentric_tolerance))
      throw py::value_error(std::string(name) + " row " + std::to_string(i) + " sums to " + std::to_string(sum) +
                            "; barycentric coordinates must sum to 1 (within 1e-9)");
  }
  return a;
}

py::array_t<std::int64_t> insert_points(Session& s, py::handle elements, py::handle barycentric, py::handle weights,
                                        py::handle targets, const char* elements_name, const char* barycentric_name,
                                        const char* weights_name, const char* targets_name)
{
  const Checked_array e = Checked_array(elements, elements_name).indices(s.num_elements());
  for(std::size_t i = 0; i < e.rows(); ++i)
    s.check_element(e.index(i), elements_name, i);
  const Checked_array b = barycentric_argument(barycentric, e.rows(), s.element_corners(), barycentric_name);
  const Checked_array w = weight_argument(weights, e.rows(), weights_name);
  std::optional<Checked_array> t;
  if(!targets.is_none())
    t.emplace(Checked_array(targets, targets_name).points(e.rows()));
  const std::size_t first = s.insert_points(e, b, w, t ? &*t : nullptr);
  py::array_t<std::int64_t> out(py::ssize_t(e.rows()));
  for(std::size_t i = 0; i < e.rows(); ++i)
    out.mutable_data()[i] = std::int64_t(first + i);
  return out;
}

void insert_point_arguments(Session& s, py::handle elements, py::handle barycentric, py::handle targets,
                            py::handle weights, const char* elements_name)
{
  if(elements.is_none())
  {
    for(const auto& [given, name] : {std::pair<py::handle, const char*>{barycentric, "point_barycentric"},
                                     {targets, "point_targets"}, {weights, "point_weights"}})
      if(!given.is_none())
        throw py::value_error(std::string(name) + " is given without " + elements_name);
    return;
  }
  if(barycentric.is_none() || targets.is_none() || weights.is_none())
    throw py::value_error(std::string(elements_name) + " needs point_barycentric, point_targets and point_weights");
  insert_points(s, elements, barycentric, weights, targets, elements_name, "point_barycentric", "point_weights",
                "point_targets");
}

ARAP::Acceleration acceleration_argument(const std::string& name)
{
  return parse_choice(ARAP::acceleration_names(), name, "acceleration");
}

Stop_rule make_stop_rule(const py::object& tolerance, const py::object& converge_to)
{
  const auto value = [](const py::object& v, const char* name) {
    const double d = v.cast<double>();
    if(!(std::isfinite(d) && d >= 0))
      throw py::value_error(std::string(name) + " must be finite and non-negative");
    return d;
  };
  double t = 0, c = 0;
  if(!tolerance.is_none())
    t = value(tolerance, "tolerance");
  if(!converge_to.is_none())
    c = value(converge_to, "converge_to");
  return ARAP::stopping_rule(tolerance.is_none() ? nullptr : &t, converge_to.is_none() ? nullptr : &c);
}

Options make_options(const std::string& energy, double alpha, unsigned threads, const std::string& sr_update,
                     const std::string& negative_weights)
{
  if(!(std::isfinite(alpha) && alpha >= 0))
    throw py::value_error("alpha must be finite and non-negative");
  Options o;
  o.energy = energy;
  o.alpha = alpha;
  o.threads = threads;
  o.sr_update = parse_choice(ARAP::smooth_rotation_update_names(), sr_update, "sr_update");
  o.negative_weights = parse_choice(ARAP::negative_weights_names(), negative_weights, "negative_weights");
  return o;
}

} // namespace arap_python
