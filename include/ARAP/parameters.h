// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_PARAMETERS_H
#define ARAP_PARAMETERS_H

/// \file parameters.h
/// \brief The package's own named parameters, all of them: the fronts' and the solver's, the
/// weights, the meshers' (TetGen, Mesh_3, the alpha wrap) and the one-off functions'.
///
/// They combine with CGAL's (`CGAL::parameters::...`): every function below has a second overload
/// that appends to an existing parameter pack, e.g.
/// `ARAP::parameters::tolerance(1e-6, CGAL::parameters::vertex_point_map(vpm))`, and a pack started
/// here takes CGAL's member functions, e.g. `ARAP::parameters::tolerance(1e-6).number_of_iterations(50)`.

#include <ARAP/Energies/Edge_weights.h>
#include <ARAP/Solver/Solver_options.h>

#include <CGAL/Named_function_parameters.h>

#include <functional>
#include <string>
#include <vector>

namespace ARAP {
namespace internal_np {
enum tolerance_t { tolerance };
enum sr_alpha_t { sr_alpha };
enum threads_t { threads };
enum smooth_rotation_update_t { smooth_rotation_update };
enum acceleration_t { acceleration };
enum negative_weights_t { negative_weights };
enum cell_weight_map_t { cell_weight_map };
enum vertex_copy_map_t { vertex_copy_map };
enum soft_controls_t { soft_controls };
enum point_handles_t { point_handles };
enum converge_to_t { converge_to };
enum weights_t { weights };
enum unconstrained_parts_t { unconstrained_parts };
enum radius_edge_ratio_t { radius_edge_ratio };
enum maximum_volume_t { maximum_volume };
enum preserve_surface_t { preserve_surface };
enum tetgen_quiet_t { tetgen_quiet };
enum tetgen_switches_t { tetgen_switches };
enum mesh_3_cell_size_t { mesh_3_cell_size };
enum mesh_3_facet_distance_t { mesh_3_facet_distance };
enum wrap_alpha_t { wrap_alpha };
enum wrap_offset_t { wrap_offset };
enum progress_t { progress };
enum record_energy_t { record_energy };
} // namespace internal_np

/// \brief Called after every local-global round with its number (from 1) and the energy after it, as
/// the function given to `Volume_deformation_3::set_progress()`; the type of `ARAP::parameters::progress`.
typedef std::function<void(unsigned iteration, double energy)> Progress_callback;


namespace parameters {

// Defines ARAP::parameters::NAME(value) and NAME(value, pack): every named parameter of the package
// is declared below with it, in one list, as CGAL keeps its own.
#define ARAP_NAMED_PARAMETER(NAME, TYPE)                                                                           \
  inline CGAL::Named_function_parameters<TYPE, internal_np::NAME##_t> NAME(TYPE v)                                 \
  {                                                                                                                \
    return CGAL::Named_function_parameters<TYPE, internal_np::NAME##_t>(v);                                        \
  }                                                                                                                \
  template <class T, class Tag, class Base>                                                                        \
  CGAL::Named_function_parameters<TYPE, internal_np::NAME##_t, CGAL::Named_function_parameters<T, Tag, Base>> NAME( \
    TYPE v, const CGAL::Named_function_parameters<T, Tag, Base>& np)                                               \
  {                                                                                                                \
    return CGAL::Named_function_parameters<TYPE, internal_np::NAME##_t, CGAL::Named_function_parameters<T, Tag, Base>>( \
      v, np);                                                                                                      \
  }

// ---- The fronts and the solver ----

/// \brief The stopping tolerance of the one-off functions (default 1e-4, as CGAL).
///
/// At most `number_of_iterations` rounds run, and they stop early once the relative energy change
/// `|E_last - E| / E` between two rounds is below the tolerance (CGAL's `tolerance` of
/// `deform(iterations, tolerance)`; never tested after the first or the last round). 0 (or less) runs
/// every round.
///
/// Read by `deform_surface()` and `deform_surface_through_volume()`. The stateful
/// fronts take it as an argument of `deform()` or through `set_tolerance()` instead.
/// \param v the tolerance, dimensionless.
/// \return a named-parameter pack holding `v`, to pass as is or to extend with CGAL's member
/// functions (`.number_of_iterations(n)`, ...) or another named parameter.
ARAP_NAMED_PARAMETER(tolerance, double)

