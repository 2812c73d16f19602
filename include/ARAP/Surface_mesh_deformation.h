// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_SURFACE_MESH_DEFORMATION_H
#define ARAP_SURFACE_MESH_DEFORMATION_H

/// \file Surface_mesh_deformation.h
/// \brief The drop-in for `CGAL::Surface_mesh_deformation`: CGAL's template parameters, constructors
/// and members, over `Surface_deformation_3`.

#include <ARAP/Solver/Closest_rotation_traits_3.h>
#include <ARAP/Solver/Solver_options.h>
#include <ARAP/Surface_deformation_3.h>
#include <ARAP/Energies/CGAL_energy_tags.h>
#include <ARAP/Energies/Surface_energy_tags.h>

#include <CGAL/Default.h>
#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Surface_mesh_deformation.h>

#include <Eigen/SparseLU>

#include <cstddef>
#include <optional>
#include <type_traits>
#include <vector>

namespace ARAP {

namespace internal {

// The traits Surface_mesh_deformation hands Surface_deformation_3: its weight calculator and
// closest-rotation traits, after CGAL's defaults.
template <class WeightCalculator, class ClosestRotationTraits>
struct Surface_mesh_deformation_traits
{
  typedef WeightCalculator Weight_calculator;
  typedef ClosestRotationTraits Closest_rotation_traits;
};

} // namespace internal

/// \ingroup PkgARAPRef
/// \brief `CGAL::Surface_mesh_deformation` on the package's solver: code written for CGAL's class
/// compiles and gives CGAL's results (to 1e-8 of the bounding-box diagonal) after changing
/// `CGAL::Surface_mesh_deformation` to `ARAP::Surface_mesh_deformation` and the include.
///
/// The template parameters, their defaults, the typedefs, the constructors and the public members
/// are CGAL 5.5's, with CGAL's meaning: 5 iterations and a tolerance of 1e-4 by default, CGAL's
/// default weights per `TAG` (cotangent for `ORIGINAL_ARAP` and `SRE_ARAP`, single cotangent for
/// `SPOKES_AND_RIMS`), alpha 0.02, SR-ARAP's rotations updated one after another in CGAL's order
/// (Gauss-Seidel), plain iterations, and `deform()` writing the region of interest to the mesh.
/// It is a thin layer over `Surface_deformation_3`, which does the work; `native()` reaches it for
/// what CGAL does not have (why `preprocess()` failed, accelerations, threads).
///
/// Differences, which do not change the results of CGAL's examples and tests:
/// - `ST` (CGAL's sparse linear solver) is accepted and ignored: the system is symmetric positive
///   definite, and the package factors it with its own exact Cholesky factorization. `Sparse_linear_solver`
///   is still CGAL's type.
/// - `CR` defaults to `ARAP::Closest_rotation_traits_3` (a faster model of the same concept,
///   `DeformationClosestRotationTraits_3`, equal to CGAL's default to rounding); pass
///   `CGAL::Deformation_Eigen_polar_closest_rotation_traits_3` for CGAL's own.
/// - The halfedge index map `HIM` is accepted and kept, but nothing reads it: the weights are
///   computed per region at `preprocess()` rather than stored per halfedge. The vertex index map
///   `VIM` is used.
/// - The weights are computed from the rest positions at `preprocess()`, not at construction, and
///   `overwrite_initial_geometry()` refreshes every weight of the region (CGAL those of ROI edges);
///   the vertices that leave the ROI go back to their rest positions only once `preprocess()`
///   succeeds (`Surface_deformation_3` lists these).
/// - `target_position()` returns a reference to a copy of the target taken at the call, valid as
///   long as the object (CGAL's refers to its working array).
///
/// \tparam TM a model of `FaceGraph` and `HalfedgeListGraph` with triangle faces.
/// \tparam VIM a readable vertex index map; default: the mesh's, initialized.
/// \tparam HIM a halfedge index map; default: the mesh's, initialized (accepted, not read).
/// \tparam TAG `CGAL::ORIGINAL_ARAP`, `CGAL::SPOKES_AND_RIMS` (default) or `CGAL::SRE_ARAP`.
/// \tparam WC a model of CGAL's `SurfaceMeshDeformationWeights`; default: CGAL's for `TAG`. It needs a
/// default constructor only if a constructor without a weight calculator is used.
/// \tparam ST CGAL's sparse linear solver traits; ignored.
/// \tparam CR a model of CGAL's `DeformationClosestRotationTraits_3`; default `Closest_rotation_traits_3`.
/// \tparam VPM a read-write vertex point map; default: the mesh's internal one.
template <class TM, class VIM = CGAL::Default, class HIM = CGAL::Default,
          CGAL::Deformation_algorithm_tag TAG = CGAL::SPOKES_AND_RIMS, class WC = CGAL::Default,
          class ST = CGAL::Default, class CR = CGAL::Default, class VPM = CGAL::Default>
class Surface_mesh_deformation
{
public:
  /// \name Types
  /// @{

