// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_TETRAHEDRALIZATION_ERROR_H
#define ARAP_TETRAHEDRALIZATION_ERROR_H

/// \file Meshing/Tetrahedralization_error.h
/// \brief What the meshers of a closed surface's inside share, without either mesher: the error they
/// throw, the report they return, and the checks of the surface they run before meshing.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/helpers.h>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace ARAP {

/// \brief Why a mesher could not mesh a surface; `what()` says what was wrong and what to do.
///
/// `tetrahedralize()` (TetGen), `mesh_3_tetrahedralize()` (CGAL's Mesh_3) and the functions deforming
/// a surface through them throw it; catch it to tell a user which
/// repair the surface needs (`reason()`), or to report TetGen's own code (`tetgen_code()`).
class Tetrahedralization_error : public std::runtime_error
{
public:
  /// \brief What was wrong. Both meshers check `too_small`, `not_triangle_mesh`, `non_finite`,
  /// `not_closed` and `self_intersecting` in this order before they run (`tetrahedralize()` then
  /// `invalid_switches` and `below_tolerance`), and throw the first that applies.
  enum Reason
  {
    not_triangle_mesh, ///< a face is not a triangle
    not_closed,        ///< the surface has border edges
    self_intersecting, ///< two faces intersect, or a face is degenerate
    non_finite,        ///< a coordinate is NaN or infinite
    too_small,         ///< fewer than 4 vertices or no face
    invalid_switches,  ///< `tetgen_switches_problem()` refused the switches; TetGen did not run
    below_tolerance,   ///< an edge is shorter than TetGen's tolerance (`-T`, 1e-8 by default) times the
                       ///< size of the bounding box: TetGen 1.5 cannot tell its ends apart, and can crash
    tetgen_failed,     ///< TetGen rejected the switches, gave up or returned an unusable mesh; `tetgen_code()`
                       ///< is its code
    surface_changed,   ///< the output does not keep surface vertex i as vertex i (TetGen), or two
                       ///< surface vertices are at one position (Mesh_3)
    out_of_range,      ///< a coordinate is too large for the alpha wrap's constructions
                       ///< (`wrap_and_tetrahedralize()`, bound `max_wrap_coordinate`)
    mesh_3_failed,     ///< `mesh_3_tetrahedralize()` left a surface vertex in no tetrahedron, or none at all
    not_manifold       ///< `mesh_3_tetrahedralize()`: an edge in more than two faces, or two fans of faces at
                       ///< a vertex, which its copy of the surface for Mesh_3 cannot hold
  };

  /// \brief An error of the given reason, as `tetrahedralize()` makes them.
  /// \param r what was wrong.
  /// \param message the sentence for the user, returned by `what()`.
  /// \param tetgen_code TetGen's error code, 0 (default) if there is none.
  Tetrahedralization_error(Reason r, const std::string& message, int tetgen_code = 0)
    : std::runtime_error(message), m_reason(r), m_code(tetgen_code)
  {}
  /// \brief What was wrong, to choose a repair without parsing `what()`.
  /// \return the reason given at construction.
  Reason reason() const { return m_reason; }
  /// \brief TetGen's error code, for a `tetgen_failed` error.
  /// \return the integer TetGen threw (see `tetgen_error_message()`), or 10 (TetGen's input-error
  /// code) when TetGen's parser rejected the switches; 0 if TetGen reported no code (every other
  /// failure).
  int tetgen_code() const { return m_code; }

private:
  Reason m_reason;
  int m_code;
};

/// \brief What `tetrahedralize()` or `mesh_3_tetrahedralize()` did.
struct Tetrahedralization_report
{
  std::string mesher = "tetgen";    ///< which mesher ran: "tetgen" or "cgal" (Mesh_3)
  std::string switches;             ///< TetGen: the switches used; Mesh_3: its criteria, as text
  std::size_t surface_vertices = 0; ///< vertices 0..surface_vertices-1 are the surface's
  std::size_t vertices = 0;         ///< vertices of the mesh: the surface's, then the interior ones
  std::size_t cells = 0;            ///< tetrahedra of the tetrahedral mesh
  double seconds = 0;               ///< wall time of the meshing
};

