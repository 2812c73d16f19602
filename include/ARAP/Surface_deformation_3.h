// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_SURFACE_DEFORMATION_3_H
#define ARAP_SURFACE_DEFORMATION_3_H

/// \file Surface_deformation_3.h
/// The stateful surface front: the API of `CGAL::Surface_mesh_deformation`, on the package's solver.

#include <ARAP/Closest_rotation_traits_3.h>
#include <ARAP/Deformation_status.h>
#include <ARAP/Local_global_solver.h>
#include <ARAP/Surface_energy_builders.h>
#include <ARAP/energy_tags.h>
#include <ARAP/parameters.h>

#include <CGAL/Default.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <sstream>
#include <vector>

namespace ARAP {

/// The types `Surface_deformation_3` takes from its `Traits` parameter; derive from it to change one.
template <class TriangleMesh, class EnergyTag>
struct Surface_deformation_traits
{
  /// A model of CGAL's `SurfaceMeshDeformationWeights`: `double operator()(halfedge, mesh, point_map)`.
  typedef typename Default_weight_calculator<TriangleMesh, EnergyTag>::type Weight_calculator;
  /// A model of CGAL's `DeformationClosestRotationTraits_3`.
  typedef Closest_rotation_traits_3 Closest_rotation_traits;
};

/// \ingroup PkgARAPRef
/// As-rigid-as-possible deformation of a triangle surface, with the interface and the meaning of
/// `CGAL::Surface_mesh_deformation`: the region of interest (ROI) is free except its control vertices,
/// the vertices around the ROI are fixed, the rest of the mesh is untouched.
///
/// \tparam TriangleMesh a model of `FaceGraph` and `HalfedgeListGraph` with triangle faces.
/// \tparam EnergyTag `Spokes_tag`, `Spokes_and_rims_tag` (default) or `SR_ARAP_tag`.
/// \tparam VertexPointMap a read-write property map from vertices to points; default: the internal one.
/// \tparam Traits bundles the weight calculator and the closest-rotation traits (`Surface_deformation_traits`).
///
/// Differences from CGAL, all on purpose: `preprocess()` explains a failure (`last_report()`);
/// `deform()` returns whether it succeeded and leaves the mesh untouched when it did not; weights are
/// computed from the rest positions at preprocess time, for the region only, so that
/// `overwrite_initial_geometry()` updates all of them (CGAL refreshes only those of ROI edges).
template <class TriangleMesh, class EnergyTag = Spokes_and_rims_tag, class VertexPointMap = CGAL::Default,
          class Traits = CGAL::Default>
class Surface_deformation_3
{
public:
  /// \name Types
  /// @{
  typedef TriangleMesh Triangle_mesh;   ///< the mesh type
  typedef TriangleMesh Halfedge_graph;  ///< the mesh type, CGAL's older name
  typedef EnergyTag Energy_tag;         ///< the energy
  /// the vertex point map: `VertexPointMap`, or the mesh's internal one
  typedef typename CGAL::Default::Get<
    VertexPointMap, typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::type Vertex_point_map;
  /// the traits: `Traits`, or `Surface_deformation_traits<TriangleMesh, EnergyTag>`
  typedef typename CGAL::Default::Get<Traits, Surface_deformation_traits<TriangleMesh, EnergyTag>>::type
    Deformation_traits;
  typedef typename Deformation_traits::Weight_calculator Weight_calculator;             ///< halfedge weights
  typedef typename Deformation_traits::Closest_rotation_traits Closest_rotation_traits; ///< local step
  typedef Local_global_solver<Closest_rotation_traits> Solver;                         ///< the solver used

  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;     ///< a vertex
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor; ///< a halfedge
  typedef typename boost::property_traits<Vertex_point_map>::value_type Point;                 ///< a position
  typedef std::vector<vertex_descriptor> Roi_vertex_range; ///< the ROI, in insertion order
  /// @}

