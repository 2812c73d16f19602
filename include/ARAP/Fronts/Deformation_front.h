// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORMATION_FRONT_H
#define ARAP_DEFORMATION_FRONT_H

/// \file Fronts/Deformation_front.h
/// \brief What the two fronts share: the targets, `preprocess()`, `deform()`, `reset()` and the
/// reports, on the region (`Deformation_region.h`) and the solver.

#include <ARAP/Fronts/Deformation_region.h>
#include <ARAP/Fronts/internal/Unconstrained_parts.h>
#include <ARAP/Deformation_status.h>
#include <ARAP/Energies/Energy_list.h>
#include <ARAP/Solver/Energy_terms.h>
#include <ARAP/Solver/Solver_options.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/number_utils.h>

#include <boost/property_map/property_map.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

namespace ARAP {

/// \ingroup PkgARAPRef
/// \brief The mesh-independent part of `Surface_deformation_3` and `Volume_deformation_3`: their
/// targets, `preprocess()`, `deform()`, `reset()`, options and reports, on the region of interest and
/// the control vertices of its base `Deformation_region`.
///
/// It holds the solver and the reports; a front adds what depends on its mesh: the index of a
/// vertex, the neighbours of a vertex, the region's cells and the energy's builder. It is a base
/// rather than a member so that the fronts expose its API as their own, with one definition and one
/// documentation; its constructor is protected, and it is not used on its own.
///
/// \tparam Front the front deriving from it, which provides (as members the base may call):
/// `std::size_t vertex_index(vertex_descriptor) const`, distinct in `[0, number of vertices)`;
/// `template <class F> void for_each_neighbour(vertex_descriptor v, F f)`, calling `f(index, u)` for
/// every vertex `u` sharing an element with `v`, in a fixed order; `std::size_t region_cells(std::vector<std::size_t>& keys)`,
/// called after the region grew, which lists a key per rotation cell (a cell keeps its rotation
/// while its key stays in the region) and returns the number of possible keys;
/// `Deformation_report build_terms(Energy_terms& terms)`, the energy of the region; and, for
/// tetrahedron cells, `template <class F> void for_each_cell_vertex(std::size_t key, F f) const`,
/// calling `f(index)` for each vertex of the cell of that key.
/// \tparam FrontTypes the front's types: `vertex_descriptor`, `Vertex_point_map`,
/// `Deformation_traits` (whose `Closest_rotation_traits` is the local step's closest rotation, a
/// model of CGAL's `DeformationClosestRotationTraits_3`) and `Energy_tag` (`Energy_list.h`: its
/// `cells` decide whether the region has an outer ring, its `smooth_rotations` whether alpha changes
/// the factorization).
template <class Front, class FrontTypes>
class Deformation_front : public Deformation_region<Front, FrontTypes>
{
  typedef typename FrontTypes::Energy_tag EnergyTag;

public:
  /// \name Types
  /// @{
  typedef Deformation_region<Front, FrontTypes> Region;          ///< the region part, a base
  typedef typename Region::Solver Solver;                         ///< the solver used
  typedef typename Region::vertex_descriptor vertex_descriptor;   ///< a vertex
  typedef typename Region::Point Point;                           ///< a position
  typedef typename Region::Roi_vertex_range Roi_vertex_range;     ///< the ROI, in insertion order
  /// @}

  /// \cond SKIP_IN_MANUAL
  using Region::is_control_vertex;
  using Region::is_roi_vertex;
  using Region::is_soft_control_vertex;
  /// \endcond

  /// Not copyable: the object refers to the mesh and holds the factorization of its region.
  Deformation_front(const Deformation_front&) = delete;
  /// Not assignable, for the same reason.
  Deformation_front& operator=(const Deformation_front&) = delete;

  /// \name Deformation
  /// @{

  /// \brief Builds the energy of the current region and factors its system, if the region, the
  /// controls, the rest geometry or the smoothness weight alpha changed since the last call.
  ///
  /// `deform()` calls it; call it yourself to pay for the factorization before the first drag, or to
  /// check the input early. Otherwise it returns the result of the last computation at no cost.
  /// \return true on success; false on failure (empty ROI, non-triangle or degenerate face or tetrahedron, non-finite
  /// coordinate, free region without a fixed or control vertex, failed factorization), and then
  /// `last_report()` says why.
  bool preprocess()
  {
    if(!prepare())
      return false;
    apply_pending_resets();
    return true;
  }

