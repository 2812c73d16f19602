// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_PARAMETERS_H
#define ARAP_PARAMETERS_H

/// \file parameters.h
/// \brief The package's own named parameters.
///
/// They combine with CGAL's (`CGAL::parameters::...`): every function below has a second overload
/// that appends to an existing parameter pack, e.g.
/// `ARAP::parameters::tolerance(1e-6, CGAL::parameters::vertex_point_map(vpm))`, and a pack started
/// here takes CGAL's member functions, e.g. `ARAP::parameters::tolerance(1e-6).number_of_iterations(50)`.

#include <ARAP/Solver_options.h>

#include <CGAL/Named_function_parameters.h>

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
enum converge_to_t { converge_to };
} // namespace internal_np

namespace parameters {

// Defines ARAP::parameters::NAME(value) and NAME(value, pack); the other headers that add named
// parameters (tetrahedralize.h, deform_surface_through_volume.h) use it too.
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
/// L-BFGS turning into Newton near the minimum, on the energy with the rotations minimised out
/// (@ref acceleration "the acceleration page").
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
/// `deform_surface()`.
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

/// \brief The weights that make the controls of `deform_surface()` soft (default: hard controls).
///
/// One positive weight per control vertex, in their order: the control pulls its vertex with the
/// handle term `weight * s * |q - target|^2` instead of pinning it (`insert_soft_control_vertex()`,
/// @ref rigidity_and_handles).
/// \param v the weights, one per control vertex.
/// \return a named-parameter pack holding `v`.
ARAP_NAMED_PARAMETER(soft_controls, std::vector<double>)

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

} // namespace parameters
} // namespace ARAP

#endif // ARAP_PARAMETERS_H
