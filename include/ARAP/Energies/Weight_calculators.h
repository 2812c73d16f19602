// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_WEIGHT_CALCULATORS_H
#define ARAP_WEIGHT_CALCULATORS_H

/// \file Energies/Weight_calculators.h
/// \brief Weight calculators of the package's own, models of CGAL's `SurfaceMeshDeformationWeights`
/// beside CGAL's cotangent weights: uniform weights, and weights read from a property map.

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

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

} // namespace ARAP

#endif // ARAP_WEIGHT_CALCULATORS_H
