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
#include <string>

namespace arap_python {

class Session
{
public:
  virtual ~Session() = default;
  virtual std::size_t num_vertices() const = 0;
  virtual bool is_control(std::size_t v) const = 0;
  virtual void insert_roi(const Checked_array& indices) = 0;
  virtual void insert_controls(const Checked_array& indices) = 0;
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

template <class Owner>
class Front_session : public Session, private Owner
{
  typedef typename Owner::Front Front;

public:
  template <class... Args>
  Front_session(const Options& o, Args&&... args)
    : Owner(std::forward<Args>(args)...), m_front(Owner::mesh(), front_parameters(o)), m_energy(o.energy)
  {
    m_front.set_negative_weights(o.negative_weights);
  }

  std::size_t num_vertices() const override { return Owner::size(); }
  bool is_control(std::size_t v) const override { return m_front.is_control_vertex(Owner::vertex(v)); }

  void insert_roi(const Checked_array& a) override
  {
    for(std::size_t i = 0; i < a.rows(); ++i)
      m_front.insert_roi_vertex(Owner::vertex(a.index(i)));
  }
  void insert_controls(const Checked_array& a) override
  {
    for(std::size_t i = 0; i < a.rows(); ++i)
      m_front.insert_control_vertex(Owner::vertex(a.index(i)));
  }

  Report preprocess() override
  {
    bool ok;
    {
      pybind11::gil_scoped_release release;
      const auto start = std::chrono::steady_clock::now();
      ok = m_front.preprocess();
      m_preprocess_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    if(!ok)
      raise_failure(m_front.last_report(), "preprocessing");
    Report r = base_report();
    return r;
  }

  void set_targets(const Checked_array& indices, const Checked_array& positions) override
  {
    for(std::size_t i = 0; i < indices.rows(); ++i)
      m_front.set_target_position(Owner::vertex(indices.index(i)),
                                  Owner::point(positions.real(i, 0), positions.real(i, 1), positions.real(i, 2)));
  }
  void translate(const Checked_array& indices, const Eigen::Vector3d& t) override
  {
    for(std::size_t i = 0; i < indices.rows(); ++i)
      m_front.translate(Owner::vertex(indices.index(i)), t);
  }
  void rotate(const Checked_array& indices, const Eigen::Vector3d& center, const Eigen::Quaterniond& q) override
  {
    for(std::size_t i = 0; i < indices.rows(); ++i)
      m_front.rotate(Owner::vertex(indices.index(i)), center, q);
  }

  Report deform(unsigned iterations, const Stop_rule& rule, ARAP::Acceleration acceleration,
                bool record_energy) override
  {
    m_front.set_acceleration(acceleration);
    m_front.set_converge_to(rule.converge_to);
    m_front.set_record_energy(record_energy);
    bool ok;
    double seconds;
    {
      pybind11::gil_scoped_release release;
      const auto start = std::chrono::steady_clock::now();
      ok = m_front.deform(iterations, rule.tolerance);
      seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    if(!ok)
      raise_failure(m_front.last_report(), "deformation");
    Report r = base_report();
    r.accelerate = ARAP::option_name(ARAP::acceleration_names(), acceleration);
    r.max_iterations = iterations;
    r.set_rule(rule);
    r.deform_seconds = seconds;
    r.set_run(m_front.last_run());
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
  void reset() override { m_front.reset(); }
  void overwrite_initial_geometry() override { m_front.overwrite_initial_geometry(); }

private:
  Report base_report() const
  {
    Report r;
    r.energy = m_energy;
    r.factorization = m_front.solver().factorization();
    r.weights = m_front.solver().weights();
    r.preprocess_seconds = m_preprocess_seconds;
    return r;
  }

  Front m_front;
  std::string m_energy;
  double m_preprocess_seconds = 0;
};

} // namespace arap_python

#endif // ARAP_PYTHON_SESSION_H
