// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_PENDING_RESETS_H
#define ARAP_INTERNAL_PENDING_RESETS_H

#include <Eigen/Core>

#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace ARAP {
namespace internal {

// The vertices that left the region of interest and the rest positions they go back to. The fronts
// write them to the mesh only once a preprocess() of the new region succeeds, so that a failing one
// leaves the mesh as it was; until then a vertex's rest position is read from here.
template <class VertexDescriptor>
class Pending_resets
{
public:
  // `index`: the vertex's dense index, below `num_vertices`.
  void defer(std::size_t index, std::size_t num_vertices, VertexDescriptor vd, const Eigen::Vector3d& rest)
  {
    if(m_index.size() != num_vertices)
      m_index.assign(num_vertices, none);
    std::size_t& k = m_index[index];
    if(k == none)
    {
      k = m_pending.size();
      m_pending.emplace_back(vd, rest);
    }
    else
      m_pending[k].second = rest;
  }

  // The pending rest position of the vertex, or `current` if it has none.
  Eigen::Vector3d rest_or(std::size_t index, const Eigen::Vector3d& current) const
  {
    const std::size_t k = index < m_index.size() ? m_index[index] : none;
    return k == none ? current : m_pending[k].second;
  }

  // Calls `write(vd, rest)` for every pending vertex, then forgets them; `index_of(vd)` is the dense index.
  template <class Write, class Index>
  void apply(const Write& write, const Index& index_of)
  {
    for(const auto& p : m_pending)
    {
      write(p.first, p.second);
      m_index[index_of(p.first)] = none;
    }
    m_pending.clear();
  }

private:
  static constexpr std::size_t none = (std::numeric_limits<std::size_t>::max)();
  std::vector<std::pair<VertexDescriptor, Eigen::Vector3d>> m_pending;
  std::vector<std::size_t> m_index; // per vertex: its entry in m_pending, or none
};

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_PENDING_RESETS_H
