// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_VOLUME_ENERGY_BUILDERS_H
#define ARAP_VOLUME_ENERGY_BUILDERS_H

/// \file Energies/Volume_energy_builders.h
/// \brief Builders of the volume energies: tetrahedra, their rest positions and an energy tag in,
/// `Energy_terms` out. Every tetrahedral cotangent weight is computed here and nowhere else.

#include <ARAP/Deformation_status.h>
#include <ARAP/Solver/Energy_terms.h>
#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_traits.h>
#include <ARAP/Energies/Volume_energy_tags.h>

#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <sstream>
#include <type_traits>
#include <utility>
#include <vector>

namespace ARAP {

/// \brief The six edges of a tetrahedron (v0, v1, v2, v3), in the order of `tet_cotangent_weights()`:
/// (0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3).
constexpr int tet_edge_vertices[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

/// \brief Index in `tet_edge_vertices` of the edge (a, b), e.g. to read the weight of an edge in the
/// array of `tet_cotangent_weights()`.
/// \param a a local vertex of the tetrahedron, in 0..3.
/// \param b another local vertex, in 0..3; the order of `a` and `b` does not matter.
/// \return the index e in 0..5 with `tet_edge_vertices[e]` = {min(a, b), max(a, b)}.
/// \pre `a != b`, both in 0..3.
constexpr int tet_edge_index(int a, int b)
{
  return a > b ? tet_edge_index(b, a) : (a == 0 ? b - 1 : (a == 1 ? b + 1 : 5));
}

/// \brief The per-tetrahedron cotangent weights of the six edges of (p0, p1, p2, p3), in the order of
/// `tet_edge_vertices`.
///
/// `build_tet_energy()` takes every weight of the volume energies from here. For edge (i, j),
/// `w_ij = (1/6) l_kl cot(theta_kl)`, with (k, l) the opposite edge, `l_kl` its length and
/// `theta_kl` the interior dihedral angle at it. They are the off-diagonal entries, negated, of the linear finite-element stiffness matrix of the tetrahedron,
/// computed as `w_ij = -V grad(phi_i) . grad(phi_j)` (phi the barycentric coordinates, V the volume),
/// which needs no angle. A weight is negative when its dihedral angle is obtuse; units: length. The
/// weights do not depend on the orientation of the tetrahedron.
///
/// \param p0 the first vertex.
/// \param p1 the second vertex.
/// \param p2 the third vertex.
/// \param p3 the fourth vertex.
/// \param w receives the six weights, `w[e]` for the edge `tet_edge_vertices[e]`.
/// \param volume if not null, receives the unsigned volume, also when the function returns false.
/// \returns true; false, leaving `w` unspecified, when the tetrahedron is degenerate: six times its
/// volume is at most 1e-12 times the cube of its longest edge (so the test does not depend on the
/// model's scale), or a coordinate is not finite.
inline bool tet_cotangent_weights(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                  const Eigen::Vector3d& p3, std::array<double, 6>& w, double* volume = nullptr)
{
  const Eigen::Vector3d* p[4] = {&p0, &p1, &p2, &p3};
  const double det = (p1 - p0).dot((p2 - p0).cross(p3 - p0));
  double longest = 0;
  for(const auto& e : tet_edge_vertices)
    longest = (std::max)(longest, (*p[e[1]] - *p[e[0]]).squaredNorm());
  longest = std::sqrt(longest);
  if(volume)
    *volume = std::abs(det) / 6;
  if(!std::isfinite(det) || !(std::abs(det) > 1e-12 * longest * longest * longest))
    return false;
  // grad(phi_i) is normal to the face opposite i, scaled so that it rises by 1 from that face to p_i.
  Eigen::Vector3d grad[4];
  for(int i = 0; i < 4; ++i)
  {
    const Eigen::Vector3d& a = *p[(i + 1) % 4];
    const Eigen::Vector3d n = (*p[(i + 2) % 4] - a).cross(*p[(i + 3) % 4] - a);
    grad[i] = n / n.dot(*p[i] - a);
  }
  const double V = std::abs(det) / 6;
  for(int e = 0; e < 6; ++e)
    w[std::size_t(e)] = -V * grad[tet_edge_vertices[e][0]].dot(grad[tet_edge_vertices[e][1]]);
  return true;
}

/// \brief Total unsigned volume of the tetrahedra of `tm`, as tet SR-ARAP scales its smoothness term.
///
/// `Volume_deformation_3` computes it once, at construction, for `Tet_SR_ARAP_tag`: it is the `volume`
/// argument of `build_tet_energy()`.
/// \tparam TetrahedralMesh a model of @ref TetrahedralMesh.
/// \tparam VertexPointMap a readable property map from the mesh's vertices to points with `p[0]`,
/// `p[1]`, `p[2]` convertible by `CGAL::to_double`.
/// \param tm the tetrahedral mesh.
/// \param vpm the positions of its vertices.
/// \return the sum over the cells of `|det(p1 - p0, p2 - p0, p3 - p0)| / 6`, in double precision;
/// inverted tetrahedra count positively.
template <class TetrahedralMesh, class VertexPointMap>
double tetrahedral_mesh_volume(const TetrahedralMesh& tm, const VertexPointMap& vpm)
{
  double volume = 0;
  for(auto c : ARAP::cells(tm))
  {
    Eigen::Vector3d p[4];
    for(int i = 0; i < 4; ++i)
    {
      const auto& q = get(vpm, ARAP::vertex(c, i, tm));
      p[i] = Eigen::Vector3d(CGAL::to_double(q[0]), CGAL::to_double(q[1]), CGAL::to_double(q[2]));
    }
    volume += std::abs((p[1] - p[0]).dot((p[2] - p[0]).cross(p[3] - p[0]))) / 6;
  }
  return volume;
}

/// \brief What a volume builder reads, in dense point indices: the tetrahedra of the region (those the
/// energy's cells touch), and for vertex-cell energies the first `num_vertex_cells` points as cells,
/// with the region tetrahedra around each (`incident[incident_offsets[c] .. incident_offsets[c+1])`).
///
/// Tetrahedron-cell energies use every region tetrahedron as a cell, in order, and ignore the rest.
/// `Volume_deformation_3` fills one at preprocess time for `build_tet_energy()`; fill one yourself to
/// build a volume energy for `Local_global_solver` without the front.
struct Tet_region
{
  /// Number of dense points: every index in `tets` is below it.
  std::size_t num_points = 0;
  /// The rest positions of the points, `num_points` of them; the weights are computed from them.
  const std::vector<Eigen::Vector3d>* rest = nullptr;
  /// The region tetrahedra, as four dense point indices each.
  std::vector<std::array<std::uint32_t, 4>> tets;
  /// Vertex-cell energies: the number of cells, points 0 to `num_vertex_cells - 1`.
  std::size_t num_vertex_cells = 0;
  /// Vertex-cell energies: start of the tetrahedra of each cell in `incident`, plus the end
  /// (`num_vertex_cells + 1` entries, starting at 0).
  std::vector<std::size_t> incident_offsets{0};
  /// Vertex-cell energies: the indices in `tets` of the tetrahedra around each cell, cell after cell;
  /// each contains its cell's point.
  std::vector<std::uint32_t> incident;
  /// For messages: the user-facing index of a point; if empty, messages show the dense index.
  std::function<std::size_t(std::uint32_t)> user_vertex;
  /// For messages: the user-facing index of a region tetrahedron (given by its index in `tets`); if
  /// empty, messages show the index in `tets`.
  std::function<std::size_t(std::size_t)> user_tet;
};

namespace internal {

inline Deformation_report tet_weights(const Tet_region& region, std::vector<std::array<double, 6>>& weights)
{
  weights.resize(region.tets.size());
  const std::vector<Eigen::Vector3d>& rest = *region.rest;
  for(std::size_t t = 0; t < region.tets.size(); ++t)
  {
    const auto& v = region.tets[t];
    double volume = 0;
    if(!tet_cotangent_weights(rest[v[0]], rest[v[1]], rest[v[2]], rest[v[3]], weights[t], &volume))
    {
      std::ostringstream msg;
      msg << "tetrahedron " << (region.user_tet ? region.user_tet(t) : t) << " (vertices";
      for(std::uint32_t i : v)
        msg << ' ' << (region.user_vertex ? region.user_vertex(i) : i);
      msg << ") has zero volume (" << volume
          << "), so its cotangent weights are undefined; remove slivers and flat tetrahedra from the mesh "
             "(e.g. TetGen with a quality bound, or CGAL::tetrahedral_isotropic_remeshing)";
      return Deformation_report::failure(Deformation_status::degenerate_element, msg.str());
    }
  }
  return Deformation_report::ok();
}

inline int local_position(const std::array<std::uint32_t, 4>& tet, std::uint32_t point)
{
  for(int k = 0; k < 4; ++k)
    if(tet[std::size_t(k)] == point)
      return k;
  return -1;
}


// The cells of each volume energy, one overload per tag: a tag without one does not compile.

// One cell per region tetrahedron: its six edges.
inline void add_tet_cells(Tet_elements_tag, const Tet_region& region, const std::vector<std::array<double, 6>>& weights,
                          double, Energy_terms& terms)
{
  for(std::size_t t = 0; t < region.tets.size(); ++t)
  {
    const auto& v = region.tets[t];
    for(int e = 0; e < 6; ++e)
      terms.edges.push_back(Weighted_edge{v[std::size_t(tet_edge_vertices[e][0])],
                                          v[std::size_t(tet_edge_vertices[e][1])], weights[t][std::size_t(e)]});
    terms.close_cell();
  }
}

// One cell per vertex cell of the region: with `rims` every edge of every tetrahedron around it, else
// one edge per neighbour with the summed weights; with `smooth` its neighbouring vertex cells as
// smoothness neighbours, weight smoothness_scale / (number of neighbours).
template <bool rims, bool smooth>
void add_tet_vertex_cells(const Tet_region& region, const std::vector<std::array<double, 6>>& weights,
                          double smoothness_scale, Energy_terms& terms)
{
  if(smooth)
    terms.neighbour_offsets.push_back(0);
  std::vector<std::pair<std::uint32_t, double>> spokes; // neighbour, summed weight: a vertex has ~15
  for(std::size_t c = 0; c < region.num_vertex_cells; ++c)
  {
    const std::uint32_t i = static_cast<std::uint32_t>(c);
    spokes.clear();
    for(std::size_t k = region.incident_offsets[c]; k < region.incident_offsets[c + 1]; ++k)
    {
      const std::uint32_t t = region.incident[k];
      const auto& v = region.tets[t];
      if constexpr(rims)
        for(int e = 0; e < 6; ++e)
          terms.edges.push_back(Weighted_edge{v[std::size_t(tet_edge_vertices[e][0])],
                                              v[std::size_t(tet_edge_vertices[e][1])], weights[t][std::size_t(e)]});
      const int a = local_position(v, i);
      for(int b = 0; b < 4; ++b)
      {
        if(b == a)
          continue;
        const double w = weights[t][std::size_t(tet_edge_index(a, b))];
        auto it = std::find_if(spokes.begin(), spokes.end(), [&](const auto& s) { return s.first == v[std::size_t(b)]; });
        if(it == spokes.end())
          spokes.emplace_back(v[std::size_t(b)], w);
        else
          it->second += w;
      }
    }
    if constexpr(!rims)
      for(const auto& s : spokes)
        terms.edges.push_back(Weighted_edge{i, s.first, s.second});
    if constexpr(smooth)
    {
      for(const auto& s : spokes)
        if(s.first < region.num_vertex_cells)
          terms.neighbours.push_back(Cell_neighbour{s.first, smoothness_scale / double(spokes.size())});
      terms.neighbour_offsets.push_back(terms.neighbours.size());
    }
    terms.close_cell();
  }
}

inline void add_tet_cells(Tet_spokes_tag, const Tet_region& region, const std::vector<std::array<double, 6>>& weights,
                          double, Energy_terms& terms)
{
  add_tet_vertex_cells<false, false>(region, weights, 0.0, terms);
}

inline void add_tet_cells(Tet_spokes_and_rims_tag, const Tet_region& region,
                          const std::vector<std::array<double, 6>>& weights, double, Energy_terms& terms)
{
  add_tet_vertex_cells<true, false>(region, weights, 0.0, terms);
}

inline void add_tet_cells(Tet_SR_ARAP_tag, const Tet_region& region, const std::vector<std::array<double, 6>>& weights,
                          double smoothness_scale, Energy_terms& terms)
{
  add_tet_vertex_cells<true, true>(region, weights, smoothness_scale, terms);
}

} // namespace internal

/// \brief Builds the terms of a volume energy over `region`; fails with `degenerate_element` on a zero-volume
/// region tetrahedron.
///
/// `Volume_deformation_3::preprocess()` calls it; it is the reference for a new volume energy
/// (@ref ARAPEnergyBuilder). Every weight is a `tet_cotangent_weights()` weight of a region
/// tetrahedron at the rest positions `region.rest`:
///
/// - tet spokes: cell of vertex i, one edge (i, j) per neighbour j, weight the sum over the tetrahedra
///   containing (i, j) of their cotangent weight of (i, j);
/// - tet spokes and rims: cell of vertex i, all six edges of every tetrahedron around i, each with
///   that tetrahedron's cotangent weight;
/// - tet elements: one cell per region tetrahedron, its six edges with its cotangent weights;
/// - tet SR-ARAP: tet spokes and rims, plus smoothness towards every neighbouring vertex cell j of
///   cell i, weight `alpha * volume / (number of neighbours of i)` (doc/volume.md explains the scale).
///
/// \tparam EnergyTag `Tet_spokes_tag`, `Tet_spokes_and_rims_tag`, `Tet_elements_tag` or
/// `Tet_SR_ARAP_tag`, or a tag of your own with its `add_tet_cells()` overload in its namespace
/// (@ref extending); a tag without one does not compile.
/// \param region the points, their rest positions, the region tetrahedra and, for vertex cells, the
/// tetrahedra around each cell.
/// \param alpha the weight of the smoothness term (`Tet_SR_ARAP_tag` only; ignored otherwise).
/// \param volume the volume that scales the smoothness term, `tetrahedral_mesh_volume()` of the mesh
/// (`Tet_SR_ARAP_tag` only; ignored otherwise).
/// \param terms receives the energy, replacing its content; unchanged on failure.
/// \return success, or `Deformation_status::degenerate_element` with a message naming the first
/// degenerate tetrahedron (as `tet_cotangent_weights()` decides) and its vertices, through
/// `region.user_tet` and `region.user_vertex`.
/// \pre for vertex-cell energies, every tetrahedron listed for cell c contains point c.
template <class EnergyTag>
Deformation_report build_tet_energy(const Tet_region& region, double alpha, double volume, Energy_terms& terms)
{
  static_assert(EnergyTag::family == Energy_family::volume, "build_tet_energy() takes a volume energy tag");
  std::vector<std::array<double, 6>> weights;
  if(Deformation_report r = internal::tet_weights(region, weights); !r)
    return r;

  terms = Energy_terms();
  terms.num_points = region.num_points;
  // Unqualified: an energy declared outside the package brings its overload, found by its tag's namespace.
  using internal::add_tet_cells;
  add_tet_cells(EnergyTag(), region, weights, alpha * volume, terms);
  check_declared_smoothness<EnergyTag>(terms);
  return Deformation_report::ok();
}

} // namespace ARAP

#endif // ARAP_VOLUME_ENERGY_BUILDERS_H
