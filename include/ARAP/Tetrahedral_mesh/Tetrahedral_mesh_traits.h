// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_TETRAHEDRAL_MESH_TRAITS_H
#define ARAP_TETRAHEDRAL_MESH_TRAITS_H

/// \file Tetrahedral_mesh/Tetrahedral_mesh_traits.h
/// \brief The @ref TetrahedralMesh concept: the traits class a model specializes, and the free
/// functions every model then has.
///
/// The free functions dispatch through `Tetrahedral_mesh_traits<TetrahedralMesh>` instead of being
/// overloaded per model on purpose: CGAL's BGL layer already defines `vertices(tr)` and
/// `num_vertices(tr)` for `Triangulation_3` in namespace `CGAL`, and overloads of the same name found
/// by argument-dependent lookup would be ambiguous with them. Going through the traits also makes the
/// free functions visible to templates defined before the model's header is included.

#include <cstddef>
#include <type_traits>

namespace ARAP {

/// Property tag of the vertex point map of a `TetrahedralMesh`: `get(ARAP::tet_vertex_point, tm)`.
enum tet_vertex_point_t { tet_vertex_point };
/// \brief Property tag of the vertex index map of a `TetrahedralMesh`: `get(ARAP::tet_vertex_index, tm)`,
/// a readable map from vertices to `std::size_t` in `[0, num_vertices(tm))`, distinct per vertex.
enum tet_vertex_index_t { tet_vertex_index };

/// \ingroup PkgARAPConcepts
/// \brief Makes `TetrahedralMesh` a model of the `TetrahedralMesh` concept.
///
/// The primary template is left undefined; a model specializes it with
///
/// | member | meaning |
/// |---|---|
/// | `vertex_descriptor`, `cell_descriptor` | copyable, equality-comparable handles |
/// | `Vertex_range`, `Cell_range` | ranges whose values convert to the descriptors |
/// | `Vertex_point_map` | read-write property map `vertex_descriptor -> Point` |
/// | `Vertex_index_map` | readable property map `vertex_descriptor -> std::size_t` |
/// | `static Vertex_range vertices(const TM&)`, `static Cell_range cells(const TM&)` | |
/// | `static std::size_t num_vertices(const TM&)`, `static std::size_t num_cells(const TM&)` | |
/// | `static vertex_descriptor vertex(cell_descriptor c, int i, const TM&)` | `i` in 0..3 |
/// | `static Vertex_point_map vertex_point_map(const TM&)` | |
/// | `static Vertex_index_map vertex_index_map(const TM&)` | |
///
/// `Point` has `p[0]`, `p[1]`, `p[2]` convertible by `CGAL::to_double` and a constructor from three
/// doubles. The four vertices of a cell are distinct; a vertex may be in no cell.
///
/// The package specializes it for `Tetrahedral_mesh_3` (`Tetrahedral_mesh_3.h`), for
/// `CGAL::Triangulation_3` and its Delaunay and regular derived classes
/// (`Triangulation_3_as_tetrahedral_mesh.h`), and for `CGAL::Mesh_complex_3_in_triangulation_3`
/// (`C3T3_as_tetrahedral_mesh.h`); `tetrahedral_mesh_traits_inheritance_macros.h` makes a class
/// derived from a model a model too.
///
/// \tparam TetrahedralMesh the type made a model.
template <class TetrahedralMesh>
struct Tetrahedral_mesh_traits;

/// \brief The vertices of `tm`, each once: `Tetrahedral_mesh_traits<TetrahedralMesh>::vertices(tm)`.
/// \tparam TetrahedralMesh a model of @ref TetrahedralMesh.
/// \param tm the mesh.
/// \return a `Vertex_range` of the model's traits.
template <class TetrahedralMesh>
auto vertices(const TetrahedralMesh& tm) -> decltype(Tetrahedral_mesh_traits<TetrahedralMesh>::vertices(tm))
{
  return Tetrahedral_mesh_traits<TetrahedralMesh>::vertices(tm);
}

/// \brief The tetrahedra of `tm`, each once: `Tetrahedral_mesh_traits<TetrahedralMesh>::cells(tm)`.
/// \tparam TetrahedralMesh a model of @ref TetrahedralMesh.
/// \param tm the mesh.
/// \return a `Cell_range` of the model's traits.
template <class TetrahedralMesh>
auto cells(const TetrahedralMesh& tm) -> decltype(Tetrahedral_mesh_traits<TetrahedralMesh>::cells(tm))
{
  return Tetrahedral_mesh_traits<TetrahedralMesh>::cells(tm);
}

/// \brief The number of vertices of `tm`: `Tetrahedral_mesh_traits<TetrahedralMesh>::num_vertices(tm)`.
/// \tparam TetrahedralMesh a model of @ref TetrahedralMesh.
/// \param tm the mesh.
/// \return the size of `vertices(tm)`, a `std::size_t`.
template <class TetrahedralMesh>
auto num_vertices(const TetrahedralMesh& tm) -> decltype(Tetrahedral_mesh_traits<TetrahedralMesh>::num_vertices(tm))
{
  return Tetrahedral_mesh_traits<TetrahedralMesh>::num_vertices(tm);
}

/// \brief The number of tetrahedra of `tm`: `Tetrahedral_mesh_traits<TetrahedralMesh>::num_cells(tm)`.
/// \tparam TetrahedralMesh a model of @ref TetrahedralMesh.
/// \param tm the mesh.
/// \return the size of `cells(tm)`, a `std::size_t`.
template <class TetrahedralMesh>
auto num_cells(const TetrahedralMesh& tm) -> decltype(Tetrahedral_mesh_traits<TetrahedralMesh>::num_cells(tm))
{
  return Tetrahedral_mesh_traits<TetrahedralMesh>::num_cells(tm);
}

/// \brief Vertex `i` of tetrahedron `c`: `Tetrahedral_mesh_traits<TetrahedralMesh>::vertex(c, i, tm)`.
/// \tparam TetrahedralMesh a model of @ref TetrahedralMesh.
/// \param c a tetrahedron of `tm`.
/// \param i which of its vertices.
/// \param tm the mesh.
/// \pre `0 <= i < 4`.
/// \return the `vertex_descriptor` of that vertex; the four vertices of a cell are distinct.
template <class TetrahedralMesh>
auto vertex(typename Tetrahedral_mesh_traits<TetrahedralMesh>::cell_descriptor c, int i, const TetrahedralMesh& tm)
  -> decltype(Tetrahedral_mesh_traits<TetrahedralMesh>::vertex(c, i, tm))
{
  return Tetrahedral_mesh_traits<TetrahedralMesh>::vertex(c, i, tm);
}

/// \brief The vertex point map of `tm` (read-write):
/// `Tetrahedral_mesh_traits<TetrahedralMesh>::vertex_point_map(tm)`.
///
/// Found by argument-dependent lookup on the tag: `get(ARAP::tet_vertex_point, tm)`. It is the
/// default point map of `Volume_deformation_3`.
/// \tparam TetrahedralMesh a model of @ref TetrahedralMesh.
/// \param tm the mesh.
/// \return the model's `Vertex_point_map`.
template <class TetrahedralMesh>
auto get(tet_vertex_point_t, const TetrahedralMesh& tm)
  -> decltype(Tetrahedral_mesh_traits<TetrahedralMesh>::vertex_point_map(tm))
{
  return Tetrahedral_mesh_traits<TetrahedralMesh>::vertex_point_map(tm);
}

/// \brief The vertex index map of `tm`: `Tetrahedral_mesh_traits<TetrahedralMesh>::vertex_index_map(tm)`.
///
/// Found by argument-dependent lookup on the tag: `get(ARAP::tet_vertex_index, tm)`. For models
/// without stored indices (CGAL's triangulations) the map is built here, in O(n): make it once and
/// keep it rather than calling this in a loop.
/// \tparam TetrahedralMesh a model of @ref TetrahedralMesh.
/// \param tm the mesh.
/// \return the model's `Vertex_index_map`: distinct indices in `[0, num_vertices(tm))`.
template <class TetrahedralMesh>
auto get(tet_vertex_index_t, const TetrahedralMesh& tm)
  -> decltype(Tetrahedral_mesh_traits<TetrahedralMesh>::vertex_index_map(tm))
{
  return Tetrahedral_mesh_traits<TetrahedralMesh>::vertex_index_map(tm);
}

} // namespace ARAP

#endif // ARAP_TETRAHEDRAL_MESH_TRAITS_H
