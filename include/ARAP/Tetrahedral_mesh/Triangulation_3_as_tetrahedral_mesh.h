// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_TRIANGULATION_3_AS_TETRAHEDRAL_MESH_H
#define ARAP_TRIANGULATION_3_AS_TETRAHEDRAL_MESH_H

/// \file Tetrahedral_mesh/Triangulation_3_as_tetrahedral_mesh.h
/// \brief `CGAL::Triangulation_3` and its usual derived classes as models of `TetrahedralMesh`: the finite
/// vertices and the finite cells.

#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_traits.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Triangulation_3.h>

#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <memory>
#include <type_traits>
#include <unordered_map>

namespace ARAP {
namespace internal {

/// Read-write point map of a triangulation. Its value is the bare point: for a regular triangulation
/// `put` keeps the vertex's weight, so that deforming moves points and never changes weights.
///
/// Moving points does not update the triangulation: after a deformation it is a tetrahedral mesh
/// whose cells may no longer be Delaunay (or even positively oriented if the deformation inverts
/// some). That is what a deformation of a mesh means; re-insert the points to get a triangulation.
template <class Triangulation>
struct Triangulation_point_map
{
  typedef typename Triangulation::Vertex_handle key_type;
  typedef typename Triangulation::Geom_traits::Point_3 value_type;
  typedef value_type reference;
  typedef boost::read_write_property_map_tag category;

  friend value_type get(const Triangulation_point_map&, key_type v)
  {
    if constexpr(std::is_same<typename Triangulation::Point, value_type>::value)
      return v->point();
    else
      return v->point().point();
  }
  friend void put(const Triangulation_point_map&, key_type v, const value_type& p)
  {
    if constexpr(std::is_same<typename Triangulation::Point, value_type>::value)
      v->set_point(p);
    else
      v->set_point(typename Triangulation::Point(p, v->point().weight()));
  }
};

/// Vertex index map of a triangulation, which stores no index: finite vertices are numbered in
/// iteration order once, when the map is made; copies share the table.
template <class Triangulation>
struct Triangulation_vertex_index_map
{
  typedef typename Triangulation::Vertex_handle key_type;
  typedef std::size_t value_type;
  typedef std::size_t reference;
  typedef boost::readable_property_map_tag category;

  std::shared_ptr<const std::unordered_map<const void*, std::size_t>> index;

  friend std::size_t get(const Triangulation_vertex_index_map& m, key_type v) { return m.index->at(&*v); }
};

} // namespace internal

/// \brief Makes `CGAL::Triangulation_3` a model of @ref TetrahedralMesh, on its finite vertices and
/// finite cells.
///
/// A triangulation of dimension lower than 3 has no cell.
/// The point map reads and writes the bare point (`GT::Point_3`): for a regular triangulation `put`
/// keeps the vertex's weight, so a deformation moves points and never changes weights. Moving points
/// does not update the triangulation: after a deformation it is a tetrahedral mesh whose cells may no
/// longer be Delaunay (or even positively oriented if the deformation inverts some); re-insert the
/// points to get a triangulation again.
///
/// \cgalModels `TetrahedralMesh`
/// \tparam GT,TDS,LDS the template parameters of the triangulation.
template <class GT, class TDS, class LDS>
struct Tetrahedral_mesh_traits<CGAL::Triangulation_3<GT, TDS, LDS>>
{
  typedef CGAL::Triangulation_3<GT, TDS, LDS> Triangulation;            ///< the model
  typedef typename Triangulation::Vertex_handle vertex_descriptor;      ///< a finite vertex handle
  typedef typename Triangulation::Cell_handle cell_descriptor;          ///< a finite cell handle
  typedef typename GT::Point_3 Point_3;                                 ///< the bare point, without weight
  typedef typename Triangulation::Finite_vertex_handles Vertex_range;   ///< the finite vertices
  typedef typename Triangulation::Finite_cell_handles Cell_range;       ///< the finite cells

