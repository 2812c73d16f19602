// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_VOLUME_DEFORMATION_3_H
#define ARAP_VOLUME_DEFORMATION_3_H

/// \file Volume_deformation_3.h
/// \brief The stateful volume front: the API and meaning of `Surface_deformation_3` (hence of
/// `CGAL::Surface_mesh_deformation`), on any `TetrahedralMesh`, on the package's solver.

#include <ARAP/Solver/Closest_rotation_traits_3.h>
#include <ARAP/Fronts/Deformation_front.h>
#include <ARAP/Deformation_status.h>
#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_traits.h>
#include <ARAP/Energies/Volume_energy_builders.h>
#include <ARAP/parameters.h>
#include <ARAP/Energies/Volume_energy_tags.h>

#include <CGAL/Default.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace ARAP {

/// \brief The types `Volume_deformation_3` takes from its `Traits` parameter; derive from it to change
/// one.
///
/// For instance CGAL's SVD-based closest rotation:
/// `struct My_traits : Volume_deformation_traits<TM, Tag> { typedef
/// CGAL::Deformation_Eigen_closest_rotation_traits_3 Closest_rotation_traits; };`.
/// \tparam TetrahedralMesh the mesh type of the deformation.
/// \tparam EnergyTag the energy of the deformation.
template <class TetrahedralMesh, class EnergyTag>
struct Volume_deformation_traits
{
  /// A model of CGAL's `DeformationClosestRotationTraits_3`.
  typedef Closest_rotation_traits_3 Closest_rotation_traits;
};

namespace internal {

// The types Volume_deformation_3 hands its base, from its template parameters and their defaults.
template <class TetrahedralMesh, class EnergyTag, class VertexPointMap, class Traits>
struct Volume_deformation_types
{
  typedef Tetrahedral_mesh_traits<TetrahedralMesh> Mesh_traits;
  typedef typename CGAL::Default::Get<VertexPointMap, typename Mesh_traits::Vertex_point_map>::type Vertex_point_map;
  typedef typename CGAL::Default::Get<Traits, Volume_deformation_traits<TetrahedralMesh, EnergyTag>>::type
    Deformation_traits;
  typedef typename Mesh_traits::vertex_descriptor vertex_descriptor;
  typedef EnergyTag Energy_tag;
};

} // namespace internal

/// \ingroup PkgARAPRef
/// \brief As-rigid-as-possible deformation of a tetrahedral mesh, with the interface and the region
/// semantics of `Surface_deformation_3`.
///
/// The region of interest (ROI) is free except its control vertices, the vertices sharing a
/// tetrahedron with the ROI are fixed, the rest is untouched.
///
/// Rotation cells: for the vertex energies, the ROI and its fixed ring, whose cells read the ring
/// around it (as CGAL does on surfaces); for `Tet_elements_tag`, the tetrahedra with an ROI vertex.
///
/// \tparam TetrahedralMesh a model of `TetrahedralMesh` (doc/concepts/TetrahedralMesh.md). Its
/// connectivity is read once, by the constructor, and must not change while the object lives.
/// \tparam EnergyTag `Tet_spokes_tag`, `Tet_spokes_and_rims_tag` (default), `Tet_elements_tag` or
/// `Tet_SR_ARAP_tag`.
/// \tparam VertexPointMap a read-write property map from vertices to points; default
/// `get(ARAP::tet_vertex_point, tm)`.
/// \tparam Traits bundles the closest-rotation traits (`Volume_deformation_traits`).
template <class TetrahedralMesh, class EnergyTag = Default_volume_energy, class VertexPointMap = CGAL::Default,
          class Traits = CGAL::Default>