  typedef TM Triangle_mesh;  ///< the mesh type
  typedef TM Halfedge_graph; ///< the mesh type, CGAL's older name
  /// the vertex index map: `VIM`, or the mesh's
  typedef typename CGAL::Default::Get<VIM, typename CGAL::GetInitializedVertexIndexMap<TM>::type>::type
    Vertex_index_map;
  /// the halfedge index map: `HIM`, or the mesh's
  typedef typename CGAL::Default::Get<HIM, typename CGAL::GetInitializedHalfedgeIndexMap<TM>::type>::type
    Hedge_index_map;
  /// the energy of `TAG`
  typedef typename Energy_tag_of<TAG>::type Energy_tag;
  /// the weights: `WC`, or CGAL's default for `TAG`
  typedef typename CGAL::Default::Get<WC, typename Default_weight_calculator<TM, Energy_tag>::type>::type
    Weight_calculator;
  /// CGAL's sparse linear solver: `ST`, or CGAL's default; ignored
  typedef typename CGAL::Default::Get<
    ST, CGAL::Eigen_solver_traits<Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType,
                                                  Eigen::COLAMDOrdering<int>>>>::type Sparse_linear_solver;
  /// the closest rotations: `CR`, or `Closest_rotation_traits_3`
  typedef typename CGAL::Default::Get<CR, Closest_rotation_traits_3>::type Closest_rotation_traits;
  /// the vertex point map: `VPM`, or the mesh's internal one
  typedef typename CGAL::Default::Get<VPM, typename boost::property_map<TM, CGAL::vertex_point_t>::type>::type
    Vertex_point_map;
  /// the class doing the work: with CGAL's defaults, the default `Surface_deformation_3` of the
  /// energy (one class, whichever of the two names code uses)
  typedef Surface_deformation_3<
    TM, Energy_tag, VPM,
    typename std::conditional<std::is_same<WC, CGAL::Default>::value && std::is_same<CR, CGAL::Default>::value,
                              CGAL::Default,
                              internal::Surface_mesh_deformation_traits<Weight_calculator, Closest_rotation_traits>>::type>
    Native;

  typedef typename boost::graph_traits<TM>::vertex_descriptor vertex_descriptor;     ///< a vertex
  typedef typename boost::graph_traits<TM>::halfedge_descriptor halfedge_descriptor; ///< a halfedge
  typedef typename boost::property_traits<Vertex_point_map>::value_type Point;       ///< a position
  typedef std::vector<vertex_descriptor> Roi_vertex_range; ///< the ROI, in insertion order
  /// @}

  /// \name Construction
  /// @{

