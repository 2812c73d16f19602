// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_C3T3_AS_TETRAHEDRAL_MESH_H
#define ARAP_C3T3_AS_TETRAHEDRAL_MESH_H

/// \file Tetrahedral_mesh/C3T3_as_tetrahedral_mesh.h
/// \brief `CGAL::Mesh_complex_3_in_triangulation_3` (what `CGAL::make_mesh_3` returns) as a model of
/// `TetrahedralMesh`: the cells in the complex, on the vertices of its triangulation.

#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_traits.h>
#include <ARAP/Tetrahedral_mesh/Triangulation_3_as_tetrahedral_mesh.h>

#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/iterator.h>

#include <cstddef>

// The triangulation of `CGAL::Mesh_triangulation_3<...>::type` derives from Regular_triangulation_3.
#define ARAP_TETRAHEDRAL_MESH_INHERITANCE_TEMPLATE_PARAMS class GT, class TDS
#define ARAP_TETRAHEDRAL_MESH_INHERITANCE_CLASS_NAME CGAL::Mesh_3_regular_triangulation_3_wrapper<GT, TDS>
#define ARAP_TETRAHEDRAL_MESH_INHERITANCE_BASE_CLASS_NAME CGAL::Regular_triangulation_3<GT, TDS>
#include <ARAP/Tetrahedral_mesh/tetrahedral_mesh_traits_inheritance_macros.h>

namespace ARAP {

/// \brief Makes `CGAL::Mesh_complex_3_in_triangulation_3` (what `CGAL::make_mesh_3` returns) a model
/// of @ref TetrahedralMesh.
///
/// Cells are the cells in the complex (any subdomain index); vertices are all finite vertices of the
/// triangulation, as a Mesh_3 triangulation may hold vertices that are in no complex cell (they are
/// then in no rotation cell and never move; putting one in a region of interest gives
/// `Deformation_status::unconstrained_region`). Points and indices are the triangulation's, so a
/// deformation writes through `c3t3.triangulation()`.
///
/// \cgalModels `TetrahedralMesh`
/// \tparam Tr,CornerIndex,CurveIndex the template parameters of the complex; `Tr` must be a model
/// itself (the triangulation of `CGAL::Mesh_triangulation_3<...>::type` is, through this header).
template <class Tr, class CornerIndex, class CurveIndex>
struct Tetrahedral_mesh_traits<CGAL::Mesh_complex_3_in_triangulation_3<Tr, CornerIndex, CurveIndex>>
{
  typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr, CornerIndex, CurveIndex> C3t3; ///< the model
  typedef Tetrahedral_mesh_traits<Tr> Triangulation_traits;        ///< the traits of its triangulation
  typedef typename Triangulation_traits::vertex_descriptor vertex_descriptor; ///< a vertex handle of the triangulation
  typedef typename Tr::Cell_handle cell_descriptor;                 ///< a cell handle of the triangulation
  typedef typename Triangulation_traits::Point_3 Point_3;           ///< the triangulation's bare point
  typedef typename Triangulation_traits::Vertex_range Vertex_range; ///< the finite vertices of the triangulation
  typedef typename C3t3::Cells_in_complex_iterator Cells_iterator;  ///< iterates over the cells in the complex

  /// The cells in the complex, as cell handles.
  typedef CGAL::Iterator_range<CGAL::Prevent_deref<Cells_iterator>> Cell_range;
  typedef typename Triangulation_traits::Vertex_point_map Vertex_point_map; ///< the triangulation's point map
  typedef typename Triangulation_traits::Vertex_index_map Vertex_index_map; ///< the triangulation's index map

  /// \brief Every finite vertex of the triangulation, in a complex cell or not.
  /// \param c the complex.
  /// \return the finite vertices of `c.triangulation()`.
  static Vertex_range vertices(const C3t3& c) { return Triangulation_traits::vertices(c.triangulation()); }
  /// \brief The cells in the complex.
  /// \param c the complex.
  /// \return the range from `c.cells_in_complex_begin()` to `c.cells_in_complex_end()`, as handles.
  static Cell_range cells(const C3t3& c)
  {
    return CGAL::make_prevent_deref_range(c.cells_in_complex_begin(), c.cells_in_complex_end());
  }
  /// \brief The number of finite vertices of the triangulation.
  /// \param c the complex.
  /// \return `c.triangulation().number_of_vertices()`.
  static std::size_t num_vertices(const C3t3& c) { return Triangulation_traits::num_vertices(c.triangulation()); }
  /// \brief The number of cells in the complex.
  /// \param c the complex.
  /// \return `c.number_of_cells_in_complex()`.
  static std::size_t num_cells(const C3t3& c) { return static_cast<std::size_t>(c.number_of_cells_in_complex()); }
  /// \brief Vertex `i` of a cell.
  /// \param cell a cell in the complex.
  /// \param i 0..3.
  /// \return `cell->vertex(i)`.
  static vertex_descriptor vertex(cell_descriptor cell, int i, const C3t3&) { return cell->vertex(i); }
  /// \brief The point map of the triangulation.
  /// \param c the complex.
  /// \return the point map of `c.triangulation()`; writing through it moves the triangulation's points.
  static Vertex_point_map vertex_point_map(const C3t3& c) { return Triangulation_traits::vertex_point_map(c.triangulation()); }
  /// \brief A new index map of the triangulation's finite vertices, made in O(n).
  /// \param c the complex.
  /// \return the index map of `c.triangulation()`.
  static Vertex_index_map vertex_index_map(const C3t3& c) { return Triangulation_traits::vertex_index_map(c.triangulation()); }
};

} // namespace ARAP

#endif // ARAP_C3T3_AS_TETRAHEDRAL_MESH_H