  /// Prepares the deformation of `tm`, which must outlive this object; nothing is computed yet.
  /// \param tm the mesh, read and written through the vertex point map.
  /// \param np optional named parameters:
  /// | name | type | default |
  /// |---|---|---|
  /// | `CGAL::parameters::vertex_point_map` | `Vertex_point_map` | `get(CGAL::vertex_point, tm)` |
  /// | `CGAL::parameters::vertex_index_map` | readable map vertex -> `std::size_t` in `[0, num_vertices)` | internal or initialized |
  /// | `CGAL::parameters::geom_traits` | a kernel whose `Construct_point_3` makes `Point`s from three doubles | `Point(x, y, z)` |
  /// | `CGAL::parameters::weight_calculator` | `Weight_calculator` | `Weight_calculator()` |
  /// | `ARAP::parameters::sr_alpha` | `double` | 0.02 |
  /// | `ARAP::parameters::threads` | `unsigned` | 0 (every core) |
  /// | `ARAP::parameters::smooth_rotation_update` | `Smooth_rotation_update` | `jacobi` |
  /// | `ARAP::parameters::acceleration` | `Acceleration` | `none` |
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Surface_deformation_3(TriangleMesh& tm,
                                 const NamedParameters& np = CGAL::parameters::default_values())
    : m_tm(tm),
      m_vpm(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                               get_default_vpm(tm))),
      m_weight(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::weight_calculator),
                                                  Weight_calculator())),
      m_alpha(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::sr_alpha), 0.02))
  {
    auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
    m_vertex_index = [vim](vertex_descriptor v) { return static_cast<std::size_t>(get(vim, v)); };
    // Points written back are made by the geometric traits' Construct_point_3 when one is given
    // (a kernel whose points do not construct from three doubles), else by Point(x, y, z).
    if constexpr(!std::is_same<typename CGAL::internal_np::Lookup_named_param_def<CGAL::internal_np::geom_traits_t,
                                                                                   NamedParameters,
                                                                                   CGAL::internal_np::Param_not_found>::type,
                               CGAL::internal_np::Param_not_found>::value)
    {
      const auto gt = CGAL::parameters::get_parameter(np, CGAL::internal_np::geom_traits);
      m_make_point = [gt](double x, double y, double z) { return gt.construct_point_3_object()(x, y, z); };
    }
    m_num_vertices = static_cast<std::size_t>(num_vertices(tm));
    m_is_roi.assign(m_num_vertices, false);
    m_is_ctrl.assign(m_num_vertices, false);
    m_ros_id.assign(m_num_vertices, no_id);
    Solver_options& options = m_solver.options();
    options.threads = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::threads), 0u);
    options.smooth_update = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::smooth_rotation_update), Smooth_rotation_update::jacobi);
    options.acceleration = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::acceleration), Acceleration::none);
    if constexpr(std::is_same<EnergyTag, SR_ARAP_tag>::value)
      m_area = surface_area(tm, m_vpm);
  }

  Surface_deformation_3(const Surface_deformation_3&) = delete;
  Surface_deformation_3& operator=(const Surface_deformation_3&) = delete;

  /// \name Region of interest and control vertices
  /// @{
  /// Empties the ROI and the control set.
  void clear_roi_vertices()
  {
    need_preprocess_both();
    m_roi.clear();
    m_is_roi.assign(m_num_vertices, false);
    m_is_ctrl.assign(m_num_vertices, false);
  }

  /// Empties the control set; the ROI stays.
  void clear_control_vertices()
  {
    m_need_factorization = true;
    m_is_ctrl.assign(m_num_vertices, false);
  }

  /// Makes `vd` a control vertex, inserting it in the ROI if needed. False if it already was one.
  bool insert_control_vertex(vertex_descriptor vd)
  {
    if(is_control_vertex(vd))
      return false;
    m_need_factorization = true;
    insert_roi_vertex(vd);
    m_is_ctrl[id(vd)] = true;
    return true;
  }

  /// Inserts every vertex of the range as a control vertex.
  template <class InputIterator>
  void insert_control_vertices(InputIterator begin, InputIterator end)
  {
    for(; begin != end; ++begin)
      insert_control_vertex(*begin);
  }

  /// Makes control vertex `vd` a free ROI vertex again. False if it was not a control vertex.
  bool erase_control_vertex(vertex_descriptor vd)
  {
    if(!is_control_vertex(vd))
      return false;
    m_need_factorization = true;
    m_is_ctrl[id(vd)] = false;
    return true;
  }

  /// Inserts every vertex of the range in the ROI.
  template <class InputIterator>
  void insert_roi_vertices(InputIterator begin, InputIterator end)
  {
    for(; begin != end; ++begin)
      insert_roi_vertex(*begin);
  }

  /// Inserts `vd` in the ROI (free unless it is or becomes a control vertex). False if it already was.
  bool insert_roi_vertex(vertex_descriptor vd)
  {
    if(is_roi_vertex(vd))
      return false;
    need_preprocess_both();
    m_is_roi[id(vd)] = true;
    m_roi.push_back(vd);
    return true;
  }

  /// Removes `vd` from the ROI (and from the control vertices). False if it was not in the ROI.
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

  /// The ROI vertices, in insertion order.
  const Roi_vertex_range& roi_vertices() const { return m_roi; }
  /// Whether `vd` is in the ROI (control vertices are).
  bool is_roi_vertex(vertex_descriptor vd) const { return m_is_roi[id(vd)]; }
  /// Whether `vd` is a control vertex.
  bool is_control_vertex(vertex_descriptor vd) const { return m_is_ctrl[id(vd)]; }
  /// @}

  /// \name Deformation
  /// @{

  /// Builds the energy of the current region and factors its system, if the region or the controls
  /// changed since the last call. Returns false on failure; `last_report()` says why.
  bool preprocess()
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

  /// Target of control vertex `vd` (ignored for any other vertex).
  void set_target_position(vertex_descriptor vd, const Point& target)
  {
    region_of_solution();
    if(!is_control_vertex(vd))
      return;
    m_solution[ros_id(vd)] = to_vector(target);
  }

  /// Moves the target of `vd` by `t` (any type with `t[0]`, `t[1]`, `t[2]`).
  template <class Vect>
  void translate(vertex_descriptor vd, const Vect& t)
  {
    region_of_solution();
    if(ros_id(vd) != no_id)
      m_solution[ros_id(vd)] += Eigen::Vector3d(CGAL::to_double(t[0]), CGAL::to_double(t[1]), CGAL::to_double(t[2]));
  }

  /// `translate(v, t)` for every vertex of the range.
  template <class InputIterator, class Vect>
  void translate(InputIterator begin, InputIterator end, const Vect& t)
  {
    for(; begin != end; ++begin)
      translate(*begin, t);
  }

  /// Rotates the target of `vd` by `quat` about `center`; `quat * Vect` must give a `Vect`
  /// (e.g. `Eigen::Quaterniond` and `Eigen::Vector3d`).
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

  /// `rotate(v, center, quat)` for every vertex of the range.
  template <class InputIterator, class Vect, class Quaternion>
  void rotate(InputIterator begin, InputIterator end, const Vect& center, const Quaternion& quat)
  {
    for(; begin != end; ++begin)
      rotate(*begin, center, quat);
  }

  /// The current target of control vertex `vd`.
  Point target_position(vertex_descriptor vd)
  {
    region_of_solution();
    return to_point(m_solution[ros_id(vd)]);
  }

  /// `deform(iterations(), tolerance())`.
  bool deform() { return deform(m_iterations, m_tolerance); }

  /// At most `iterations` local-global rounds from the last solution, stopping when the relative
  /// energy change falls below `tolerance` (never at the first round; `tolerance <= 0` runs them all),
  /// then writes the ROI positions to the mesh. Returns false, with the mesh and the state untouched,
  /// if preprocessing fails or the iteration produces a non-finite position.
  bool deform(unsigned int iterations, double tolerance)
  {
    if(!preprocess())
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
    for(std::size_t i = 0; i < m_ros.size(); ++i)
      if(m_is_roi[id(m_ros[i])])
        put(m_vpm, m_ros[i], to_point(m_solution[i]));
    return true;
  }

  /// Puts the ROI back to its rest positions, targets included, and the rotations to identity.
  void reset()
  {
    region_of_solution();
    for(vertex_descriptor vd : m_roi)
    {
      const std::size_t i = ros_id(vd);
      put(m_vpm, vd, to_point(m_original[i]));
      m_solution[i] = m_original[i];
    }
    std::fill(m_rotations.begin(), m_rotations.end(), Eigen::Matrix3d::Identity());
  }

  /// Makes the current positions of the ROI its rest positions.
  void overwrite_initial_geometry()
  {
    if(m_roi.empty())
      return;
    region_of_solution();
    for(vertex_descriptor vd : m_roi)
      m_original[ros_id(vd)] = to_vector(get(m_vpm, vd));
    std::fill(m_rotations.begin(), m_rotations.end(), Eigen::Matrix3d::Identity());
    need_preprocess_both();
  }
  /// @}

  /// \name Parameters
  /// @{
  /// Rounds `deform()` runs at most (default 5, as CGAL).
  unsigned int iterations() const { return m_iterations; }
  /// Relative energy change below which `deform()` stops (default 1e-4, as CGAL).
  double tolerance() const { return m_tolerance; }
  /// Sets `iterations()`.
  void set_iterations(unsigned int iterations) { m_iterations = iterations; }
  /// Sets `tolerance()`.
  void set_tolerance(double tolerance) { m_tolerance = tolerance; }

  /// Weight of the rotation smoothness term (SR-ARAP only; ignored by the other energies).
  void set_sre_arap_alpha(double a)
  {
    if(a == m_alpha)
      return;
    m_alpha = a;
    if(std::is_same<EnergyTag, SR_ARAP_tag>::value)
      m_need_factorization = true;
  }
  /// The weight of the rotation smoothness term (SR-ARAP).
  double sre_arap_alpha() const { return m_alpha; }

  /// Threads of the local step (0: every core). The result does not depend on it.
  void set_threads(unsigned threads) { m_solver.options().threads = threads; }
  /// SR-ARAP's update order: `jacobi` (default, order-independent, parallel) or `gauss_seidel` (CGAL's).
  void set_smooth_rotation_update(Smooth_rotation_update u) { m_solver.options().smooth_update = u; }
  /// `Acceleration::none` (default) is CGAL's plain iteration; `Acceleration::anderson` reaches the
  /// converged shape in far fewer rounds (no longer equal to CGAL round by round).
  void set_acceleration(Acceleration a) { m_solver.options().acceleration = a; }
  /// Number of previous rounds Anderson acceleration combines (default 5).
  void set_anderson_depth(unsigned m) { m_solver.options().anderson_depth = m; }

  /// Record the energy after every iteration in `last_run().energy_trace` (costs about a local step).
  void set_record_energy(bool on) { m_record_energy = on; }
  /// Called after every iteration with its number and, when computed, the energy (NaN otherwise).
  void set_progress(typename Solver::Progress progress) { m_progress = std::move(progress); }
  /// @}

  /// \name Results and diagnostics
  /// @{
  /// Why the last `preprocess()` or `deform()` failed (`status == success` if it did not).
  const Deformation_report& last_report() const { return m_report; }
  /// Iterations, convergence and energy trace of the last `deform()`.
  const Run_report& last_run() const { return m_run; }
  /// The solver, for its options and `factorization()`.
  const Solver& solver() const { return m_solver; }
  /// Vertices in the region of solution: the ROI, then the fixed ring around it.
  const std::vector<vertex_descriptor>& region_of_solution_vertices() { region_of_solution(); return m_ros; }
  /// The deformed mesh.
  const Triangle_mesh& triangle_mesh() const { return m_tm; }
  /// The deformed mesh (CGAL's older name).
  const Triangle_mesh& halfedge_graph() const { return m_tm; }
  /// @}