  /// \brief A deformation of `triangle_mesh` with an empty region of interest, its index maps, its
  /// internal point map and `Weight_calculator()`.
  /// \param triangle_mesh the mesh, which outlives the object and keeps its vertices while it lives.
  Surface_mesh_deformation(Triangle_mesh& triangle_mesh)
    : Surface_mesh_deformation(triangle_mesh, CGAL::get_initialized_vertex_index_map(triangle_mesh),
                               CGAL::get_initialized_halfedge_index_map(triangle_mesh),
                               get(CGAL::vertex_point, triangle_mesh))
  {}
  /// \brief The same with the vertex index map `vertex_index_map`.
  /// \param triangle_mesh the mesh.
  /// \param vertex_index_map distinct indices of the vertices in `[0, num_vertices(triangle_mesh))`.
  Surface_mesh_deformation(Triangle_mesh& triangle_mesh, Vertex_index_map vertex_index_map)
    : Surface_mesh_deformation(triangle_mesh, vertex_index_map, CGAL::get_initialized_halfedge_index_map(triangle_mesh),
                               get(CGAL::vertex_point, triangle_mesh))
  {}
  /// \brief The same with both index maps.
  /// \param triangle_mesh the mesh.
  /// \param vertex_index_map distinct indices of the vertices in `[0, num_vertices(triangle_mesh))`.
  /// \param hedge_index_map distinct indices of the halfedges (kept, not read).
  Surface_mesh_deformation(Triangle_mesh& triangle_mesh, Vertex_index_map vertex_index_map,
                           Hedge_index_map hedge_index_map)
    : Surface_mesh_deformation(triangle_mesh, vertex_index_map, hedge_index_map, get(CGAL::vertex_point, triangle_mesh))
  {}
  /// \brief The same with every parameter.
  /// \param triangle_mesh the mesh.
  /// \param vertex_index_map distinct indices of the vertices in `[0, num_vertices(triangle_mesh))`.
  /// \param hedge_index_map distinct indices of the halfedges (kept, not read).
  /// \param vertex_point_map the positions read and written.
  /// \param weight_calculator the halfedge weights.
  Surface_mesh_deformation(Triangle_mesh& triangle_mesh, Vertex_index_map vertex_index_map,
                           Hedge_index_map hedge_index_map, Vertex_point_map vertex_point_map,
                           Weight_calculator weight_calculator = Weight_calculator())
    : m_native(triangle_mesh, CGAL::parameters::vertex_point_map(vertex_point_map)
                                .vertex_index_map(vertex_index_map)
                                .weight_calculator(weight_calculator)),
      m_vertex_index_map(vertex_index_map),
      m_hedge_index_map(hedge_index_map)
  {
    // CGAL updates SR-ARAP's rotations one after another, each reading its neighbours' latest.
    m_native.set_smooth_rotation_update(Smooth_rotation_update::gauss_seidel);
  }

  /// Not copyable, as CGAL's.
  Surface_mesh_deformation(const Surface_mesh_deformation&) = delete;
  /// @}

  /// \name Preprocessing
  /// As `Surface_deformation_3`'s members of the same names.
  /// @{

