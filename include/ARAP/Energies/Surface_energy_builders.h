// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_SURFACE_ENERGY_BUILDERS_H
#define ARAP_SURFACE_ENERGY_BUILDERS_H

/// \file Energies/Surface_energy_builders.h
/// \brief Builders: a triangle mesh, its rest positions and an energy tag in, `Energy_terms` out. The
/// cells of each surface energy, one overload per tag, run on the mesh's faces
/// (`internal/Surface_cells.h`) and on an intrinsic triangulation (`internal/Intrinsic_cells.h`) alike.

#include <ARAP/Deformation_status.h>
#include <ARAP/Solver/Energy_terms.h>
#include <ARAP/Energies/Surface_energy_tags.h>
#include <ARAP/Energies/Weight_calculators.h>
#include <ARAP/Energies/internal/Intrinsic_cells.h>
#include <ARAP/Energies/internal/Polygon_faces.h>
#include <ARAP/Energies/internal/Surface_cells.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Core>

#include <boost/graph/graph_traits.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ARAP {
namespace internal {

// The cells of each energy, one overload per tag, and nothing else of the tag's: a tag without one
// does not compile. Each appends the terms of cell c (and its smoothness neighbours) to `terms`
// through the cell context (`Surface_cell_context` or `Intrinsic_cell_context`, which give the
// spokes and the rims of a cell with their weights); the caller closes the cell. An energy declared
// outside the package puts its overloads in its tag's namespace, where the builders find them.

// Spokes: every spoke (i, j) of the cell of vertex i, weight w. Returns the number of spokes.
template <class Context>
std::size_t add_surface_cell(Spokes_tag, const Context& cell, std::size_t c, Energy_terms& terms)
{
  return cell.for_each_spoke(c, [&](std::uint32_t j, double w) {
    terms.edges.push_back(Weighted_edge{std::uint32_t(c), j, w});
  });
}

// Spokes and rims: every halfedge (s -> t) of every triangle around i gives the edge (t, s), weight w.
template <class Context>
void add_surface_cell(Spokes_and_rims_tag, const Context& cell, std::size_t c, Energy_terms& terms)
{
  cell.for_each_rim(c, [&](std::uint32_t t, std::uint32_t s, double w) { terms.edges.push_back(Weighted_edge{t, s, w}); });
}

// SR-ARAP: spokes, and as CGAL's SRE_ARAP every cell j a spoke reaches (the diagonals of polygon faces
// included) is a smoothness neighbour of weight alpha * area / (number of spokes of i).
template <class Context>
void add_surface_cell(SR_ARAP_tag, const Context& cell, std::size_t c, Energy_terms& terms)
{
  const std::size_t first = terms.edges.size();
  const std::size_t degree = add_surface_cell(Spokes_tag(), cell, c, terms);
  for(std::size_t k = first; k < terms.edges.size(); ++k)
    if(terms.edges[k].j < cell.num_cells())
      terms.neighbours.push_back(Cell_neighbour{terms.edges[k].j, cell.smoothness_scale / double(degree)});
  terms.neighbour_offsets.push_back(terms.neighbours.size());
}

// How many terms a halfedge around a cell's vertex gives on the mesh, to reserve the arrays exactly:
// one overload per tag as well.
template <class TriangleMesh>
std::size_t terms_of_halfedge(Spokes_tag, typename boost::graph_traits<TriangleMesh>::halfedge_descriptor, const TriangleMesh&)
{
  return 1;
}
template <class TriangleMesh>
std::size_t terms_of_halfedge(Spokes_and_rims_tag, typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                              const TriangleMesh& tm)
{
  return CGAL::is_border(h, tm) ? 0 : 3;
}
template <class TriangleMesh>
std::size_t terms_of_halfedge(SR_ARAP_tag, typename boost::graph_traits<TriangleMesh>::halfedge_descriptor, const TriangleMesh&)
{
  return 1;
}

// Every cell of the region through the energy's cell builder, then the check that the smoothness
// neighbours are what the tag declares. `terms` is empty but for its reservations.
template <class EnergyTag, class Context>
void add_surface_cells(const Context& cell, Energy_terms& terms)
{
  if(EnergyTag::smooth_rotations)
    terms.neighbour_offsets.push_back(0);
  for(std::size_t c = 0; c < cell.num_cells(); ++c)
  {
    add_surface_cell(EnergyTag(), cell, c, terms);
    terms.close_cell();
  }
  check_declared_smoothness<EnergyTag>(terms);
}

// The terms of a surface energy on an intrinsic triangulation (`Edge_weights::intrinsic_delaunay`),
// through the same cell builders as on the mesh:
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
  const Intrinsic_cell_context<Region, VertexIndex, Dense> cell{it, u, region, vertex_index, dense, alpha * area};
  std::size_t degenerate = 0;
  if(Deformation_report r = cell.check_cells(degenerate); !r)
    return r;
  if(degenerate_faces)
    *degenerate_faces = degenerate;
  terms = Energy_terms();
  terms.num_points = region.points->size();
  add_surface_cells<EnergyTag>(cell, terms);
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
/// \tparam EnergyTag `Spokes_tag`, `Spokes_and_rims_tag` or `SR_ARAP_tag`, or a tag of your own with its
/// `add_surface_cell()` and `terms_of_halfedge()` overloads in its namespace (@ref extending); a tag
/// without them does not compile.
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
  // The exact sizes first: grown by doubling, the largest arrays of the preprocessing would be copied
  // into fresh memory several times, and a page's first touch is most of their cost.
  {
    using internal::terms_of_halfedge;
    std::size_t edges = 0;
    for(std::size_t c = 0; c < region.num_cells; ++c)
      for(halfedge_descriptor h : CGAL::halfedges_around_target((*region.points)[c], tm))
        edges += terms_of_halfedge(EnergyTag(), h, tm);
    terms.edges.reserve(edges);
    terms.cell_offsets.reserve(region.num_cells + 1);
    if(EnergyTag::smooth_rotations)
    {
      terms.neighbours.reserve(edges);
      terms.neighbour_offsets.reserve(region.num_cells + 1);
    }
  }

  internal::add_surface_cells<EnergyTag>(cell, terms);
  return Deformation_report::ok();
}

} // namespace ARAP

#endif // ARAP_SURFACE_ENERGY_BUILDERS_H
