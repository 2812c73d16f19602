// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_C3T3_AS_TETRAHEDRAL_MESH_H
#define ARAP_C3T3_AS_TETRAHEDRAL_MESH_H

/// \file C3T3_as_tetrahedral_mesh.h
/// `CGAL::Mesh_complex_3_in_triangulation_3` (what `CGAL::make_mesh_3` returns) as a model of
/// `TetrahedralMesh`: the cells in the complex, on the vertices of its triangulation.

#include <ARAP/Tetrahedral_mesh_traits.h>
#include <ARAP/Triangulation_3_as_tetrahedral_mesh.h>

#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/iterator.h>

#include <cstddef>

// The triangulation of `CGAL::Mesh_triangulation_3<...>::type` derives from Regular_triangulation_3.
#define ARAP_TETRAHEDRAL_MESH_INHERITANCE_TEMPLATE_PARAMS class GT, class TDS
#define ARAP_TETRAHEDRAL_MESH_INHERITANCE_CLASS_NAME CGAL::Mesh_3_regular_triangulation_3_wrapper<GT, TDS>
#define ARAP_TETRAHEDRAL_MESH_INHERITANCE_BASE_CLASS_NAME CGAL::Regular_triangulation_3<GT, TDS>
#include <ARAP/tetrahedral_mesh_traits_inheritance_macros.h>

namespace ARAP {

/// \cgalModels `TetrahedralMesh`: cells are the cells in the complex (any subdomain index); vertices
/// are all finite vertices of the triangulation, as a Mesh_3 triangulation may hold vertices that are
/// in no complex cell (they are then in no rotation cell and never move; putting one in a region of
/// interest gives `Deformation_status::unconstrained_region`). Points and indices are the
/// triangulation's, so a deformation writes through `c3t3.triangulation()`.
template <class Tr, class CornerIndex, class CurveIndex>
struct Tetrahedral_mesh_traits<CGAL::Mesh_complex_3_in_triangulation_3<Tr, CornerIndex, CurveIndex>>
{
  typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr, CornerIndex, CurveIndex> C3t3;
  typedef Tetrahedral_mesh_traits<Tr> Triangulation_traits;
  typedef typename Triangulation_traits::vertex_descriptor vertex_descriptor;
  typedef typename Tr::Cell_handle cell_descriptor;
  typedef typename Triangulation_traits::Point_3 Point_3;
  typedef typename Triangulation_traits::Vertex_range Vertex_range;
  typedef typename C3t3::Cells_in_complex_iterator Cells_iterator;
  typedef CGAL::Iterator_range<CGAL::Prevent_deref<Cells_iterator>> Cell_range;
  typedef typename Triangulation_traits::Vertex_point_map Vertex_point_map;
  typedef typename Triangulation_traits::Vertex_index_map Vertex_index_map;

  static Vertex_range vertices(const C3t3& c) { return Triangulation_traits::vertices(c.triangulation()); }
  static Cell_range cells(const C3t3& c)
  {
    return CGAL::make_prevent_deref_range(c.cells_in_complex_begin(), c.cells_in_complex_end());
  }
  static std::size_t num_vertices(const C3t3& c) { return Triangulation_traits::num_vertices(c.triangulation()); }
  static std::size_t num_cells(const C3t3& c) { return static_cast<std::size_t>(c.number_of_cells_in_complex()); }
  static vertex_descriptor vertex(cell_descriptor cell, int i, const C3t3&) { return cell->vertex(i); }
  static Vertex_point_map vertex_point_map(const C3t3& c) { return Triangulation_traits::vertex_point_map(c.triangulation()); }
  static Vertex_index_map vertex_index_map(const C3t3& c) { return Triangulation_traits::vertex_index_map(c.triangulation()); }
};

} // namespace ARAP

#endif // ARAP_C3T3_AS_TETRAHEDRAL_MESH_H