  /// \brief Empties the ROI and the control set.
  void clear_roi_vertices() { m_native.clear_roi_vertices(); }
  /// \brief Empties the control set.
  void clear_control_vertices() { m_native.clear_control_vertices(); }
  /// \brief Makes `vd` a control vertex, and a ROI vertex if it is not.
  /// \param vd a vertex.
  /// \return false if `vd` already was a control vertex.
  bool insert_control_vertex(vertex_descriptor vd) { return m_native.insert_control_vertex(vd); }
  /// \brief `insert_control_vertex()` for each vertex of the range.
  /// \tparam InputIterator an input iterator over `vertex_descriptor`.
  /// \param begin the first vertex.
  /// \param end past the last vertex.
  template <class InputIterator>
  void insert_control_vertices(InputIterator begin, InputIterator end)
  {
    m_native.insert_control_vertices(begin, end);
  }
  /// \brief Removes `vd` from the control set.
  /// \param vd a vertex.
  /// \return true if `vd` was a control vertex.
  bool erase_control_vertex(vertex_descriptor vd) { return m_native.erase_control_vertex(vd); }
  /// \brief `insert_roi_vertex()` for each vertex of the range.
  /// \tparam InputIterator an input iterator over `vertex_descriptor`.
  /// \param begin the first vertex.
  /// \param end past the last vertex.
  template <class InputIterator>
  void insert_roi_vertices(InputIterator begin, InputIterator end)
  {
    m_native.insert_roi_vertices(begin, end);
  }
  /// \brief Inserts `vd` in the ROI.
  /// \param vd a vertex.
  /// \return false if `vd` already was in the ROI.
  bool insert_roi_vertex(vertex_descriptor vd) { return m_native.insert_roi_vertex(vd); }
  /// \brief Removes `vd` from the ROI and the control set.
  /// \param vd a vertex.
  /// \return true if `vd` was in the ROI.
  bool erase_roi_vertex(vertex_descriptor vd) { return m_native.erase_roi_vertex(vd); }
  /// \brief Builds the region and factors its system if anything changed.
  /// \return true on success; on failure `native().last_report()` says why.
  bool preprocess() { return m_native.preprocess(); }
  /// @}

  /// \name Deformation
  /// @{

  /// \brief Sets the target of control vertex `vd`.
  /// \param vd a vertex; ignored unless it is a control vertex.
  /// \param target_position the target.
  void set_target_position(vertex_descriptor vd, const Point& target_position)
  {
    m_native.set_target_position(vd, target_position);
  }
  /// \brief Moves the target of `vd` by `t`.
  /// \tparam Vect a vector with `t[0]`, `t[1]`, `t[2]`.
  /// \param vd a control vertex.
  /// \param t the translation.
  template <class Vect>
  void translate(vertex_descriptor vd, const Vect& t)
  {
    m_native.translate(vd, t);
  }
  /// \brief `translate(v, t)` for each vertex `v` of the range.
  /// \tparam InputIterator an input iterator over `vertex_descriptor`.
  /// \tparam Vect a vector with `t[0]`, `t[1]`, `t[2]`.
  /// \param begin the first vertex.
  /// \param end past the last vertex.
  /// \param t the translation.
  template <class InputIterator, class Vect>
  void translate(InputIterator begin, InputIterator end, const Vect& t)
  {
    m_native.translate(begin, end, t);
  }
  /// \brief Rotates the target of `vd` by `quat` about `to_rotation_center`.
  /// \tparam Quaternion a rotation with `Vect operator*(Quaternion, Vect)`.
  /// \tparam Vect a vector constructible from three coordinates, with `v[0]`, `v[1]`, `v[2]`.
  /// \param vd a control vertex.
  /// \param to_rotation_center the center.
  /// \param quat the rotation.
  template <typename Quaternion, typename Vect>
  void rotate(vertex_descriptor vd, const Vect& to_rotation_center, const Quaternion& quat)
  {
    m_native.rotate(vd, to_rotation_center, quat);
  }
  /// \brief `rotate(v, to_rotation_center, quat)` for each vertex `v` of the range.
  /// \tparam InputIterator an input iterator over `vertex_descriptor`.
  /// \tparam Vect,Quaternion as for the single-vertex `rotate()`.
  /// \param begin the first vertex.
  /// \param end past the last vertex.
  /// \param to_rotation_center the center.
  /// \param quat the rotation.
  template <typename InputIterator, typename Vect, typename Quaternion>
  void rotate(InputIterator begin, InputIterator end, const Vect& to_rotation_center, const Quaternion& quat)
  {
    m_native.rotate(begin, end, to_rotation_center, quat);
  }
  /// \brief The target of control vertex `vd`.
  /// \param vd a control vertex.
  /// \return a copy of the target taken now, held by the object until the next call for `vd`.
  const Point& target_position(vertex_descriptor vd)
  {
    if(m_targets.empty())
      m_targets.resize(num_vertices(m_native.triangle_mesh()));
    std::optional<Point>& slot = m_targets[static_cast<std::size_t>(get(m_vertex_index_map, vd))];
    slot.emplace(m_native.target_position(vd));
    return *slot;
  }
  /// \brief `deform(iterations(), tolerance())`.
  void deform() { m_native.deform(); }
  /// \brief Runs `preprocess()`, then at most `iterations` rounds, stopping when the relative energy
  /// change falls below `tolerance`, and writes the ROI to the mesh; does nothing if `preprocess()` fails.
  /// \param iterations the maximum number of rounds.
  /// \param tolerance the stopping threshold; 0 or less runs every round.
  void deform(unsigned int iterations, double tolerance) { m_native.deform(iterations, tolerance); }
  /// \brief Puts the ROI back to its rest positions, in the mesh and the targets.
  void reset() { m_native.reset(); }
  /// \brief Makes the current positions of the ROI its rest positions.
  void overwrite_initial_geometry() { m_native.overwrite_initial_geometry(); }
  /// @}

