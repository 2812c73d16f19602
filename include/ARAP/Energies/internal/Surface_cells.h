// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_SURFACE_CELLS_H
#define ARAP_INTERNAL_SURFACE_CELLS_H

/// \file Energies/internal/Surface_cells.h
/// \brief The cells of a surface energy on the mesh's own faces: the region's dense points, the
/// zero-area and polygon faces around the cells, and the cell context the energies' cell builders
/// read (spokes and rims of a cell, with the weight calculator's weights).

#include <ARAP/Deformation_status.h>
#include <ARAP/Energies/internal/Polygon_faces.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Weights/cotangent_weights.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <type_traits>
#include <utility>
#include <vector>

namespace ARAP {
namespace internal {

/// Readable point map handing weight calculators the rest positions: the stored rest position of the
/// vertices the deformation knows, the mesh's own position (never moved by it) for the others.
template <class TriangleMesh, class VertexPointMap, class LocalIndex>
struct Rest_point_map
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor key_type;
  typedef CGAL::Simple_cartesian<double>::Point_3 value_type;
  typedef value_type reference;
  typedef boost::readable_property_map_tag category;

  const std::vector<Eigen::Vector3d>* rest;
  VertexPointMap vpm;
  LocalIndex local;

  friend value_type get(const Rest_point_map& m, key_type v)
  {
    const std::uint32_t i = m.local(v);
    if(i != std::numeric_limits<std::uint32_t>::max())
    {
      const Eigen::Vector3d& p = (*m.rest)[i];
      return value_type(p.x(), p.y(), p.z());
    }
    const auto& p = get(m.vpm, v);
    return value_type(CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2]));
  }
};

/// What a surface builder needs besides the mesh: the dense points, of which the first `num_cells`
/// are the rotation cells, their rest positions, the dense index of a vertex (max for an unknown one),
/// and the user-facing index of a vertex for messages.
template <class TriangleMesh, class LocalIndex, class UserIndex>
struct Surface_region
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  const std::vector<vertex_descriptor>* points;
  std::size_t num_cells;
  const std::vector<Eigen::Vector3d>* rest;
  LocalIndex local;
  UserIndex user_index;
};

// Whether the triangle of halfedge h has zero area at the rest positions: twice its area at most
// 1e-12 times the square of its longest edge, so that the test does not depend on the model's scale.
template <class TriangleMesh, class Region>
bool is_degenerate_triangle(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h, const TriangleMesh& tm,
                            const Region& region)
{
  const std::uint32_t a = region.local(source(h, tm)), b = region.local(target(h, tm)),
                      d = region.local(target(next(h, tm), tm));
  const Eigen::Vector3d& pa = (*region.rest)[a];
  const Eigen::Vector3d e1 = (*region.rest)[b] - pa, e2 = (*region.rest)[d] - pa;
  const double longest = (std::max)({e1.squaredNorm(), e2.squaredNorm(), (e2 - e1).squaredNorm()});
  return !(e1.cross(e2).norm() > 1e-12 * longest);
}

// The failure of a cell whose every triangle has zero area, naming its vertex by `user_index`.
template <class UserIndex>
Deformation_report all_flat_failure(const UserIndex& user_index)
{
  std::ostringstream msg;
  msg << "every triangle around vertex " << user_index
      << " has zero area, so nothing determines its cell's rotation; remove degenerate faces first "
         "(CGAL::Polygon_mesh_processing::remove_degenerate_faces)";
  return Deformation_report::failure(Deformation_status::degenerate_element, msg.str());
}

// The faces around the cells: triangles, or polygons if `polygons` (the weights can be computed on
// them), and not all of a cell's triangles of zero area. Counts the zero-area triangles (each once),
// which contribute no energy, and says whether there is a polygon.
template <class TriangleMesh, class Region>
Deformation_report check_cell_faces(const TriangleMesh& tm, const Region& region, bool polygons,
                                    std::size_t& degenerate, bool& has_polygons)
{
  has_polygons = false;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  std::vector<std::array<std::uint32_t, 3>> flat;
  for(std::size_t c = 0; c < region.num_cells; ++c)
  {
    std::size_t faces = 0, flat_faces = 0;
    for(halfedge_descriptor h : CGAL::halfedges_around_target((*region.points)[c], tm))
    {
      if(CGAL::is_border(h, tm))
        continue;
      if(next(next(next(h, tm), tm), tm) != h)
      {
        if(polygons)
        {
          has_polygons = true;
          ++faces;
          continue;
        }
        std::ostringstream msg;
        msg << "a face around vertex " << region.user_index(target(h, tm))
            << " is not a triangle, and the weight calculator weighs triangle faces only (the default weights "
               "weigh polygon faces); triangulate the mesh first (CGAL::Polygon_mesh_processing::triangulate_faces)";
        return Deformation_report::failure(Deformation_status::non_triangle_face, msg.str());
      }
      ++faces;
      if(is_degenerate_triangle(h, tm, region))
      {
        ++flat_faces;
        std::array<std::uint32_t, 3> t{region.local(source(h, tm)), region.local(target(h, tm)),
                                       region.local(target(next(h, tm), tm))};
        std::sort(t.begin(), t.end());
        flat.push_back(t);
      }
    }
    if(faces > 0 && flat_faces == faces)
      return all_flat_failure(region.user_index((*region.points)[c]));
  }
  std::sort(flat.begin(), flat.end());
  degenerate = std::size_t(std::unique(flat.begin(), flat.end()) - flat.begin());
  return Deformation_report::ok();
}