private:
  static constexpr std::size_t no_id = (std::numeric_limits<std::size_t>::max)();

  static Vertex_point_map get_default_vpm(TriangleMesh& tm)
  {
    if constexpr(std::is_same<Vertex_point_map,
                              typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value)
      return get(CGAL::vertex_point, tm);
    else
      return Vertex_point_map();
  }

  std::size_t id(vertex_descriptor vd) const { return m_vertex_index(vd); }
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

  void need_preprocess_both()
  {
    m_need_factorization = true;
    m_need_region = true;
  }

  // The region of solution: the ROI (ids 0..|roi|-1, in insertion order), the fixed ring around it,
  // then the ring around that, whose positions the cells of the first ring read. Rest positions,
  // current positions and rotations of vertices that stay in the region carry over, as in CGAL.
  void region_of_solution()
  {
    if(!m_need_region)
      return;
    m_need_region = false;

    const std::vector<std::size_t> old_ros_id = m_ros_id;
    const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
    const typename Solver::Rotations old_rotations = m_rotations;
    const typename Solver::Positions old_solution = m_solution, old_original = m_original;

    // Vertices that leave the ROI go back to their rest positions.
    for(vertex_descriptor vd : m_ros)
      if(!is_roi_vertex(vd))
        put(m_vpm, vd, to_point(old_original[old_ros_id[id(vd)]]));

    m_ros.assign(m_roi.begin(), m_roi.end());
    m_ros_id.assign(m_num_vertices, no_id);
    for(std::size_t i = 0; i < m_roi.size(); ++i)
      ros_id(m_roi[i]) = i;
    for(std::size_t i = 0; i < m_roi.size(); ++i)
      assign_one_ring(m_roi[i], m_ros);
    m_outside.clear();
    for(std::size_t i = m_roi.size(); i < m_ros.size(); ++i)
      assign_one_ring(m_ros[i], m_outside);
    m_points = m_ros;
    m_points.insert(m_points.end(), m_outside.begin(), m_outside.end());

    m_rotations.assign(m_ros.size(), identity);
    for(std::size_t i = 0; i < m_ros.size(); ++i)
    {
      const std::size_t old = old_ros_id[id(m_ros[i])];
      if(old != no_id && old < old_rotations.size())
        m_rotations[i] = old_rotations[old];
    }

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
        m_original[i] = m_solution[i] = to_vector(get(m_vpm, vd));
    }
  }

  void assign_one_ring(vertex_descriptor vd, std::vector<vertex_descriptor>& out)
  {
    for(halfedge_descriptor h : CGAL::halfedges_around_target(vd, m_tm))
    {
      const vertex_descriptor vt = source(h, m_tm);
      if(ros_id(vt) == no_id)
      {
        // Ids follow the order of discovery: ROI, then the ring (pushed to m_ros), then the outer ring.
        ros_id(vt) = (&out == &m_ros) ? m_ros.size() : m_ros.size() + out.size();
        out.push_back(vt);
      }
    }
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

    if constexpr(std::is_same<EnergyTag, SR_ARAP_tag>::value)
      if(!std::isfinite(m_area) || !(m_area > 0))
        return Deformation_report::failure(
          Deformation_status::non_finite_input,
          "the surface area that scales the SR-ARAP smoothness term is " + std::to_string(m_area) +
            ": a vertex of the mesh (possibly outside the region) has a non-finite coordinate, or the mesh has no "
            "area; fix the input mesh");

    auto local = [this](vertex_descriptor v) -> std::uint32_t {
      const std::size_t i = m_ros_id[id(v)];
      return i == no_id ? (std::numeric_limits<std::uint32_t>::max)() : static_cast<std::uint32_t>(i);
    };
    auto user_index = [this](vertex_descriptor v) { return id(v); };
    internal::Surface_region<TriangleMesh, decltype(local), decltype(user_index)> region{
      &m_points, m_ros.size(), &m_original, local, user_index};
    Energy_terms terms;
    if(Deformation_report r = build_surface_energy<EnergyTag>(m_tm, region, m_vpm, m_weight, m_alpha, m_area, terms); !r)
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

  TriangleMesh& m_tm;
  Vertex_point_map m_vpm;
  Weight_calculator m_weight;
  double m_alpha;
  double m_area = 0;
  std::function<std::size_t(vertex_descriptor)> m_vertex_index;
  std::function<Point(double, double, double)> m_make_point;
  std::size_t m_num_vertices = 0;

  std::vector<vertex_descriptor> m_roi, m_ros, m_outside, m_points;
  std::vector<std::size_t> m_ros_id;
  std::vector<bool> m_is_roi, m_is_ctrl;
  typename Solver::Positions m_original, m_solution;
  typename Solver::Rotations m_rotations;

  Solver m_solver;
  unsigned int m_iterations = 5;
  double m_tolerance = 1e-4;
  bool m_need_factorization = true;
  bool m_need_region = true;
  bool m_last_preprocess_successful = false;
  bool m_record_energy = false;
  typename Solver::Progress m_progress;
  Deformation_report m_report;
  Run_report m_run;
};

} // namespace ARAP

#endif // ARAP_SURFACE_DEFORMATION_3_H
