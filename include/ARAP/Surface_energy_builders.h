// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_SURFACE_ENERGY_BUILDERS_H
#define ARAP_SURFACE_ENERGY_BUILDERS_H

/// \file Surface_energy_builders.h
/// \brief Builders: a triangle mesh, its rest positions and an energy tag in, `Energy_terms` out.
/// Every cotangent of the surface energies is computed here and nowhere else.

#include <ARAP/Deformation_status.h>
#include <ARAP/Energy_terms.h>
#include <ARAP/energy_tags.h>
#include <ARAP/internal/Intrinsic_delaunay.h>
#include <ARAP/internal/Polygon_faces.h>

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
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace ARAP {

/// \brief Weight calculator giving every halfedge the weight 1 (the uniform, "umbrella" Laplacian).
///
/// Make it the `Weight_calculator` of a traits class derived from `Surface_deformation_traits` for
/// weights that do not depend on the geometry.
/// \cgalModels CGAL's `SurfaceMeshDeformationWeights`.
struct Uniform_weight
{
  /// \brief The weight of a halfedge.
  /// \tparam TriangleMesh the mesh type.
  /// \tparam VertexPointMap the point map type.
  /// \return 1, whatever the halfedge, the mesh and the point map.
  template <class TriangleMesh, class VertexPointMap>
  double operator()(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor, const TriangleMesh&,
                    const VertexPointMap&) const
  {
    return 1.0;
  }
};

/// \brief Weight calculator reading the weight of each halfedge from a user property map.
///
/// Make it the `Weight_calculator` of a traits class derived from `Surface_deformation_traits`, and
/// pass the object with `CGAL::parameters::weight_calculator(Weight_map_calculator<Map>(map))`, for
/// weights computed elsewhere (e.g. ported from another library).
/// \cgalModels CGAL's `SurfaceMeshDeformationWeights`.
/// \tparam HalfedgeWeightMap a readable property map from halfedge descriptors to a value
/// convertible to `double`.
template <class HalfedgeWeightMap>
struct Weight_map_calculator
{
  HalfedgeWeightMap map; ///< the weights, read per halfedge

  /// \brief A calculator with a default-constructed map.
  Weight_map_calculator() = default;
  /// \brief A calculator reading `m`.
  /// \param m the map of the halfedge weights, copied.
  explicit Weight_map_calculator(HalfedgeWeightMap m) : map(m) {}

  /// \brief The weight of a halfedge.
  /// \tparam TriangleMesh the mesh type.
  /// \tparam VertexPointMap the point map type.
  /// \param h the halfedge; the mesh and the point map are not read.
  /// \return `get(map, h)`, converted to `double`.
  template <class TriangleMesh, class VertexPointMap>
  double operator()(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h, const TriangleMesh&,
                    const VertexPointMap&) const
  {
    return static_cast<double>(get(map, h));
  }
};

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

// The cells of each energy, one overload per tag: a tag without one does not compile. Each appends
// the terms of cell c (and its smoothness neighbours) to `terms`; the caller closes the cell.

// Spokes: every halfedge h = (j -> i) at vertex i gives the edge (i, j) with weight w(h). Returns the
// number of edges at i.
template <class Context>
std::size_t add_surface_cell(Spokes_tag, const Context& cell, std::size_t c, Energy_terms& terms)
{
  if(cell.cell_has_polygon(c))
  {
    std::vector<std::pair<std::uint32_t, double>> spokes;
    cell.polygon_spokes(c, spokes);
    for(const auto& [j, w] : spokes)
      terms.edges.push_back(Weighted_edge{std::uint32_t(c), j, w});
    return spokes.size();
  }
  std::size_t degree = 0;
  for(auto h : CGAL::halfedges_around_target((*cell.region.points)[c], cell.tm))
  {
    terms.edges.push_back(Weighted_edge{std::uint32_t(c), cell.region.local(source(h, cell.tm)), cell.weight_of(h)});
    ++degree;
  }
  return degree;
}

// Spokes and rims: every halfedge g = (s -> t) of every triangle around i gives the edge (t, s) with
// weight w(g).
template <class Context>
void add_surface_cell(Spokes_and_rims_tag, const Context& cell, std::size_t c, Energy_terms& terms)
{
  if(cell.cell_has_polygon(c))
  {
    // Every halfedge (s -> t) of every triangle the energy sees around c, weighted by the cotangent
    // at its third vertex (CGAL's single cotangent weight) times the triangle's share.
    const std::vector<Eigen::Vector3d>& p = *cell.region.rest;
    cell.for_each_cell_triangle(c, [&](std::uint32_t a, std::uint32_t b, std::uint32_t d, double share) {
      const std::uint32_t t[3] = {a, b, d};
      for(int k = 0; k < 3; ++k)
      {
        const std::uint32_t s = t[k], e = t[(k + 1) % 3], o = t[(k + 2) % 3];
        terms.edges.push_back(Weighted_edge{e, s, share * cotangent_at(p[e], p[o], p[s])});
      }
    });
    return;
  }
  for(auto h : CGAL::halfedges_around_target((*cell.region.points)[c], cell.tm))
  {
    if(CGAL::is_border(h, cell.tm) || (cell.has_degenerate && cell.is_flat_side(h)))
      continue;
    for(auto g : CGAL::halfedges_around_face(h, cell.tm))
      terms.edges.push_back(
        Weighted_edge{cell.region.local(target(g, cell.tm)), cell.region.local(source(g, cell.tm)), cell.weight_of(g)});
  }
}

// SR-ARAP: spokes, and as CGAL's SRE_ARAP every cell j adjacent to i is a smoothness neighbour of
// weight alpha * area / (number of edges at i).
template <class Context>
void add_surface_cell(SR_ARAP_tag, const Context& cell, std::size_t c, Energy_terms& terms)
{
  const std::size_t first = terms.edges.size();
  const std::size_t degree = add_surface_cell(Spokes_tag(), cell, c, terms);
  if(cell.cell_has_polygon(c))
  {
    // The smoothness neighbours are the spokes' cells, the diagonals of polygons included.
    for(std::size_t k = first; k < terms.edges.size(); ++k)
      if(terms.edges[k].j < cell.region.num_cells)
        terms.neighbors.push_back(Cell_neighbor{terms.edges[k].j, cell.smoothness_scale / double(degree)});
    terms.neighbor_offsets.push_back(terms.neighbors.size());
    return;
  }
  for(auto h : CGAL::halfedges_around_target((*cell.region.points)[c], cell.tm))
  {
    const std::uint32_t j = cell.region.local(source(h, cell.tm));
    if(j < cell.region.num_cells)
      terms.neighbors.push_back(Cell_neighbor{j, cell.smoothness_scale / double(degree)});
  }
  terms.neighbor_offsets.push_back(terms.neighbors.size());
}

// How many terms a halfedge around a cell's vertex gives, to reserve the arrays exactly.
template <class Tag, class TriangleMesh>
std::size_t terms_of_halfedge(Tag, typename boost::graph_traits<TriangleMesh>::halfedge_descriptor, const TriangleMesh&)
{
  return 1;
}
template <class TriangleMesh>
std::size_t terms_of_halfedge(Spokes_and_rims_tag, typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                              const TriangleMesh& tm)
{
  return CGAL::is_border(h, tm) ? 0 : 3;
}

// The terms of a surface energy on an intrinsic triangulation (`Edge_weights::intrinsic_delaunay`):
// the cell of a vertex is its intrinsic umbrella, the triangles of `it` around it, and its edges are
// vertex pairs that may share no mesh edge. The same formulas as the mesh's default weights, on the
// intrinsic triangles' lengths: spokes and SR-ARAP weigh the edge (i, j) by each side's cotangent
// clamped at 0, halved (CGAL's Cotangent_weight); spokes and rims take every halfedge (s -> e) of
// every triangle around i with the cotangent at its third vertex (Single_cotangent_weight). A
// triangle of zero area contributes no energy. `vertex_index(v)` is the index of a region's vertex
// in `it`, `dense(k)` the dense index of vertex k of `it` (its maximum for a vertex outside the region).
template <class EnergyTag, class Region, class VertexIndex, class Dense>
Deformation_report build_intrinsic_surface_energy(const Intrinsic_triangulation& it, const Intrinsic_umbrellas& u,
                                                  const Region& region, const VertexIndex& vertex_index,
                                                  const Dense& dense, double alpha, double area, Energy_terms& terms,
                                                  std::size_t* degenerate_faces)
{
  static_assert(EnergyTag::family == Energy_family::surface, "a surface energy tag");
  auto flat = [&it](std::size_t t) {
    const auto& l = it.lengths[t];
    return is_flat_from_lengths(l[0], l[1], l[2]);
  };
  std::vector<std::size_t> flat_triangles;
  for(std::size_t c = 0; c < region.num_cells; ++c)
  {
    const std::size_t v = vertex_index((*region.points)[c]);
    std::size_t faces = 0, flat_faces = 0;
    for(std::size_t k = u.triangle_offsets[v]; k < u.triangle_offsets[v + 1]; ++k)
    {
      ++faces;
      if(flat(u.triangles_of[k]))
      {
        ++flat_faces;
        flat_triangles.push_back(u.triangles_of[k]);
      }
    }
    if(faces > 0 && flat_faces == faces)
      return all_flat_failure(region.user_index((*region.points)[c]));
  }
  std::sort(flat_triangles.begin(), flat_triangles.end());
  if(degenerate_faces)
    *degenerate_faces = std::size_t(std::unique(flat_triangles.begin(), flat_triangles.end()) - flat_triangles.begin());

  terms = Energy_terms();
  terms.num_points = region.points->size();
  if(EnergyTag::smooth_rotations)
    terms.neighbor_offsets.push_back(0);
  std::vector<std::pair<std::uint32_t, double>> spokes;
  for(std::size_t c = 0; c < region.num_cells; ++c)
  {
    const std::size_t v = vertex_index((*region.points)[c]);
    // Calls f(vertices, lengths) for each triangle of v's umbrella that has an area.
    auto for_each_triangle = [&](const auto& f) {
      for(std::size_t k = u.triangle_offsets[v]; k < u.triangle_offsets[v + 1]; ++k)
        if(!flat(u.triangles_of[k]))
          f(it.triangles[u.triangles_of[k]], it.lengths[u.triangles_of[k]]);
    };
    if constexpr(std::is_same<EnergyTag, Spokes_and_rims_tag>::value)
    {
      for_each_triangle([&](const auto& tri, const auto& l) {
        for(int m = 0; m < 3; ++m) // halfedge tri[m] -> tri[m + 1], opposite tri[m + 2]
          terms.edges.push_back(Weighted_edge{dense(tri[(m + 1) % 3]), dense(tri[m]),
                                              cotangent_opposite(l[m], l[(m + 1) % 3], l[(m + 2) % 3])});
      });
      terms.close_cell();
      continue;
    }
    spokes.clear();
    for(std::size_t k = u.neighbour_offsets[v]; k < u.neighbour_offsets[v + 1]; ++k)
      spokes.emplace_back(dense(u.neighbours[k]), 0.0);
    auto add = [&spokes](std::uint32_t j, double w) {
      for(auto& s : spokes)
        if(s.first == j)
        {
          s.second += w;
          return;
        }
    };
    for_each_triangle([&](const auto& tri, const auto& l) {
      const int m = tri[0] == v ? 0 : tri[1] == v ? 1 : 2;
      // l[m] = |v x|, l[m + 1] = |x y|, l[m + 2] = |y v|.
      const double l0 = l[m], l1 = l[(m + 1) % 3], l2 = l[(m + 2) % 3];
      add(dense(tri[(m + 1) % 3]), (std::max)(0.0, cotangent_opposite(l0, l1, l2)) / 2);
      add(dense(tri[(m + 2) % 3]), (std::max)(0.0, cotangent_opposite(l2, l0, l1)) / 2);
    });
    for(const auto& [j, w] : spokes)
      terms.edges.push_back(Weighted_edge{std::uint32_t(c), j, w});
    if(EnergyTag::smooth_rotations)
    {
      for(const auto& s : spokes)
        if(s.first < region.num_cells)
          terms.neighbors.push_back(Cell_neighbor{s.first, alpha * area / double(spokes.size())});
      terms.neighbor_offsets.push_back(terms.neighbors.size());
    }
    terms.close_cell();
  }
  return Deformation_report::ok();
}

} // namespace internal