// CGAL's cotangent weight of h (each side's cotangent clamped at 0, halved), with no share from a side
// whose triangle has zero area: the weight of an edge of a degenerate triangle for the default
// weights of spokes and SR-ARAP.
template <class TriangleMesh, class Region, class RestMap>
double cotangent_weight_without_flat_sides(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                                           const TriangleMesh& tm, const Region& region, const RestMap& rest)
{
  typedef CGAL::Simple_cartesian<double> K;
  double w = 0;
  for(auto g : {h, opposite(h, tm)})
  {
    if(CGAL::is_border(g, tm) || is_degenerate_triangle(g, tm, region))
      continue;
    const double cot = CGAL::Weights::internal::cotangent_3(K(), get(rest, target(g, tm)),
                                                            get(rest, target(next(g, tm), tm)), get(rest, source(g, tm)));
    w += (std::max)(0.0, cot) / 2;
  }
  return w;
}

// What the cell builders below read: the mesh, the region, the rest positions as a point map for the
// weight calculator, and the smoothness scale alpha * area.
template <class TriangleMesh, class Region, class RestMap, class WeightCalculator>
struct Surface_cell_context
{
  const TriangleMesh& tm;
  const Region& region;
  RestMap rest_map;
  const WeightCalculator& weight;
  double smoothness_scale;
  bool has_degenerate; // a zero-area triangle around a cell: its sides take no share of the weights
  bool has_polygons;   // a face around a cell has more than three vertices

  double weight_of(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h) const
  {
    if constexpr(std::is_same<WeightCalculator, CGAL::Weights::Cotangent_weight<TriangleMesh>>::value)
      if(has_degenerate && (is_flat_side(h) || is_flat_side(opposite(h, tm))))
        return cotangent_weight_without_flat_sides(h, tm, region, rest_map);
    // CGAL's SurfaceMeshDeformationWeights takes the mesh by non-const reference and calls the
    // calculator as non-const (CGAL's own examples declare theirs so); neither is changed here, and
    // both are the caller's mutable objects when a front builds.
    return static_cast<double>(
      const_cast<WeightCalculator&>(weight)(h, const_cast<TriangleMesh&>(tm), rest_map));
  }

  bool is_flat_side(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor g) const
  {
    return !CGAL::is_border(g, tm) && is_degenerate_triangle(g, tm, region);
  }

  // Whether a face around the vertex of cell c has more than three vertices.
  bool cell_has_polygon(std::size_t c) const
  {
    if(!has_polygons)
      return false;
    for(auto h : CGAL::halfedges_around_target((*region.points)[c], tm))
      if(!CGAL::is_border(h, tm) && next(next(next(h, tm), tm), tm) != h)
        return true;
    return false;
  }

  // The dense indices of the vertices of the face of h, from target(h) on, in the face's orientation.
  void face_points(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                   std::vector<std::uint32_t>& ids) const
  {
    ids.clear();
    auto g = h;
    do
    {
      ids.push_back(region.local(target(g, tm)));
      g = next(g, tm);
    } while(g != h);
  }

  // Calls f(a, b, c, share) with dense indices for each triangle the energy sees in the faces around
  // the vertex of cell c that contains it (a triangle face itself, share 1; a polygon's fan
  // triangles), in the faces' orientation, skipping zero-area ones.
  template <class F>
  void for_each_cell_triangle(std::size_t c, const F& f) const
  {
    std::vector<std::uint32_t> ids;
    const std::vector<Eigen::Vector3d>& p = *region.rest;
    for(auto h : CGAL::halfedges_around_target((*region.points)[c], tm))
    {
      if(CGAL::is_border(h, tm))
        continue;
      face_points(h, ids); // ids[0] is the cell's point
      for_each_fan_triangle(ids.size(), [&](std::size_t a, std::size_t b, std::size_t d, double share) {
        if((a == 0 || b == 0 || d == 0) && !is_flat_triangle(p[ids[a]], p[ids[b]], p[ids[d]]))
          f(ids[a], ids[b], ids[d], share);
      });
    }
  }