  /// \name Utilities
  /// @{

  /// \brief The number of rounds of `deform()` without arguments.
  /// \return 5 unless set.
  unsigned int iterations() { return m_native.iterations(); }
  /// \brief The tolerance of `deform()` without arguments.
  /// \return 1e-4 unless set.
  double tolerance() { return m_native.tolerance(); }
  /// \brief Sets `iterations()`.
  /// \param iterations the number of rounds.
  void set_iterations(unsigned int iterations) { m_native.set_iterations(iterations); }
  /// \brief Sets `tolerance()`.
  /// \param tolerance the stopping threshold; 0 or less runs every round.
  void set_tolerance(double tolerance) { m_native.set_tolerance(tolerance); }
  /// \brief The ROI, control vertices included.
  /// \return the vertices in insertion order.
  const Roi_vertex_range& roi_vertices() const { return m_native.roi_vertices(); }
  /// \brief Whether `vd` is in the ROI.
  /// \param vd a vertex.
  /// \return true if it is.
  bool is_roi_vertex(vertex_descriptor vd) const { return m_native.is_roi_vertex(vd); }
  /// \brief Whether `vd` is a control vertex.
  /// \param vd a vertex.
  /// \return true if it is.
  bool is_control_vertex(vertex_descriptor vd) const { return m_native.is_control_vertex(vd); }
  /// \brief The deformed mesh.
  /// \return the mesh given to the constructor.
  const Triangle_mesh& triangle_mesh() const { return m_native.triangle_mesh(); }
  /// \brief The deformed mesh (CGAL's older name).
  /// \return the mesh given to the constructor.
  const Triangle_mesh& halfedge_graph() const { return m_native.triangle_mesh(); }
  /// \brief Sets the weight alpha of SR-ARAP's rotation smoothness (0.02 by default); the other
  /// energies ignore it.
  /// \param a alpha.
  void set_sre_arap_alpha(double a) { m_native.set_sre_arap_alpha(a); }
  /// @}

  /// \name Beyond CGAL
  /// @{

  /// \brief The `Surface_deformation_3` doing the work: its `last_report()`, `last_run()`,
  /// accelerations, threads.
  /// \return the object, which the calls above drive.
  Native& native() { return m_native; }
  /// \brief The same, read-only.
  /// \return the object.
  const Native& native() const { return m_native; }
  /// @}

private:
  Native m_native;
  Vertex_index_map m_vertex_index_map;
  [[maybe_unused]] Hedge_index_map m_hedge_index_map; // CGAL's, kept; the weights need no halfedge storage
  std::vector<std::optional<Point>> m_targets;
};

} // namespace ARAP

#endif // ARAP_SURFACE_MESH_DEFORMATION_H
