// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_REGION_GROWTH_H
#define ARAP_INTERNAL_REGION_GROWTH_H

// The region of solution grown from the region of interest, and the rotations carried over from the
// previous region: the mesh-independent steps of Deformation_front's region rebuild.

#include <cstddef>
#include <limits>
#include <vector>

namespace ARAP {
namespace internal {

constexpr std::size_t no_region_id = (std::numeric_limits<std::size_t>::max)();

// Grows the region of solution from the ROI. `ros` becomes the ROI (ids 0..|roi|-1, in insertion
// order) then the ring around it; with `outer_ring`, `outside` gets the ring around that, whose
// positions vertex cells read. Ids follow the order of discovery; `ros_id` (one entry per mesh
// vertex, by `index`) gets them, `no_region_id` elsewhere. `for_each_neighbour(v, f)` calls
// `f(index, u)` for every neighbour u of v, in a fixed order.
template <class Vertex, class Index, class Neighbours>
void grow_region(const std::vector<Vertex>& roi, std::size_t num_vertices, bool outer_ring, const Index& index,
                 const Neighbours& for_each_neighbour, std::vector<Vertex>& ros, std::vector<Vertex>& outside,
                 std::vector<std::size_t>& ros_id)
{
  ros.assign(roi.begin(), roi.end());
  ros_id.assign(num_vertices, no_region_id);
  for(std::size_t i = 0; i < roi.size(); ++i)
    ros_id[index(roi[i])] = i;
  auto ring = [&](const Vertex& v, std::vector<Vertex>& out, std::size_t first_id) {
    for_each_neighbour(v, [&](std::size_t u, const Vertex& uv) {
      if(ros_id[u] == no_region_id)
      {
        ros_id[u] = first_id + out.size();
        out.push_back(uv);
      }
    });
  };
  for(std::size_t i = 0; i < roi.size(); ++i)
    ring(roi[i], ros, 0);
  outside.clear();
  if(outer_ring)
    for(std::size_t i = roi.size(); i < ros.size(); ++i)
      ring(ros[i], outside, ros.size());
}

// The rotations of the new region's cells: a cell whose key was in the old region keeps its
// rotation, a new one starts at identity. Keys are below `key_space`.
template <class Rotations>
Rotations carry_over_rotations(const std::vector<std::size_t>& old_keys, const Rotations& old_rotations,
                               const std::vector<std::size_t>& keys, std::size_t key_space)
{
  std::vector<std::size_t> old_cell(key_space, no_region_id);
  for(std::size_t c = 0; c < old_keys.size() && c < old_rotations.size(); ++c)
    old_cell[old_keys[c]] = c;
  Rotations rotations(keys.size(), Rotations::value_type::Identity());
  for(std::size_t c = 0; c < keys.size(); ++c)
    if(old_cell[keys[c]] != no_region_id)
      rotations[c] = old_rotations[old_cell[keys[c]]];
  return rotations;
}

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_REGION_GROWTH_H
