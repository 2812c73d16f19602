// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_SOFT_HANDLES_H
#define ARAP_INTERNAL_SOFT_HANDLES_H

/// \file Fronts/internal/Soft_handles.h
/// \brief The handle energies of a front, by vertex index: soft control vertices and soft points of
/// elements, their weights and targets, and the solver's soft constraints for a region.

#include <ARAP/Deformation_status.h>
#include <ARAP/Solver/Energy_terms.h>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace ARAP {
namespace internal {

// The fronts index vertices densely, `[0, number of vertices)`; a region of solution numbers its
// points again, and the solver sees only those. This class keeps the handles by vertex, so that they
// survive a new region, and translates them to the region's points when the system is built.
class Soft_handles
{
public:
  static constexpr std::size_t no_id = (std::numeric_limits<std::size_t>::max)();

  // A soft constraint at a point of an element (a face: three vertices, the fourth slot's coordinate
  // 0; a tetrahedron: four): its vertices, barycentric coordinates, weight, target.
  struct Point_handle
  {
    std::size_t vertex[Soft_constraint::max_points];
    double b[Soft_constraint::max_points];
    double weight;
    Eigen::Vector3d target;
  };

  // Throws std::invalid_argument, naming `what`, unless the weight is positive and finite.
  static void check_weight(double weight, const char* what)
  {
    if(!(weight > 0) || !std::isfinite(weight))
      throw std::invalid_argument(std::string("the weight of a ") + what + " must be positive and finite, not " +
                                  std::to_string(weight));
  }

  // No soft vertex among `num_vertices`, and no point handle.
  void assign(std::size_t num_vertices)
  {
    m_weight.assign(num_vertices, 0.0);
    m_target.assign(num_vertices, Eigen::Vector3d::Zero());
    m_points.clear();
  }
  // Every soft vertex and point handle removed; the vertices' targets are kept for no one.
  void clear()
  {
    m_weight.assign(m_weight.size(), 0.0);
    m_points.clear();
  }

  bool is_soft(std::size_t v) const { return m_weight[v] > 0; }
  double weight(std::size_t v) const { return m_weight[v]; }
  void set_weight(std::size_t v, double weight) { m_weight[v] = weight; }
  Eigen::Vector3d& target(std::size_t v) { return m_target[v]; }
  const Eigen::Vector3d& target(std::size_t v) const { return m_target[v]; }

  std::vector<Point_handle>& points() { return m_points; }
  const std::vector<Point_handle>& points() const { return m_points; }

  // The soft constraints of a region, `out`: its soft vertices in the order of `roi` (vertex indices),
  // then the point handles; `ros_id[v]` is vertex v's point in the region, or no_id. Remembers the
  // order for targets(). A point handle with a vertex outside the region is an error.
  template <class VertexIndexRange>
  Deformation_report constraints(const VertexIndexRange& roi, const std::vector<std::size_t>& ros_id,
                                 std::vector<Soft_constraint>& out)
  {
    out.clear();
    m_order.clear();
    for(std::size_t v : roi)
      if(is_soft(v))
      {
        const std::uint32_t i = static_cast<std::uint32_t>(ros_id[v]);
        out.push_back(Soft_constraint{{i, i, i, i}, {1.0, 0.0, 0.0, 0.0}, m_weight[v]});
        m_order.push_back(v);
      }
    for(std::size_t k = 0; k < m_points.size(); ++k)
    {
      const Point_handle& p = m_points[k];
      Soft_constraint s{{0, 0, 0, 0}, {p.b[0], p.b[1], p.b[2], p.b[3]}, p.weight};
      for(int a = 0; a < Soft_constraint::max_points; ++a)
      {
        const std::size_t i = ros_id[p.vertex[a]];
        if(i == no_id && p.b[a] != 0)
          return Deformation_report::failure(
            Deformation_status::unconstrained_region,
            "soft control point " + std::to_string(k) + " lies on an element (a face or a tetrahedron) whose vertex " +
              std::to_string(p.vertex[a]) +
              " is outside the region of solution; insert the element's vertices in the region of interest");
        s.point[a] = static_cast<std::uint32_t>(i == no_id ? 0 : i);
      }
      out.push_back(s);
    }
    return Deformation_report::ok();
  }

  // The targets of the last constraints(), in their order.
  template <class Positions>
  Positions targets() const
  {
    Positions t;
    t.reserve(m_order.size() + m_points.size());
    for(std::size_t v : m_order)
      t.push_back(m_target[v]);
    for(const Point_handle& p : m_points)
      t.push_back(p.target);
    return t;
  }

  // Every point handle's target back to its point at the rest positions `rest` of the region's points.
  template <class Positions>
  void reset_point_targets(const std::vector<std::size_t>& ros_id, const Positions& rest)
  {
    for(Point_handle& p : m_points)
    {
      Eigen::Vector3d at_rest = Eigen::Vector3d::Zero();
      for(int a = 0; a < Soft_constraint::max_points; ++a)
        if(p.b[a] != 0 && ros_id[p.vertex[a]] != no_id)
          at_rest += p.b[a] * rest[ros_id[p.vertex[a]]];
      p.target = at_rest;
    }
  }

private:
  // Per vertex, its weight (0: not soft) and its target; the soft vertices of the last constraints().
  std::vector<double> m_weight;
  std::vector<Eigen::Vector3d> m_target;
  std::vector<std::size_t> m_order;
  std::vector<Point_handle> m_points;
};

} // namespace internal
} // namespace ARAP
/// \endcond

#endif // ARAP_INTERNAL_SOFT_HANDLES_H