  /// \brief Sets the target of control vertex `vd`: where the next `deform()` puts it (a soft control
  /// vertex: where it pulls it).
  ///
  /// Targets need no new factorization, so moving them between `deform()` calls is cheap.
  /// \param vd a vertex; the call is ignored unless it is a control vertex or a soft one.
  /// \param target the target position.
  void set_target_position(vertex_descriptor vd, const Point& target)
  {
    region_of_solution();
    if(is_soft_control_vertex(vd))
    {
      m_soft.target(id(vd)) = to_vector(target);
      return;
    }
    if(!is_control_vertex(vd))
      return;
    m_solution[ros_id(vd)] = to_vector(target);
  }

  /// \brief Moves the target of control vertex `vd` by `t`.
  ///
  /// As CGAL's `translate()`, it does not check that `vd` is a control vertex: for another vertex of
  /// the region it moves the position the deformation holds for it (where the iteration starts for a
  /// free vertex, the constraint for a fixed one); for a vertex away from the ROI it does nothing.
  /// \tparam Vect any type with `t[0]`, `t[1]`, `t[2]` convertible by `CGAL::to_double`.
  /// \param vd a control vertex.
  /// \param t the translation.
  template <class Vect>
  void translate(vertex_descriptor vd, const Vect& t)
  {
    region_of_solution();
    const Eigen::Vector3d d(CGAL::to_double(t[0]), CGAL::to_double(t[1]), CGAL::to_double(t[2]));
    if(is_soft_control_vertex(vd))
      m_soft.target(id(vd)) += d;
    else if(ros_id(vd) != no_id)
      m_solution[ros_id(vd)] += d;
  }

  /// \brief `translate(v, t)` for every vertex `v` of the range.
  /// \tparam InputIterator an input iterator whose value type is `vertex_descriptor`.
  /// \tparam Vect as for the single-vertex `translate()`.
  /// \param begin the first vertex.
  /// \param end past the last vertex.
  /// \param t the translation.
  template <class InputIterator, class Vect>
  void translate(InputIterator begin, InputIterator end, const Vect& t)
  {
    for(; begin != end; ++begin)
      translate(*begin, t);
  }

  /// \brief Rotates the target of control vertex `vd` by `quat` about `center`.
  ///
  /// Like `translate()`, it does not check that `vd` is a control vertex (as CGAL's `rotate()`).
  /// \tparam Quaternion a rotation such that `quat * v` gives a `Vect`, e.g. `Eigen::Quaterniond`.
  /// \tparam Vect a vector type constructible from three coordinates, with `v[0]`, `v[1]`, `v[2]`,
  /// e.g. `Eigen::Vector3d`.
  /// \param vd a control vertex.
  /// \param center the center of the rotation.
  /// \param quat the rotation.
  template <class Quaternion, class Vect>
  void rotate(vertex_descriptor vd, const Vect& center, const Quaternion& quat)
  {
    region_of_solution();
    const std::size_t i = ros_id(vd);
    const bool soft = is_soft_control_vertex(vd);
    if(i == no_id && !soft)
      return;
    Eigen::Vector3d& p = soft ? m_soft.target(id(vd)) : m_solution[i];
    const Vect v = quat * Vect(p.x() - center[0], p.y() - center[1], p.z() - center[2]);
    p = Eigen::Vector3d(CGAL::to_double(center[0] + v[0]), CGAL::to_double(center[1] + v[1]),
                        CGAL::to_double(center[2] + v[2]));
  }

  /// \brief `rotate(v, center, quat)` for every vertex `v` of the range.
  /// \tparam InputIterator an input iterator whose value type is `vertex_descriptor`.
  /// \tparam Vect,Quaternion as for the single-vertex `rotate()`.
  /// \param begin the first vertex.
  /// \param end past the last vertex.
  /// \param center the center of the rotation.
  /// \param quat the rotation.
  template <class InputIterator, class Vect, class Quaternion>
  void rotate(InputIterator begin, InputIterator end, const Vect& center, const Quaternion& quat)
  {
    for(; begin != end; ++begin)
      rotate(*begin, center, quat);
  }

