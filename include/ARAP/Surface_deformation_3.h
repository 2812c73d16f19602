// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_SURFACE_DEFORMATION_3_H
#define ARAP_SURFACE_DEFORMATION_3_H

/// \file Surface_deformation_3.h
/// \brief The stateful surface front: the API of `CGAL::Surface_mesh_deformation`, on the package's solver.

#include <ARAP/Solver/Closest_rotation_traits_3.h>
#include <ARAP/Fronts/Deformation_front.h>
#include <ARAP/Deformation_status.h>
#include <ARAP/Energies/Edge_weights.h>
#include <ARAP/Energies/Surface_energy_builders.h>
#include <ARAP/Energies/Weight_calculators.h>
#include <ARAP/Energies/Surface_energy_tags.h>
#include <ARAP/parameters.h>

#include <CGAL/Default.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace ARAP {

/// \brief The types `Surface_deformation_3` takes from its `Traits` parameter; derive from it to change one.
///
/// For instance uniform weights: `struct My_traits : Surface_deformation_traits<Mesh, Spokes_tag>
/// { typedef Uniform_weight Weight_calculator; };`, then `Surface_deformation_3<Mesh, Spokes_tag,
/// CGAL::Default, My_traits>`.
/// \tparam TriangleMesh the mesh type of the deformation.
/// \tparam EnergyTag the energy of the deformation; it selects the default weights.
template <class TriangleMesh, class EnergyTag>
struct Surface_deformation_traits
{
  /// A model of CGAL's `SurfaceMeshDeformationWeights`: `double operator()(halfedge, mesh, point_map)`.
  typedef typename Default_weight_calculator<TriangleMesh, EnergyTag>::type Weight_calculator;
  /// A model of CGAL's `DeformationClosestRotationTraits_3`.
  typedef Closest_rotation_traits_3 Closest_rotation_traits;
};

namespace internal {

// The types Surface_deformation_3 hands its base, from its template parameters and their defaults.
template <class TriangleMesh, class EnergyTag, class VertexPointMap, class Traits>
struct Surface_deformation_types
{
  typedef typename CGAL::Default::Get<
    VertexPointMap, typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::type Vertex_point_map;
  typedef typename CGAL::Default::Get<Traits, Surface_deformation_traits<TriangleMesh, EnergyTag>>::type
    Deformation_traits;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef EnergyTag Energy_tag;
};

} // namespace internal

/// \ingroup PkgARAPRef
/// \brief As-rigid-as-possible deformation of a triangle surface, with the interface and the meaning
/// of `CGAL::Surface_mesh_deformation`.
///
/// The region of interest (ROI) is free except its control vertices, the vertices around the ROI are
/// fixed, the rest of the mesh is untouched. The object keeps the factorization of its region, so that
/// moving the targets and calling `deform()` again (an interactive drag) costs only the iterations.
///
/// \tparam TriangleMesh a model of `FaceGraph` and `HalfedgeListGraph`; faces with more than three
/// vertices are deformed as the mean of their fan triangulations, with the default weights
/// (`build_surface_energy()`), and are never changed.
/// \tparam EnergyTag `Spokes_tag`, `Spokes_and_rims_tag` (default) or `SR_ARAP_tag`.
/// \tparam VertexPointMap a read-write property map from vertices to points; default: the internal one.
/// \tparam Traits bundles the weight calculator and the closest-rotation traits (`Surface_deformation_traits`).
///
/// Differences from CGAL, all on purpose: `preprocess()` explains a failure (`last_report()`);
/// `deform()` returns whether it succeeded and leaves the mesh untouched when it did not; weights are
/// computed from the rest positions at preprocess time, for the region only, so that
/// `overwrite_initial_geometry()` updates all of them (CGAL refreshes only those of ROI edges);
/// vertices that leave the ROI go back to their rest positions once the next `preprocess()` succeeds
/// (CGAL moves them even when it then fails), so that no failing call changes the mesh.
template <class TriangleMesh, class EnergyTag = Default_surface_energy, class VertexPointMap = CGAL::Default,
          class Traits = CGAL::Default>