/// \brief Total area of a triangle mesh, as CGAL's SRE_ARAP scales its smoothness term.
///
/// `Surface_deformation_3` computes it once, at construction, for `SR_ARAP_tag`: it is the `area`
/// argument of `build_surface_energy()`.
/// \tparam TriangleMesh a model of CGAL's `FaceListGraph`.
/// \tparam VertexPointMap a readable property map from vertices to points with `p[0]`, `p[1]`, `p[2]`
/// convertible by `CGAL::to_double`.
/// \param tm the mesh; a face with more than three vertices counts as the energies see it, the mean
/// area of its fan triangulations (exactly its area if it is planar and convex).
/// \param vpm the positions of the vertices of `tm`.
/// \return the sum of the areas of the faces, in double precision; 0 for a mesh without faces.
template <class TriangleMesh, class VertexPointMap>
double surface_area(const TriangleMesh& tm, const VertexPointMap& vpm)
{
  typedef CGAL::Simple_cartesian<double>::Point_3 P;
  double area = 0;
  for(auto f : faces(tm))
  {
    const auto h = halfedge(f, tm);
    auto pt = [&](auto v) {
      const auto& p = get(vpm, v);
      return P(CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2]));
    };
    if(next(next(next(h, tm), tm), tm) == h)
    {
      area += std::sqrt(CGAL::squared_area(pt(source(h, tm)), pt(target(h, tm)), pt(target(next(h, tm), tm))));
      continue;
    }
    std::vector<Eigen::Vector3d> polygon;
    for(auto v : CGAL::vertices_around_face(h, tm))
    {
      const P q = pt(v);
      polygon.emplace_back(q.x(), q.y(), q.z());
    }
    area += internal::fan_area(polygon);
  }
  return area;
}

