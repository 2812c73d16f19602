// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_SURFACE_H
#define ARAP_DEFORM_SURFACE_H

/// \file deform_surface.h
/// \brief One call, one deformation: for a user who does not need the stateful `Surface_deformation_3`.

#include <ARAP/Surface_deformation_3.h>

#include <cstddef>
#include <iterator>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace ARAP {

/// \ingroup PkgARAPRef
/// \brief Deforms `tm` in place, in one call: the vertices of `roi` are free, those of `controls` go to
/// `targets` (same order and length), the vertices around the ROI stay fixed.
///
/// It is `Surface_deformation_3` used once: insert the ROI and the controls, `preprocess()`, set the
/// targets, `deform(iterations, tolerance)`. Use the class instead to move the targets several times
/// on one factorization (interactive editing).
///
/// \tparam EnergyTag `Spokes_tag`, `Spokes_and_rims_tag` (default) or `SR_ARAP_tag`.
/// \tparam TriangleMesh a model of `FaceGraph` and `HalfedgeListGraph` with triangle faces.
/// \tparam VertexRange a range of vertex descriptors of `TriangleMesh`.
/// \tparam ControlRange a range of vertex descriptors of `TriangleMesh`.
/// \tparam PointRange a range of points of the vertex point map's value type.
/// \tparam NamedParameters a sequence of named parameters (deduced).
/// \param tm the mesh, deformed in place through the vertex point map.
/// \param roi the free vertices of the region of interest.
/// \param controls the control vertices; they are in the region of interest whether `roi` has them or not.
/// \param targets the target of each control vertex, in the order of `controls`.
/// \param np optional named parameters:
/// | name | type | default | meaning |
/// |---|---|---|---|
/// | `CGAL::parameters::vertex_point_map` | read-write property map vertex -> point | `get(CGAL::vertex_point, tm)` | the positions read and written |
/// | `CGAL::parameters::vertex_index_map` | readable map vertex -> `std::size_t` in `[0, num_vertices(tm))` | the mesh's, initialized if needed | distinct indices of the vertices |
/// | `CGAL::parameters::geom_traits` | a kernel whose `construct_point_3_object()(x, y, z)` makes a point | none: `Point(x, y, z)` | how deformed positions are made |
/// | `CGAL::parameters::weight_calculator` | the `Weight_calculator` of `Surface_deformation_traits<TriangleMesh, EnergyTag>` | default-constructed | the halfedge weights |
/// | `CGAL::parameters::number_of_iterations` | `unsigned` | 5 | the maximum number of local-global rounds |
/// | `ARAP::parameters::tolerance` | `double` | 1e-4 | stop when the relative energy change is below it; 0: run every round |
/// | `ARAP::parameters::sr_alpha` | `double` | 0.02 | weight of the rotation smoothness term (`SR_ARAP_tag` only) |
/// | `ARAP::parameters::threads` | `unsigned` | 0 (every core) | threads of the local step; the result does not depend on it |
/// | `ARAP::parameters::smooth_rotation_update` | `Smooth_rotation_update` | `jacobi` | SR-ARAP's update order |
/// | `ARAP::parameters::acceleration` | `Acceleration` | `none` | plain, Anderson-accelerated, L-BFGS or Newton iteration |
/// | `ARAP::parameters::negative_weights` | `Negative_weights` | `keep` | keep or clamp negative cotangent term weights |
/// | `ARAP::parameters::cell_weight_map` | a property map on vertices | 1 everywhere | the rigidity weight of each vertex cell |
/// | `ARAP::parameters::vertex_copy_map` | a property map vertex -> vertex | every vertex its own | the copies of one point (a repaired non-manifold vertex), which share its position |
/// | `ARAP::parameters::soft_controls` | `std::vector<double>` | empty: hard controls | one weight per control vertex, making it soft (`insert_soft_control_vertex()`) |
/// | `ARAP::parameters::point_handles` | a range of `IO::Point_handle` | none | soft control points on triangle faces (faces by `face_index_map`; `insert_soft_control_point()`) |
///
/// \returns what the iteration did: rounds run, whether the stopping rule was met, Anderson fallbacks.
/// \throws std::invalid_argument if `controls` and `targets` differ in length, `soft_controls`
/// does not give one positive finite weight per control vertex, or a point handle is not on a
/// triangle face or not as `IO::Point_handle` says.
/// \throws Deformation_error if the input cannot be deformed (empty ROI, non-finite coordinates,
/// non-triangle or degenerate faces, a free region with no constraint, a non-finite result, ...);
/// `tm` is then unchanged.
template <class EnergyTag = Default_surface_energy, class TriangleMesh, class VertexRange, class ControlRange,
          class PointRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Run_report deform_surface(TriangleMesh& tm, const VertexRange& roi, const ControlRange& controls,
                          const PointRange& targets, const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::type Vpm;
  Surface_deformation_3<TriangleMesh, EnergyTag, Vpm> deformation(tm, np);
  if(std::distance(std::begin(controls), std::end(controls)) != std::distance(std::begin(targets), std::end(targets)))
    throw std::invalid_argument("deform_surface: controls and targets differ in length");
  deformation.insert_roi_vertices(std::begin(roi), std::end(roi));
  const std::vector<double> soft = CGAL::parameters::choose_parameter(
    CGAL::parameters::get_parameter(np, internal_np::soft_controls), std::vector<double>());
  if(soft.empty())
    deformation.insert_control_vertices(std::begin(controls), std::end(controls));
  else
  {
    if(std::ptrdiff_t(soft.size()) != std::distance(std::begin(controls), std::end(controls)))
      throw std::invalid_argument("deform_surface: soft_controls has " + std::to_string(soft.size()) +
                                  " weights; give one per control vertex");
    std::size_t k = 0;
    for(auto c = std::begin(controls); c != std::end(controls); ++c)
      deformation.insert_soft_control_vertex(*c, soft[k++]);
  }
  if constexpr(!std::is_same<typename CGAL::internal_np::Lookup_named_param_def<
                               internal_np::point_handles_t, NamedParameters, CGAL::internal_np::Param_not_found>::type,
                             CGAL::internal_np::Param_not_found>::value)
  {
    const auto& points = CGAL::parameters::get_parameter_reference(np, internal_np::point_handles);
    typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
    const auto fim = CGAL::get_initialized_face_index_map(tm, np);
    std::vector<face_descriptor> face_of(static_cast<std::size_t>(num_faces(tm)));
    for(face_descriptor f : faces(tm))
      face_of[static_cast<std::size_t>(get(fim, f))] = f;
    for(const auto& h : points)
    {
      if(h.face >= face_of.size())
        throw std::invalid_argument("deform_surface: a point handle is on face " + std::to_string(h.face) +
                                    ", but the mesh has " + std::to_string(face_of.size()) + " faces");
      const std::size_t k =
        deformation.insert_soft_control_point(face_of[h.face], {double(h.b[0]), double(h.b[1]), double(h.b[2])}, h.weight);
      deformation.set_soft_point_target(k, typename decltype(deformation)::Point(h.target[0], h.target[1], h.target[2]));
    }
  }
  if(!deformation.preprocess())
    throw Deformation_error(deformation.last_report());
  auto t = std::begin(targets);
  for(auto c = std::begin(controls); c != std::end(controls); ++c, ++t)
    deformation.set_target_position(*c, *t);
  const unsigned iterations =
    CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::number_of_iterations), cgal_deform_policy.iterations);
  const double tolerance =
    CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::tolerance), cgal_deform_policy.tolerance);
  if(!deformation.deform(iterations, tolerance))
    throw Deformation_error(deformation.last_report());
  return deformation.last_run();
}

} // namespace ARAP

#endif // ARAP_DEFORM_SURFACE_H