class Surface_deformation_3
  : public Deformation_front<Surface_deformation_3<TriangleMesh, EnergyTag, VertexPointMap, Traits>,
                             internal::Surface_deformation_types<TriangleMesh, EnergyTag, VertexPointMap, Traits>>
{
  static_assert(EnergyTag::family == Energy_family::surface, "Surface_deformation_3 takes a surface energy tag");
  typedef internal::Surface_deformation_types<TriangleMesh, EnergyTag, VertexPointMap, Traits> Types;
  typedef Deformation_front<Surface_deformation_3, Types> Base;
  friend Base;
  friend typename Base::Region;

public:
  /// \name Types
  /// @{
  typedef TriangleMesh Triangle_mesh;   ///< the mesh type
  typedef TriangleMesh Halfedge_graph;  ///< the mesh type, CGAL's older name
  typedef EnergyTag Energy_tag;         ///< the energy

  /// the vertex point map: `VertexPointMap`, or the mesh's internal one
  typedef typename Types::Vertex_point_map Vertex_point_map;
  /// the traits: `Traits`, or `Surface_deformation_traits<TriangleMesh, EnergyTag>`
  typedef typename Types::Deformation_traits Deformation_traits;
  typedef typename Deformation_traits::Weight_calculator Weight_calculator;             ///< halfedge weights
  typedef typename Deformation_traits::Closest_rotation_traits Closest_rotation_traits; ///< local step
  typedef typename Base::Solver Solver;                                                ///< the solver used

  typedef typename Base::vertex_descriptor vertex_descriptor;                                  ///< a vertex
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor; ///< a halfedge
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;         ///< a face
  typedef typename Base::Point Point;                                                          ///< a position
  typedef typename Base::Roi_vertex_range Roi_vertex_range; ///< the ROI, in insertion order
  /// @}

  /// \brief Prepares the deformation of `tm`, with an empty region of interest; nothing is computed yet
  /// (but the total area of `tm`, for `SR_ARAP_tag`).
  ///
  /// Then insert ROI and control vertices, call `preprocess()` (or let `deform()` do it), set the
  /// targets, and `deform()`.
  /// \param tm the mesh, read and written through the vertex point map.
  /// \param np optional named parameters:
  /// | name | type | default | meaning |
  /// |---|---|---|---|
  /// | `CGAL::parameters::vertex_point_map` | `Vertex_point_map` | `get(CGAL::vertex_point, tm)` | the positions the deformation reads and writes |
  /// | `CGAL::parameters::vertex_index_map` | readable map vertex -> `std::size_t` in `[0, num_vertices(tm))` | the mesh's, initialized if needed | distinct indices of the vertices, for the object's per-vertex arrays and for messages |
  /// | `CGAL::parameters::geom_traits` | a kernel whose `construct_point_3_object()(x, y, z)` makes a `Point` from three doubles | none: `Point(x, y, z)` | how deformed positions are made, for point types without a constructor from three doubles |
  /// | `CGAL::parameters::weight_calculator` | `Weight_calculator` | `Weight_calculator()` | the halfedge weights, computed from the rest positions at preprocess time; `Weight_calculator` needs a default constructor only when none is given |
  /// | `ARAP::parameters::sr_alpha` | `double` | 0.02 | weight of the rotation smoothness term (`SR_ARAP_tag` only), as `set_sre_arap_alpha()` |
  /// | `ARAP::parameters::threads` | `unsigned` | 0 (every core) | threads of the local step, as `set_threads()`; the result does not depend on it |
  /// | `ARAP::parameters::smooth_rotation_update` | `Smooth_rotation_update` | `jacobi` | SR-ARAP's update order, as `set_smooth_rotation_update()` |
  /// | `ARAP::parameters::acceleration` | `Acceleration` | `none` | plain, Anderson-accelerated, L-BFGS or Newton iteration, as `set_acceleration()` |
  /// | `ARAP::parameters::negative_weights` | `Negative_weights` | `keep` | keep or clamp negative term weights, as `set_negative_weights()` |
  /// | `ARAP::parameters::weights` | `Edge_weights` | `cotangent` | the energy's weights: `cotangent` (the weight calculator's, CGAL-equal), `intrinsic_delaunay` (computed here, once, from the positions of `tm`) or `uniform`; anything but `cotangent` needs the default `Weight_calculator` (@ref robustness) |
  /// | `ARAP::parameters::cell_weight_map` | a property map on vertices, values convertible to `double` | 1 everywhere (nothing scaled) | the rigidity weight of each vertex cell (@ref rigidity_and_handles) |
  /// | `ARAP::parameters::vertex_copy_map` | a property map vertex -> vertex | every vertex its own | the copies of one point that a repair split (a non-manifold vertex): each keeps its one-ring as its cell, all share the original's position (@ref robustness) |
  ///
  /// \pre `tm` outlives this object, and no vertex is added to or removed from it while this object
  /// lives (the vertex count and the index map are read here, once).
  /// \throws std::invalid_argument if `ARAP::parameters::weights` is not `Edge_weights::cotangent` and
  /// `Weight_calculator` is not the energy's default, or if `ARAP::parameters::vertex_copy_map` maps a
  /// vertex to a copy.
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Surface_deformation_3(TriangleMesh& tm,
                                 const NamedParameters& np = CGAL::parameters::default_values())
    : Base(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                              get_default_vpm(tm)),
           static_cast<std::size_t>(num_vertices(tm)), np),
      m_tm(tm),
      // The one-argument choose_parameter constructs Weight_calculator() only when none is given:
      // a calculator passed in need not be default-constructible (as in CGAL).
      m_weight(CGAL::parameters::choose_parameter<Weight_calculator>(
        CGAL::parameters::get_parameter(np, CGAL::internal_np::weight_calculator)))
  {
    auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
    m_vertex_index = [vim](vertex_descriptor v) { return static_cast<std::size_t>(get(vim, v)); };
    // Points written back are made by the geometric traits' Construct_point_3 when one is given
    // (a kernel whose points do not construct from three doubles), else by Point(x, y, z).
    if constexpr(!std::is_same<typename CGAL::internal_np::Lookup_named_param_def<CGAL::internal_np::geom_traits_t,
                                                                                   NamedParameters,
                                                                                   CGAL::internal_np::Param_not_found>::type,
                               CGAL::internal_np::Param_not_found>::value)
    {
      const auto gt = CGAL::parameters::get_parameter(np, CGAL::internal_np::geom_traits);
      this->m_make_point = [gt](double x, double y, double z) { return gt.construct_point_3_object()(x, y, z); };
    }
    if constexpr(!std::is_same<typename CGAL::internal_np::Lookup_named_param_def<internal_np::vertex_copy_map_t,
                                                                                   NamedParameters,
                                                                                   CGAL::internal_np::Param_not_found>::type,
                               CGAL::internal_np::Param_not_found>::value)
    {
      const auto copy_of = CGAL::parameters::get_parameter(np, internal_np::vertex_copy_map);
      std::vector<std::size_t> original(this->m_num_vertices);
      for(vertex_descriptor v : vertices(tm))
        original[m_vertex_index(v)] = m_vertex_index(get(copy_of, v));
      std::string message;
      if(!this->m_copies.assign(original.size(), [&](std::size_t v) { return original[v]; }, message))
        throw std::invalid_argument(message);
    }
    if constexpr(EnergyTag::smooth_rotations)
      m_area = surface_area(tm, this->m_vpm);
    m_weights = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::weights),
                                                   Edge_weights::cotangent);
    if(m_weights != Edge_weights::cotangent)
    {
      if(!std::is_same<Weight_calculator, typename Default_weight_calculator<TriangleMesh, EnergyTag>::type>::value)
        throw std::invalid_argument("ARAP::parameters::weights chooses among the package's weights, which replace "
                                    "the weight calculator: with a Weight_calculator of your own, leave it at "
                                    "Edge_weights::cotangent");
      if(m_weights == Edge_weights::intrinsic_delaunay)
        make_intrinsic_triangulation();
    }
  }

  /// \name Soft control points on faces
  /// A point of a face pulled towards a target (see the soft control points of `Deformation_region`,
  /// whose `set_soft_point_target()`, `soft_point_target()`, `number_of_soft_control_points()` and
  /// `clear_soft_control_points()` this front has): the energy gains
  /// `weight * s * |b_0 q_0 + b_1 q_1 + b_2 q_2 - target|^2`.
  /// @{

  /// \brief Adds a soft control point on face `f`.
  ///
  /// Its target is its current position in the deformation until `set_soft_point_target()` moves it.
  /// \param f a triangle face of the mesh.
  /// \param b the barycentric coordinates of the point for the vertices of `f` in the order of
  /// `CGAL::vertices_around_face(halfedge(f, tm), tm)`: finite, summing to 1 within
  /// `Soft_constraint::barycentric_tolerance` (1e-9).
  /// \param weight the relative weight, positive and finite.
  /// \return the point's index, from 0 in insertion order.
  /// \throws std::invalid_argument if `f` is not a triangle, or `b` or `weight` is not as stated.
  std::size_t insert_soft_control_point(face_descriptor f, const std::array<double, 3>& b, double weight)
  {
    std::array<vertex_descriptor, 3> corners;
    std::size_t k = 0;
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, m_tm), m_tm))
    {
      if(k == 3)
        throw std::invalid_argument("a soft control point must lie on a triangle face");
      corners[k++] = v;
    }
    if(k != 3)
      throw std::invalid_argument("a soft control point must lie on a triangle face");
    return this->add_soft_point(corners, b, weight);
  }
  /// @}

  /// \name The mesh
  /// @{

  /// \brief The deformed mesh.
  /// \return the mesh given to the constructor.
  const Triangle_mesh& triangle_mesh() const { return m_tm; }
  /// \brief The deformed mesh (CGAL's older name of `triangle_mesh()`).
  /// \return the mesh given to the constructor.
  const Triangle_mesh& halfedge_graph() const { return m_tm; }

  /// \brief How many triangles around the region's cells had zero area at the last `preprocess()`.
  ///
  /// Such a triangle (twice its area at most 1e-12 times the square of its longest edge) contributes
  /// no energy, as `build_surface_energy()` says; its vertices get their positions from their other
  /// triangles. A vertex whose every triangle has zero area makes `preprocess()` fail.
  /// \return the count, each triangle once; 0 before the first `preprocess()`.
  std::size_t number_of_degenerate_faces() const { return m_degenerate_faces; }

  /// \brief The weights of the energy, as `ARAP::parameters::weights` chose them.
  /// \return `Edge_weights::cotangent` unless chosen otherwise.
  Edge_weights weights() const { return m_weights; }

  /// \brief How many edges the intrinsic Delaunay triangulation flipped (`Edge_weights::intrinsic_delaunay`).
  ///
  /// The triangulation is made once, at construction, from the positions of the whole mesh: each
  /// polygon face is first split into the fan of triangles from the target of `halfedge(f, tm)` (on a
  /// planar convex face the intrinsic Delaunay triangulation, hence the energy, does not depend on
  /// that choice but for cocircular vertices, whose weights are the same either way), then the edges
  /// whose opposite angles sum to more than pi are flipped on their lengths. `overwrite_initial_geometry()`
  /// changes the rest positions, not this triangulation.
  /// \return the number of flips; 0 for the other weights, and on a mesh that is already Delaunay.
  std::size_t number_of_intrinsic_flips() const { return m_intrinsic.flips; }

  /// \brief How many interior edges of the mesh (and of the fans of its polygon faces) were not
  /// Delaunay (`Edge_weights::intrinsic_delaunay`; 0 for the other weights).
  /// \return the count of edges whose two opposite angles sum to more than pi.
  std::size_t number_of_non_delaunay_edges() const { return m_intrinsic.non_delaunay_edges; }
  /// @}