  /// \brief The current target of control vertex `vd` (or of soft control vertex `vd`).
  /// \param vd a control vertex.
  /// \pre `vd` is a control vertex (for a free ROI vertex the result is its current position in the
  /// deformation; for a vertex outside the region it is not defined).
  /// \return the target.
  Point target_position(vertex_descriptor vd)
  {
    region_of_solution();
    if(is_soft_control_vertex(vd))
      return to_point(m_soft.target(id(vd)));
    return to_point(m_solution[ros_id(vd)]);
  }

  /// \brief `deform(iterations(), tolerance())`.
  /// \return true on success, false on failure (`last_report()` says why).
  bool deform() { return deform(m_iterations, m_tolerance); }

  /// \brief Deforms the ROI towards the targets and writes its new positions to the mesh.
  ///
  /// Runs `preprocess()`, then at most `iterations` local-global rounds from the last solution (so
  /// that repeated calls continue the iteration), stopping when the relative energy change falls
  /// below `tolerance` (never at the first round nor after the last; `tolerance <= 0` runs them all),
  /// as CGAL's `deform(iterations, tolerance)`. `last_run()` then says how many rounds ran and
  /// whether the rule was met.
  /// \param iterations the maximum number of rounds; 0 only places the control vertices.
  /// \param tolerance the relative energy change below which the iteration stops.
  /// \return true on success; false, with the mesh and the state untouched, if preprocessing fails,
  /// a target is not finite, or the iteration produces a non-finite position (`last_report()` says
  /// which).
  bool deform(unsigned int iterations, double tolerance)
  {
    // The vertices that left the ROI go back to rest only if the whole call succeeds.
    if(!prepare())
      return false;
    for(std::size_t i = 0; i < m_ros.size(); ++i)
      if(!m_solution[i].allFinite())
      {
        std::ostringstream msg;
        msg << "the target of vertex " << id(m_ros[i]) << " is not finite";
        m_report = Deformation_report::failure(Deformation_status::non_finite_input, msg.str());
        return false;
      }
    if(!m_solver.set_soft_targets(m_soft.template targets<typename Solver::Positions>()))
    {
      m_report = Deformation_report::failure(Deformation_status::non_finite_input,
                                             "the target of a soft control vertex or point is not finite");
      return false;
    }
    m_run = m_solver.run(m_solution, m_rotations, iterations, tolerance, m_record_energy, m_progress);
    if(!m_run.status)
    {
      m_report = m_run.status;
      return false;
    }
    m_report = Deformation_report::ok();
    apply_pending_resets();
    m_copies.copy_positions(m_solution);
    for(std::size_t i = 0; i < m_ros.size(); ++i)
      if(m_is_roi[id(m_ros[i])])
        put(m_vpm, m_ros[i], to_point(m_solution[i]));
    return true;
  }

  /// \brief Puts the ROI back to its rest positions, in the mesh too, targets included (those of
  /// soft control vertices and points too), and the rotations to identity. The factorization is kept.
  void reset()
  {
    region_of_solution();
    apply_pending_resets();
    for(vertex_descriptor vd : m_roi)
    {
      const std::size_t i = ros_id(vd);
      put(m_vpm, vd, to_point(m_original[i]));
      m_solution[i] = m_original[i];
      if(is_soft_control_vertex(vd))
        m_soft.target(id(vd)) = m_original[i];
    }
    m_soft.reset_point_targets(m_ros_id, m_original);
    std::fill(m_rotations.begin(), m_rotations.end(), Eigen::Matrix3d::Identity());
  }

