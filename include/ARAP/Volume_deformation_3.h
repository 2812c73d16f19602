// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_VOLUME_DEFORMATION_3_H
#define ARAP_VOLUME_DEFORMATION_3_H

/// \file Volume_deformation_3.h
/// \brief The stateful volume front: the API and meaning of `Surface_deformation_3` (hence of
/// `CGAL::Surface_mesh_deformation`), on any `TetrahedralMesh`, on the package's solver.

#include <ARAP/Closest_rotation_traits_3.h>
#include <ARAP/Deformation_status.h>
#include <ARAP/Local_global_solver.h>
#include <ARAP/internal/Pending_resets.h>
#include <ARAP/Tetrahedral_mesh_traits.h>
#include <ARAP/Volume_energy_builders.h>
#include <ARAP/parameters.h>
#include <ARAP/volume_energy_tags.h>

#include <CGAL/Default.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <sstream>
#include <type_traits>
#include <vector>

namespace ARAP {

/// \brief The types `Volume_deformation_3` takes from its `Traits` parameter; derive from it to change
/// one.
///
/// For instance CGAL's SVD-based closest rotation:
/// `struct My_traits : Volume_deformation_traits<TM, Tag> { typedef
/// CGAL::Deformation_Eigen_closest_rotation_traits_3 Closest_rotation_traits; };`.
/// \tparam TetrahedralMesh the mesh type of the deformation.
/// \tparam EnergyTag the energy of the deformation.
template <class TetrahedralMesh, class EnergyTag>
struct Volume_deformation_traits
{
  /// A model of CGAL's `DeformationClosestRotationTraits_3`.
  typedef Closest_rotation_traits_3 Closest_rotation_traits;
};

/// \ingroup PkgARAPRef
/// \brief As-rigid-as-possible deformation of a tetrahedral mesh, with the interface and the region
/// semantics of `Surface_deformation_3`.
///
/// The region of interest (ROI) is free except its control vertices, the vertices sharing a
/// tetrahedron with the ROI are fixed, the rest is untouched.
///
/// Rotation cells: for the vertex energies, the ROI and its fixed ring, whose cells read the ring
/// around it (as CGAL does on surfaces); for `Tet_elements_tag`, the tetrahedra with an ROI vertex.
///
/// \tparam TetrahedralMesh a model of `TetrahedralMesh` (doc/concepts/TetrahedralMesh.md). Its
/// connectivity is read once, by the constructor, and must not change while the object lives.
/// \tparam EnergyTag `Tet_spokes_tag`, `Tet_spokes_and_rims_tag` (default), `Tet_elements_tag` or
/// `Tet_SR_ARAP_tag`.
/// \tparam VertexPointMap a read-write property map from vertices to points; default
/// `get(ARAP::tet_vertex_point, tm)`.
/// \tparam Traits bundles the closest-rotation traits (`Volume_deformation_traits`).
template <class TetrahedralMesh, class EnergyTag = Tet_spokes_and_rims_tag, class VertexPointMap = CGAL::Default,
          class Traits = CGAL::Default>
class Volume_deformation_3
{
  typedef Tetrahedral_mesh_traits<TetrahedralMesh> Mesh_traits;

public:
  /// \name Types
  /// @{
  typedef TetrahedralMesh Tetrahedral_mesh; ///< the mesh type
  typedef EnergyTag Energy_tag;             ///< the energy

  /// the vertex point map: `VertexPointMap`, or the mesh's own
  typedef typename CGAL::Default::Get<VertexPointMap, typename Mesh_traits::Vertex_point_map>::type Vertex_point_map;
  /// the traits: `Traits`, or `Volume_deformation_traits<TetrahedralMesh, EnergyTag>`
  typedef typename CGAL::Default::Get<Traits, Volume_deformation_traits<TetrahedralMesh, EnergyTag>>::type
    Deformation_traits;
  typedef typename Deformation_traits::Closest_rotation_traits Closest_rotation_traits; ///< local step
  typedef Local_global_solver<Closest_rotation_traits> Solver;                         ///< the solver used

