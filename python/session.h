// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_PYTHON_SESSION_H
#define ARAP_PYTHON_SESSION_H

// A deformation object behind SurfaceDeformation and VolumeDeformation: the mesh it owns and the
// library's front over it (Surface_deformation_3 or Volume_deformation_3), with the energy chosen
// at run time. The arguments reach it checked (session_binding.h); it only calls the front.

#include "arrays.h"
#include "options.h"
#include "report.h"

#include <ARAP/Deformation_status.h>
#include <ARAP/parameters.h>

#include <Eigen/Geometry>

#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace arap_python {

class Session
{
public:
  virtual ~Session() = default;
  // The input's vertices (a repaired surface's copies are not counted: they follow their vertex).
  virtual std::size_t num_vertices() const = 0;
  // A control vertex, hard or soft: set_targets() moves its target.
  virtual bool is_control(std::size_t v) const = 0;
  virtual void insert_roi(const Checked_array& indices) = 0;
  virtual void insert_controls(const Checked_array& indices) = 0;
  // Soft control vertices, with their (checked) weights.
  virtual void insert_soft_controls(const Checked_array& indices, const Checked_array& weights) = 0;
  // The elements of soft points: the faces (3 coordinates) or the tetrahedra (4).
  virtual std::size_t num_elements() const = 0;
  virtual std::size_t element_corners() const = 0;
  // ValueError unless element `e` can hold a point (a surface's faces must be triangles).
  virtual void check_element(std::size_t e, const std::string& argument, std::size_t row) const = 0;
  // Soft points in (checked) elements, with barycentric coordinates, weights and targets (each a
  // checked array, or rows == 0 for the targets: the points where they are). Returns the first index.
  virtual std::size_t insert_points(const Checked_array& elements, const Checked_array& barycentric,
                                    const Checked_array& weights, const Checked_array* targets) = 0;
  virtual std::size_t num_points() const = 0;
  virtual void set_point_targets(const Checked_array& points, const Checked_array& positions) = 0;
  // Without the GIL. Throws ValueError or RuntimeError (raise_failure()).
  virtual Report preprocess() = 0;
  virtual void set_targets(const Checked_array& indices, const Checked_array& positions) = 0;
  virtual void translate(const Checked_array& indices, const Eigen::Vector3d& t) = 0;
  virtual void rotate(const Checked_array& indices, const Eigen::Vector3d& center, const Eigen::Quaterniond& q) = 0;
  // Without the GIL. Throws as preprocess().
  virtual Report deform(unsigned iterations, const Stop_rule& rule, ARAP::Acceleration acceleration,
                        bool record_energy) = 0;
  // out: num_vertices() rows of 3 doubles.
  virtual void copy_positions(double* out) const = 0;
  virtual void reset() = 0;
  virtual void overwrite_initial_geometry() = 0;
};

// ValueError for a failure the input causes, RuntimeError for one after preprocessing succeeded.
[[noreturn]] void raise_failure(const ARAP::Deformation_report& r, const char* stage);

// Session over a front of the library. `Owner` holds the mesh (it is built before the front and
// outlives it) and says how an index is a vertex and where a vertex is.
// The front options both kinds of deformation take from the keyword arguments.
inline auto front_parameters(const Options& o)
{
  return ARAP::parameters::threads(
    o.threads, ARAP::parameters::smooth_rotation_update(o.sr_update, ARAP::parameters::sr_alpha(o.alpha)));
}

//
// `rigidity` (empty: none) is the rigidity weight of each rotation cell, as the front keys its cells
// (vertex or tetrahedron indices). The Owner's `original` (empty: none) maps each mesh vertex to the
// input's vertex it copies (a repaired soup, ARAP::IO::repair_polygon_soup()): a copy takes its
// vertex's role in every call, as arap_deform gives it its vertex's status.
template <class Owner>
class Front_session : public Session, private Owner
{
  typedef typename Owner::Front Front;

public:
  template <class... Args>
  Front_session(const Options& o, std::vector<double> rigidity, Args&&... args)
    : Owner(std::forward<Args>(args)...), m_rigidity(std::move(rigidity)), m_energy(o.energy)
  {
    const auto np = front_parameters(o);
    Owner::make_front(m_front, np, m_rigidity);
    front().set_negative_weights(o.negative_weights);
    const std::vector<std::size_t>& original = Owner::original();
    for(std::size_t v = Owner::size(); v < original.size(); ++v)
      m_copy_original.push_back(original[v]);
  }

  std::size_t num_vertices() const override { return Owner::size(); }
  bool is_control(std::size_t v) const override
  {
    return front().is_control_vertex(Owner::vertex(v)) || front().is_soft_control_vertex(Owner::vertex(v));
  }

  void insert_roi(const Checked_array& a) override
  {
    for_vertices_then_copies(a, [&](std::size_t v, std::size_t) { front().insert_roi_vertex(Owner::vertex(v)); });
  }
  void insert_controls(const Checked_array& a) override
  {
    for_vertices_then_copies(a, [&](std::size_t v, std::size_t) { front().insert_control_vertex(Owner::vertex(v)); });
  }
  void insert_soft_controls(const Checked_array& a, const Checked_array& weights) override
  {
    for_vertices_then_copies(a, [&](std::size_t v, std::size_t i) {
      front().insert_soft_control_vertex(Owner::vertex(v), weights.real(i));
    });
  }

