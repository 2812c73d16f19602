// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_INTRINSIC_CELLS_H
#define ARAP_INTERNAL_INTRINSIC_CELLS_H

/// \file Energies/internal/Intrinsic_cells.h
/// \brief The cells of a surface energy on an intrinsic triangulation (`Edge_weights::intrinsic_delaunay`):
/// the cell context the energies' cell builders read, with the same members as the mesh's
/// (`Surface_cells.h`), so that every energy runs on both through its one cell builder.

#include <ARAP/Deformation_status.h>
#include <ARAP/Energies/internal/Intrinsic_delaunay.h>
#include <ARAP/Energies/internal/Surface_cells.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace ARAP {
namespace internal {

// The cell context of an intrinsic triangulation `it`: the cell of a vertex is its intrinsic umbrella
// (the triangles of `it` around it, `umbrellas`), whose edges are vertex pairs that may share no mesh
// edge. The weights are the formulas of the mesh's default weights on the intrinsic triangles'
// lengths: a spoke (i, j) takes each side's cotangent clamped at 0, halved (CGAL's Cotangent_weight);
// a rim (s -> e) of a triangle the cotangent at its third vertex (Single_cotangent_weight). A
// triangle of zero area contributes nothing. `vertex_index(v)` is the index of a region's vertex in
// `it`, `dense(k)` the dense index of vertex k of `it` (its maximum for a vertex outside the region).
template <class Region, class VertexIndex, class Dense>
struct Intrinsic_cell_context
{
  const Intrinsic_triangulation& it;
  const Intrinsic_umbrellas& umbrellas;
  const Region& region;
  VertexIndex vertex_index;
  Dense dense;
  double smoothness_scale;

  std::size_t num_cells() const { return region.num_cells; }

  bool is_flat(std::size_t t) const
  {
    const auto& l = it.lengths[t];
    return is_flat_from_lengths(l[0], l[1], l[2]);
  }

  // Calls f(vertices, lengths) for each triangle of the umbrella of vertex v of `it` that has an area.
  template <class F>
  void for_each_triangle(std::size_t v, const F& f) const
  {
    for(std::size_t k = umbrellas.triangle_offsets[v]; k < umbrellas.triangle_offsets[v + 1]; ++k)
      if(!is_flat(umbrellas.triangles_of[k]))
        f(it.triangles[umbrellas.triangles_of[k]], it.lengths[umbrellas.triangles_of[k]]);
  }

  // As the mesh context's: every intrinsic neighbour of the cell's vertex, in the umbrella's order.
  template <class F>
  std::size_t for_each_spoke(std::size_t c, const F& f) const
  {
    const std::size_t v = vertex_index((*region.points)[c]);
    std::vector<std::pair<std::uint32_t, double>> spokes;
    for(std::size_t k = umbrellas.neighbour_offsets[v]; k < umbrellas.neighbour_offsets[v + 1]; ++k)
      spokes.emplace_back(dense(umbrellas.neighbours[k]), 0.0);
    auto add = [&spokes](std::uint32_t j, double w) {
      for(auto& s : spokes)
        if(s.first == j)
        {
          s.second += w;
          return;
        }
    };
    for_each_triangle(v, [&](const auto& tri, const auto& l) {
      const int m = tri[0] == v ? 0 : tri[1] == v ? 1 : 2;
      // l[m] = |v x|, l[m + 1] = |x y|, l[m + 2] = |y v|.
      const double l0 = l[m], l1 = l[(m + 1) % 3], l2 = l[(m + 2) % 3];
      add(dense(tri[(m + 1) % 3]), (std::max)(0.0, cotangent_opposite(l0, l1, l2)) / 2);
      add(dense(tri[(m + 2) % 3]), (std::max)(0.0, cotangent_opposite(l2, l0, l1)) / 2);
    });
    for(const auto& [j, w] : spokes)
      f(j, w);
    return spokes.size();
  }

  // As the mesh context's: every halfedge (s -> t) of every intrinsic triangle around the cell.
  template <class F>
  void for_each_rim(std::size_t c, const F& f) const
  {
    for_each_triangle(vertex_index((*region.points)[c]), [&](const auto& tri, const auto& l) {
      for(int m = 0; m < 3; ++m) // halfedge tri[m] -> tri[m + 1], opposite tri[m + 2]
        f(dense(tri[(m + 1) % 3]), dense(tri[m]), cotangent_opposite(l[m], l[(m + 1) % 3], l[(m + 2) % 3]));
    });
  }

  // Fails as the mesh's check_cell_faces() when every triangle of a cell's umbrella has zero area;
  // else counts the zero-area triangles around the cells, each once.
  Deformation_report check_cells(std::size_t& degenerate) const
  {
    std::vector<std::size_t> flat_triangles;
    for(std::size_t c = 0; c < region.num_cells; ++c)
    {
      const std::size_t v = vertex_index((*region.points)[c]);
      std::size_t faces = 0, flat_faces = 0;
      for(std::size_t k = umbrellas.triangle_offsets[v]; k < umbrellas.triangle_offsets[v + 1]; ++k)
      {
        ++faces;
        if(is_flat(umbrellas.triangles_of[k]))
        {
          ++flat_faces;
          flat_triangles.push_back(umbrellas.triangles_of[k]);
        }
      }
      if(faces > 0 && flat_faces == faces)
        return all_flat_failure(region.user_index((*region.points)[c]));
    }
    std::sort(flat_triangles.begin(), flat_triangles.end());
    degenerate = std::size_t(std::unique(flat_triangles.begin(), flat_triangles.end()) - flat_triangles.begin());
    return Deformation_report::ok();
  }
};

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_INTRINSIC_CELLS_H