  /// \brief Makes the current positions of the ROI (read through the vertex point map) its rest
  /// positions, and the rotations identity.
  ///
  /// Every weight of the region is recomputed from the new rest positions at the next `preprocess()`.
  /// The total area (surface) or volume that scales the smoothness term of SR-ARAP energies stays the
  /// one computed at construction.
  /// Does nothing when the ROI is empty.
  void overwrite_initial_geometry()
  {
    if(m_roi.empty())
      return;
    region_of_solution();
    apply_pending_resets();
    for(vertex_descriptor vd : m_roi)
      m_original[ros_id(vd)] = to_vector(get(m_vpm, vd));
    std::fill(m_rotations.begin(), m_rotations.end(), Eigen::Matrix3d::Identity());
    need_preprocess_both();
  }
  /// @}

  /// \name Results and diagnostics
  /// @{

  /// \brief Why the last `preprocess()` or `deform()` failed.
  /// \return the report: its status, a message naming the vertex, the face or the tetrahedron and what to do, and the
  /// vertex index when there is one; `status == Deformation_status::success` if nothing failed.
  const Deformation_report& last_report() const { return m_report; }
  /// \brief What the last `deform()` that reached the iteration did.
  /// \return its rounds, whether it converged, its Anderson fallbacks and, with
  /// `set_record_energy(true)`, its energy trace.
  const Run_report& last_run() const { return m_run; }
  /// \brief How many parts the last successful `preprocess()` held in place, with
  /// `Unconstrained_parts::keep`.
  /// \return the number of connected parts of free vertices that reached no fixed vertex, control
  /// vertex or soft constraint; 0 with `Unconstrained_parts::fail`.
  std::size_t kept_parts() const { return m_kept_parts; }
  /// \brief How many vertices those parts have.
  /// \return the vertices `kept_parts()` counts, held where they were.
  std::size_t kept_part_vertices() const { return m_kept_part_vertices; }
  /// \brief The solver, for its options and `factorization()`.
  /// \return the solver of this deformation.
  const Solver& solver() const { return m_solver; }

  /// \brief How far the deformed mesh is from rigid around each vertex: the relative fitting error
  /// of the rotation cells (`Local_global_solver::rigidity_errors()`), per vertex.
  ///
  /// A vertex cell gives its value to its vertex; with tetrahedron cells (`Tet_elements_tag`) a
  /// vertex gets the largest value of its cells. It describes the positions and rotations the last
  /// `deform()` reached (the rest shape, all 0, before any); it runs `preprocess()` first, which costs
  /// nothing when the region and the controls did not change since the last `deform()`.
  /// \return one value per vertex, indexed by the vertex index map, dimensionless and >= 0: 0 for a
  /// rigid motion of the cells around the vertex, `(s - 1)^2` where they are scaled by `s`; 0 for the
  /// vertices outside the region of solution (the ROI and its fixed ring), and for every vertex if
  /// `preprocess()` fails.
  std::vector<double> rigidity_errors()
  {
    std::vector<double> per_vertex(m_num_vertices, 0.0);
    if(!preprocess())
      return per_vertex;
    const std::vector<double> per_cell = m_solver.rigidity_errors(m_solution, m_rotations);
    for(std::size_t c = 0; c < per_cell.size(); ++c)
    {
      if constexpr(EnergyTag::cells == Rotation_cells::vertices)
        per_vertex[m_cell_keys[c]] = per_cell[c];
      else
        front().for_each_cell_vertex(m_cell_keys[c],
                                     [&](std::size_t v) { per_vertex[v] = std::max(per_vertex[v], per_cell[c]); });
    }
    return per_vertex;
  }
  /// @}

  /// \cond SKIP_IN_MANUAL
  // The state and the steps the fronts share, and the hooks they provide: not part of the API.
protected:
  using Region::m_alpha;
  using Region::m_iterations;
  using Region::m_need_factorization;
  using Region::m_progress;
  using Region::m_record_energy;
  using Region::m_solver;
  using Region::m_tolerance;
  using Region::m_unconstrained_parts;
  using Region::no_id;
  using Region::apply_pending_resets;
  using Region::current_position;
  using Region::front;
  using Region::id;
  using Region::need_preprocess_both;
  using Region::region_of_solution;
  using Region::ros_id;
  using Region::cell_weights;
  using Region::m_need_region;
  using Region::to_point;
  using Region::to_vector;
  using Region::m_cell_keys;
  using Region::m_cell_weight;
  using Region::m_copies;
  using Region::m_is_ctrl;
  using Region::m_is_roi;
  using Region::m_original;
  using Region::m_points;
  using Region::m_roi;
  using Region::m_ros;
  using Region::m_ros_id;
  using Region::m_rotations;
  using Region::m_soft;
  using Region::m_solution;
  using Region::m_vpm;
  using Region::m_num_vertices;

