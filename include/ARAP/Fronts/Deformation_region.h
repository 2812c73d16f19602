// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORMATION_REGION_H
#define ARAP_DEFORMATION_REGION_H

/// \file Fronts/Deformation_region.h
/// \brief What the two fronts share of their region: the region of interest and the control vertices
/// (the API), and the region of solution built from them, with its rest and current positions, its
/// rotations and the resets of the vertices that left it.

#include <ARAP/Fronts/Deformation_parameters.h>
#include <ARAP/Energies/Energy_list.h>
#include <ARAP/Solver/Local_global_solver.h>
#include <ARAP/Fronts/internal/Pending_resets.h>
#include <ARAP/Fronts/internal/Region_growth.h>
#include <ARAP/Fronts/internal/Soft_handles.h>
#include <ARAP/Fronts/internal/Vertex_copies.h>
#include <ARAP/Deformation_status.h>
#include <ARAP/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/number_utils.h>

#include <boost/property_map/property_map.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace ARAP {

/// \ingroup PkgARAPRef
/// \brief The region part of `Surface_deformation_3` and `Volume_deformation_3` (through
/// `Deformation_front`): their region of interest and control vertices.
///
/// It holds the region of solution as dense indices (the ROI in insertion order, the fixed vertices
/// around it, then the vertices the cells of those read), the rest and current positions and the
/// rotations of the region. A base of `Deformation_front`, not used on its own; its members are the
/// fronts' own.
///
/// \tparam Front the front (`Surface_deformation_3`, `Volume_deformation_3`), which provides
/// `vertex_index()`, `for_each_neighbour()` and `region_cells()` as `Deformation_front` says.
/// \tparam FrontTypes the front's types, as for `Deformation_front`.
template <class Front, class FrontTypes>
class Deformation_region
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
  Deformation_region(const Deformation_region&) = delete;
  /// Not assignable, for the same reason.
  Deformation_region& operator=(const Deformation_region&) = delete;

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
  /// \brief The vertices in the region of solution, rebuilding the region if it changed.
  /// \return the ROI (in insertion order), then the fixed vertices around it.
  const std::vector<vertex_descriptor>& region_of_solution_vertices() { region_of_solution(); return m_ros; }
  /// @}

  /// \name Soft control points
  /// A soft control point is a point of a face or of a tetrahedron, given by barycentric coordinates,
  /// pulled towards a target by the handle term `weight * s * |sum_k b_k q_k - target|^2` (`s` as for
  /// `insert_soft_control_vertex()`): the handle a user clicks on a mesh is rarely a vertex. Each
  /// front adds its own `insert_soft_control_point()` (on a face of a surface; on a tetrahedron or a
  /// triangle of a volume); the element's vertices must be in the region of solution (ROI or fixed).
  /// Inserting or clearing points refactors at the next `preprocess()` or `deform()`; moving their
  /// targets does not.
  /// @{

  /// \brief Sets the target of soft control point `i`; no new factorization is needed.
  /// \param i a point's index, as `insert_soft_control_point()` returned it.
  /// \param target the target position.
  /// \throws std::out_of_range if there is no point `i`.
  void set_soft_point_target(std::size_t i, const Point& target) { m_soft.points().at(i).target = to_vector(target); }

  /// \brief The target of soft control point `i`.
  /// \param i a point's index.
  /// \return its target.
  /// \throws std::out_of_range if there is no point `i`.
  Point soft_point_target(std::size_t i) const { return to_point(m_soft.points().at(i).target); }

  /// \brief The number of soft control points.
  /// \return how many `insert_soft_control_point()` added since the last `clear_soft_control_points()`.
  std::size_t number_of_soft_control_points() const { return m_soft.points().size(); }

  /// \brief Removes every soft control point.
  void clear_soft_control_points()
  {
    if(m_soft.points().empty())
      return;
    m_soft.points().clear();
    m_need_factorization = true;
  }
  /// @}

  /// \cond SKIP_IN_MANUAL
  // The region's state and steps, for Deformation_front and the fronts: not part of the API.
protected:
  using Parameters::m_need_factorization;

  static constexpr std::size_t no_id = internal::no_region_id;

  // The region's mesh-independent options, from the named parameters both constructors take.
  template <class NamedParameters>
  Deformation_region(const VertexPointMap& vpm, std::size_t num_vertices, const NamedParameters& np)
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
  ~Deformation_region() = default;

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

  // A soft control point on the N vertices `corners` (N = 3: a triangle, 4: a tetrahedron) with
  // barycentric coordinates `b`, checked; its target is where the point is now. \return its index.
  template <std::size_t N>
  std::size_t add_soft_point(const std::array<vertex_descriptor, N>& corners, const std::array<double, N>& b,
                             double weight)
  {
    static_assert(N >= 1 && N <= std::size_t(Soft_constraint::max_points), "a soft point has 1 to 4 vertices");
    internal::Soft_handles::check_weight(weight, "soft control point");
    double sum = 0;
    bool finite = true;
    for(std::size_t k = 0; k < N; ++k)
    {
      sum += b[k];
      finite = finite && std::isfinite(b[k]);
    }
    if(!finite || !(std::abs(sum - 1.0) <= Soft_constraint::barycentric_tolerance))
      throw std::invalid_argument("the barycentric coordinates of a soft control point must be finite and sum to 1 "
                                  "(within 1e-9)");
    internal::Soft_handles::Point_handle p{{}, {}, weight, Eigen::Vector3d::Zero()};
    for(int k = 0; k < Soft_constraint::max_points; ++k)
    {
      // The slots past N repeat the first vertex with a coordinate of 0, which nothing reads.
      const std::size_t from = std::size_t(k) < N ? std::size_t(k) : 0;
      p.vertex[k] = id(corners[from]);
      p.b[k] = std::size_t(k) < N ? b[from] : 0.0;
    }
    for(std::size_t k = 0; k < N; ++k)
      p.target += b[k] * current_position(corners[k]);
    m_soft.points().push_back(p);
    m_need_factorization = true;
    return m_soft.points().size() - 1;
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
  internal::Pending_resets<vertex_descriptor> m_pending_resets; // vertices that left the ROI
  /// \endcond
};

} // namespace ARAP

#endif // ARAP_DEFORMATION_REGION_H