private:
  static Vertex_point_map get_default_vpm(TriangleMesh& tm)
  {
    if constexpr(std::is_same<Vertex_point_map,
                              typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value)
      return get(CGAL::vertex_point, tm);
    else
      return Vertex_point_map();
  }

  // What Deformation_front asks of its front.
  std::size_t vertex_index(vertex_descriptor vd) const { return m_vertex_index(vd); }

  template <class F>
  void for_each_neighbour(vertex_descriptor vd, const F& f) const
  {
    if(m_weights == Edge_weights::intrinsic_delaunay)
    {
      // The cells are the intrinsic umbrellas (build_intrinsic_surface_energy()).
      const std::size_t v = vertex_index(vd);
      for(std::size_t k = m_umbrellas.neighbour_offsets[v]; k < m_umbrellas.neighbour_offsets[v + 1]; ++k)
        f(std::size_t(m_umbrellas.neighbours[k]), m_vertex_of[m_umbrellas.neighbours[k]]);
      return;
    }
    for(halfedge_descriptor h : CGAL::halfedges_around_target(vd, m_tm))
    {
      const vertex_descriptor u = source(h, m_tm);
      f(vertex_index(u), u);
      // A polygon face's cells have spokes to all its vertices (Surface_energy_builders.h).
      if(!CGAL::is_border(h, m_tm) && next(next(next(h, m_tm), m_tm), m_tm) != h)
        for(vertex_descriptor w : CGAL::vertices_around_face(h, m_tm))
          if(w != vd)
            f(vertex_index(w), w);
    }
  }

  std::size_t region_cells(std::vector<std::size_t>& keys) const { return this->vertex_cell_keys(keys); }

  Deformation_report build_terms(Energy_terms& terms)
  {
    if constexpr(EnergyTag::smooth_rotations)
      if(!std::isfinite(m_area) || !(m_area > 0))
        return Deformation_report::failure(
          Deformation_status::non_finite_input,
          "the surface area that scales the SR-ARAP smoothness term is " + std::to_string(m_area) +
            ": a vertex of the mesh (possibly outside the region) has a non-finite coordinate, or the mesh has no "
            "area; fix the input mesh");

    const std::vector<std::size_t>& ros_id = this->m_ros_id;
    auto local = [&ros_id, this](vertex_descriptor v) -> std::uint32_t {
      const std::size_t i = ros_id[vertex_index(v)];
      return i == Base::no_id ? (std::numeric_limits<std::uint32_t>::max)() : static_cast<std::uint32_t>(i);
    };
    auto user_index = [this](vertex_descriptor v) { return vertex_index(v); };
    internal::Surface_region<TriangleMesh, decltype(local), decltype(user_index)> region{
      &this->m_points, this->m_ros.size(), &this->m_original, local, user_index};
    if(m_weights == Edge_weights::intrinsic_delaunay)
      return internal::build_intrinsic_surface_energy<EnergyTag>(
        m_intrinsic, m_umbrellas, region, [this](vertex_descriptor v) { return vertex_index(v); },
        [&ros_id](std::uint32_t k) {
          const std::size_t i = ros_id[k];
          return i == Base::no_id ? (std::numeric_limits<std::uint32_t>::max)() : static_cast<std::uint32_t>(i);
        },
        this->m_alpha, m_area, terms, &m_degenerate_faces);
    if(m_weights == Edge_weights::uniform)
      return build_surface_energy<EnergyTag>(m_tm, region, this->m_vpm, Uniform_weight(), this->m_alpha, m_area,
                                             terms, &m_degenerate_faces);
    return build_surface_energy<EnergyTag>(m_tm, region, this->m_vpm, m_weight, this->m_alpha, m_area, terms,
                                           &m_degenerate_faces);
  }

  // The intrinsic Delaunay triangulation of the mesh at its current positions, its vertices by
  // vertex_index(); each polygon face as the fan from the target of its halfedge.
  void make_intrinsic_triangulation()
  {
    const std::size_t n = this->m_num_vertices;
    m_vertex_of.assign(n, vertex_descriptor());
    std::vector<std::array<double, 3>> points(n, std::array<double, 3>{0, 0, 0});
    for(halfedge_descriptor h : halfedges(m_tm))
    {
      const vertex_descriptor v = target(h, m_tm);
      const auto& p = get(this->m_vpm, v);
      m_vertex_of[vertex_index(v)] = v;
      points[vertex_index(v)] = {CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2])};
    }
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<std::uint32_t> ids;
    for(halfedge_descriptor h : halfedges(m_tm))
    {
      if(CGAL::is_border(h, m_tm) || halfedge(face(h, m_tm), m_tm) != h)
        continue;
      ids.clear();
      for(vertex_descriptor v : CGAL::vertices_around_face(h, m_tm))
        ids.push_back(std::uint32_t(vertex_index(v)));
      for(std::size_t k = 1; k + 1 < ids.size(); ++k)
        triangles.push_back({ids[0], ids[k], ids[k + 1]});
    }
    m_intrinsic = internal::intrinsic_delaunay(triangles, points);
    m_umbrellas = internal::umbrellas_of(m_intrinsic, n);
  }

  TriangleMesh& m_tm;
  Weight_calculator m_weight;
  double m_area = 0;
  std::size_t m_degenerate_faces = 0;
  Edge_weights m_weights = Edge_weights::cotangent;
  internal::Intrinsic_triangulation m_intrinsic;  // Edge_weights::intrinsic_delaunay only
  internal::Intrinsic_umbrellas m_umbrellas;      // its triangles and neighbours by vertex
  std::vector<vertex_descriptor> m_vertex_of;     // the vertex of each vertex_index()
  std::function<std::size_t(vertex_descriptor)> m_vertex_index;
};

} // namespace ARAP

#endif // ARAP_SURFACE_DEFORMATION_3_H