  template <class NamedParameters>
  Deformation_front(const typename FrontTypes::Vertex_point_map& vpm, std::size_t num_vertices, const NamedParameters& np)
    : Region(vpm, num_vertices, np)
  {}
  ~Deformation_front() = default;

  // preprocess() but for the pending resets: the region, and the factorization if it is out of date.
  bool prepare()
  {
    region_of_solution();
    if(m_need_factorization)
    {
      m_need_factorization = false;
      m_report = build_and_factor();
      m_last_preprocess_successful = bool(m_report);
    }
    return m_last_preprocess_successful;
  }

  // The checks of the region's input, the front's energy, and the factorization.
  Deformation_report build_and_factor()
  {
    if(m_roi.empty())
      return Deformation_report::failure(Deformation_status::empty_roi,
                                         "the region of interest is empty; insert ROI or control vertices first");
    for(std::size_t i = 0; i < m_points.size(); ++i)
      if(!m_original[i].allFinite())
      {
        std::ostringstream msg;
        msg << "vertex " << id(m_points[i]) << " has a non-finite coordinate (" << m_original[i].transpose()
            << "); fix the input mesh";
        return Deformation_report::failure(Deformation_status::non_finite_input, msg.str());
      }

    Energy_terms terms;
    if(Deformation_report r = front().build_terms(terms); !r)
      return r;
    std::vector<double> weights;
    if(Deformation_report r = cell_weights(weights); !r)
      return r;
    if(!weights.empty())
      terms.scale_cells(weights);
    std::vector<std::size_t> roi_ids;
    roi_ids.reserve(m_roi.size());
    for(vertex_descriptor vd : m_roi)
      roi_ids.push_back(id(vd));
    if(Deformation_report r = m_soft.constraints(roi_ids, m_ros_id, terms.soft_constraints); !r)
      return r;

    if(Deformation_report r = m_copies.merge(
         m_points.size(), [this](std::size_t i) { return id(m_points[i]); },
         [this](std::size_t v) { return m_ros_id[v]; }, [this](std::size_t v) { return bool(m_is_roi[v]); },
         [this](std::size_t v) { return bool(m_is_ctrl[v]); });
       !r)
      return r;

    std::vector<char> is_free(m_points.size(), 0);
    for(std::size_t i = 0; i < m_ros.size(); ++i)
      is_free[i] = is_roi_vertex(m_ros[i]) && !is_control_vertex(m_ros[i]);
    m_copies.apply(terms, is_free);
    m_kept_parts = m_kept_part_vertices = 0;
    if(m_unconstrained_parts == Unconstrained_parts::keep)
      std::tie(m_kept_parts, m_kept_part_vertices) = internal::hold_unconstrained_parts(
        terms.soft_constraints,
        [this](std::size_t i, const auto& f) {
          m_copies.for_each_neighbour(
            i,
            [this](std::size_t k, const auto& g) {
              front().for_each_neighbour(m_points[k], [&](std::size_t u, vertex_descriptor) { g(m_ros_id[u]); });
            },
            f);
        },
        is_free);
    Deformation_report r = m_solver.factor(std::move(terms), m_original, is_free);
    if(!r && r.status == Deformation_status::unconstrained_region)
    {
      r.index = id(m_points[r.index]);
      r.message = unconstrained_message(r.index);
      if(m_cell_weight)
        r.message += " (a rigidity weight of 0 removes the terms of its cell)";
    }
    return r;
  }

  bool m_last_preprocess_successful = false;
  internal::Pending_resets<vertex_descriptor> m_pending_resets; // vertices that left the ROI
  Deformation_report m_report;
  Run_report m_run;
  std::size_t m_kept_parts = 0, m_kept_part_vertices = 0;
  /// \endcond
};

} // namespace ARAP

#endif // ARAP_DEFORMATION_FRONT_H
