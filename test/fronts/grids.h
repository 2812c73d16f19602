// Small triangulated grids (CGAL::make_grid) for the tests of the surface front that need a mesh
// they can break or bend one vertex at a time.
#ifndef ARAP_TEST_FRONTS_GRIDS_H
#define ARAP_TEST_FRONTS_GRIDS_H

#include "support/surface_models.h"

#include <CGAL/boost/graph/generators.h>

#include <cstddef>

namespace arap_test {

// make_grid(n, n) has (n + 1)^2 vertices, row by row.
inline Mesh::Vertex_index interior_vertex(std::size_t n = 6) { return Mesh::Vertex_index(unsigned(2 * (n + 1) + 2)); }

inline Mesh grid(std::size_t n = 6)
{
  Mesh g;
  CGAL::make_grid(n, n, g, [](std::size_t i, std::size_t j) { return Point(double(i), double(j), 0.1 * double(i * j % 3)); }, true);
  return g;
}

} // namespace arap_test

#endif
