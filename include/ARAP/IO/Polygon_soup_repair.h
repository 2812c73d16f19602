// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_IO_POLYGON_SOUP_REPAIR_H
#define ARAP_IO_POLYGON_SOUP_REPAIR_H

/// \file IO/Polygon_soup_repair.h
/// \brief Faces that are not a mesh as they are, made one as CGAL repairs a polygon soup, with the
/// copies of points it makes (what the command-line tool and the Python module do with such a file;
/// the deformation then takes `ARAP::parameters::vertex_copy_map`).

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace ARAP {
namespace IO {

/// What `repair_polygon_soup()` did.
struct Soup_repair
{
  std::size_t input_vertices = 0;   ///< the points before the repair; the copies follow them
  /// by point after the repair: the input point it copies (itself for an input point)
  std::vector<std::size_t> original;
  std::size_t reoriented_faces = 0; ///< faces turned to agree with their neighbours

  /// \brief The number of copies the repair appended.
  /// \return `original.size() - input_vertices`.
  std::size_t copies() const { return original.size() - input_vertices; }
};

/// \cond SKIP_IN_MANUAL
namespace internal {
// What orient_polygon_soup() did: the point each copy copies, and the faces it turned.
struct Soup_repair_visitor : CGAL::Polygon_mesh_processing::Default_orientation_visitor
{
  std::vector<std::size_t>* original;
  std::vector<char>* turned;

  void duplicated_vertex(std::size_t of, std::size_t copy)
  {
    if(original->size() <= copy)
      original->resize(copy + 1, 0);
    (*original)[copy] = of;
  }
  void polygon_orientation_reversed(std::size_t f) { (*turned)[f] ^= 1; }
};
} // namespace internal
/// \endcond

/// \brief Makes the faces `polygons` over `points` a mesh as CGAL repairs a soup
/// (`CGAL::Polygon_mesh_processing::orient_polygon_soup()`): faces turned to agree with their
/// neighbours, and every point where the faces still do not form a surface (a vertex where separate
/// sheets of faces meet, an edge of more than two faces) split into copies, one per sheet, appended to
/// `points`.
///
/// A turned face starts at its first vertex in the input, as the face of a consistent input would:
/// the mesh `polygon_soup_to_polygon_mesh()` then makes is that input's, halfedge for halfedge. A
/// copy of a copy is mapped to the input's point.
/// \tparam PointRange a random-access, resizable range of points (`std::vector<Point_3>`).
/// \tparam PolygonRange a range of ranges of point indices (`std::vector<std::vector<std::size_t>>`).
/// \param points the points, copies appended.
/// \param polygons the faces, repaired in place.
/// \return the copies' originals and the number of faces turned.
template <class PointRange, class PolygonRange>
Soup_repair repair_polygon_soup(PointRange& points, PolygonRange& polygons)
{
  Soup_repair repair;
  repair.input_vertices = points.size();
  std::vector<std::size_t> original;
  std::vector<char> turned(polygons.size(), 0);
  internal::Soup_repair_visitor visitor;
  visitor.original = &original;
  visitor.turned = &turned;
  CGAL::Polygon_mesh_processing::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(visitor));
  repair.original.resize(points.size());
  for(std::size_t v = 0; v < points.size(); ++v)
  {
    std::size_t o = v;
    while(o >= repair.input_vertices)
      o = original[o];
    repair.original[v] = o;
  }
  for(std::size_t f = 0; f < polygons.size(); ++f)
    if(turned[f])
      std::rotate(polygons[f].begin(), polygons[f].end() - 1, polygons[f].end());
  repair.reoriented_faces = std::size_t(std::count(turned.begin(), turned.end(), 1));
  return repair;
}

} // namespace IO
} // namespace ARAP

#endif // ARAP_IO_POLYGON_SOUP_REPAIR_H
