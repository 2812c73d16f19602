// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_VERTEX_COPIES_H
#define ARAP_INTERNAL_VERTEX_COPIES_H

/// \file Fronts/internal/Vertex_copies.h
/// \brief Vertices that are copies of one point (`ARAP::parameters::vertex_copy_map`): each keeps its
/// own one-ring, and so its own rotation cell, but the energy sees one point, that of the original.

#include <ARAP/Deformation_status.h>
#include <ARAP/Solver/Energy_terms.h>

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <vector>

namespace ARAP {
namespace internal {

/// The copies of a mesh, by vertex index, and the points of a region they merge.
///
/// A halfedge mesh cannot hold a vertex where separate sheets of faces meet (a non-manifold vertex),
/// nor two faces of opposite orientations on one edge: CGAL's repairs
/// (`Polygon_mesh_processing::duplicate_non_manifold_vertices()`, `orient_polygon_soup()`) split such a
/// point into copies, one per sheet. The copies' umbrellas stay separate cells, as they are on the
/// mesh, but a copy in the region of interest takes the position of its original: every term of
/// the energy on the copy's point is moved to the original's point, and the copy's own point, then in
/// no term, is held and written back with the original's position.
class Vertex_copies
{
public:
  /// Reads `original_of(v)` for the vertex indices `0..n-1`; nothing when no vertex is a copy.
  /// \return false (and `message` says why) if an original is out of range or is itself a copy.
  template <class OriginalOf>
  bool assign(std::size_t n, const OriginalOf& original_of, std::string& message)
  {
    m_original.assign(n, 0);
    bool any = false;
    for(std::size_t v = 0; v < n; ++v)
    {
      const std::size_t o = original_of(v);
      if(o >= n)
      {
        std::ostringstream msg;
        msg << "vertex_copy_map: vertex " << v << " is given as a copy of vertex " << o << ", but the mesh has " << n
            << " vertices";
        message = msg.str();
        return false;
      }
      m_original[v] = o;
      any = any || o != v;
    }
    for(std::size_t v = 0; v < n; ++v)
      if(m_original[m_original[v]] != m_original[v])
      {
        std::ostringstream msg;
        msg << "vertex_copy_map: vertex " << v << " is given as a copy of vertex " << m_original[v]
            << ", itself a copy of vertex " << m_original[m_original[v]]
            << "; map every copy to a vertex that is no copy";
        message = msg.str();
        return false;
      }
    if(!any)
      m_original.clear();
    return true;
  }

  bool empty() const { return m_original.empty(); }

  /// The points of a region that merge: `point_of[i]` is the point that carries point i (i itself
  /// but for a copy in the region of interest). `vertex_of(i)` is the vertex index of point i,
  /// `point_of_vertex(v)` the point of an ROI vertex v, `is_roi(v)` and `is_control(v)` the status
  /// of vertex v. A copy and its original must both be in the ROI or both out, both control
  /// vertices or neither, wherever they are: a copy left out of the ROI would stay behind.
  template <class VertexOf, class PointOfVertex, class IsRoi, class IsControl>
  Deformation_report merge(std::size_t num_points, const VertexOf& vertex_of, const PointOfVertex& point_of_vertex,
                           const IsRoi& is_roi, const IsControl& is_control)
  {
    for(std::size_t v = 0; v < m_original.size(); ++v)
    {
      const std::size_t o = m_original[v];
      if(o != v && (is_roi(v) != is_roi(o) || is_control(v) != is_control(o)))
      {
        std::ostringstream msg;
        msg << "vertex " << v << " is a copy of vertex " << o << " (vertex_copy_map), but "
            << (is_roi(v) != is_roi(o) ? "only one of them is in the region of interest"
                                       : "only one of them is a control vertex")
            << "; a copy shares its original's position, so give both the same status";
        return Deformation_report::failure(Deformation_status::inconsistent_copies, msg.str(), v);
      }
    }
    m_point_of.resize(num_points);
    m_merged = false;
    m_merged_into.clear();
    for(std::size_t i = 0; i < num_points; ++i)
    {
      m_point_of[i] = std::uint32_t(i);
      if(m_original.empty())
        continue;
      const std::size_t v = vertex_of(i), o = m_original[v];
      if(o == v || !is_roi(v))
        continue; // no copy, or held where it is, as its original is
      m_point_of[i] = std::uint32_t(point_of_vertex(o));
      m_merged = true;
    }
    return Deformation_report::ok();
  }

  /// Whether the last `merge()` moved any point.
  bool merged() const { return m_merged; }
  /// The point that carries point i.
  std::uint32_t point_of(std::size_t i) const { return m_point_of[i]; }

  /// Moves the terms on merged points to the points that carry them, and holds the merged points.
  void apply(Energy_terms& terms, std::vector<char>& is_free) const
  {
    if(!m_merged)
      return;
    for(Weighted_edge& e : terms.edges)
    {
      e.i = m_point_of[e.i];
      e.j = m_point_of[e.j];
      if(e.i == e.j) // an edge between two copies of one point: no term
        e.w = 0;
    }
    for(Soft_constraint& s : terms.soft_constraints)
      for(std::uint32_t& p : s.point)
        p = m_point_of[p];
    for(std::size_t i = 0; i < m_point_of.size(); ++i)
      if(m_point_of[i] != i)
        is_free[i] = 0;
  }

  /// The neighbours of point i through the points that merge: `neighbours(i, f)` calls `f` on the
  /// points next to point i on the mesh; this adds those next to the points merged into i, and maps
  /// every neighbour to the point that carries it.
  template <class Neighbours, class F>
  void for_each_neighbour(std::size_t i, const Neighbours& neighbours, const F& f) const
  {
    auto mapped = [&](std::size_t j) { f(j < m_point_of.size() ? std::size_t(m_point_of[j]) : j); };
    neighbours(i, mapped);
    if(!m_merged)
      return;
    if(m_merged_into.empty())
      index_merged();
    for(std::size_t k = m_merged_offsets[i]; k < m_merged_offsets[i + 1]; ++k)
      neighbours(m_merged_into[k], mapped);
  }

  /// The positions of merged points, copied from the points that carry them.
  template <class Positions>
  void copy_positions(Positions& x) const
  {
    if(!m_merged)
      return;
    for(std::size_t i = 0; i < m_point_of.size(); ++i)
      if(m_point_of[i] != i)
        x[i] = x[m_point_of[i]];
  }

private:
  void index_merged() const
  {
    const std::size_t n = m_point_of.size();
    m_merged_offsets.assign(n + 1, 0);
    for(std::size_t i = 0; i < n; ++i)
      if(m_point_of[i] != i)
        ++m_merged_offsets[m_point_of[i] + 1];
    for(std::size_t i = 0; i < n; ++i)
      m_merged_offsets[i + 1] += m_merged_offsets[i];
    m_merged_into.assign(m_merged_offsets[n], 0);
    std::vector<std::size_t> fill(m_merged_offsets.begin(), m_merged_offsets.end() - 1);
    for(std::size_t i = 0; i < n; ++i)
      if(m_point_of[i] != i)
        m_merged_into[fill[m_point_of[i]]++] = i;
  }

  std::vector<std::size_t> m_original; // by vertex index; empty when no vertex is a copy
  std::vector<std::uint32_t> m_point_of;
  bool m_merged = false;
  // The points merged into each point (built when first asked for, after a merge).
  mutable std::vector<std::size_t> m_merged_offsets, m_merged_into;
};

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_VERTEX_COPIES_H