  typedef typename Mesh_traits::vertex_descriptor vertex_descriptor;            ///< a vertex
  typedef typename Mesh_traits::cell_descriptor cell_descriptor;                ///< a tetrahedron
  typedef typename boost::property_traits<Vertex_point_map>::value_type Point; ///< a position
  typedef std::vector<vertex_descriptor> Roi_vertex_range;                     ///< the ROI, in insertion order
  /// @}

  /// \brief Prepares the deformation of `tm`, with an empty region of interest.
  ///
  /// Reads the connectivity of `tm` (its cells and its vertex index map) once, and for
  /// `Tet_SR_ARAP_tag` its total rest volume. Then insert ROI and control vertices, call
  /// `preprocess()` (or let `deform()` do it), set the targets, and `deform()`.
  /// \param tm the tetrahedral mesh, read and written through the vertex point map.
  /// \param np optional named parameters:
  /// | name | type | default | meaning |
  /// |---|---|---|---|
  /// | `CGAL::parameters::vertex_point_map` | `Vertex_point_map` | `get(ARAP::tet_vertex_point, tm)` | the positions the deformation reads and writes |
  /// | `ARAP::parameters::sr_alpha` | `double` | 0.02 | weight of the rotation smoothness term (`Tet_SR_ARAP_tag` only), as `set_sre_arap_alpha()` |
  /// | `ARAP::parameters::threads` | `unsigned` | 0 (every core) | threads of the local step, as `set_threads()`; the result does not depend on it |
  /// | `ARAP::parameters::smooth_rotation_update` | `Smooth_rotation_update` | `jacobi` | tet SR-ARAP's update order, as `set_smooth_rotation_update()` |
  /// | `ARAP::parameters::acceleration` | `Acceleration` | `none` | plain, Anderson-accelerated, L-BFGS or Newton iteration, as `set_acceleration()` |
  /// | `ARAP::parameters::negative_weights` | `Negative_weights` | `keep` | keep or clamp negative term weights, as `set_negative_weights()` |
  ///
  /// \pre `tm` outlives this object, and its connectivity (vertices and cells) does not change while
  /// this object lives.
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Volume_deformation_3(TetrahedralMesh& tm, const NamedParameters& np = CGAL::parameters::default_values())
    : m_tm(tm),
      m_vpm(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                               default_vpm(tm))),
      m_vim(get(tet_vertex_index, tm)),
      m_alpha(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::sr_alpha), 0.02))
  {
    Solver_options& options = m_solver.options();
    options.threads = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::threads), 0u);
    options.smooth_update = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::smooth_rotation_update), Smooth_rotation_update::jacobi);
    options.acceleration = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::acceleration), Acceleration::none);
    options.negative_weights = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::negative_weights), Negative_weights::keep);
    read_connectivity();
    if constexpr(std::is_same<EnergyTag, Tet_SR_ARAP_tag>::value)
      m_volume = tetrahedral_mesh_volume(tm, m_vpm);
  }

  /// Not copyable: the object refers to the mesh and holds the factorization of its region.
  Volume_deformation_3(const Volume_deformation_3&) = delete;
  /// Not assignable, for the same reason.
  Volume_deformation_3& operator=(const Volume_deformation_3&) = delete;

  /// \name Region of interest and control vertices
  /// The region of interest (ROI) is free but for its control vertices, whose positions are their
  /// targets; the vertices sharing a tetrahedron with the ROI are fixed at their rest positions; the
  /// rest of the mesh is untouched. A change here takes effect at the next `preprocess()` (or
  /// `deform()`), which rebuilds the region and refactors the system.
  /// @{

  /// \brief Empties the ROI and the control set.
  ///
  /// The vertices that leave the ROI go back to their rest positions when the region is next rebuilt.
  void clear_roi_vertices()
  {
    need_preprocess_both();
    m_roi.clear();
    m_is_roi.assign(m_num_vertices, false);
    m_is_ctrl.assign(m_num_vertices, false);
  }

  /// \brief Empties the control set; the ROI stays, and its former control vertices become free.
  void clear_control_vertices()
  {
    m_need_factorization = true;
    m_is_ctrl.assign(m_num_vertices, false);
  }

  /// \brief Makes `vd` a control vertex, inserting it in the ROI if needed.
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
    return true;
  }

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
  /// controls, the rest geometry or tet SR-ARAP's alpha changed since the last call.
  ///
  /// `deform()` calls it; call it yourself to pay for the factorization before the first move, or to
  /// check the input early. Otherwise it returns the result of the last computation at no cost.
  /// \return true on success; false on failure (empty ROI, degenerate tetrahedron, non-finite
  /// coordinate, free region without a fixed or control vertex, failed factorization), and then
  /// `last_report()` says why.
  bool preprocess()
  {
    if(!prepare())
      return false;
    apply_pending_resets();
    return true;
  }

  /// \brief Sets the target of control vertex `vd`: where the next `deform()` puts it.
  ///
  /// Targets need no new factorization, so moving them between `deform()` calls is cheap.
  /// \param vd a vertex; the call is ignored unless it is a control vertex.
  /// \param target the target position.
  void set_target_position(vertex_descriptor vd, const Point& target)
  {
    region_of_solution();
    if(!is_control_vertex(vd))
      return;
    m_solution[ros_id(vd)] = to_vector(target);
  }

  /// \brief Moves the target of control vertex `vd` by `t`.
  ///
  /// As `Surface_deformation_3::translate()`, it does not check that `vd` is a control vertex: for
  /// another vertex of the region it moves the position the deformation holds for it (where the
  /// iteration starts for a free vertex, the constraint for a fixed one); for a vertex away from the
  /// ROI it does nothing.
  /// \tparam Vect any type with `t[0]`, `t[1]`, `t[2]` convertible by `CGAL::to_double`.
  /// \param vd a control vertex.
  /// \param t the translation.
  template <class Vect>
  void translate(vertex_descriptor vd, const Vect& t)
  {
    region_of_solution();
    if(ros_id(vd) != no_id)
      m_solution[ros_id(vd)] += Eigen::Vector3d(CGAL::to_double(t[0]), CGAL::to_double(t[1]), CGAL::to_double(t[2]));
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
  /// Like `translate()`, it does not check that `vd` is a control vertex.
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
    if(i == no_id)
      return;
    const Eigen::Vector3d& p = m_solution[i];
    const Vect v = quat * Vect(p.x() - center[0], p.y() - center[1], p.z() - center[2]);
    m_solution[i] = Eigen::Vector3d(CGAL::to_double(center[0] + v[0]), CGAL::to_double(center[1] + v[1]),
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

  /// \brief The current target of control vertex `vd`.
  /// \param vd a control vertex.
  /// \pre `vd` is a control vertex (for a free ROI vertex the result is its current position in the
  /// deformation; for a vertex outside the region it is not defined).
  /// \return the target.
  Point target_position(vertex_descriptor vd)
  {
    region_of_solution();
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
  /// the rule of `Surface_deformation_3::deform()`. `last_run()` then says how many rounds ran and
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
    m_run = m_solver.run(m_solution, m_rotations, iterations, tolerance, m_record_energy, m_progress);
    if(!m_run.status)
    {
      m_report = m_run.status;
      return false;
    }
    m_report = Deformation_report::ok();
    apply_pending_resets();
    for(std::size_t i = 0; i < m_ros.size(); ++i)
      if(m_is_roi[id(m_ros[i])])
        put(m_vpm, m_ros[i], to_point(m_solution[i]));
    return true;
  }

  /// \brief Puts the ROI back to its rest positions, in the mesh too, targets included, and the
  /// rotations to identity. The factorization is kept.
  void reset()
  {
    region_of_solution();
    apply_pending_resets();
    for(vertex_descriptor vd : m_roi)
    {
      const std::size_t i = ros_id(vd);
      put(m_vpm, vd, to_point(m_original[i]));
      m_solution[i] = m_original[i];
    }
    std::fill(m_rotations.begin(), m_rotations.end(), Eigen::Matrix3d::Identity());
  }

  /// \brief Makes the current positions of the ROI (read through the vertex point map) its rest
  /// positions, and the rotations identity.
  ///
  /// Every weight of the region is recomputed from the new rest positions at the next `preprocess()`.
  /// The total rest volume of tet SR-ARAP (`rest_volume()`) stays the one computed at construction.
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

  /// \name Parameters
  /// None of them needs a new factorization, except `set_sre_arap_alpha()` for tet SR-ARAP.
  /// @{

  /// \brief The maximum number of rounds of `deform()` without arguments.
  /// \return the number of rounds (default 5).
  unsigned int iterations() const { return m_iterations; }
  /// \brief The tolerance of `deform()` without arguments: the relative energy change below which it stops.
  /// \return the tolerance (default 1e-4).
  double tolerance() const { return m_tolerance; }
  /// \brief Sets `iterations()`.
  /// \param iterations the maximum number of rounds.
  void set_iterations(unsigned int iterations) { m_iterations = iterations; }
  /// \brief Sets `tolerance()`.
  /// \param tolerance the relative energy change below which `deform()` stops; 0 or less runs every round.
  void set_tolerance(double tolerance) { m_tolerance = tolerance; }

  /// \brief Sets the weight alpha of the rotation smoothness term of tet SR-ARAP.
  ///
  /// With `Tet_SR_ARAP_tag`, a new value refactors the system at the next `preprocess()` or
  /// `deform()`; the other energies ignore it.
  /// \param a alpha, 0.02 by default (`ARAP::parameters::sr_alpha`).
  void set_sre_arap_alpha(double a)
  {
    if(a == m_alpha)
      return;
    m_alpha = a;
    if(std::is_same<EnergyTag, Tet_SR_ARAP_tag>::value)
      m_need_factorization = true;
  }
  /// \brief The weight alpha of the rotation smoothness term of tet SR-ARAP.
  /// \return alpha (default 0.02), whatever the energy.
  double sre_arap_alpha() const { return m_alpha; }

  /// \brief Sets the number of threads of the local step and of the right-hand side
  /// (`Solver_options::threads`).
  /// \param threads 0 (default) for every core, 1 for the calling thread only; the result does not
  /// depend on it.
  void set_threads(unsigned threads) { m_solver.options().threads = threads; }
  /// \brief Sets how tet SR-ARAP's local step reads the neighbours' rotations
  /// (`Solver_options::smooth_update`).
  /// \param u `Smooth_rotation_update::jacobi` (default: order-independent, parallel) or
  /// `Smooth_rotation_update::gauss_seidel` (sequential, in cell order). Ignored by the other energies.
  void set_smooth_rotation_update(Smooth_rotation_update u) { m_solver.options().smooth_update = u; }
  /// \brief Sets how `deform()` iterates (`Solver_options::acceleration`; see
  /// @ref acceleration "the acceleration page").
  /// \param a `Acceleration::none` (default) is the plain local-global iteration;
  /// `Acceleration::anderson` reaches the converged shape in far fewer rounds (no longer equal to the
  /// plain one round by round).
  /// `Acceleration::lbfgs` and `Acceleration::newton` (L-BFGS, then Newton rounds near the minimum)
  /// reach it too on energies without smooth rotations, and run `anderson` on those with them.
  void set_acceleration(Acceleration a) { m_solver.options().acceleration = a; }
  /// \brief Sets what the next `preprocess()` does with negative term weights
  /// (`Solver_options::negative_weights`, `ARAP::parameters::negative_weights`).
  /// \param w `Negative_weights::keep` (default, CGAL's weights) or `Negative_weights::clamp` (each
  /// negative term weight becomes 0). A new value refactors the system at the next `preprocess()` or
  /// `deform()`.
  void set_negative_weights(Negative_weights w)
  {
    if(w == m_solver.options().negative_weights)
      return;
    m_solver.options().negative_weights = w;
    m_need_factorization = true;
  }

  /// \brief Whether `deform()` records the energy after every round in `last_run().energy_trace`.
  /// \param on true to record (it costs about a local step per round); false (default) not to.
  void set_record_energy(bool on) { m_record_energy = on; }
  /// \brief A function `deform()` calls after every round, e.g. to show progress or to log the energy.
  /// \param progress called with the round number (from 1) and the energy after the round; a callback
  /// makes `deform()` evaluate the energy at every round (about a local step each). An empty function
  /// (the default) is not called.
  void set_progress(typename Solver::Progress progress) { m_progress = std::move(progress); }
  /// @}

  /// \name Results and diagnostics
  /// @{

  /// \brief Why the last `preprocess()` or `deform()` failed.
  /// \return the report: its status, a message naming the vertex or the tetrahedron and what to do,
  /// and the vertex index when there is one; `status == Deformation_status::success` if nothing failed.
  const Deformation_report& last_report() const { return m_report; }
  /// \brief What the last `deform()` that reached the iteration did.
  /// \return its rounds, whether it converged, its Anderson fallbacks and, with
  /// `set_record_energy(true)`, its energy trace.
  const Run_report& last_run() const { return m_run; }
  /// \brief The solver, for its options and `factorization()`.
  /// \return the solver of this deformation.
  const Solver& solver() const { return m_solver; }
  /// \brief The vertices in the region of solution, rebuilding the region if it changed.
  /// \return the ROI (in insertion order), then the fixed vertices around it.
  const std::vector<vertex_descriptor>& region_of_solution_vertices()
  {
    region_of_solution();
    return m_ros;
  }
  /// \brief The number of rotation cells of the current region, rebuilding the region if it changed.
  /// \return for the vertex energies, the number of vertices of the region of solution (one cell
  /// each); for `Tet_elements_tag`, the number of tetrahedra with an ROI vertex.
  std::size_t number_of_rotation_cells()
  {
    region_of_solution();
    return m_rotations.size();
  }
  /// \brief The deformed mesh.
  /// \return the mesh given to the constructor.
  const Tetrahedral_mesh& tetrahedral_mesh() const { return m_tm; }
  /// \brief The total rest volume that scales the smoothness weight of tet SR-ARAP, computed at
  /// construction.
  /// \return the sum of the unsigned volumes of the tetrahedra, or 0 for the other energies.
  double rest_volume() const { return m_volume; }
  /// @}

private:
  static constexpr std::size_t no_id = (std::numeric_limits<std::size_t>::max)();
  static constexpr bool element_cells = std::is_same<EnergyTag, Tet_elements_tag>::value;

  static Vertex_point_map default_vpm(TetrahedralMesh& tm)
  {
    if constexpr(std::is_same<Vertex_point_map, typename Mesh_traits::Vertex_point_map>::value)
      return get(tet_vertex_point, tm);
    else
      return Vertex_point_map();
  }

  std::size_t id(vertex_descriptor vd) const { return static_cast<std::size_t>(get(m_vim, vd)); }
  std::size_t& ros_id(vertex_descriptor vd) { return m_ros_id[id(vd)]; }

  template <class P>
  static Eigen::Vector3d to_vector(const P& p)
  {
    return Eigen::Vector3d(CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2]));
  }
  static Point to_point(const Eigen::Vector3d& v) { return Point(v.x(), v.y(), v.z()); }

  void need_preprocess_both()
  {
    m_need_factorization = true;
    m_need_region = true;
  }

  // The mesh is touched through the concept once: cells as vertex indices, and the tetrahedra around
  // every vertex, which is all the region growth and the builders need.
  void read_connectivity()
  {
    m_num_vertices = static_cast<std::size_t>(ARAP::num_vertices(m_tm));
    m_vertices.assign(m_num_vertices, vertex_descriptor());
    for(vertex_descriptor v : ARAP::vertices(m_tm))
      m_vertices[id(v)] = v;
    m_tets.clear();
    m_tets.reserve(static_cast<std::size_t>(ARAP::num_cells(m_tm)));
    for(cell_descriptor c : ARAP::cells(m_tm))
    {
      std::array<std::size_t, 4> t;
      for(int i = 0; i < 4; ++i)
        t[std::size_t(i)] = id(ARAP::vertex(c, i, m_tm));
      m_tets.push_back(t);
    }
    m_incident_offsets.assign(m_num_vertices + 1, 0);
    for(const auto& t : m_tets)
      for(std::size_t v : t)
        ++m_incident_offsets[v + 1];
    for(std::size_t v = 0; v < m_num_vertices; ++v)
      m_incident_offsets[v + 1] += m_incident_offsets[v];
    m_incident.resize(m_incident_offsets.back());
    std::vector<std::size_t> fill(m_incident_offsets.begin(), m_incident_offsets.end() - 1);
    for(std::size_t t = 0; t < m_tets.size(); ++t)
      for(std::size_t v : m_tets[t])
        m_incident[fill[v]++] = t;
    m_is_roi.assign(m_num_vertices, false);
    m_is_ctrl.assign(m_num_vertices, false);
    m_ros_id.assign(m_num_vertices, no_id);
    m_tet_mark.assign(m_tets.size(), no_id);
  }

  // The vertices sharing a tetrahedron with vertex `v` (by index) that have no region id yet get the
  // next one and go to `out`.
  void assign_one_ring(std::size_t v, std::vector<vertex_descriptor>& out, std::size_t first_id)
  {
    for(std::size_t k = m_incident_offsets[v]; k < m_incident_offsets[v + 1]; ++k)
      for(std::size_t u : m_tets[m_incident[k]])
        if(m_ros_id[u] == no_id)
        {
          m_ros_id[u] = first_id + out.size();
          out.push_back(m_vertices[u]);
        }
  }

  // The region of solution: the ROI (ids 0..|roi|-1, in insertion order), the fixed ring around it,
  // then (vertex energies) the ring around that, which the cells of the first ring read. The region
  // tetrahedra are those around the cell vertices, or, for element cells, those with an ROI vertex.
  // Rest positions, current positions and rotations of what stays in the region carry over, as in CGAL.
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

    m_ros.assign(m_roi.begin(), m_roi.end());
    m_ros_id.assign(m_num_vertices, no_id);
    for(std::size_t i = 0; i < m_roi.size(); ++i)
      ros_id(m_roi[i]) = i;
    for(std::size_t i = 0; i < m_roi.size(); ++i)
      assign_one_ring(id(m_roi[i]), m_ros, 0);
    m_outside.clear();
    if(!element_cells)
      for(std::size_t i = m_roi.size(); i < m_ros.size(); ++i)
        assign_one_ring(id(m_ros[i]), m_outside, m_ros.size());
    m_points = m_ros;
    m_points.insert(m_points.end(), m_outside.begin(), m_outside.end());

    // Region tetrahedra, in discovery order from the cell vertices.
    std::fill(m_tet_mark.begin(), m_tet_mark.end(), no_id);
    m_region_tets.clear();
    const std::size_t seeds = element_cells ? m_roi.size() : m_ros.size();
    for(std::size_t i = 0; i < seeds; ++i)
    {
      const std::size_t v = id(m_ros[i]);
      for(std::size_t k = m_incident_offsets[v]; k < m_incident_offsets[v + 1]; ++k)
        if(m_tet_mark[m_incident[k]] == no_id)
        {
          m_tet_mark[m_incident[k]] = m_region_tets.size();
          m_region_tets.push_back(m_incident[k]);
        }
    }

    // A rotation cell is keyed by its vertex or tetrahedron index, so that it keeps its rotation
    // while it stays in the region.
    m_cell_keys.clear();
    if(element_cells)
      m_cell_keys = m_region_tets;
    else
      for(vertex_descriptor vd : m_ros)
        m_cell_keys.push_back(id(vd));
    std::vector<std::size_t> old_cell(element_cells ? m_tets.size() : m_num_vertices, no_id);
    for(std::size_t c = 0; c < old_cell_keys.size() && c < old_rotations.size(); ++c)
      old_cell[old_cell_keys[c]] = c;
    m_rotations.assign(m_cell_keys.size(), Eigen::Matrix3d::Identity());
    for(std::size_t c = 0; c < m_cell_keys.size(); ++c)
      if(old_cell[m_cell_keys[c]] != no_id)
        m_rotations[c] = old_rotations[old_cell[m_cell_keys[c]]];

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

    Tet_region region;
    region.num_points = m_points.size();
    region.rest = &m_original;
    region.tets.reserve(m_region_tets.size());
    for(std::size_t t : m_region_tets)
    {
      std::array<std::uint32_t, 4> local;
      for(int k = 0; k < 4; ++k)
        local[std::size_t(k)] = static_cast<std::uint32_t>(m_ros_id[m_tets[t][std::size_t(k)]]);
      region.tets.push_back(local);
    }
    if(!element_cells)
    {
      region.num_vertex_cells = m_ros.size();
      region.incident_offsets.assign(1, 0);
      for(std::size_t c = 0; c < m_ros.size(); ++c)
      {
        const std::size_t v = id(m_ros[c]);
        for(std::size_t k = m_incident_offsets[v]; k < m_incident_offsets[v + 1]; ++k)
          region.incident.push_back(static_cast<std::uint32_t>(m_tet_mark[m_incident[k]]));
        region.incident_offsets.push_back(region.incident.size());
      }
    }
    region.user_vertex = [this](std::uint32_t i) { return id(m_points[i]); };
    region.user_tet = [this](std::size_t t) { return m_region_tets[t]; };

    Energy_terms terms;
    if(Deformation_report r = build_tet_energy<EnergyTag>(region, m_alpha, m_volume, terms); !r)
      return r;

    std::vector<char> is_free(m_points.size(), 0);
    for(std::size_t i = 0; i < m_ros.size(); ++i)
      is_free[i] = is_roi_vertex(m_ros[i]) && !is_control_vertex(m_ros[i]);
    Deformation_report r = m_solver.factor(std::move(terms), m_original, is_free);
    if(!r && r.status == Deformation_status::unconstrained_region)
    {
      r.index = id(m_points[r.index]);
      r.message = unconstrained_message(r.index);
    }
    return r;
  }

  TetrahedralMesh& m_tm;
  Vertex_point_map m_vpm;
  typename Mesh_traits::Vertex_index_map m_vim;
  double m_alpha;
  double m_volume = 0;
  std::size_t m_num_vertices = 0;

  // Connectivity, by vertex index: the vertices, the tetrahedra, the tetrahedra around each vertex.
  std::vector<vertex_descriptor> m_vertices;
  std::vector<std::array<std::size_t, 4>> m_tets;
  std::vector<std::size_t> m_incident_offsets, m_incident;

  std::vector<vertex_descriptor> m_roi, m_ros, m_outside, m_points;
  std::vector<std::size_t> m_ros_id, m_region_tets, m_tet_mark, m_cell_keys;
  std::vector<bool> m_is_roi, m_is_ctrl;
  typename Solver::Positions m_original, m_solution;
  typename Solver::Rotations m_rotations;

  Solver m_solver;
  unsigned int m_iterations = 5;
  double m_tolerance = 1e-4;
  bool m_need_factorization = true;
  bool m_need_region = true;
  bool m_last_preprocess_successful = false;
  internal::Pending_resets<vertex_descriptor> m_pending_resets; // vertices that left the ROI
  bool m_record_energy = false;
  typename Solver::Progress m_progress;
  Deformation_report m_report;
  Run_report m_run;
};

} // namespace ARAP

#endif // ARAP_VOLUME_DEFORMATION_3_H
