// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORMATION_FRONT_H
#define ARAP_DEFORMATION_FRONT_H

/// \file Deformation_front.h
/// \brief What the two fronts share: the region of interest, the controls and their targets,
/// `deform()`, `reset()`, the options and the reports, on dense indices and the solver.

#include <ARAP/Deformation_parameters.h>
#include <ARAP/Deformation_status.h>
#include <ARAP/Energy_list.h>
#include <ARAP/Local_global_solver.h>
#include <ARAP/internal/Pending_resets.h>
#include <ARAP/internal/Region_growth.h>
#include <ARAP/internal/Soft_handles.h>
#include <ARAP/internal/Vertex_copies.h>
#include <ARAP/Unconstrained_parts.h>
#include <ARAP/parameters.h>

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
/// region of interest, control vertices and targets, `deform()`, `reset()`, options and reports.
///
/// It holds the region of solution as dense indices (the ROI in insertion order, the fixed vertices
/// around it, then the vertices the cells of those read), the rest and current positions and the
/// rotations of the region, and the solver; a front adds what depends on its mesh: the index of a
/// vertex, the neighbours of a vertex, the region's cells and the energy's builder. It is a base
/// rather than a member so that the fronts expose its API as their own, with one definition and one
/// documentation; its constructor is protected, and it is not used on its own.
///
/// \tparam Front the front deriving from it, which provides (as members the base may call):
/// `std::size_t vertex_index(vertex_descriptor) const`, distinct in `[0, number of vertices)`;
/// `template <class F> void for_each_neighbour(vertex_descriptor v, F f)`, calling `f(index, u)` for
/// every vertex `u` sharing an element with `v`, in a fixed order; `std::size_t region_cells(std::vector<std::size_t>& keys)`,
/// called after the region grew, which lists a key per rotation cell (a cell keeps its rotation
/// while its key stays in the region) and returns the number of possible keys; and
/// `Deformation_report build_terms(Energy_terms& terms)`, the energy of the region.
/// \tparam FrontTypes the front's types: `vertex_descriptor`, `Vertex_point_map`,
/// `Deformation_traits` (whose `Closest_rotation_traits` is the local step's closest rotation, a
/// model of CGAL's `DeformationClosestRotationTraits_3`) and `Energy_tag` (`Energy_list.h`: its
/// `cells` decide whether the region has an outer ring, its `smooth_rotations` whether alpha changes
/// the factorization).
template <class Front, class FrontTypes>
class Deformation_front
  : public Deformation_parameters<
      Local_global_solver<typename FrontTypes::Deformation_traits::Closest_rotation_traits>,
      typename FrontTypes::Energy_tag>
{
  typedef typename FrontTypes::Vertex_point_map VertexPointMap;
  typedef typename FrontTypes::Energy_tag EnergyTag;
  typedef Deformation_parameters<Local_global_solver<typename FrontTypes::Deformation_traits::Closest_rotation_traits>,
                                 EnergyTag>
    Parameters;

public:
  /// \name Types
  /// @{
  typedef Local_global_solver<typename FrontTypes::Deformation_traits::Closest_rotation_traits>
    Solver; ///< the solver used
  typedef typename FrontTypes::vertex_descriptor vertex_descriptor;            ///< a vertex
  typedef typename boost::property_traits<VertexPointMap>::value_type Point; ///< a position
  typedef std::vector<vertex_descriptor> Roi_vertex_range;                   ///< the ROI, in insertion order
  /// @}

  /// Not copyable: the object refers to the mesh and holds the factorization of its region.
  Deformation_front(const Deformation_front&) = delete;
  /// Not assignable, for the same reason.
  Deformation_front& operator=(const Deformation_front&) = delete;

  /// \name Region of interest and control vertices
  /// The region of interest (ROI) is free but for its control vertices, whose positions are their
  /// targets; the vertices around the ROI (adjacent to it on a surface, sharing a tetrahedron with it
  /// in a volume) are fixed at their rest positions; the rest of the mesh is untouched. A change here takes effect at the next `preprocess()` (or `deform()`), which
  /// rebuilds the region and refactors the system.
  /// @{

  /// \brief Empties the ROI and the control set (soft control vertices and points included).
  ///
  /// The vertices that leave the ROI go back to their rest positions when the region is next rebuilt.
  void clear_roi_vertices()
  {
    need_preprocess_both();
    m_roi.clear();
    m_is_roi.assign(m_num_vertices, false);
    m_is_ctrl.assign(m_num_vertices, false);
    m_soft.clear();
  }

  /// \brief Empties the control set, soft control vertices and points included; the ROI stays, and its former
  /// control vertices become free.
  void clear_control_vertices()
  {
    m_need_factorization = true;
    m_is_ctrl.assign(m_num_vertices, false);
    m_soft.clear();
  }

  /// \brief Makes `vd` a control vertex, inserting it in the ROI if needed (as CGAL does).
  ///
  /// Its target is its current position in the deformation until `set_target_position()`,
  /// `translate()` or `rotate()` moves it.
  /// \param vd a vertex of the mesh.
  /// \return false if `vd` already was a control vertex (nothing changes then), true otherwise.
  bool insert_control_vertex(vertex_descriptor vd)
  {
    if(is_control_vertex(vd))
      return false;
    m_need_factorization = true;
    insert_roi_vertex(vd);
    m_is_ctrl[id(vd)] = true;
    m_soft.set_weight(id(vd), 0.0);
    return true;
  }

  /// \brief Makes `vd` a soft control vertex of weight `weight`, inserting it in the ROI if needed:
  /// it stays free, and the energy gains the handle term `weight * s * |q_vd - target|^2`.
  ///
  /// `s` is the mean diagonal of the Laplacian of the cell terms over the free vertices
  /// (`Local_global_solver::handle_scale()`), so that a weight means the same on any mesh and at any
  /// scale: about 1 pulls the vertex as hard as its cells hold it; large weights approach a
  /// (hard) control vertex. Its target is its current position in the deformation until
  /// `set_target_position()`, `translate()` or `rotate()` moves it; moving it needs no new
  /// factorization, a new weight does (at the next `preprocess()` or `deform()`). A control vertex
  /// made soft stops being a (hard) control vertex, and `insert_control_vertex()` makes a soft one
  /// hard.
  /// \param vd a vertex of the mesh.
  /// \param weight the relative weight, positive and finite.
  /// \return false if `vd` already was a soft control vertex of that weight (nothing changes then),
  /// true otherwise.
  /// \throws std::invalid_argument if `weight` is not positive and finite.
  bool insert_soft_control_vertex(vertex_descriptor vd, double weight)
  {
    internal::Soft_handles::check_weight(weight, "soft control vertex");
    if(m_soft.weight(id(vd)) == weight)
      return false;
    const bool was_soft = is_soft_control_vertex(vd);
    m_need_factorization = true;
    insert_roi_vertex(vd);
    m_is_ctrl[id(vd)] = false;
    m_soft.set_weight(id(vd), weight);
    if(!was_soft)
      m_soft.target(id(vd)) = current_position(vd);
    return true;
  }

  /// \brief Makes soft control vertex `vd` a free ROI vertex again; it stays in the ROI.
  /// \param vd a vertex of the mesh.
  /// \return false if `vd` was not a soft control vertex (nothing changes then), true otherwise.
  bool erase_soft_control_vertex(vertex_descriptor vd)
  {
    if(!is_soft_control_vertex(vd))
      return false;
    m_need_factorization = true;
    m_soft.set_weight(id(vd), 0.0);
    return true;
  }

  /// \brief Whether `vd` is a soft control vertex.
  /// \param vd a vertex of the mesh.
  /// \return true if `vd` is a soft control vertex.
  bool is_soft_control_vertex(vertex_descriptor vd) const { return m_soft.is_soft(id(vd)); }
  /// \brief The weight of soft control vertex `vd`.
  /// \param vd a vertex of the mesh.
  /// \return its relative weight, 0 if it is not a soft control vertex.
  double soft_control_weight(vertex_descriptor vd) const { return m_soft.weight(id(vd)); }

  /// \brief `insert_control_vertex(v)` for every vertex `v` of the range.
  /// \tparam InputIterator an input iterator whose value type is `vertex_descriptor`.
  /// \param begin the first vertex.
  /// \param end past the last vertex.
  template <class InputIterator>
  void insert_control_vertices(InputIterator begin, InputIterator end)
  {
    for(; begin != end; ++begin)
      insert_control_vertex(*begin);
  }

  /// \brief Makes control vertex `vd` a free ROI vertex again; it stays in the ROI.
  /// \param vd a vertex of the mesh.
  /// \return false if `vd` was not a control vertex (nothing changes then), true otherwise.
  bool erase_control_vertex(vertex_descriptor vd)
  {
    if(!is_control_vertex(vd))
      return false;
    m_need_factorization = true;
    m_is_ctrl[id(vd)] = false;
    return true;
  }

  /// \brief `insert_roi_vertex(v)` for every vertex `v` of the range.
  /// \tparam InputIterator an input iterator whose value type is `vertex_descriptor`.
  /// \param begin the first vertex.
  /// \param end past the last vertex.
  template <class InputIterator>
  void insert_roi_vertices(InputIterator begin, InputIterator end)
  {
    for(; begin != end; ++begin)
      insert_roi_vertex(*begin);
  }

  /// \brief Inserts `vd` in the ROI, free unless it is or becomes a control vertex.
  /// \param vd a vertex of the mesh.
  /// \return false if `vd` already was in the ROI (nothing changes then), true otherwise.
  bool insert_roi_vertex(vertex_descriptor vd)
  {
    if(is_roi_vertex(vd))
      return false;
    need_preprocess_both();
    m_is_roi[id(vd)] = true;
    m_roi.push_back(vd);
    return true;
  }

  /// \brief Removes `vd` from the ROI, and from the control vertices if it was one.
  ///
  /// The vertex goes back to its rest position when the region is next rebuilt.
  /// \param vd a vertex of the mesh.
  /// \return false if `vd` was not in the ROI (nothing changes then), true otherwise.
  bool erase_roi_vertex(vertex_descriptor vd)
  {
    if(!is_roi_vertex(vd))
      return false;
    erase_control_vertex(vd);
    erase_soft_control_vertex(vd);
    m_roi.erase(std::find(m_roi.begin(), m_roi.end(), vd));
    m_is_roi[id(vd)] = false;
    need_preprocess_both();
    return true;
  }

  /// \brief The ROI vertices, control vertices included.
  /// \return the vertices in insertion order.
  const Roi_vertex_range& roi_vertices() const { return m_roi; }
  /// \brief Whether `vd` is in the ROI (control vertices are).
  /// \param vd a vertex of the mesh.
  /// \return true if `vd` is in the ROI.
  bool is_roi_vertex(vertex_descriptor vd) const { return m_is_roi[id(vd)]; }
  /// \brief Whether `vd` is a control vertex.
  /// \param vd a vertex of the mesh.
  /// \return true if `vd` is a control vertex.
  bool is_control_vertex(vertex_descriptor vd) const { return m_is_ctrl[id(vd)]; }
  /// @}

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
  /// \brief The vertices in the region of solution, rebuilding the region if it changed.
  /// \return the ROI (in insertion order), then the fixed vertices around it.
  const std::vector<vertex_descriptor>& region_of_solution_vertices() { region_of_solution(); return m_ros; }
  /// @}

  /// \cond SKIP_IN_MANUAL
  // The state and the steps the fronts share, and the hooks they provide: not part of the API.
protected:
  using Parameters::m_alpha;
  using Parameters::m_iterations;
  using Parameters::m_need_factorization;
  using Parameters::m_progress;
  using Parameters::m_record_energy;
  using Parameters::m_solver;
  using Parameters::m_tolerance;
  using Parameters::m_unconstrained_parts;

  static constexpr std::size_t no_id = internal::no_region_id;

  // The front's mesh-independent options, from the named parameters both constructors take.
  template <class NamedParameters>
  Deformation_front(const VertexPointMap& vpm, std::size_t num_vertices, const NamedParameters& np)
    : Parameters(np),
      m_vpm(vpm),
      m_num_vertices(num_vertices)
  {
    m_is_roi.assign(m_num_vertices, false);
    m_is_ctrl.assign(m_num_vertices, false);
    m_soft.assign(m_num_vertices);
    m_ros_id.assign(m_num_vertices, no_id);
    if constexpr(EnergyTag::cells == Rotation_cells::vertices &&
                 !std::is_same<typename CGAL::internal_np::Lookup_named_param_def<
                                 internal_np::cell_weight_map_t, NamedParameters, CGAL::internal_np::Param_not_found>::type,
                               CGAL::internal_np::Param_not_found>::value)
    {
      const auto map = CGAL::parameters::get_parameter(np, internal_np::cell_weight_map);
      m_cell_weight = [this, map](std::size_t c) { return double(get(map, m_ros[c])); };
    }
  }
  ~Deformation_front() = default;

  Front& front() { return static_cast<Front&>(*this); }
  const Front& front() const { return static_cast<const Front&>(*this); }

  std::size_t id(vertex_descriptor vd) const { return front().vertex_index(vd); }
  std::size_t& ros_id(vertex_descriptor vd) { return m_ros_id[id(vd)]; }

  template <class P>
  static Eigen::Vector3d to_vector(const P& p)
  {
    return Eigen::Vector3d(CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2]));
  }
  Point to_point(const Eigen::Vector3d& v) const
  {
    return m_make_point ? m_make_point(v.x(), v.y(), v.z()) : Point(v.x(), v.y(), v.z());
  }

  // Where vd is in the deformation now: its position in the region if it is there, else in the mesh.
  Eigen::Vector3d current_position(vertex_descriptor vd) const
  {
    const std::size_t i = m_ros_id[id(vd)];
    if(!m_need_region && i != no_id && i < m_solution.size())
      return m_solution[i];
    return to_vector(get(m_vpm, vd));
  }

  // The rigidity weights of the region's cells, checked: empty without a cell weight map.
  Deformation_report cell_weights(std::vector<double>& weights) const
  {
    weights.clear();
    if(!m_cell_weight)
      return Deformation_report::ok();
    weights.resize(m_cell_keys.size());
    for(std::size_t c = 0; c < m_cell_keys.size(); ++c)
    {
      const double w = m_cell_weight(c);
      if(!(w >= 0) || !std::isfinite(w))
      {
        std::ostringstream msg;
        msg << "the rigidity weight of cell " << m_cell_keys[c]
            << (EnergyTag::cells == Rotation_cells::vertices ? " (a vertex)" : " (a tetrahedron)") << " is " << w
            << "; rigidity weights must be finite and non-negative";
        return Deformation_report::failure(Deformation_status::non_finite_input, msg.str());
      }
      weights[c] = w;
    }
    return Deformation_report::ok();
  }

  void need_preprocess_both()
  {
    m_need_factorization = true;
    m_need_region = true;
  }

  // The keys of vertex cells: the vertices of the region of solution, by index.
  std::size_t vertex_cell_keys(std::vector<std::size_t>& keys) const
  {
    keys.clear();
    keys.reserve(m_ros.size());
    for(vertex_descriptor vd : m_ros)
      keys.push_back(id(vd));
    return m_num_vertices;
  }

  // The region of solution: the ROI (ids 0..|roi|-1, in insertion order), the fixed vertices around
  // it, then, for vertex cells, the ring around those, whose positions their cells read. Rest
  // positions, current positions and rotations of what stays in the region carry over, as in CGAL.
  void region_of_solution()
  {
    if(!m_need_region)
      return;
    m_need_region = false;

    const std::vector<std::size_t> old_ros_id = m_ros_id;
    const std::vector<std::size_t> old_cell_keys = m_cell_keys;
    const typename Solver::Rotations old_rotations = m_rotations;
    const typename Solver::Positions old_solution = m_solution, old_original = m_original;

    // Vertices that leave the ROI go back to their rest positions (as in CGAL), once a preprocess()
    // of the new region succeeds: a failing one leaves the mesh as it was.
    for(vertex_descriptor vd : m_ros)
      if(!is_roi_vertex(vd))
        defer_reset(vd, old_original[old_ros_id[id(vd)]]);

    internal::grow_region(
      m_roi, m_num_vertices, EnergyTag::cells == Rotation_cells::vertices, [this](vertex_descriptor vd) { return id(vd); },
      [this](vertex_descriptor vd, const auto& f) { front().for_each_neighbour(vd, f); }, m_ros, m_outside, m_ros_id);
    m_points = m_ros;
    m_points.insert(m_points.end(), m_outside.begin(), m_outside.end());

    const std::size_t key_space = front().region_cells(m_cell_keys);
    m_rotations = internal::carry_over_rotations(old_cell_keys, old_rotations, m_cell_keys, key_space);

    m_solution.resize(m_points.size());
    m_original.resize(m_points.size());
    for(std::size_t i = 0; i < m_points.size(); ++i)
    {
      const vertex_descriptor vd = m_points[i];
      const std::size_t old = old_ros_id[id(vd)];
      if(i < m_ros.size() && is_roi_vertex(vd) && old != no_id)
      {
        m_original[i] = old_original[old];
        m_solution[i] = old_solution[old];
      }
      else
        m_original[i] = m_solution[i] = rest_or_current(vd);
    }
  }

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

  // The rest position of a vertex waiting for its reset, else its current position.
  Eigen::Vector3d rest_or_current(vertex_descriptor vd) const
  {
    return m_pending_resets.rest_or(id(vd), to_vector(get(m_vpm, vd)));
  }

  void defer_reset(vertex_descriptor vd, const Eigen::Vector3d& rest)
  {
    m_pending_resets.defer(id(vd), m_num_vertices, vd, rest);
  }

  void apply_pending_resets()
  {
    m_pending_resets.apply([this](vertex_descriptor vd, const Eigen::Vector3d& p) { put(m_vpm, vd, to_point(p)); },
                           [this](vertex_descriptor vd) { return id(vd); });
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

  VertexPointMap m_vpm;
  // Makes a point from three doubles when the point type has no such constructor (the surface
  // front's geometric traits); empty: Point(x, y, z).
  std::function<Point(double, double, double)> m_make_point;
  std::size_t m_num_vertices = 0;

  // The ROI, the region of solution (ROI then the fixed vertices), the outer ring its cells read,
  // and all of them in id order.
  std::vector<vertex_descriptor> m_roi, m_ros, m_outside, m_points;
  std::vector<std::size_t> m_ros_id, m_cell_keys;
  std::vector<bool> m_is_roi, m_is_ctrl;
  // The soft control vertices and point handles, by vertex index.
  internal::Soft_handles m_soft;
  // The vertices that are copies of one point (the surface front's vertex_copy_map).
  internal::Vertex_copies m_copies;
  // The rigidity weight of cell c of the region (`m_cell_keys`); empty: 1 everywhere, and no scaling.
  std::function<double(std::size_t)> m_cell_weight;
  typename Solver::Positions m_original, m_solution;
  typename Solver::Rotations m_rotations;

  bool m_need_region = true;
  bool m_last_preprocess_successful = false;
  internal::Pending_resets<vertex_descriptor> m_pending_resets; // vertices that left the ROI
  Deformation_report m_report;
  Run_report m_run;
  std::size_t m_kept_parts = 0, m_kept_part_vertices = 0;
  /// \endcond
};

} // namespace ARAP

#endif // ARAP_DEFORMATION_FRONT_H
