// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_SURFACE_ENERGY_BUILDERS_H
#define ARAP_SURFACE_ENERGY_BUILDERS_H

/// \file Surface_energy_builders.h
/// Builders: a triangle mesh, its rest positions and an energy tag in, `Energy_terms` out.
/// Every cotangent of the surface energies is computed here and nowhere else.

#include <ARAP/Deformation_status.h>
#include <ARAP/Energy_terms.h>
#include <ARAP/energy_tags.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Weights/cotangent_weights.h>

#include <Eigen/Core>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace ARAP {

/// Weight calculator giving every halfedge the weight 1 (the uniform, "umbrella" Laplacian).
/// Models CGAL's `SurfaceMeshDeformationWeights`.
struct Uniform_weight
{
  template <class TriangleMesh, class VertexPointMap>
  double operator()(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor, const TriangleMesh&,
                    const VertexPointMap&) const
  {
    return 1.0;
  }
};

/// Weight calculator reading the weight of each halfedge from a user property map.
/// Models CGAL's `SurfaceMeshDeformationWeights`.
/// \tparam HalfedgeWeightMap a readable property map from halfedge descriptors to `double`.
template <class HalfedgeWeightMap>
struct Weight_map_calculator
{
  HalfedgeWeightMap map;

  Weight_map_calculator() = default;
  explicit Weight_map_calculator(HalfedgeWeightMap m) : map(m) {}

  template <class TriangleMesh, class VertexPointMap>
  double operator()(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h, const TriangleMesh&,
                    const VertexPointMap&) const
  {
    return static_cast<double>(get(map, h));
  }
};

/// The weights CGAL's `Surface_mesh_deformation` uses for each energy: per halfedge, half the sum of the
/// two (clamped) opposite cotangents for spokes and SR-ARAP, the cotangent of the opposite angle in the
/// halfedge's own triangle for spokes and rims.
template <class TriangleMesh, class EnergyTag>
struct Default_weight_calculator
{
  typedef CGAL::Weights::Cotangent_weight<TriangleMesh> type;
};

template <class TriangleMesh>
struct Default_weight_calculator<TriangleMesh, Spokes_and_rims_tag>
{
  typedef CGAL::Weights::Single_cotangent_weight<TriangleMesh> type;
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

} // namespace internal

/// Total area of a triangle mesh, as CGAL's SRE_ARAP scales its smoothness term.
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

/// Builds the terms of a surface energy over `region`. Fails on a non-triangle or zero-area face
/// around a cell.
///
/// - spokes: cell of vertex i, every halfedge h = (j -> i): edge (i, j), weight w(h);
/// - spokes and rims: cell of vertex i, every halfedge g = (s -> t) of every triangle around i:
///   edge (t, s), weight w(g);
/// - SR-ARAP: spokes, plus the smoothness neighbours of CGAL's SRE_ARAP: every cell j adjacent to i,
///   weight `alpha * area / (number of edges at i)`.
template <class EnergyTag, class TriangleMesh, class Region, class VertexPointMap, class WeightCalculator>
Deformation_report build_surface_energy(const TriangleMesh& tm, const Region& region, const VertexPointMap& vpm,
                                        const WeightCalculator& weight, double alpha, double area, Energy_terms& terms)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  if(Deformation_report r = internal::check_cell_faces(tm, region); !r)
    return r;

  internal::Rest_point_map<TriangleMesh, VertexPointMap, decltype(region.local)> rest_map{region.rest, vpm,
                                                                                           region.local};
  terms = Energy_terms();
  terms.num_points = region.points->size();
  constexpr bool smooth = std::is_same<EnergyTag, SR_ARAP_tag>::value;
  if(smooth)
    terms.neighbor_offsets.push_back(0);

  for(std::size_t c = 0; c < region.num_cells; ++c)
  {
    const auto v = (*region.points)[c];
    if constexpr(std::is_same<EnergyTag, Spokes_and_rims_tag>::value)
    {
      for(halfedge_descriptor h : CGAL::halfedges_around_target(v, tm))
      {
        if(CGAL::is_border(h, tm))
          continue;
        for(halfedge_descriptor g : CGAL::halfedges_around_face(h, tm))
          terms.edges.push_back(Weighted_edge{region.local(target(g, tm)), region.local(source(g, tm)),
                                              static_cast<double>(weight(g, tm, rest_map))});
      }
    }
    else
    {
      std::size_t degree = 0;
      for(halfedge_descriptor h : CGAL::halfedges_around_target(v, tm))
      {
        terms.edges.push_back(Weighted_edge{std::uint32_t(c), region.local(source(h, tm)),
                                            static_cast<double>(weight(h, tm, rest_map))});
        ++degree;
      }
      if constexpr(smooth)
      {
        for(halfedge_descriptor h : CGAL::halfedges_around_target(v, tm))
        {
          const std::uint32_t j = region.local(source(h, tm));
          if(j < region.num_cells)
            terms.neighbors.push_back(Cell_neighbor{j, alpha * area / double(degree)});
        }
        terms.neighbor_offsets.push_back(terms.neighbors.size());
      }
    }
    terms.close_cell();
  }
  return Deformation_report::ok();
}

} // namespace ARAP

#endif // ARAP_SURFACE_ENERGY_BUILDERS_H