/// \brief Builds the terms of a surface energy over `region`. Fails on a non-triangle face around a
/// cell, or a cell whose every triangle has zero area.
///
/// `Surface_deformation_3::preprocess()` calls it; it is the reference for a new surface energy
/// (@ref ARAPEnergyBuilder). Cell c is the vertex `(*region.points)[c]`, i.e. dense point c, for c
/// below `region.num_cells`:
///
/// - spokes: cell of vertex i, every halfedge h = (j -> i): edge (i, j), weight w(h);
/// - spokes and rims: cell of vertex i, every halfedge g = (s -> t) of every triangle around i:
///   edge (t, s), weight w(g);
/// - SR-ARAP: spokes, plus the smoothness neighbours of CGAL's SRE_ARAP: every cell j adjacent to i,
///   weight `alpha * area / (number of edges at i)`.
///
/// The weights w are those of `weight`, called with a point map of the rest positions: `region.rest`
/// for the region's points, `vpm` for any other vertex.
///
/// A triangle of zero area at the rest positions (twice its area at most 1e-12 times the square of
/// its longest edge), whose cotangents are undefined, contributes no energy: spokes and rims skip its
/// terms; with the default weights of spokes and SR-ARAP (`CGAL::Weights::Cotangent_weight`) an edge
/// of it takes the share of its other triangle only; other weight calculators are called as they are.
/// Its vertices get their positions from their other triangles.
///
/// A face with n > 3 vertices is never changed: the energy sees it as the mean of its n fan
/// triangulations (from each of its vertices, each with weight 1/n), so that no choice of diagonal
/// matters, and a cell around it has spokes to every vertex of the face. On such a cell the weights
/// are CGAL's cotangent formulas applied to those triangles (clamped and halved per side for spokes and
/// SR-ARAP, as `CGAL::Weights::Cotangent_weight`; the single cotangent for spokes and rims), which needs
/// the default weight calculator; another one fails on a polygon face. Cells whose faces are all
/// triangles are built as before, bit for bit.
/// \tparam EnergyTag `Spokes_tag`, `Spokes_and_rims_tag` or `SR_ARAP_tag`; a tag without a cell builder
/// (`internal::add_surface_cell`) does not compile.
/// \tparam TriangleMesh a model of CGAL's `FaceGraph`.
/// \tparam Region a type with the members `points` (a pointer to the `std::vector` of the vertices of
/// the dense points), `num_cells` (the first `num_cells` points are the cells), `rest` (a pointer to a
/// `std::vector<Eigen::Vector3d>` of their rest positions), `local` (a function from a vertex to its
/// dense index as `std::uint32_t`, its maximum for a vertex that is not a point) and `user_index` (a
/// function from a vertex to the index that messages show), as `Surface_deformation_3` makes it.
/// \tparam VertexPointMap a readable property map from vertices to points with `p[0]`, `p[1]`, `p[2]`
/// convertible by `CGAL::to_double`.
/// \tparam WeightCalculator a model of CGAL's `SurfaceMeshDeformationWeights`.
/// \param tm the mesh.
/// \param region the dense points and the cells.
/// \param vpm the mesh's positions, which `weight` sees as the rest positions of the vertices that are
/// not points of `region`.
/// \param weight the halfedge weights.
/// \param alpha the weight of the smoothness term (`SR_ARAP_tag` only; ignored otherwise).
/// \param area the area that scales the smoothness term, `surface_area()` of the mesh (`SR_ARAP_tag`
/// only; ignored otherwise).
/// \param terms receives the energy, replacing its content; unchanged on failure.
/// \param degenerate_faces if not null, receives the number of zero-area triangles around the cells.
/// \return success, or the failure: `Deformation_status::non_triangle_face` if a face around a cell is
/// not a triangle and `weight` is not the default, `Deformation_status::degenerate_element` if every triangle around a cell's vertex
/// has zero area, with a message naming the vertex by `region.user_index`.
/// \pre every neighbour of a cell's vertex is a point of `region`.
template <class EnergyTag, class TriangleMesh, class Region, class VertexPointMap, class WeightCalculator>
Deformation_report build_surface_energy(const TriangleMesh& tm, const Region& region, const VertexPointMap& vpm,
                                        const WeightCalculator& weight, double alpha, double area, Energy_terms& terms,
                                        std::size_t* degenerate_faces = nullptr)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  static_assert(EnergyTag::family == Energy_family::surface, "build_surface_energy() takes a surface energy tag");
  std::size_t degenerate = 0;
  bool has_polygons = false;
  if(Deformation_report r = internal::check_cell_faces(
       tm, region, internal::weighs_polygons<TriangleMesh, WeightCalculator>(), degenerate, has_polygons);
     !r)
    return r;
  if(degenerate_faces)
    *degenerate_faces = degenerate;

  typedef internal::Rest_point_map<TriangleMesh, VertexPointMap, decltype(region.local)> Rest_map;
  const internal::Surface_cell_context<TriangleMesh, Region, Rest_map, WeightCalculator> cell{
    tm, region, Rest_map{region.rest, vpm, region.local}, weight, alpha * area, degenerate > 0, has_polygons};
  terms = Energy_terms();
  terms.num_points = region.points->size();
  if(EnergyTag::smooth_rotations)
    terms.neighbor_offsets.push_back(0);
  // The exact sizes first: grown by doubling, the largest arrays of the preprocessing would be copied
  // into fresh memory several times, and a page's first touch is most of their cost.
  {
    std::size_t edges = 0;
    for(std::size_t c = 0; c < region.num_cells; ++c)
      for(halfedge_descriptor h : CGAL::halfedges_around_target((*region.points)[c], tm))
        edges += internal::terms_of_halfedge(EnergyTag(), h, tm);
    terms.edges.reserve(edges);
    terms.cell_offsets.reserve(region.num_cells + 1);
    if(EnergyTag::smooth_rotations)
    {
      terms.neighbors.reserve(edges);
      terms.neighbor_offsets.reserve(region.num_cells + 1);
    }
  }

  for(std::size_t c = 0; c < region.num_cells; ++c)
  {
    internal::add_surface_cell(EnergyTag(), cell, c, terms);
    terms.close_cell();
  }
  return Deformation_report::ok();
}

} // namespace ARAP

#endif // ARAP_SURFACE_ENERGY_BUILDERS_H