  std::size_t num_elements() const override { return Owner::num_elements(); }
  std::size_t element_corners() const override { return Owner::element_corners; }
  void check_element(std::size_t e, const std::string& argument, std::size_t row) const override
  {
    Owner::check_element(e, argument, row);
  }
  std::size_t insert_points(const Checked_array& elements, const Checked_array& barycentric,
                            const Checked_array& weights, const Checked_array* targets) override
  {
    const std::size_t first = front().number_of_soft_control_points();
    for(std::size_t i = 0; i < elements.rows(); ++i)
    {
      const std::size_t k = Owner::insert_point(front(), elements.index(i), barycentric, i, weights.real(i));
      if(targets)
        front().set_soft_point_target(k, Owner::point(targets->real(i, 0), targets->real(i, 1), targets->real(i, 2)));
    }
    return first;
  }
  std::size_t num_points() const override { return front().number_of_soft_control_points(); }
  void set_point_targets(const Checked_array& points, const Checked_array& positions) override
  {
    for(std::size_t i = 0; i < points.rows(); ++i)
      front().set_soft_point_target(points.index(i),
                                    Owner::point(positions.real(i, 0), positions.real(i, 1), positions.real(i, 2)));
  }

  Report preprocess() override
  {
    bool ok;
    {
      pybind11::gil_scoped_release release;
      const auto start = std::chrono::steady_clock::now();
      ok = front().preprocess();
      m_preprocess_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    if(!ok)
      raise_failure(front().last_report(), "preprocessing");
    Report r = base_report();
    return r;
  }

  void set_targets(const Checked_array& indices, const Checked_array& positions) override
  {
    for(std::size_t i = 0; i < indices.rows(); ++i)
      front().set_target_position(Owner::vertex(indices.index(i)),
                                  Owner::point(positions.real(i, 0), positions.real(i, 1), positions.real(i, 2)));
  }
  void translate(const Checked_array& indices, const Eigen::Vector3d& t) override
  {
    for(std::size_t i = 0; i < indices.rows(); ++i)
      front().translate(Owner::vertex(indices.index(i)), t);
  }
  void rotate(const Checked_array& indices, const Eigen::Vector3d& center, const Eigen::Quaterniond& q) override
  {
    for(std::size_t i = 0; i < indices.rows(); ++i)
      front().rotate(Owner::vertex(indices.index(i)), center, q);
  }

  Report deform(unsigned iterations, const Stop_rule& rule, ARAP::Acceleration acceleration,
                bool record_energy) override
  {
    front().set_acceleration(acceleration);
    front().set_converge_to(rule.converge_to);
    front().set_record_energy(record_energy);
    bool ok;
    double seconds;
    {
      pybind11::gil_scoped_release release;
      const auto start = std::chrono::steady_clock::now();
      ok = front().deform(iterations, rule.tolerance);
      seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    if(!ok)
      raise_failure(front().last_report(), "deformation");
    Report r = base_report();
    r.accelerate = ARAP::option_name(ARAP::acceleration_names(), acceleration);
    r.max_iterations = iterations;
    r.set_rule(rule);
    r.deform_seconds = seconds;
    r.set_run(front().last_run());
    return r;
  }

  void copy_positions(double* out) const override
  {
    for(std::size_t v = 0; v < Owner::size(); ++v)
    {
      const auto& p = Owner::position(v);
      out[3 * v] = p.x();
      out[3 * v + 1] = p.y();
      out[3 * v + 2] = p.z();
    }
  }
  void reset() override { front().reset(); }
  void overwrite_initial_geometry() override { front().overwrite_initial_geometry(); }

private:
  Report base_report() const
  {
    Report r;
    r.energy = m_energy;
    r.factorization = front().solver().factorization();
    r.weights = front().solver().weights();
    r.preprocess_seconds = m_preprocess_seconds;
    return r;
  }

  Front& front() { return *m_front; }
  const Front& front() const { return *m_front; }
  // f(v, i) for the vertex v of each row i of `a`, then for the copies of those vertices in the order
  // of the mesh (a copy with the row of its vertex): the order in which arap_deform inserts a
  // repaired surface's vertices, so that the region, hence the result, is the tool's to the bit.
  template <class F>
  void for_vertices_then_copies(const Checked_array& a, const F& f) const
  {
    for(std::size_t i = 0; i < a.rows(); ++i)
      f(a.index(i), i);
    if(m_copy_original.empty())
      return;
    std::vector<std::size_t> row(Owner::size(), Checked_array::npos);
    for(std::size_t i = 0; i < a.rows(); ++i)
      if(row[a.index(i)] == Checked_array::npos)
        row[a.index(i)] = i;
    for(std::size_t k = 0; k < m_copy_original.size(); ++k)
      if(row[m_copy_original[k]] != Checked_array::npos)
        f(Owner::size() + k, row[m_copy_original[k]]);
  }

  // Read by the front's cell weight map: declared before it, and never resized.
  std::vector<double> m_rigidity;
  std::optional<Front> m_front;
  std::vector<std::size_t> m_copy_original; // per copy (mesh vertex size() + k), its input vertex
  std::string m_energy;
  double m_preprocess_seconds = 0;
};

} // namespace arap_python

#endif // ARAP_PYTHON_SESSION_H