namespace internal {
// The surface's points, read from a copy of its coordinates, as exact-predicates points.
template <class VertexDescriptor, class VertexIndexMap>
struct Epick_point_map
{
  typedef VertexDescriptor key_type;
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 value_type;
  typedef value_type reference;
  typedef boost::readable_property_map_tag category;
  const std::vector<double>* coordinates;
  VertexIndexMap vim;
  friend value_type get(const Epick_point_map& m, key_type v)
  {
    const std::size_t i = static_cast<std::size_t>(get(m.vim, v));
    return value_type((*m.coordinates)[3 * i], (*m.coordinates)[3 * i + 1], (*m.coordinates)[3 * i + 2]);
  }
};

// The check of two optional lengths a mesher reads from its named parameters, 0 asking for its
// default (Mesh_3's cell size and facet distance, the wrap's alpha and offset): `who` starts the
// message, `what` names the two. \throws std::invalid_argument unless both are finite and not negative.
inline void check_optional_lengths(double a, double b, const std::string& who, const std::string& what)
{
  if(!(a >= 0) || !std::isfinite(a) || !(b >= 0) || !std::isfinite(b))
    throw std::invalid_argument(who + ": " + what + " must be finite and positive (or 0 for the defaults)");
}

// The checks both meshers run first, in the order `Tetrahedralization_error::Reason` documents; `who`
// starts the messages. \return the coordinates, x y z per vertex index.
template <class TriangleMesh, class VertexPointMap, class VertexIndexMap>
std::vector<double> checked_closed_surface(const TriangleMesh& surface, const VertexPointMap& vpm,
                                           const VertexIndexMap& vim, const std::string& who)
{
  typedef Tetrahedralization_error Error;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  const std::size_t n = static_cast<std::size_t>(num_vertices(surface));
  if(n < 4 || faces(surface).empty())
    throw Error(Error::too_small, who + ": the surface has " + std::to_string(n) +
                                    " vertices and " + std::to_string(faces(surface).size()) +
                                    " faces; a closed surface needs at least 4 vertices");
  if(!CGAL::is_triangle_mesh(surface))
    throw Error(Error::not_triangle_mesh, who + ": the surface has non-triangle faces; triangulate it first "
                                          "(CGAL::Polygon_mesh_processing::triangulate_faces)");
  std::vector<double> coordinates(3 * n);
  for(vertex_descriptor v : vertices(surface))
  {
    const std::size_t i = static_cast<std::size_t>(get(vim, v));
    const auto& p = get(vpm, v);
    for(int k = 0; k < 3; ++k)
    {
      coordinates[3 * i + std::size_t(k)] = CGAL::to_double(p[k]);
      if(!std::isfinite(coordinates[3 * i + std::size_t(k)]))
        throw Error(Error::non_finite, who + ": vertex " + std::to_string(i) +
                                         " has a non-finite coordinate; fix the surface");
    }
  }
  if(!CGAL::is_closed(surface))
  {
    std::size_t border = 0;
    for(halfedge_descriptor h : halfedges(surface))
      border += is_border(h, surface) ? 1 : 0;
    throw Error(Error::not_closed, who + ": the surface is not closed (" + std::to_string(border) +
                                     " border edges), so it bounds no volume; close its holes first "
                                     "(CGAL::Polygon_mesh_processing::triangulate_hole) or deform it with "
                                     "ARAP::Surface_deformation_3");
  }
  // TetGen's own self-intersection detection is where its program exits and its library may loop
  // or crash in some 1.5 paths, and Mesh_3's polyhedral domain needs a surface free of them: checking
  // here means neither sees a surface it cannot mesh.
  // With exact predicates: an inexact kernel reports false intersections between adjacent faces of
  // finely tessellated surfaces (the Botsch08 cylinder is one).
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
  internal::Epick_point_map<vertex_descriptor, decltype(vim)> exact_points{&coordinates, vim};
  if(CGAL::Polygon_mesh_processing::does_self_intersect(
       surface, CGAL::parameters::vertex_point_map(exact_points).geom_traits(Epick())))
    throw Error(Error::self_intersecting,
                who + ": the surface self-intersects or has a degenerate (zero-area) face; repair it "
                "first (CGAL::Polygon_mesh_processing::remove_degenerate_faces, autorefine)");

  return coordinates;
}
} // namespace internal

} // namespace ARAP

#endif // ARAP_TETRAHEDRALIZATION_ERROR_H
