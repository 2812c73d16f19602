// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_TETRAHEDRAL_MESH_3_H
#define ARAP_TETRAHEDRAL_MESH_3_H

/// \file Tetrahedral_mesh/Tetrahedral_mesh_3.h
/// \brief An indexed tetrahedral mesh: a vector of points and a vector of four-index cells.

#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_traits.h>

#include <boost/property_map/property_map.hpp>
#include <boost/range/irange.hpp>

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace ARAP {

/// \ingroup PkgARAPRef
/// \brief The simplest model of `TetrahedralMesh`: a vector of points and a vector of four-index cells.
///
/// Vertex `i` is `points()[i]`, tetrahedron `c` is the four vertex indices `cells()[c]`. Descriptors
/// are the indices themselves, so the index map is the identity and the point map a view of the point
/// vector.
///
/// The two vectors are public through accessors so that a mesh can be filled in one go from a
/// mesher's output; `add_cell()` checks its indices, direct writes do not.
///
/// \tparam Point a point type with `p[0..2]` and a constructor from three coordinates, e.g.
/// `CGAL::Simple_cartesian<double>::Point_3` or `Eigen::Vector3d`.
///
/// \cgalModels `TetrahedralMesh`
template <class Point>
class Tetrahedral_mesh_3
{
public:
  /// \name Types
  /// @{
  typedef Point Point_3;                 ///< the point type
  typedef std::size_t Vertex_index;      ///< a vertex: its index in `points()`
  typedef std::size_t Cell_index;        ///< a tetrahedron: its index in `cells()`
  typedef std::array<std::size_t, 4> Cell; ///< a tetrahedron as its four vertex indices

  /// \brief Read-write lvalue property map from vertex indices to points; stays valid while the mesh lives,
  /// even when vertices are added.
  struct Point_map
  {
    typedef std::size_t key_type;                     ///< a vertex index
    typedef Point value_type;                         ///< the point
    typedef Point& reference;                         ///< a reference to the stored point
    typedef boost::lvalue_property_map_tag category;  ///< an lvalue property map

    /// The mesh whose points the map reads and writes; the map is valid while it lives.
    Tetrahedral_mesh_3* mesh = nullptr;

    /// \brief The point of vertex `v`, for writing in place.
    /// \param v a vertex index of `*mesh`.
    /// \return `mesh->points()[v]`.
    Point& operator[](std::size_t v) const { return mesh->points()[v]; }
    /// \brief The point of vertex `v` (property map interface).
    /// \param m the map.
    /// \param v a vertex index of `*m.mesh`.
    /// \return `m.mesh->points()[v]`.
    friend Point& get(const Point_map& m, std::size_t v) { return m.mesh->points()[v]; }
    /// \brief Moves vertex `v` to `p` (property map interface).
    /// \param m the map.
    /// \param v a vertex index of `*m.mesh`.
    /// \param p the new point.
    friend void put(const Point_map& m, std::size_t v, const Point& p) { m.mesh->points()[v] = p; }
  };
  /// @}

  /// \name Creation
  /// @{

  /// An empty mesh.
  Tetrahedral_mesh_3() = default;
  /// \brief A mesh made of the given points and cells in one go, e.g. from a mesher's output.
  ///
  /// The cells are not checked, unlike with `add_cell()`: each must hold four distinct indices below
  /// `points.size()`.
  /// \param points the points; vertex `i` is `points[i]`.
  /// \param cells the tetrahedra, as four vertex indices each.
  Tetrahedral_mesh_3(std::vector<Point> points, std::vector<Cell> cells)
    : m_points(std::move(points)), m_cells(std::move(cells))
  {}

  /// \brief Adds a vertex at `p`.
  /// \param p the point of the new vertex.
  /// \return the index of the new vertex, `number_of_vertices() - 1`.
  Vertex_index add_vertex(const Point& p)
  {
    m_points.push_back(p);
    return m_points.size() - 1;
  }

  /// \brief Adds the tetrahedron (a, b, c, d), in any orientation.
  ///
  /// The indices are checked, since every later step assumes four distinct vertices.
  /// \param a the first vertex index.
  /// \param b the second vertex index.
  /// \param c the third vertex index.
  /// \param d the fourth vertex index.
  /// \pre the four indices are below `number_of_vertices()` and distinct.
  /// \return the index of the new tetrahedron, `number_of_cells() - 1`.
  /// \throws std::invalid_argument if an index is not a vertex or two are equal; the mesh is then
  /// unchanged.
  Cell_index add_cell(std::size_t a, std::size_t b, std::size_t c, std::size_t d)
  {
    const Cell cell{{a, b, c, d}};
    for(int i = 0; i < 4; ++i)
    {
      if(cell[i] >= m_points.size())
        throw std::invalid_argument("Tetrahedral_mesh_3::add_cell: vertex index " + std::to_string(cell[i]) +
                                    " is not below the number of vertices (" + std::to_string(m_points.size()) +
                                    "); add the vertices first");
      for(int j = 0; j < i; ++j)
        if(cell[i] == cell[j])
          throw std::invalid_argument("Tetrahedral_mesh_3::add_cell: vertex " + std::to_string(cell[i]) +
                                      " appears twice in one tetrahedron");
    }
    m_cells.push_back(cell);
    return m_cells.size() - 1;
  }
  /// @}

  /// \name Access and modification
  /// @{

  /// \brief The number of vertices.
  /// \return `points().size()`.
  std::size_t number_of_vertices() const { return m_points.size(); }
  /// \brief The number of tetrahedra.
  /// \return `cells().size()`.
  std::size_t number_of_cells() const { return m_cells.size(); }

  /// \brief The points, vertex `i` at index `i`, for filling or editing the mesh directly.
  /// \return the point vector; writes are not checked.
  std::vector<Point>& points() { return m_points; }
  /// \brief The points, vertex `i` at index `i`.
  /// \return the point vector.
  const std::vector<Point>& points() const { return m_points; }
  /// \brief The tetrahedra, for filling or editing the mesh directly.
  /// \return the cell vector; writes are not checked (see `add_cell()` for what a cell must be).
  std::vector<Cell>& cells() { return m_cells; }
  /// \brief The tetrahedra, tetrahedron `c` at index `c`.
  /// \return the cell vector.
  const std::vector<Cell>& cells() const { return m_cells; }

  /// \brief The point of a vertex.
  /// \param v a vertex index.
  /// \pre `v < number_of_vertices()`.
  /// \return `points()[v]`.
  const Point& point(Vertex_index v) const { return m_points[v]; }
  /// \brief The point of a vertex, for writing in place.
  /// \param v a vertex index.
  /// \pre `v < number_of_vertices()`.
  /// \return `points()[v]`.
  Point& point(Vertex_index v) { return m_points[v]; }
  /// \brief The four vertex indices of a tetrahedron.
  /// \param c a tetrahedron index.
  /// \pre `c < number_of_cells()`.
  /// \return `cells()[c]`.
  const Cell& cell(Cell_index c) const { return m_cells[c]; }

  /// \brief The read-write point map of the mesh, the same as `get(ARAP::tet_vertex_point, mesh)`.
  /// \return a map on this mesh; it stays valid while the mesh lives, even when vertices are added.
  Point_map point_map() { return Point_map{this}; }

  /// \brief Removes every vertex and every tetrahedron.
  void clear()
  {
    m_points.clear();
    m_cells.clear();
  }
  /// @}

private:
  std::vector<Point> m_points;
  std::vector<Cell> m_cells;
};

/// \brief Makes `Tetrahedral_mesh_3` a model of @ref TetrahedralMesh, in which descriptors are the
/// indices, the ranges are index ranges and the index map is the identity.
/// \tparam Point the point type of the mesh.
template <class Point>
struct Tetrahedral_mesh_traits<Tetrahedral_mesh_3<Point>>
{
  typedef Tetrahedral_mesh_3<Point> Mesh;                                  ///< the model
  typedef std::size_t vertex_descriptor;                                   ///< a vertex index
  typedef std::size_t cell_descriptor;                                     ///< a tetrahedron index
  typedef Point Point_3;                                                   ///< the point type
  typedef boost::integer_range<std::size_t> Vertex_range;                  ///< `0 .. number_of_vertices()-1`
  typedef boost::integer_range<std::size_t> Cell_range;                    ///< `0 .. number_of_cells()-1`
  typedef typename Mesh::Point_map Vertex_point_map;                       ///< `Tetrahedral_mesh_3::Point_map`
  typedef boost::typed_identity_property_map<std::size_t> Vertex_index_map; ///< the identity

  /// \brief Every vertex index.
  /// \param tm the mesh.
  /// \return the range `[0, tm.number_of_vertices())`.
  static Vertex_range vertices(const Mesh& tm) { return boost::irange<std::size_t>(0, tm.number_of_vertices()); }
  /// \brief Every tetrahedron index.
  /// \param tm the mesh.
  /// \return the range `[0, tm.number_of_cells())`.
  static Cell_range cells(const Mesh& tm) { return boost::irange<std::size_t>(0, tm.number_of_cells()); }
  /// \brief The number of vertices.
  /// \param tm the mesh.
  /// \return `tm.number_of_vertices()`.
  static std::size_t num_vertices(const Mesh& tm) { return tm.number_of_vertices(); }
  /// \brief The number of tetrahedra.
  /// \param tm the mesh.
  /// \return `tm.number_of_cells()`.
  static std::size_t num_cells(const Mesh& tm) { return tm.number_of_cells(); }
  /// \brief Vertex `i` of tetrahedron `c`.
  /// \param c a tetrahedron index.
  /// \param i 0..3.
  /// \param tm the mesh.
  /// \return `tm.cell(c)[i]`.
  static vertex_descriptor vertex(cell_descriptor c, int i, const Mesh& tm) { return tm.cell(c)[std::size_t(i)]; }
  /// \brief The point map of `tm`.
  ///
  /// It writes through a const mesh, as CGAL's `get(vertex_point, const Surface_mesh&)` does: the
  /// concept has one `get`, and the deformation fronts hold a non-const reference anyway.
  /// \param tm the mesh.
  /// \return a `Tetrahedral_mesh_3::Point_map` on `tm`.
  static Vertex_point_map vertex_point_map(const Mesh& tm) { return Vertex_point_map{const_cast<Mesh*>(&tm)}; }
  /// \brief The identity index map; it stores nothing and needs no mesh.
  /// \return `boost::typed_identity_property_map<std::size_t>()`.
  static Vertex_index_map vertex_index_map(const Mesh&) { return Vertex_index_map(); }
};

} // namespace ARAP

#endif // ARAP_TETRAHEDRAL_MESH_3_H
