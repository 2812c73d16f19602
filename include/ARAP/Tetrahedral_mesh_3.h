// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_TETRAHEDRAL_MESH_3_H
#define ARAP_TETRAHEDRAL_MESH_3_H

/// \file Tetrahedral_mesh_3.h
/// An indexed tetrahedral mesh: a vector of points and a vector of four-index cells.

#include <ARAP/Tetrahedral_mesh_traits.h>

#include <boost/property_map/property_map.hpp>
#include <boost/range/irange.hpp>

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace ARAP {

/// \ingroup PkgARAPRef
/// The simplest model of `TetrahedralMesh`: vertex `i` is `points()[i]`, tetrahedron `c` is the four
/// vertex indices `cells()[c]`. Descriptors are the indices themselves, so the index map is the
/// identity and the point map a view of the point vector.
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
  typedef Point Point_3;
  typedef std::size_t Vertex_index;
  typedef std::size_t Cell_index;
  typedef std::array<std::size_t, 4> Cell;

  /// Read-write lvalue property map from vertex indices to points; stays valid while the mesh lives,
  /// even when vertices are added.
  struct Point_map
  {
    typedef std::size_t key_type;
    typedef Point value_type;
    typedef Point& reference;
    typedef boost::lvalue_property_map_tag category;

    Tetrahedral_mesh_3* mesh = nullptr;

    Point& operator[](std::size_t v) const { return mesh->points()[v]; }
    friend Point& get(const Point_map& m, std::size_t v) { return m.mesh->points()[v]; }
    friend void put(const Point_map& m, std::size_t v, const Point& p) { m.mesh->points()[v] = p; }
  };

  Tetrahedral_mesh_3() = default;
  Tetrahedral_mesh_3(std::vector<Point> points, std::vector<Cell> cells)
    : m_points(std::move(points)), m_cells(std::move(cells))
  {}

  Vertex_index add_vertex(const Point& p)
  {
    m_points.push_back(p);
    return m_points.size() - 1;
  }

  /// Adds the tetrahedron (a, b, c, d). Throws `std::invalid_argument` if an index is not a vertex or
  /// two are equal, since every later step assumes four distinct vertices.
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

  std::size_t number_of_vertices() const { return m_points.size(); }
  std::size_t number_of_cells() const { return m_cells.size(); }

  std::vector<Point>& points() { return m_points; }
  const std::vector<Point>& points() const { return m_points; }
  std::vector<Cell>& cells() { return m_cells; }
  const std::vector<Cell>& cells() const { return m_cells; }

  const Point& point(Vertex_index v) const { return m_points[v]; }
  Point& point(Vertex_index v) { return m_points[v]; }
  const Cell& cell(Cell_index c) const { return m_cells[c]; }

  Point_map point_map() { return Point_map{this}; }

  void clear()
  {
    m_points.clear();
    m_cells.clear();
  }

private:
  std::vector<Point> m_points;
  std::vector<Cell> m_cells;
};

template <class Point>
struct Tetrahedral_mesh_traits<Tetrahedral_mesh_3<Point>>
{
  typedef Tetrahedral_mesh_3<Point> Mesh;
  typedef std::size_t vertex_descriptor;
  typedef std::size_t cell_descriptor;
  typedef Point Point_3;
  typedef boost::integer_range<std::size_t> Vertex_range;
  typedef boost::integer_range<std::size_t> Cell_range;
  typedef typename Mesh::Point_map Vertex_point_map;
  typedef boost::typed_identity_property_map<std::size_t> Vertex_index_map;

  static Vertex_range vertices(const Mesh& tm) { return boost::irange<std::size_t>(0, tm.number_of_vertices()); }
  static Cell_range cells(const Mesh& tm) { return boost::irange<std::size_t>(0, tm.number_of_cells()); }
  static std::size_t num_vertices(const Mesh& tm) { return tm.number_of_vertices(); }
  static std::size_t num_cells(const Mesh& tm) { return tm.number_of_cells(); }
  static vertex_descriptor vertex(cell_descriptor c, int i, const Mesh& tm) { return tm.cell(c)[std::size_t(i)]; }
  // The map writes through a const mesh as CGAL's `get(vertex_point, const Surface_mesh&)` does:
  // the concept has one `get`, and deformation fronts hold a non-const reference anyway.
  static Vertex_point_map vertex_point_map(const Mesh& tm) { return Vertex_point_map{const_cast<Mesh*>(&tm)}; }
  static Vertex_index_map vertex_index_map(const Mesh&) { return Vertex_index_map(); }
};

} // namespace ARAP

#endif // ARAP_TETRAHEDRAL_MESH_3_H