class Volume_deformation_3
  : public Deformation_front<Volume_deformation_3<TetrahedralMesh, EnergyTag, VertexPointMap, Traits>,
                             internal::Volume_deformation_types<TetrahedralMesh, EnergyTag, VertexPointMap, Traits>>
{
  static_assert(EnergyTag::family == Energy_family::volume, "Volume_deformation_3 takes a volume energy tag");
  typedef internal::Volume_deformation_types<TetrahedralMesh, EnergyTag, VertexPointMap, Traits> Types;
  typedef typename Types::Mesh_traits Mesh_traits;
  typedef Deformation_front<Volume_deformation_3, Types> Base;
  friend Base;
  friend typename Base::Region;

public:
  /// \name Types
  /// @{
  typedef TetrahedralMesh Tetrahedral_mesh; ///< the mesh type
  typedef EnergyTag Energy_tag;             ///< the energy

  /// the vertex point map: `VertexPointMap`, or the mesh's own
  typedef typename Types::Vertex_point_map Vertex_point_map;
  /// the traits: `Traits`, or `Volume_deformation_traits<TetrahedralMesh, EnergyTag>`
  typedef typename Types::Deformation_traits Deformation_traits;
  typedef typename Deformation_traits::Closest_rotation_traits Closest_rotation_traits; ///< local step
  typedef typename Base::Solver Solver;                                                ///< the solver used

  typedef typename Base::vertex_descriptor vertex_descriptor;    ///< a vertex
  typedef typename Mesh_traits::cell_descriptor cell_descriptor; ///< a tetrahedron
  typedef typename Base::Point Point;                            ///< a position
  typedef typename Base::Roi_vertex_range Roi_vertex_range;      ///< the ROI, in insertion order
  /// @}

  /// \brief Prepares the deformation of `tm`, with an empty region of interest.
  ///
  /// Reads the connectivity of `tm` (its cells and its vertex index map) once, and for
  /// `Tet_SR_ARAP_tag` its total rest volume. Then insert ROI and control vertices, call
  /// `preprocess()` (or let `deform()` do it), set the targets, and `deform()`.
  /// \param tm the tetrahedral mesh, read and written through the vertex point map.
  /// \param np optional named parameters:
  /// | name | type | default | meaning |
  /// |---|---|---|---|
  /// | `CGAL::parameters::vertex_point_map` | `Vertex_point_map` | `get(ARAP::tet_vertex_point, tm)` | the positions the deformation reads and writes |
  /// | `ARAP::parameters::sr_alpha` | `double` | 0.02 | weight of the rotation smoothness term (`Tet_SR_ARAP_tag` only), as `set_sre_arap_alpha()` |
  /// | `ARAP::parameters::threads` | `unsigned` | 0 (every core) | threads of the local step, as `set_threads()`; the result does not depend on it |
  /// | `ARAP::parameters::smooth_rotation_update` | `Smooth_rotation_update` | `jacobi` | tet SR-ARAP's update order, as `set_smooth_rotation_update()` |
  /// | `ARAP::parameters::acceleration` | `Acceleration` | `none` | plain, Anderson-accelerated, L-BFGS or Newton iteration, as `set_acceleration()` |
  /// | `ARAP::parameters::negative_weights` | `Negative_weights` | `keep` | keep or clamp negative term weights, as `set_negative_weights()` |
  /// | `ARAP::parameters::cell_weight_map` | a property map on vertices (vertex cells) or on `cell_descriptor` (`Tet_elements_tag`), values convertible to `double` | 1 everywhere (nothing scaled) | the rigidity weight of each rotation cell (@ref rigidity_and_handles) |
  ///
  /// \pre `tm` outlives this object, and its connectivity (vertices and cells) does not change while
  /// this object lives.
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Volume_deformation_3(TetrahedralMesh& tm, const NamedParameters& np = CGAL::parameters::default_values())
    : Base(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                              default_vpm(tm)),
           static_cast<std::size_t>(ARAP::num_vertices(tm)), np),
      m_tm(tm),
      m_vim(get(tet_vertex_index, tm))
  {
    read_connectivity();
    // Element cells read their rigidity weights here (vertex cells in the base): keyed by tetrahedron.
    if constexpr(element_cells &&
                 !std::is_same<typename CGAL::internal_np::Lookup_named_param_def<
                                 internal_np::cell_weight_map_t, NamedParameters, CGAL::internal_np::Param_not_found>::type,
                               CGAL::internal_np::Param_not_found>::value)
    {
      std::vector<cell_descriptor> tets;
      for(cell_descriptor c : ARAP::cells(tm))
        tets.push_back(c);
      const auto map = CGAL::parameters::get_parameter(np, internal_np::cell_weight_map);
      this->m_cell_weight = [this, map, tets](std::size_t c) { return double(get(map, tets[this->m_cell_keys[c]])); };
    }
    if constexpr(EnergyTag::smooth_rotations)
      m_volume = tetrahedral_mesh_volume(tm, this->m_vpm);
  }

  /// \name Soft control points in tetrahedra and on triangles
  /// A point of the solid pulled towards a target (see the soft control points of
  /// `Deformation_region`, whose `set_soft_point_target()`, `soft_point_target()`,
  /// `number_of_soft_control_points()` and `clear_soft_control_points()` this front has): a user can
  /// pull on any point of the solid, not only on its vertices.
  /// @{

  /// \brief Adds a soft control point in tetrahedron `c`: the energy gains
  /// `weight * s * |b_0 q_0 + b_1 q_1 + b_2 q_2 + b_3 q_3 - target|^2`, `q_i` the position of
  /// `vertex(c, i, tm)`.
  ///
  /// Its target is its current position in the deformation until `set_soft_point_target()` moves it.
  /// A point at `b = (1, 0, 0, 0)` is a soft control vertex at `vertex(c, 0, tm)`, to the bit.
  /// \param c a tetrahedron of the mesh.
  /// \param b the barycentric coordinates of the point for the vertices `vertex(c, 0..3, tm)`: finite,
  /// summing to 1 within `Soft_constraint::barycentric_tolerance` (1e-9); a point outside the
  /// tetrahedron (a negative coordinate) is allowed, as an affine combination of its corners.
  /// \param weight the relative weight, positive and finite.
  /// \return the point's index, from 0 in insertion order.
  /// \throws std::invalid_argument if `b` or `weight` is not as stated.
  std::size_t insert_soft_control_point(cell_descriptor c, const std::array<double, 4>& b, double weight)
  {
    std::array<vertex_descriptor, 4> corners;
    for(int k = 0; k < 4; ++k)
      corners[std::size_t(k)] = ARAP::vertex(c, k, m_tm);
    return this->add_soft_point(corners, b, weight);
  }

  /// \brief Adds a soft control point on the triangle of three vertices, for instance a boundary face
  /// of the solid, or a face of the surface a mesher made the solid of (whose vertices it keeps): the
  /// energy gains `weight * s * |b_0 q_0 + b_1 q_1 + b_2 q_2 - target|^2`.
  /// \param triangle three distinct vertices of the mesh.
  /// \param b the barycentric coordinates of the point for them, as for the tetrahedron's.
  /// \param weight the relative weight, positive and finite.
  /// \return the point's index, from 0 in insertion order.
  /// \throws std::invalid_argument if two vertices are the same, or `b` or `weight` is not as stated.
  std::size_t insert_soft_control_point(const std::array<vertex_descriptor, 3>& triangle, const std::array<double, 3>& b,
                                        double weight)
  {
    for(std::size_t k = 0; k < 3; ++k)
      if(vertex_index(triangle[k]) == vertex_index(triangle[(k + 1) % 3]))
        throw std::invalid_argument("the triangle of a soft control point has vertex " +
                                    std::to_string(vertex_index(triangle[k])) + " twice");
    return this->add_soft_point(triangle, b, weight);
  }
  /// @}

  /// \name The mesh and its cells
  /// @{

  /// \brief The number of rotation cells of the current region, rebuilding the region if it changed.
  /// \return for the vertex energies, the number of vertices of the region of solution (one cell
  /// each); for `Tet_elements_tag`, the number of tetrahedra with an ROI vertex.
  std::size_t number_of_rotation_cells()
  {
    this->region_of_solution();
    return this->m_rotations.size();
  }
  /// \brief The deformed mesh.
  /// \return the mesh given to the constructor.
  const Tetrahedral_mesh& tetrahedral_mesh() const { return m_tm; }
  /// \brief The total rest volume that scales the smoothness weight of tet SR-ARAP, computed at
  /// construction.
  /// \return the sum of the unsigned volumes of the tetrahedra, or 0 for the other energies.
  double rest_volume() const { return m_volume; }
  /// @}