  /// \brief A read-write property map from vertex handles to `Point_3`; `put` keeps a regular
  /// triangulation's weights.
  typedef internal::Triangulation_point_map<Triangulation> Vertex_point_map;
  /// \brief A readable property map from vertex handles to `std::size_t`, numbering the finite
  /// vertices in iteration order when it is made; copies share one table.
  typedef internal::Triangulation_vertex_index_map<Triangulation> Vertex_index_map;

  /// \brief The finite vertices.
  /// \param tr the triangulation.
  /// \return `tr.finite_vertex_handles()`.
  static Vertex_range vertices(const Triangulation& tr) { return tr.finite_vertex_handles(); }
  /// \brief The finite cells.
  /// \param tr the triangulation.
  /// \return `tr.finite_cell_handles()`.
  static Cell_range cells(const Triangulation& tr) { return tr.finite_cell_handles(); }
  /// \brief The number of finite vertices.
  /// \param tr the triangulation.
  /// \return `tr.number_of_vertices()`.
  static std::size_t num_vertices(const Triangulation& tr) { return tr.number_of_vertices(); }
  /// \brief The number of finite cells.
  /// \param tr the triangulation.
  /// \return `tr.number_of_finite_cells()`, or 0 if `tr.dimension() < 3`.
  static std::size_t num_cells(const Triangulation& tr) { return tr.dimension() < 3 ? 0 : tr.number_of_finite_cells(); }
  /// \brief Vertex `i` of cell `c`.
  /// \param c a finite cell.
  /// \param i 0..3.
  /// \return `c->vertex(i)`.
  static vertex_descriptor vertex(cell_descriptor c, int i, const Triangulation&) { return c->vertex(i); }
  /// \brief The point map; it needs no triangulation, the points are in the vertices.
  /// \return a `Vertex_point_map`.
  static Vertex_point_map vertex_point_map(const Triangulation&) { return Vertex_point_map(); }
  /// \brief A new index map, numbering the finite vertices of `tr` in iteration order, in O(n).
  ///
  /// Vertices inserted after the call have no index in it: make the map after the triangulation
  /// is complete (`Volume_deformation_3` makes it once, in its constructor).
  /// \param tr the triangulation.
  /// \return the map.
  static Vertex_index_map vertex_index_map(const Triangulation& tr)
  {
    auto index = std::make_shared<std::unordered_map<const void*, std::size_t>>();
    index->reserve(tr.number_of_vertices());
    for(vertex_descriptor v : tr.finite_vertex_handles())
      index->emplace(&*v, index->size());
    return Vertex_index_map{index};
  }
};

} // namespace ARAP

// The derived classes model TetrahedralMesh through their Triangulation_3 base:
// CGAL::Delaunay_triangulation_3<GT, TDS, CGAL::Default, LDS> and CGAL::Regular_triangulation_3<GT, TDS, LDS>.
#define ARAP_TETRAHEDRAL_MESH_INHERITANCE_TEMPLATE_PARAMS class GT, class TDS, class LDS
#define ARAP_TETRAHEDRAL_MESH_INHERITANCE_CLASS_NAME CGAL::Delaunay_triangulation_3<GT, TDS, CGAL::Default, LDS>
#define ARAP_TETRAHEDRAL_MESH_INHERITANCE_BASE_CLASS_NAME \
  typename CGAL::Delaunay_triangulation_3<GT, TDS, CGAL::Default, LDS>::Tr_Base
#include <ARAP/Tetrahedral_mesh/tetrahedral_mesh_traits_inheritance_macros.h>

#define ARAP_TETRAHEDRAL_MESH_INHERITANCE_TEMPLATE_PARAMS class GT, class TDS, class LDS
#define ARAP_TETRAHEDRAL_MESH_INHERITANCE_CLASS_NAME CGAL::Regular_triangulation_3<GT, TDS, LDS>
#define ARAP_TETRAHEDRAL_MESH_INHERITANCE_BASE_CLASS_NAME typename CGAL::Regular_triangulation_3<GT, TDS, LDS>::Tr_Base
#include <ARAP/Tetrahedral_mesh/tetrahedral_mesh_traits_inheritance_macros.h>

#endif // ARAP_TRIANGULATION_3_AS_TETRAHEDRAL_MESH_H
