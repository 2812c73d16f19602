// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_SOLID_HANDLES_H
#define ARAP_INTERNAL_SOLID_HANDLES_H

/// \file Fronts/internal/Solid_handles.h
/// \brief The rigidity weights, soft controls and point handles a user gives on a surface, checked,
/// and carried to the solid that deforms it (`deform_surface_through_volume()` and its siblings).

#include <ARAP/Deformation_status.h>
#include <ARAP/Solver/Energy_terms.h>
#include <ARAP/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <iterator>
#include <limits>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace ARAP {
namespace internal {

// What the energy's terms beyond the cells' hard controls are in the solid's terms: the rigidity
// weight of each tetrahedral vertex, the weights of soft controls, and the soft points. The surface's
// are read and checked by the functions below, then carried to the solid's vertices by each path.
struct Solid_handles
{
  // By tetrahedral vertex; empty: no cell_weight_map (nothing is scaled).
  std::vector<double> vertex_rigidity;
  // By control vertex, in their order; empty: hard controls.
  std::vector<double> soft_controls;
  // A soft point of the solid: on three vertices (a triangle), or in tetrahedron `cell` (then
  // `vertex` is empty and `b` has its four coordinates in the cell's vertex order).
  struct Point
  {
    std::vector<std::size_t> vertex;
    std::vector<double> b;
    Eigen::Vector3d target;
    double weight;
    std::size_t cell = 0;
  };
  std::vector<Point> points;
};

template <class NamedParameters, class Tag>
constexpr bool has_parameter()
{
  return !std::is_same<typename CGAL::internal_np::Lookup_named_param_def<Tag, NamedParameters,
                                                                          CGAL::internal_np::Param_not_found>::type,
                       CGAL::internal_np::Param_not_found>::value;
}

// The rigidity weights of cell_weight_map on the surface's vertices, by vertex index, checked
// (finite, non-negative: Deformation_error otherwise, as a front's preprocess() says); empty without
// the parameter.
template <class TriangleMesh, class VertexIndexMap, class NamedParameters>
std::vector<double> surface_rigidity(TriangleMesh& surface, const VertexIndexMap& vim, const NamedParameters& np)
{
  std::vector<double> w;
  if constexpr(has_parameter<NamedParameters, internal_np::cell_weight_map_t>())
  {
    const auto map = CGAL::parameters::get_parameter(np, internal_np::cell_weight_map);
    w.assign(static_cast<std::size_t>(num_vertices(surface)), 0.0);
    for(auto v : vertices(surface))
    {
      const std::size_t i = static_cast<std::size_t>(get(vim, v));
      w[i] = double(get(map, v));
      if(!(w[i] >= 0) || !std::isfinite(w[i]))
      {
        std::ostringstream msg;
        msg << "the rigidity weight of surface vertex " << i << " is " << w[i]
            << "; rigidity weights must be finite and non-negative";
        throw Deformation_error(Deformation_report::failure(Deformation_status::non_finite_input, msg.str()));
      }
    }
  }
  return w;
}

// The soft_controls weights, one positive finite weight per control (std::invalid_argument naming
// `function` otherwise, as deform_surface() says); empty without the parameter.
template <class NamedParameters>
std::vector<double> soft_control_weights(const NamedParameters& np, std::size_t controls, const char* function)
{
  std::vector<double> soft = CGAL::parameters::choose_parameter(
    CGAL::parameters::get_parameter(np, internal_np::soft_controls), std::vector<double>());
  if(!soft.empty() && soft.size() != controls)
    throw std::invalid_argument(std::string(function) + ": soft_controls has " + std::to_string(soft.size()) +
                                " weights; give one per control vertex");
  for(double w : soft)
    Soft_handles::check_weight(w, "soft control vertex");
  return soft;
}

// The point_handles on the surface's faces as points on three surface vertex indices, checked
// (std::invalid_argument naming `function`: a face out of range or not a triangle, coordinates that
// are not finite or do not sum to 1, a weight that is not positive and finite, a target that is not
// finite).
template <class TriangleMesh, class VertexIndexMap, class NamedParameters>
std::vector<Solid_handles::Point> surface_points(TriangleMesh& surface, const VertexIndexMap& vim,
                                                 const NamedParameters& np, const char* function)
{
  std::vector<Solid_handles::Point> points;
  if constexpr(has_parameter<NamedParameters, internal_np::point_handles_t>())
  {
    const auto& handles = CGAL::parameters::get_parameter_reference(np, internal_np::point_handles);
    typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
    const auto fim = CGAL::get_initialized_face_index_map(surface, np);
    std::vector<face_descriptor> face_of(static_cast<std::size_t>(num_faces(surface)));
    for(face_descriptor f : faces(surface))
      face_of[static_cast<std::size_t>(get(fim, f))] = f;
    std::size_t k = 0;
    for(auto it = std::begin(handles); it != std::end(handles); ++it, ++k)
    {
      const auto& h = *it;
      const std::string what = std::string(function) + ": point handle " + std::to_string(k) + " ";
      if(h.face >= face_of.size())
        throw std::invalid_argument(what + "is on face " + std::to_string(h.face) + ", but the surface has " +
                                    std::to_string(face_of.size()) + " faces");
      Soft_handles::check_weight(h.weight, "soft control point");
      const double sum = h.b[0] + h.b[1] + h.b[2];
      if(!std::isfinite(h.b[0]) || !std::isfinite(h.b[1]) || !std::isfinite(h.b[2]) ||
         !(std::abs(sum - 1.0) <= Soft_constraint::barycentric_tolerance))
        throw std::invalid_argument(what + "has barycentric coordinates that are not finite or do not sum to 1 "
                                           "(within 1e-9)");
      Solid_handles::Point p{{}, {h.b[0], h.b[1], h.b[2]}, Eigen::Vector3d(h.target[0], h.target[1], h.target[2]), h.weight};
      if(!p.target.allFinite())
        throw std::invalid_argument(what + "has a target that is not finite");
      for(auto v : CGAL::vertices_around_face(halfedge(face_of[h.face], surface), surface))
        p.vertex.push_back(static_cast<std::size_t>(get(vim, v)));
      if(p.vertex.size() != 3)
        throw std::invalid_argument(what + "is on face " + std::to_string(h.face) + ", which has " +
                                    std::to_string(p.vertex.size()) + " vertices; point handles lie on triangle faces");
      points.push_back(std::move(p));
    }
  }
  return points;
}

// The rigidity weight of every vertex of `volume` from those of `known` (NaN: none): a vertex without
// one takes the weight of the nearest vertex with one along the mesh's edges (rest lengths; a tie
// goes to the lower index), so that a uniform weight stays uniform to the bit and a part's inside is
// as stiff as its own surface. A part of the mesh without a known vertex gets 1.
template <class Tet_mesh>
std::vector<double> solid_vertex_weights(const Tet_mesh& volume, std::vector<double> known)
{
  const std::size_t m = volume.number_of_vertices();
  std::vector<std::vector<std::size_t>> adjacent(m);
  for(const auto& c : volume.cells())
    for(std::size_t a = 0; a < 4; ++a)
      for(std::size_t b = 0; b < 4; ++b)
        if(a != b)
          adjacent[c[a]].push_back(c[b]);
  for(std::vector<std::size_t>& list : adjacent)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> distance(m, infinity);
  std::vector<std::size_t> source(m, m);
  typedef std::tuple<double, std::size_t, std::size_t> Entry; // distance, source, vertex
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for(std::size_t v = 0; v < m; ++v)
    if(!std::isnan(known[v]))
    {
      distance[v] = 0;
      source[v] = v;
      queue.emplace(0.0, v, v);
    }
  auto position = [&](std::size_t v) {
    const auto& p = volume.point(v);
    return Eigen::Vector3d(CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2]));
  };
  while(!queue.empty())
  {
    const auto [d, from, v] = queue.top();
    queue.pop();
    if(d != distance[v] || from != source[v])
      continue;
    for(std::size_t u : adjacent[v])
    {
      const double du = d + (position(u) - position(v)).norm();
      if(du < distance[u] || (du == distance[u] && from < source[u]))
      {
        distance[u] = du;
        source[u] = from;
        queue.emplace(du, from, u);
      }
    }
  }
  for(std::size_t v = 0; v < m; ++v)
    if(std::isnan(known[v]))
      known[v] = source[v] < m ? known[source[v]] : 1.0;
  return known;
}

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_SOLID_HANDLES_H