private:
  static constexpr bool element_cells = EnergyTag::cells == Rotation_cells::tetrahedra;

  static Vertex_point_map default_vpm(TetrahedralMesh& tm)
  {
    if constexpr(std::is_same<Vertex_point_map, typename Mesh_traits::Vertex_point_map>::value)
      return get(tet_vertex_point, tm);
    else
      return Vertex_point_map();
  }

  // The mesh is touched through the concept once: cells as vertex indices, and the tetrahedra around
  // every vertex, which is all the region growth and the builders need.
  void read_connectivity()
  {
    const std::size_t num_vertices = this->m_num_vertices;
    m_vertices.assign(num_vertices, vertex_descriptor());
    for(vertex_descriptor v : ARAP::vertices(m_tm))
      m_vertices[vertex_index(v)] = v;
    m_tets.clear();
    m_tets.reserve(static_cast<std::size_t>(ARAP::num_cells(m_tm)));
    for(cell_descriptor c : ARAP::cells(m_tm))
    {
      std::array<std::size_t, 4> t;
      for(int i = 0; i < 4; ++i)
        t[std::size_t(i)] = vertex_index(ARAP::vertex(c, i, m_tm));
      m_tets.push_back(t);
    }
    m_incident_offsets.assign(num_vertices + 1, 0);
    for(const auto& t : m_tets)
      for(std::size_t v : t)
        ++m_incident_offsets[v + 1];
    for(std::size_t v = 0; v < num_vertices; ++v)
      m_incident_offsets[v + 1] += m_incident_offsets[v];
    m_incident.resize(m_incident_offsets.back());
    std::vector<std::size_t> fill(m_incident_offsets.begin(), m_incident_offsets.end() - 1);
    for(std::size_t t = 0; t < m_tets.size(); ++t)
      for(std::size_t v : m_tets[t])
        m_incident[fill[v]++] = t;
    m_tet_mark.assign(m_tets.size(), Base::no_id);
  }

  // What Deformation_front asks of its front.
  std::size_t vertex_index(vertex_descriptor vd) const { return static_cast<std::size_t>(get(m_vim, vd)); }

  // The vertices of the tetrahedra around `vd`, itself included.
  template <class F>
  void for_each_neighbour(vertex_descriptor vd, const F& f) const
  {
    const std::size_t v = vertex_index(vd);
    for(std::size_t k = m_incident_offsets[v]; k < m_incident_offsets[v + 1]; ++k)
      for(std::size_t u : m_tets[m_incident[k]])
        f(u, m_vertices[u]);
  }

  // The vertices of tetrahedron t: the cell of key t, with tetrahedron cells.
  template <class F>
  void for_each_cell_vertex(std::size_t t, const F& f) const
  {
    for(std::size_t v : m_tets[t])
      f(v);
  }

  // The region tetrahedra, in discovery order from the cell vertices: those around the vertex cells
  // (the region of solution), or, for element cells, those with an ROI vertex, which are the cells.
  std::size_t region_cells(std::vector<std::size_t>& keys)
  {
    const std::vector<vertex_descriptor>& ros = this->m_ros;
    std::fill(m_tet_mark.begin(), m_tet_mark.end(), Base::no_id);
    m_region_tets.clear();
    const std::size_t seeds = element_cells ? this->m_roi.size() : ros.size();
    for(std::size_t i = 0; i < seeds; ++i)
    {
      const std::size_t v = vertex_index(ros[i]);
      for(std::size_t k = m_incident_offsets[v]; k < m_incident_offsets[v + 1]; ++k)
        if(m_tet_mark[m_incident[k]] == Base::no_id)
        {
          m_tet_mark[m_incident[k]] = m_region_tets.size();
          m_region_tets.push_back(m_incident[k]);
        }
    }
    if(!element_cells)
      return this->vertex_cell_keys(keys);
    keys = m_region_tets;
    return m_tets.size();
  }

  Deformation_report build_terms(Energy_terms& terms)
  {
    const std::vector<vertex_descriptor>& ros = this->m_ros;
    const std::vector<std::size_t>& ros_id = this->m_ros_id;
    Tet_region region;
    region.num_points = this->m_points.size();
    region.rest = &this->m_original;
    region.tets.reserve(m_region_tets.size());
    for(std::size_t t : m_region_tets)
    {
      std::array<std::uint32_t, 4> local;
      for(int k = 0; k < 4; ++k)
        local[std::size_t(k)] = static_cast<std::uint32_t>(ros_id[m_tets[t][std::size_t(k)]]);
      region.tets.push_back(local);
    }
    if(!element_cells)
    {
      region.num_vertex_cells = ros.size();
      region.incident_offsets.assign(1, 0);
      for(std::size_t c = 0; c < ros.size(); ++c)
      {
        const std::size_t v = vertex_index(ros[c]);
        for(std::size_t k = m_incident_offsets[v]; k < m_incident_offsets[v + 1]; ++k)
          region.incident.push_back(static_cast<std::uint32_t>(m_tet_mark[m_incident[k]]));
        region.incident_offsets.push_back(region.incident.size());
      }
    }
    region.user_vertex = [this](std::uint32_t i) { return vertex_index(this->m_points[i]); };
    region.user_tet = [this](std::size_t t) { return m_region_tets[t]; };
    return build_tet_energy<EnergyTag>(region, this->m_alpha, m_volume, terms);
  }

  TetrahedralMesh& m_tm;
  typename Mesh_traits::Vertex_index_map m_vim;
  double m_volume = 0;

  // Connectivity, by vertex index: the vertices, the tetrahedra, the tetrahedra around each vertex.
  std::vector<vertex_descriptor> m_vertices;
  std::vector<std::array<std::size_t, 4>> m_tets;
  std::vector<std::size_t> m_incident_offsets, m_incident;
  // The region's tetrahedra, and per tetrahedron its position among them (no_id if not in the region).
  std::vector<std::size_t> m_region_tets, m_tet_mark;
};

} // namespace ARAP

#endif // ARAP_VOLUME_DEFORMATION_3_H