/// \brief The weight alpha of the rotation smoothness term of SR-ARAP (default 0.02, CGAL's).
///
/// Used by `SR_ARAP_tag` and `Tet_SR_ARAP_tag`; the other energies ignore it. 0 removes the term;
/// larger values make the rotations vary more slowly from cell to cell, so bends and twists spread out
/// (@ref sr_arap "the SR-ARAP page").
///
/// Read by the constructors of `Surface_deformation_3` and `Volume_deformation_3`, by
/// `deform_surface()` and by `deform_surface_through_volume()`.
/// \param v alpha, dimensionless: a neighbour's smoothness weight is `alpha * A / deg`, with A the
/// rest area (surface) or volume (tetrahedra) and deg the number of neighbours of the cell.
/// \return a named-parameter pack holding `v`, to pass as is or to extend with CGAL's member
/// functions (`.number_of_iterations(n)`, ...) or another named parameter.
ARAP_NAMED_PARAMETER(sr_alpha, double)

/// \brief The number of threads of the local step and of the right-hand side (default 0: every core).
///
/// 1 runs on the calling thread only. The result does not depend on it, bit for bit; without TBB
/// (`ARAP_HAS_TBB`) everything runs on the calling thread.
///
/// Read by the constructors of `Surface_deformation_3` and `Volume_deformation_3`, by
/// `deform_surface()` and by `deform_surface_through_volume()` (it sets `Solver_options::threads`).
/// \param v the number of threads, 0 for every core.
/// \return a named-parameter pack holding `v`, to pass as is or to extend with CGAL's member
/// functions (`.number_of_iterations(n)`, ...) or another named parameter.
ARAP_NAMED_PARAMETER(threads, unsigned)

/// \brief How smooth-rotation energies read the neighbours' rotations in a local step (default
/// `Smooth_rotation_update::jacobi`).
///
/// `Smooth_rotation_update::jacobi` reads those of the previous iteration, in parallel, independent of
/// the cell order; `Smooth_rotation_update::gauss_seidel` updates them in place, in cell order, on one
/// thread, as CGAL's `SRE_ARAP`. Only `SR_ARAP_tag` and `Tet_SR_ARAP_tag` use it.
///
/// Read by the constructors of `Surface_deformation_3` and `Volume_deformation_3`, by
/// `deform_surface()` and by `deform_surface_through_volume()` (it sets `Solver_options::smooth_update`).
/// \param v the update order.
/// \return a named-parameter pack holding `v`, to pass as is or to extend with CGAL's member
/// functions (`.number_of_iterations(n)`, ...) or another named parameter.
ARAP_NAMED_PARAMETER(smooth_rotation_update, Smooth_rotation_update)

/// \brief How the local-global iteration runs (default `Acceleration::none`).
///
/// `Acceleration::none` is CGAL's plain iteration, equal to it round by round;
/// `Acceleration::anderson` is Anderson acceleration with an energy safeguard: the same converged
/// shape in far fewer rounds; `Acceleration::lbfgs` and `Acceleration::newton` are L-BFGS, and
/// L-BFGS turning into Newton near the minimum, on the energy with the rotations minimised out;
/// `Acceleration::newton_krylov` is truncated Newton on it without a second factorization, and
/// `Acceleration::automatic` the fastest for the energy (@ref acceleration "the acceleration page").
///
/// Read by the constructors of `Surface_deformation_3` and `Volume_deformation_3`, by
/// `deform_surface()` and by `deform_surface_through_volume()` (it sets `Solver_options::acceleration`).
/// \param v the iteration mode.
/// \return a named-parameter pack holding `v`, to pass as is or to extend with CGAL's member
/// functions (`.number_of_iterations(n)`, ...) or another named parameter.
ARAP_NAMED_PARAMETER(acceleration, Acceleration)

/// \brief What to do with energy terms of negative weight (default `Negative_weights::keep`).
///
/// Cotangent weights are negative at obtuse angles: the single cotangents of spokes-and-rims on
/// obtuse triangles, and the weights of every volume energy at obtuse dihedral angles. `keep` uses
/// them as built (CGAL's behaviour: its results, and an energy that may not be bounded below on such
/// cells); `clamp` sets each negative term weight to 0 before factoring (a robust, no longer
/// CGAL-equal energy). Either way `solver().weights()` counts them, and `solver().fell_back_to_lu()`
/// says whether the Laplacian was not positive definite (then sparse LU replaces Cholesky).
///
/// Read by the constructors of `Surface_deformation_3` and `Volume_deformation_3`, by
/// `deform_surface()` and by `deform_surface_through_volume()` (it sets
/// `Solver_options::negative_weights`).
/// \param v keep or clamp.
/// \return a named-parameter pack holding `v`, to pass as is or to extend with CGAL's member
/// functions (`.number_of_iterations(n)`, ...) or another named parameter.
ARAP_NAMED_PARAMETER(negative_weights, Negative_weights)