  // Calls f(j, w) for each spoke (c, j) of cell c with its weight, in the mesh's order around the
  // cell's vertex (on a cell with a polygon face, as polygon_spokes() orders them); returns their number.
  template <class F>
  std::size_t for_each_spoke(std::size_t c, const F& f) const
  {
    if(cell_has_polygon(c))
    {
      std::vector<std::pair<std::uint32_t, double>> spokes;
      polygon_spokes(c, spokes);
      for(const auto& [j, w] : spokes)
        f(j, w);
      return spokes.size();
    }
    std::size_t degree = 0;
    for(auto h : CGAL::halfedges_around_target((*region.points)[c], tm))
    {
      f(region.local(source(h, tm)), weight_of(h));
      ++degree;
    }
    return degree;
  }

  // Calls f(t, s, w) for every halfedge (s -> t) of every triangle the energy sees around cell c,
  // weighted by the weight calculator (by the cotangent at its third vertex times the triangle's share
  // on a cell with a polygon face: CGAL's single cotangent weight); zero-area triangles are skipped.
  template <class F>
  void for_each_rim(std::size_t c, const F& f) const
  {
    if(cell_has_polygon(c))
    {
      const std::vector<Eigen::Vector3d>& p = *region.rest;
      for_each_cell_triangle(c, [&](std::uint32_t a, std::uint32_t b, std::uint32_t d, double share) {
        const std::uint32_t t[3] = {a, b, d};
        for(int k = 0; k < 3; ++k)
        {
          const std::uint32_t s = t[k], e = t[(k + 1) % 3], o = t[(k + 2) % 3];
          f(e, s, share * cotangent_at(p[e], p[o], p[s]));
        }
      });
      return;
    }
    for(auto h : CGAL::halfedges_around_target((*region.points)[c], tm))
    {
      if(CGAL::is_border(h, tm) || (has_degenerate && is_flat_side(h)))
        continue;
      for(auto g : CGAL::halfedges_around_face(h, tm))
        f(region.local(target(g, tm)), region.local(source(g, tm)), weight_of(g));
    }
  }

  // The number of the region's cells; the others points are fixed.
  std::size_t num_cells() const { return region.num_cells; }

  // The spokes of cell c on faces of any degree: each edge (c, j) of the triangles the energy sees
  // around c, weighted as CGAL's cotangent weight (each side's cotangent clamped at 0, halved) times
  // the triangle's share, summed over the triangles; in order of first appearance.
  void polygon_spokes(std::size_t c, std::vector<std::pair<std::uint32_t, double>>& spokes) const
  {
    spokes.clear();
    const std::vector<Eigen::Vector3d>& p = *region.rest;
    auto add = [&spokes](std::uint32_t j, double w) {
      for(auto& s : spokes)
        if(s.first == j)
        {
          s.second += w;
          return;
        }
      spokes.emplace_back(j, w);
    };
    for(auto h : CGAL::halfedges_around_target((*region.points)[c], tm))
      add(region.local(source(h, tm)), 0.0); // every mesh neighbour is a spoke, as for triangles
    for_each_cell_triangle(c, [&](std::uint32_t a, std::uint32_t b, std::uint32_t d, double share) {
      const std::uint32_t t[3] = {a, b, d};
      for(int k = 0; k < 3; ++k)
        if(t[k] == c)
        {
          const std::uint32_t x = t[(k + 1) % 3], y = t[(k + 2) % 3];
          add(x, share * (std::max)(0.0, cotangent_at(p[c], p[y], p[x])) / 2);
          add(y, share * (std::max)(0.0, cotangent_at(p[c], p[x], p[y])) / 2);
        }
    });
  }
};

// Whether a weight calculator's weights can be computed on polygon faces: the defaults, CGAL's
// cotangent weights, whose formula the polygon path applies to the triangles the energy sees.
template <class TriangleMesh, class WeightCalculator>
constexpr bool weighs_polygons()
{
  return std::is_same<WeightCalculator, CGAL::Weights::Cotangent_weight<TriangleMesh>>::value ||
         std::is_same<WeightCalculator, CGAL::Weights::Single_cotangent_weight<TriangleMesh>>::value;
}

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_SURFACE_CELLS_H
