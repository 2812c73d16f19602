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

#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Weights/cotangent_weights.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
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

template <class TriangleMesh, class Region>
Deformation_report check_cell_faces(const TriangleMesh& tm, const Region& region)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  for(std::size_t c = 0; c < region.num_cells; ++c)
  {
    for(halfedge_descriptor h : CGAL::halfedges_around_target((*region.points)[c], tm))
    {
      if(CGAL::is_border(h, tm))
        continue;
      if(next(next(next(h, tm), tm), tm) != h)
      {
        std::ostringstream msg;
        msg << "a face around vertex " << region.user_index(target(h, tm))
            << " is not a triangle; triangulate the mesh first (CGAL::Polygon_mesh_processing::triangulate_faces)";
        return Deformation_report::failure(Deformation_status::non_triangle_face, msg.str());
      }
      const std::uint32_t a = region.local(source(h, tm)), b = region.local(target(h, tm)),
                          d = region.local(target(next(h, tm), tm));
      const Eigen::Vector3d& pa = (*region.rest)[a];
      const Eigen::Vector3d e1 = (*region.rest)[b] - pa, e2 = (*region.rest)[d] - pa;
      const double longest = (std::max)({e1.squaredNorm(), e2.squaredNorm(), (e2 - e1).squaredNorm()});
      // Relative to the longest edge, so that the test does not depend on the scale of the model.
      if(!(e1.cross(e2).norm() > 1e-12 * longest))
      {
        std::ostringstream msg;
        msg << "the triangle (" << region.user_index(source(h, tm)) << ", " << region.user_index(target(h, tm)) << ", "
            << region.user_index(target(next(h, tm), tm))
            << ") has zero area, so its cotangent weights are undefined; remove degenerate faces first "
               "(CGAL::Polygon_mesh_processing::remove_degenerate_faces) or use uniform weights";
        return Deformation_report::failure(Deformation_status::degenerate_element, msg.str());
      }
    }
  }
  return Deformation_report::ok();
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

  double weight_of(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h) const
  {
    // CGAL's SurfaceMeshDeformationWeights takes the mesh by non-const reference and calls the
    // calculator as non-const (CGAL's own examples declare theirs so); neither is changed here, and
    // both are the caller's mutable objects when a front builds.
    return static_cast<double>(
      const_cast<WeightCalculator&>(weight)(h, const_cast<TriangleMesh&>(tm), rest_map));
  }
};

// The cells of each energy, one overload per tag: a tag without one does not compile. Each appends
// the terms of cell c (and its smoothness neighbours) to `terms`; the caller closes the cell.

// Spokes: every halfedge h = (j -> i) at vertex i gives the edge (i, j) with weight w(h). Returns the
// number of edges at i.
template <class Context>
std::size_t add_surface_cell(Spokes_tag, const Context& cell, std::size_t c, Energy_terms& terms)
{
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
  for(auto h : CGAL::halfedges_around_target((*cell.region.points)[c], cell.tm))
  {
    if(CGAL::is_border(h, cell.tm))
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
  const std::size_t degree = add_surface_cell(Spokes_tag(), cell, c, terms);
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

} // namespace internal

/// \brief Total area of a triangle mesh, as CGAL's SRE_ARAP scales its smoothness term.
///
/// `Surface_deformation_3` computes it once, at construction, for `SR_ARAP_tag`: it is the `area`
/// argument of `build_surface_energy()`.
/// \tparam TriangleMesh a model of CGAL's `FaceListGraph`.
/// \tparam VertexPointMap a readable property map from vertices to points with `p[0]`, `p[1]`, `p[2]`
/// convertible by `CGAL::to_double`.
/// \param tm the mesh; each face counts as the triangle of its halfedge `halfedge(f, tm)`, its target
/// and the next target, so a face with more than three vertices counts only that triangle.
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
    area += std::sqrt(CGAL::squared_area(pt(source(h, tm)), pt(target(h, tm)), pt(target(next(h, tm), tm))));
  }
  return area;
}

/// \brief Builds the terms of a surface energy over `region`. Fails on a non-triangle or zero-area face
/// around a cell.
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
/// \return success, or the failure: `Deformation_status::non_triangle_face` if a face around a cell is
/// not a triangle, `Deformation_status::degenerate_element` if one has zero area at the rest positions
/// (twice its area is at most 1e-12 times the square of its longest edge), with a message naming the vertex
/// or the face by `region.user_index`.
/// \pre every neighbour of a cell's vertex is a point of `region`.
template <class EnergyTag, class TriangleMesh, class Region, class VertexPointMap, class WeightCalculator>
Deformation_report build_surface_energy(const TriangleMesh& tm, const Region& region, const VertexPointMap& vpm,
                                        const WeightCalculator& weight, double alpha, double area, Energy_terms& terms)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  static_assert(EnergyTag::family == Energy_family::surface, "build_surface_energy() takes a surface energy tag");
  if(Deformation_report r = internal::check_cell_faces(tm, region); !r)
    return r;

  typedef internal::Rest_point_map<TriangleMesh, VertexPointMap, decltype(region.local)> Rest_map;
  const internal::Surface_cell_context<TriangleMesh, Region, Rest_map, WeightCalculator> cell{
    tm, region, Rest_map{region.rest, vpm, region.local}, weight, alpha * area};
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