// The overloads that append to a pack, defined by the same ARAP_NAMED_PARAMETER lines above.

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<double, internal_np::tolerance_t, CGAL::Named_function_parameters<T, Tag, Base> > tolerance(double v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `tolerance` to the named-parameter pack `np`: `tolerance(v, np)` is `np` plus `tolerance(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v the tolerance, dimensionless; see the single-argument overload.
/// \param np the parameters `tolerance` is added to.
/// \return the pack of `np`'s parameters and `tolerance`.

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<double, internal_np::sr_alpha_t, CGAL::Named_function_parameters<T, Tag, Base> > sr_alpha(double v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `sr_alpha` to the named-parameter pack `np`: `sr_alpha(v, np)` is `np` plus `sr_alpha(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v alpha; see the single-argument overload.
/// \param np the parameters `sr_alpha` is added to.
/// \return the pack of `np`'s parameters and `sr_alpha`.

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<unsigned, internal_np::threads_t, CGAL::Named_function_parameters<T, Tag, Base> > threads(unsigned v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `threads` to the named-parameter pack `np`: `threads(v, np)` is `np` plus `threads(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v the number of threads, 0 for every core; see the single-argument overload.
/// \param np the parameters `threads` is added to.
/// \return the pack of `np`'s parameters and `threads`.

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<Smooth_rotation_update, internal_np::smooth_rotation_update_t, CGAL::Named_function_parameters<T, Tag, Base> > smooth_rotation_update(Smooth_rotation_update v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `smooth_rotation_update` to the named-parameter pack `np`:
/// `smooth_rotation_update(v, np)` is `np` plus `smooth_rotation_update(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v the update order; see the single-argument overload.
/// \param np the parameters `smooth_rotation_update` is added to.
/// \return the pack of `np`'s parameters and `smooth_rotation_update`.

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<Acceleration, internal_np::acceleration_t, CGAL::Named_function_parameters<T, Tag, Base> > acceleration(Acceleration v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `acceleration` to the named-parameter pack `np`: `acceleration(v, np)` is `np` plus
/// `acceleration(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v the iteration mode; see the single-argument overload.
/// \param np the parameters `acceleration` is added to.
/// \return the pack of `np`'s parameters and `acceleration`.

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<Negative_weights, internal_np::negative_weights_t, CGAL::Named_function_parameters<T, Tag, Base> > negative_weights(Negative_weights v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `negative_weights` to the named-parameter pack `np`: `negative_weights(v, np)` is
/// `np` plus `negative_weights(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v keep or clamp; see the single-argument overload.
/// \param np the parameters `negative_weights` is added to.
/// \return the pack of `np`'s parameters and `negative_weights`.

/// \brief The rigidity weight of each rotation cell (default 1 everywhere): a property map whose
/// value converts to `double`, on vertices for the energies of vertex cells, on tetrahedra
/// (`cell_descriptor`) for `Tet_elements_tag`.
///
/// It scales every term of a cell: its edges in the Laplacian, its share of the right-hand side and
/// of the rotation fit, and its rotation smoothness terms. A weight of 0 frees a cell from its shape
/// (the region must stay anchored through the other cells); negative and non-finite weights make
/// `preprocess()` fail. Without the parameter nothing is scaled, and the results are bit for bit
/// those of a map of ones (@ref rigidity_and_handles).
///
/// Read by the constructors of `Surface_deformation_3` and `Volume_deformation_3` and by
/// `deform_surface()`; by the through-volume functions (`deform_surface_through_volume()`,
/// `deform_surface_through_mesh_3()`, `deform_surface_through_wrap()` and their second halves) as a
/// map on the surface's vertices, whose weights the solid's cells take by the rule of
/// @ref rigidity_and_handles "the rigidity page" (an inside vertex takes the weight of the surface
/// vertex nearest to it through the solid; a tetrahedron the mean of its four vertices').
/// \tparam PropertyMap a readable property map.
/// \param m the map.
/// \return a named-parameter pack holding `m`.
template <class PropertyMap>
CGAL::Named_function_parameters<PropertyMap, internal_np::cell_weight_map_t> cell_weight_map(const PropertyMap& m)
{
  return CGAL::Named_function_parameters<PropertyMap, internal_np::cell_weight_map_t>(m);
}

/// \brief `cell_weight_map(m)` appended to the pack `np`.
/// \tparam PropertyMap a readable property map.
/// \param m the map.
/// \param np the pack to extend.
/// \return the extended pack.
template <class PropertyMap, class T, class Tag, class Base>
CGAL::Named_function_parameters<PropertyMap, internal_np::cell_weight_map_t, CGAL::Named_function_parameters<T, Tag, Base>>
cell_weight_map(const PropertyMap& m, const CGAL::Named_function_parameters<T, Tag, Base>& np)
{
  return CGAL::Named_function_parameters<PropertyMap, internal_np::cell_weight_map_t,
                                         CGAL::Named_function_parameters<T, Tag, Base>>(m, np);
}

/// \brief The vertices that are copies of one point (default: none), as a property map from each
/// vertex to the vertex it is a copy of (itself for a vertex that is no copy).
///
/// A halfedge mesh cannot hold a non-manifold vertex (where separate sheets of faces meet) nor an
/// edge between faces of opposite orientations: CGAL's repairs split such points into copies, one per
/// sheet (`CGAL::Polygon_mesh_processing::duplicate_non_manifold_vertices()` lists them with its
/// `output_iterator` parameter; `orient_polygon_soup()` appends them to the points). With this map
/// the deformation keeps each copy's one-ring as its own rotation cell and gives all copies of a point
/// one position, their original's: the energy is that of the unrepaired surface. A copy and its
/// original must have the same status (both in the ROI or not, both control vertices or not), else
/// `preprocess()` fails with `Deformation_status::inconsistent_copies`; the original's target counts.
///
/// Read by the constructor of `Surface_deformation_3` and by `deform_surface()`, which throw `std::invalid_argument` if an original is itself a copy.
/// \tparam PropertyMap a readable property map, key and value `vertex_descriptor`.
/// \param m the map.
/// \return a named-parameter pack holding `m`.
template <class PropertyMap>
CGAL::Named_function_parameters<PropertyMap, internal_np::vertex_copy_map_t> vertex_copy_map(const PropertyMap& m)
{
  return CGAL::Named_function_parameters<PropertyMap, internal_np::vertex_copy_map_t>(m);
}

/// \brief `vertex_copy_map(m)` appended to the pack `np`.
/// \tparam PropertyMap a readable property map, key and value `vertex_descriptor`.
/// \param m the map.
/// \param np the pack to extend.
/// \return the extended pack.
template <class PropertyMap, class T, class Tag, class Base>
CGAL::Named_function_parameters<PropertyMap, internal_np::vertex_copy_map_t, CGAL::Named_function_parameters<T, Tag, Base>>
vertex_copy_map(const PropertyMap& m, const CGAL::Named_function_parameters<T, Tag, Base>& np)
{
  return CGAL::Named_function_parameters<PropertyMap, internal_np::vertex_copy_map_t,
                                         CGAL::Named_function_parameters<T, Tag, Base>>(m, np);
}

/// \brief The weights that make the controls of `deform_surface()` and of the through-volume
/// functions soft (default: hard controls).
///
/// One positive weight per control vertex, in their order: the control pulls its vertex with the
/// handle term `weight * s * |q - target|^2` instead of pinning it (`insert_soft_control_vertex()`,
/// @ref rigidity_and_handles). Through the volume the control's vertex of the solid is soft.
/// \param v the weights, one per control vertex.
/// \return a named-parameter pack holding `v`.
ARAP_NAMED_PARAMETER(soft_controls, std::vector<double>)

/// \brief Soft control points on faces of the surface (default: none): each adds the handle term
/// `weight * s * |b_0 q_0 + b_1 q_1 + b_2 q_2 - target|^2` of a point of a triangle face
/// (`Surface_deformation_3::insert_soft_control_point()`, @ref rigidity_and_handles).
///
/// Read by `deform_surface()`, and by the through-volume functions (`deform_surface_through_volume()`,
/// `deform_surface_through_mesh_3()`, `deform_surface_through_wrap()` and their second halves), for
/// which the face's vertices are vertices of the solid: the point is one of the solid's
/// (`Volume_deformation_3::insert_soft_control_point()` on a triangle).
/// \tparam PointHandleRange a range of points with the members of `IO::Point_handle` (what the
/// tool's `--point-handles` file gives, `IO::read_point_handles()`): `face` (an index by the
/// surface's face index map), `b` (three barycentric coordinates, for the face's vertices in the order
/// of `CGAL::vertices_around_face(halfedge(f, tm), tm)`), `target` (three coordinates) and `weight`
/// (positive and finite), e.g. `std::vector<ARAP::IO::Point_handle>`.
/// \param points the points.
/// \return a named-parameter pack holding `points`.
template <class PointHandleRange>
CGAL::Named_function_parameters<PointHandleRange, internal_np::point_handles_t> point_handles(const PointHandleRange& points)
{
  return CGAL::Named_function_parameters<PointHandleRange, internal_np::point_handles_t>(points);
}

/// \brief `point_handles(points)` appended to the pack `np`.
/// \tparam PointHandleRange as for the single-argument overload.
/// \param points the points.
/// \param np the pack to extend.
/// \return the extended pack.
template <class PointHandleRange, class T, class Tag, class Base>
CGAL::Named_function_parameters<PointHandleRange, internal_np::point_handles_t, CGAL::Named_function_parameters<T, Tag, Base>>
point_handles(const PointHandleRange& points, const CGAL::Named_function_parameters<T, Tag, Base>& np)
{
  return CGAL::Named_function_parameters<PointHandleRange, internal_np::point_handles_t,
                                         CGAL::Named_function_parameters<T, Tag, Base>>(points, np);
}

/// \brief The distance rule (default 0: off): stop when the estimated distance of the shape to the
/// energy's minimum is at most `v` times the bounding-box diagonal (`Solver_options::converge_to`,
/// @ref acceleration "the acceleration page"); `tolerance` is then not read.
///
/// `ARAP::recommended_converge_to` (1e-4) with `Acceleration::automatic` reaches the minimum
/// soonest. Read by the constructors of `Surface_deformation_3` and `Volume_deformation_3`, by
/// `deform_surface()` and by `deform_surface_through_volume()`.
/// \param v the bound, a fraction of the diagonal; 0 (or less) keeps CGAL's relative-energy rule.
/// \return a named-parameter pack holding `v`.
ARAP_NAMED_PARAMETER(converge_to, double)

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<double, internal_np::converge_to_t, CGAL::Named_function_parameters<T, Tag, Base> > converge_to(double v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `converge_to` to the named-parameter pack `np`: `converge_to(v, np)` is `np` plus `converge_to(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v the bound; see the single-argument overload.
/// \param np the parameters `converge_to` is added to.
/// \return the pack of `np`'s parameters and `converge_to`.

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<std::vector<double>, internal_np::soft_controls_t, CGAL::Named_function_parameters<T, Tag, Base> > soft_controls(std::vector<double> v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `soft_controls` to the named-parameter pack `np`: `soft_controls(v, np)` is `np` plus `soft_controls(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v the weights, one per control vertex; see the single-argument overload.
/// \param np the parameters `soft_controls` is added to.
/// \return the pack of `np`'s parameters and `soft_controls`.

// ---- The weights of the surface energies ----

/// \brief The weights of a surface energy: cotangent (the default), intrinsic Delaunay or uniform.
///
/// Read by the constructor of `Surface_deformation_3`; anything but `Edge_weights::cotangent` needs
/// the energy's default weight calculator.
/// \param v the weights.
/// \return a named-parameter pack holding `v`, to pass as is or to extend with CGAL's member
/// functions or another named parameter.
ARAP_NAMED_PARAMETER(weights, Edge_weights)

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<Edge_weights, internal_np::weights_t, CGAL::Named_function_parameters<T, Tag, Base> > weights(Edge_weights v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `weights` to the named-parameter pack `np`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v the weights; see the single-argument overload.
/// \param np the parameters `weights` is added to.
/// \return the pack of `np`'s parameters and `weights`.

// ---- Parts of the region that nothing holds ----

/// \brief What preprocessing does with a part of the region of interest that nothing holds: fail, as
/// CGAL does (the default), or keep it in place.
///
/// Read by the constructors of `Surface_deformation_3` and `Volume_deformation_3`, as
/// `set_unconstrained_parts()`.
/// \param v fail or keep.
/// \return a named-parameter pack holding `v`, to pass as is or to extend with CGAL's member
/// functions or another named parameter.
ARAP_NAMED_PARAMETER(unconstrained_parts, Unconstrained_parts)

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<Unconstrained_parts, internal_np::unconstrained_parts_t, CGAL::Named_function_parameters<T, Tag, Base> > unconstrained_parts(Unconstrained_parts v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `unconstrained_parts` to the named-parameter pack `np`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v fail or keep; see the single-argument overload.
/// \param np the parameters `unconstrained_parts` is added to.
/// \return the pack of `np`'s parameters and `unconstrained_parts`.

// ---- TetGen (`tetrahedralize()`) ----

/// \brief Upper bound on the radius-edge ratio of the tetrahedra (TetGen `-q`). Default 2, TetGen's own
/// `-q` default.
///
/// A lower bound asks TetGen for better-shaped tetrahedra, which it gets by adding Steiner points.
/// 0 (or less) adds no `q` switch: no
/// quality refinement, slivers allowed. A value between 0 and 1 is refused (`Tetrahedralization_error`
/// with reason `invalid_switches`), as TetGen may not terminate on it.
///
/// Read by `tetrahedralize()` and by `deform_surface_through_volume()`, which passes its named
/// parameters on to it; ignored when `tetgen_switches` is given.
/// \param v the bound, dimensionless; at least 1, or 0 for none.
/// \return a named-parameter pack holding `v`, to pass as is or to extend with CGAL's member
/// functions (`.vertex_point_map(vpm)`, ...) or another named parameter.
ARAP_NAMED_PARAMETER(radius_edge_ratio, double)

/// \brief Upper bound on the volume of a tetrahedron (TetGen `-a`). Default 0: none.
///
/// Use it for a finer mesh of the inside: TetGen adds Steiner points until no tetrahedron is larger.
/// 0 (or less) adds no `a` switch.
///
/// Read by `tetrahedralize()` and by `deform_surface_through_volume()`, which passes its named
/// parameters on to it; ignored when `tetgen_switches` is given.
/// \param v the bound, in the surface's units cubed; 0 for none.
/// \return a named-parameter pack holding `v`, to pass as is or to extend with CGAL's member
/// functions (`.vertex_point_map(vpm)`, ...) or another named parameter.
ARAP_NAMED_PARAMETER(maximum_volume, double)

/// \brief No Steiner point on the surface (TetGen `-Y`). Default true.
///
/// With it the surface's triangles are faces of the mesh and it has no vertex but the surface's on
/// it; false lets TetGen split surface triangles, the surface vertices still come first.
///
/// Read by `tetrahedralize()` and by `deform_surface_through_volume()`, which passes its named
/// parameters on to it; ignored when `tetgen_switches` is given.
/// \param v true to preserve the surface (add `Y`), false not to.
/// \return a named-parameter pack holding `v`, to pass as is or to extend with CGAL's member
/// functions (`.vertex_point_map(vpm)`, ...) or another named parameter.
ARAP_NAMED_PARAMETER(preserve_surface, bool)

/// \brief No TetGen output on stdout (TetGen `-Q`). Default true.
///
/// Read by `tetrahedralize()` and by `deform_surface_through_volume()`, which passes its named
/// parameters on to it; ignored when `tetgen_switches` is given.
/// \param v true to silence TetGen (add `Q`), false to let it print its progress.
/// \return a named-parameter pack holding `v`, to pass as is or to extend with CGAL's member
/// functions (`.vertex_point_map(vpm)`, ...) or another named parameter.
ARAP_NAMED_PARAMETER(tetgen_quiet, bool)

/// \brief TetGen's switches as one string, used as is instead of those the four parameters above build
/// (the tool's `--tetgen SWITCHES`), e.g. "pq1.2a0.001YQ".
///
/// For TetGen switches the other parameters do not offer. Nothing is added to them (not even the
/// `pzJ` of the built switches), and an empty string counts as not given. `tetgen_switches_problem()`
/// checks them before TetGen runs: switches it refuses (without `p`, with `r`, `d`, `c`, `g`, `k`,
/// `h`, ..., a volume bound of 0 or a radius-edge bound below 1) throw a `Tetrahedralization_error`
/// with reason `invalid_switches`.
///
/// Read by `tetrahedralize()` and by `deform_surface_through_volume()`, which passes its named
/// parameters on to it.
/// \param v the switches, without a leading `-`.
/// \return a named-parameter pack holding `v`, to pass as is or to extend with CGAL's member
/// functions (`.vertex_point_map(vpm)`, ...) or another named parameter.
ARAP_NAMED_PARAMETER(tetgen_switches, std::string)

// The overloads that append to a pack, defined by the same ARAP_NAMED_PARAMETER lines above.

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<double, internal_np::radius_edge_ratio_t, CGAL::Named_function_parameters<T, Tag, Base> > radius_edge_ratio(double v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `radius_edge_ratio` to the named-parameter pack `np`: `radius_edge_ratio(v, np)` is
/// `np` plus `radius_edge_ratio(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v the bound, dimensionless; see the single-argument overload.
/// \param np the parameters `radius_edge_ratio` is added to.
/// \return the pack of `np`'s parameters and `radius_edge_ratio`.

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<double, internal_np::maximum_volume_t, CGAL::Named_function_parameters<T, Tag, Base> > maximum_volume(double v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `maximum_volume` to the named-parameter pack `np`: `maximum_volume(v, np)` is `np`
/// plus `maximum_volume(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v the bound, in the surface's units cubed; see the single-argument overload.
/// \param np the parameters `maximum_volume` is added to.
/// \return the pack of `np`'s parameters and `maximum_volume`.

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<bool, internal_np::preserve_surface_t, CGAL::Named_function_parameters<T, Tag, Base> > preserve_surface(bool v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `preserve_surface` to the named-parameter pack `np`: `preserve_surface(v, np)` is
/// `np` plus `preserve_surface(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v whether to preserve the surface; see the single-argument overload.
/// \param np the parameters `preserve_surface` is added to.
/// \return the pack of `np`'s parameters and `preserve_surface`.

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<bool, internal_np::tetgen_quiet_t, CGAL::Named_function_parameters<T, Tag, Base> > tetgen_quiet(bool v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `tetgen_quiet` to the named-parameter pack `np`: `tetgen_quiet(v, np)` is `np` plus
/// `tetgen_quiet(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v whether to silence TetGen; see the single-argument overload.
/// \param np the parameters `tetgen_quiet` is added to.
/// \return the pack of `np`'s parameters and `tetgen_quiet`.

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<std::string, internal_np::tetgen_switches_t, CGAL::Named_function_parameters<T, Tag, Base> > tetgen_switches(std::string v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `tetgen_switches` to the named-parameter pack `np`: `tetgen_switches(v, np)` is
/// `np` plus `tetgen_switches(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v the switches; see the single-argument overload.
/// \param np the parameters `tetgen_switches` is added to.
/// \return the pack of `np`'s parameters and `tetgen_switches`.

// ---- CGAL's Mesh_3 (`mesh_3_tetrahedralize()`) ----

/// \brief The size of Mesh_3's tetrahedra and boundary triangles (`CGAL::Mesh_criteria_3`'s
/// `cell_size` and `facet_size`), in the surface's units. Default 0: twice the mean edge length of the
/// surface, which gives about as many tetrahedra as TetGen's default switches on the Botsch08 models.
///
/// A smaller size gives more interior vertices (more tetrahedra, longer runs, a stiffer solid
/// closer to the continuum); a larger one fewer. Read by `mesh_3_tetrahedralize()` and
/// `deform_surface_through_mesh_3()`.
/// \param v the size, greater than 0, or 0 for the default.
/// \return a named-parameter pack holding `v`.
ARAP_NAMED_PARAMETER(mesh_3_cell_size, double)

/// \brief The largest distance between Mesh_3's boundary triangles and the surface
/// (`CGAL::Mesh_criteria_3`'s `facet_distance`), in the surface's units. Default 0: a tenth of the
/// cell size.
///
/// It shapes where Mesh_3 puts its interior vertices near curved parts of the surface; Mesh_3's
/// boundary vertices themselves are replaced by the surface's. Read by `mesh_3_tetrahedralize()` and
/// `deform_surface_through_mesh_3()`.
/// \param v the distance, greater than 0, or 0 for the default.
/// \return a named-parameter pack holding `v`.
ARAP_NAMED_PARAMETER(mesh_3_facet_distance, double)

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<double, internal_np::mesh_3_cell_size_t, CGAL::Named_function_parameters<T, Tag, Base> > mesh_3_cell_size(double v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `mesh_3_cell_size` to the named-parameter pack `np`: `mesh_3_cell_size(v, np)` is `np`
/// plus `mesh_3_cell_size(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v the size; see the single-argument overload.
/// \param np the parameters `mesh_3_cell_size` is added to.
/// \return the pack of `np`'s parameters and `mesh_3_cell_size`.

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<double, internal_np::mesh_3_facet_distance_t, CGAL::Named_function_parameters<T, Tag, Base> > mesh_3_facet_distance(double v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `mesh_3_facet_distance` to the named-parameter pack `np`: `mesh_3_facet_distance(v, np)`
/// is `np` plus `mesh_3_facet_distance(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v the distance; see the single-argument overload.
/// \param np the parameters `mesh_3_facet_distance` is added to.
/// \return the pack of `np`'s parameters and `mesh_3_facet_distance`.

// ---- The alpha wrap (`wrap_and_tetrahedralize()`) ----

/// \brief The alpha of the alpha wrap (`CGAL::alpha_wrap_3()`), in the surface's units. Default 0:
/// the diagonal of the surface's bounding box divided by 20.
///
/// The wrap does not enter cavities narrower than about alpha: a smaller alpha follows the surface
/// more closely (more wrap faces, more tetrahedra, longer runs), a larger one glues nearby parts
/// into one solid, which then deform together.
/// Read by `wrap_and_tetrahedralize()` and `deform_surface_through_wrap()`.
/// \param v the alpha, greater than 0, or 0 for the default.
/// \return a named-parameter pack holding `v`.
ARAP_NAMED_PARAMETER(wrap_alpha, double)

/// \brief The offset of the alpha wrap: its distance from the surface, in the surface's units. Default
/// 0: alpha divided by 30 (CGAL's default ratio; the bounding box diagonal over 600 with the default alpha).
///
/// Every input vertex lies inside the wrap by about the offset; a very small offset makes thin
/// tetrahedra between the input vertices and the wrap.
/// Read by `wrap_and_tetrahedralize()` and `deform_surface_through_wrap()`.
/// \param v the offset, greater than 0, or 0 for the default.
/// \return a named-parameter pack holding `v`.
ARAP_NAMED_PARAMETER(wrap_offset, double)

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<double, internal_np::wrap_alpha_t, CGAL::Named_function_parameters<T, Tag, Base> > wrap_alpha(double v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `wrap_alpha` to the named-parameter pack `np`: `wrap_alpha(v, np)` is `np` plus `wrap_alpha(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v the alpha; see the single-argument overload.
/// \param np the parameters `wrap_alpha` is added to.
/// \return the pack of `np`'s parameters and `wrap_alpha`.

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<double, internal_np::wrap_offset_t, CGAL::Named_function_parameters<T, Tag, Base> > wrap_offset(double v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `wrap_offset` to the named-parameter pack `np`: `wrap_offset(v, np)` is `np` plus `wrap_offset(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v the offset; see the single-argument overload.
/// \param np the parameters `wrap_offset` is added to.
/// \return the pack of `np`'s parameters and `wrap_offset`.

// ---- The one-off functions through a volume ----

/// \brief The progress callback of `deform_surface_through_volume()` and its siblings (none by default).
///
/// It is called after every round with its number and the energy after it, e.g. to show progress on a
/// long deformation. A callback makes every round evaluate the energy (about the cost of a local step).
/// \param v the callback.
/// \return a named-parameter pack holding `v`.
ARAP_NAMED_PARAMETER(progress, Progress_callback)
/// \brief Whether `deform_surface_through_volume()` and its siblings record the energy after every round (default true).
///
/// The energies go to `Through_volume_report::energy_trace`; evaluating them costs about a local step
/// per round.
/// \param v false to skip the trace and its cost.
/// \return a named-parameter pack holding `v`.
ARAP_NAMED_PARAMETER(record_energy, bool)

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<Progress_callback, internal_np::progress_t, CGAL::Named_function_parameters<T, Tag, Base> > progress(Progress_callback v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `progress` to the named-parameter pack `np`: `progress(v, np)` is `np` plus `progress(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v the callback; see the single-argument overload.
/// \param np the parameters `progress` is added to.
/// \return the pack of `np`'s parameters and `progress`.

/// \fn template <class T, class Tag, class Base> CGAL::Named_function_parameters<bool, internal_np::record_energy_t, CGAL::Named_function_parameters<T, Tag, Base> > record_energy(bool v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
/// \brief Appends `record_energy` to the named-parameter pack `np`: `record_energy(v, np)` is `np` plus
/// `record_energy(v)`.
/// \tparam T,Tag,Base the type of the pack `np` (deduced).
/// \param v whether to record the energy; see the single-argument overload.
/// \param np the parameters `record_energy` is added to.
/// \return the pack of `np`'s parameters and `record_energy`.

} // namespace parameters
} // namespace ARAP

#endif // ARAP_PARAMETERS_H
