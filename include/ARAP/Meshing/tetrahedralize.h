// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_TETRAHEDRALIZE_H
#define ARAP_TETRAHEDRALIZE_H

/// \file Meshing/tetrahedralize.h
/// \brief The TetGen bridge: a closed triangle surface in, a `Tetrahedral_mesh_3` of its inside out, with
/// surface vertex i as tetrahedral vertex i. TetGen is AGPL, so this header is usable only through
/// the CMake target `ARAP::TetGen_support`.

#ifndef ARAP_TETGEN_ENABLED
#error "ARAP/Meshing/tetrahedralize.h needs TetGen: link your target with ARAP::TetGen_support (target_link_libraries(<target> PRIVATE ARAP::TetGen_support)); it defines ARAP_TETGEN_ENABLED and TETLIBRARY. Configure with -DARAP_WITH_TETGEN=ON and TetGen installed (Debian: libtet1.5-dev)."
#endif
#ifndef TETLIBRARY
// TetGen declares its string-switch entry point, and makes its failures throw instead of exit, only
// for library builds.
#define TETLIBRARY
#endif

#include <ARAP/parameters.h>
#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_3.h>
#include <ARAP/Meshing/Tetrahedralization_error.h>

#include <CGAL/Named_function_parameters.h>
#include <ARAP/Meshing/tetgen_switches.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <tetgen.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstddef>
#include <iomanip>
#include <limits>
#include <map>
#include <array>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ARAP {

/// \brief The sentence for an integer thrown by TetGen 1.5 (its `terminatetetgen` codes).
///
/// `tetrahedralize()` puts it in the message of a `tetgen_failed` error; call it to explain a
/// `Tetrahedralization_error::tetgen_code()` yourself.
/// \param code TetGen's code: 1 out of memory, 2 internal error, 3 self-intersection, 4 very small
/// input feature, 5 very close facets, 10 input error.
/// \return what the code means and, for codes 1 to 5, what to do; "TetGen failed with code N" for
/// any other code.
inline std::string tetgen_error_message(int code)
{
  switch(code)
  {
    case 1: return "TetGen ran out of memory; lower the quality bound or raise the maximum volume";
    case 2: return "TetGen hit an internal error; try other switches (e.g. without a quality bound)";
    case 3: return "TetGen found a self-intersection of the surface; repair it first (CGAL::Polygon_mesh_processing::autorefine or remove_self_intersections)";
    case 4: return "TetGen found a very small input feature; remove tiny edges or faces (or pass TetGen's -T with a smaller tolerance)";
    case 5: return "TetGen found two very close input facets; keep the surface preserved (-Y) or remove near-duplicate faces";
    case 10: return "TetGen found an input error (invalid switches or an invalid surface)";
    default: return "TetGen failed with code " + std::to_string(code);
  }
}


/// \ingroup PkgARAPRef
/// \brief Tetrahedralizes the inside of the closed triangle surface `surface` with TetGen into `out`.
///
/// Call it to deform a closed surface as a solid: the result is a mesh for `Volume_deformation_3`
/// whose first vertices are the surface's (`deform_surface_through_volume()` does all of it in one
/// call). Surface vertex `v` is tetrahedral vertex `get(vertex_index_map, v)` (the vertex's position
/// in `vertices(surface)` for the default index map), with the same coordinates (converted to
/// `double`); TetGen's Steiner points follow.
///
/// The surface is checked first (at least 4 vertices and a face, triangles only, finite coordinates,
/// closed, no self-intersection or degenerate face, with CGAL), so that TetGen never sees an input it
/// is known to fail on, and so are the switches (`tetgen_switches_problem()`); what TetGen still
/// throws becomes a `Tetrahedralization_error`, never an exit of the process (the library build of
/// TetGen 1.5 throws an int where the program would call `exit`). TetGen's output is checked too: it
/// must keep every surface vertex at its index, unmoved, and in at least one tetrahedron
/// (`surface_changed` otherwise).
///
/// \tparam TriangleMesh a model of CGAL's `VertexListGraph`, `HalfedgeListGraph` and `FaceListGraph`,
/// e.g. `CGAL::Surface_mesh`; it is checked to have triangle faces.
/// \tparam Point the point type of the tetrahedral mesh, constructible from three `double`s.
/// \tparam NamedParameters a sequence of named parameters (deduced).
/// \param surface the closed triangle surface; it is only read.
/// \param out receives the tetrahedral mesh, replacing its content; unchanged if an exception is thrown.
/// \param np optional named parameters:
/// | name | type | default | meaning |
/// |---|---|---|---|
/// | `CGAL::parameters::vertex_point_map` | readable map vertex -> point, with `p[0]`, `p[1]`, `p[2]` convertible by `CGAL::to_double` | `get(CGAL::vertex_point, surface)` | the surface's positions |
/// | `CGAL::parameters::vertex_index_map` | readable map vertex -> `std::size_t` in `[0, num_vertices(surface))` | the mesh's, initialized if needed | surface vertex `v` is tetrahedral vertex `get(vertex_index_map, v)` |
/// | `ARAP::parameters::radius_edge_ratio` | `double` | 2 | TetGen `-q`: bound on the radius-edge ratio; 0: none |
/// | `ARAP::parameters::maximum_volume` | `double` | 0 (none) | TetGen `-a`: bound on the volume of a tetrahedron |
/// | `ARAP::parameters::preserve_surface` | `bool` | true | TetGen `-Y`: no Steiner point on the surface |
/// | `ARAP::parameters::tetgen_quiet` | `bool` | true | TetGen `-Q`: no output on stdout |
/// | `ARAP::parameters::tetgen_switches` | `std::string` | built from the above: `pzJ`, then `Y`, `q<ratio>`, `a<volume>`, `Q` as they apply (`pzJYq2Q` by default) | the whole switch string, used as is instead |
///
/// \return the switches used, the number of surface vertices, of vertices and of tetrahedra of `out`,
/// and the time TetGen took.
/// \pre the vertex index map gives the vertices distinct indices in `[0, num_vertices(surface))`.
/// \throws Tetrahedralization_error on an unmeshable surface, refused switches or a TetGen failure
/// (`Tetrahedralization_error::reason()` says which); `out` is then unchanged.
template <class TriangleMesh, class Point, class NamedParameters = CGAL::parameters::Default_named_parameters>
Tetrahedralization_report tetrahedralize(const TriangleMesh& surface, Tetrahedral_mesh_3<Point>& out,
                                         const NamedParameters& np = CGAL::parameters::default_values());

namespace internal {
// tetrahedralize(), with `added` (x, y, z triples, strictly inside the surface) as vertices too:
// `added_index[k]` is the tetrahedral vertex at added point k, or -1 if TetGen did not keep it (it
// merged it with another vertex, or it fell outside). They are input points on no facet, which
// TetGen's Delaunay step inserts with the surface's: its -i switch (insertion after meshing)
// crashes TetGen 1.5 in point location (seen on the wrap of a box of quads).
template <class TriangleMesh, class Point, class NamedParameters>
Tetrahedralization_report tetrahedralize_with_points(const TriangleMesh& surface, Tetrahedral_mesh_3<Point>& out,
                                                     const NamedParameters& np, const std::vector<double>& added,
                                                     std::vector<std::ptrdiff_t>& added_index)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef Tetrahedralization_error Error;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;

  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, surface));
  const auto vim = CGAL::get_initialized_vertex_index_map(surface, np);
  const std::size_t n = static_cast<std::size_t>(num_vertices(surface));

  const std::vector<double> coordinates = internal::checked_closed_surface(surface, vpm, vim, "tetrahedralize");

  std::string switches = choose_parameter(get_parameter(np, internal_np::tetgen_switches), std::string());
  if(switches.empty())
  {
    const double ratio = choose_parameter(get_parameter(np, internal_np::radius_edge_ratio), 2.0);
    const double volume = choose_parameter(get_parameter(np, internal_np::maximum_volume), 0.0);
    std::ostringstream s;
    s << std::setprecision(17) << "pzJ";
    if(choose_parameter(get_parameter(np, internal_np::preserve_surface), true))
      s << 'Y';
    if(ratio > 0)
      s << 'q' << ratio;
    if(volume > 0)
      s << 'a' << volume;
    if(choose_parameter(get_parameter(np, internal_np::tetgen_quiet), true))
      s << 'Q';
    switches = s.str();
  }

  // Checked before the surface's coordinates are copied: some switch strings abort TetGen's process.
  if(const std::string problem = tetgen_switches_problem(switches); !problem.empty())
    throw Error(Error::invalid_switches, "tetrahedralize: " + problem);

  // TetGen 1.5 merges points closer than its tolerance times the longest side of the bounding box;
  // a shorter edge makes it fail, and its clean-up after that failure can crash the process (seen
  // on a surface spanning 1e31 with unit edges). Refused here, with the numbers.
  {
    double epsilon = 1e-8;
    const std::size_t t = switches.find('T');
    if(t != std::string::npos && t + 1 < switches.size())
    {
      const double given = std::strtod(switches.c_str() + t + 1, nullptr);
      if(given > 0)
        epsilon = given;
    }
    double lo[3], hi[3];
    for(int k = 0; k < 3; ++k)
      lo[k] = hi[k] = coordinates[std::size_t(k)];
    for(std::size_t i = 0; i < n; ++i)
      for(std::size_t k = 0; k < 3; ++k)
      {
        lo[k] = (std::min)(lo[k], coordinates[3 * i + k]);
        hi[k] = (std::max)(hi[k], coordinates[3 * i + k]);
      }
    const double longest = (std::max)({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    double shortest = std::numeric_limits<double>::infinity();
    std::size_t a = 0, b = 0;
    for(halfedge_descriptor h : halfedges(surface))
    {
      const std::size_t i = static_cast<std::size_t>(get(vim, source(h, surface)));
      const std::size_t j = static_cast<std::size_t>(get(vim, target(h, surface)));
      double d2 = 0;
      for(std::size_t k = 0; k < 3; ++k)
        d2 += (coordinates[3 * i + k] - coordinates[3 * j + k]) * (coordinates[3 * i + k] - coordinates[3 * j + k]);
      if(std::sqrt(d2) < shortest)
      {
        shortest = std::sqrt(d2);
        a = i;
        b = j;
      }
    }
    if(!(shortest > epsilon * longest))
    {
      std::ostringstream m;
      m << "tetrahedralize: the edge from vertex " << a << " to vertex " << b << " is " << shortest
        << " long, not more than TetGen's tolerance " << epsilon << " times the bounding box's longest side "
        << longest << "; TetGen cannot mesh it: remove the tiny edges or the far-away vertices";
      throw Error(Error::below_tolerance, m.str());
    }
  }

  tetgenio in, result;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(n + added.size() / 3);
  in.pointlist = new REAL[3 * n + added.size()];
  std::copy(coordinates.begin(), coordinates.end(), in.pointlist);
  std::copy(added.begin(), added.end(), in.pointlist + 3 * n);
  in.numberoffacets = static_cast<int>(faces(surface).size());
  in.facetlist = new tetgenio::facet[std::size_t(in.numberoffacets)];
  int f_index = 0;
  for(auto f : faces(surface))
  {
    tetgenio::facet& facet = in.facetlist[f_index++];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&facet.polygonlist[0]);
    facet.polygonlist[0].numberofvertices = 3;
    facet.polygonlist[0].vertexlist = new int[3];
    int k = 0;
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, surface), surface))
      facet.polygonlist[0].vertexlist[k++] = static_cast<int>(get(vim, target(h, surface)));
  }

  tetgenbehavior behavior;
  std::vector<char> buffer(switches.begin(), switches.end());
  buffer.push_back('\0');
  const auto start = std::chrono::steady_clock::now();
  try
  {
    if(!behavior.parse_commandline(buffer.data()))
      throw Error(Error::tetgen_failed, "tetrahedralize: TetGen rejected the switches \"" + switches + "\"", 10);
    if(!behavior.plc)
      throw Error(Error::tetgen_failed, "tetrahedralize: the switches \"" + switches +
                                          "\" do not mesh a surface; they must include 'p'");
    ::tetrahedralize(&behavior, &in, &result);
  }
  catch(int code)
  {
    throw Error(Error::tetgen_failed, "tetrahedralize: " + tetgen_error_message(code) + " (switches \"" + switches + "\")",
                code);
  }
  Tetrahedralization_report report;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.switches = switches;
  report.surface_vertices = n;

  const int first = result.firstnumber;
  if(result.numberofpoints < int(n) || result.numberoftetrahedra <= 0 || result.numberofcorners < 4)
    throw Error(Error::tetgen_failed, "tetrahedralize: TetGen returned " + std::to_string(result.numberofpoints) +
                                        " points and " + std::to_string(result.numberoftetrahedra) +
                                        " tetrahedra for a surface of " + std::to_string(n) + " vertices");
  for(std::size_t i = 0; i < 3 * n; ++i)
    if(result.pointlist[i] != coordinates[i])
      throw Error(Error::surface_changed, "tetrahedralize: TetGen moved or renumbered surface vertex " +
                                            std::to_string(i / 3) + "; do not pass switches that jettison or "
                                            "reorder vertices, or merge duplicate vertices first");

  Tetrahedral_mesh_3<Point> mesh;
  mesh.points().reserve(std::size_t(result.numberofpoints));
  for(int i = 0; i < result.numberofpoints; ++i)
    mesh.points().emplace_back(result.pointlist[3 * i], result.pointlist[3 * i + 1], result.pointlist[3 * i + 2]);
  mesh.cells().reserve(std::size_t(result.numberoftetrahedra));
  std::vector<char> used(n, 0);
  for(int t = 0; t < result.numberoftetrahedra; ++t)
  {
    typename Tetrahedral_mesh_3<Point>::Cell cell;
    for(int k = 0; k < 4; ++k)
    {
      const int v = result.tetrahedronlist[t * result.numberofcorners + k] - first;
      if(v < 0 || v >= result.numberofpoints)
        throw Error(Error::tetgen_failed, "tetrahedralize: TetGen returned an invalid vertex index");
      cell[std::size_t(k)] = std::size_t(v);
      if(std::size_t(v) < n)
        used[std::size_t(v)] = 1;
    }
    mesh.cells().push_back(cell);
  }
  for(std::size_t i = 0; i < n; ++i)
    if(!used[i])
      throw Error(Error::surface_changed, "tetrahedralize: surface vertex " + std::to_string(i) +
                                            " is in no tetrahedron (TetGen merged it with another at the same position); merge "
                                            "duplicate points first (e.g. through a polygon soup and "
                                            "CGAL::Polygon_mesh_processing::merge_duplicate_points_in_polygon_soup)");
  // With 'J' TetGen keeps the input points at their indices; found back by their coordinates all the
  // same, which it copies unchanged, so that other switches cannot mislead. A point counts only if a
  // tetrahedron uses it.
  added_index.assign(added.size() / 3, -1);
  if(!added.empty())
  {
    std::vector<char> in_cell(mesh.number_of_vertices(), 0);
    for(const auto& cell : mesh.cells())
      for(std::size_t v : cell)
        in_cell[v] = 1;
    std::map<std::array<double, 3>, std::size_t> at;
    for(std::size_t v = n; v < mesh.number_of_vertices(); ++v)
      if(in_cell[v])
        at.emplace(std::array<double, 3>{result.pointlist[3 * v], result.pointlist[3 * v + 1], result.pointlist[3 * v + 2]}, v);
    for(std::size_t k = 0; k < added_index.size(); ++k)
    {
      const auto found = at.find(std::array<double, 3>{added[3 * k], added[3 * k + 1], added[3 * k + 2]});
      if(found != at.end())
        added_index[k] = static_cast<std::ptrdiff_t>(found->second);
    }
  }
  report.vertices = mesh.number_of_vertices();
  report.cells = mesh.number_of_cells();
  out = std::move(mesh);
  return report;
}
} // namespace internal

template <class TriangleMesh, class Point, class NamedParameters>
Tetrahedralization_report tetrahedralize(const TriangleMesh& surface, Tetrahedral_mesh_3<Point>& out,
                                         const NamedParameters& np)
{
  std::vector<std::ptrdiff_t> none;
  return internal::tetrahedralize_with_points(surface, out, np, std::vector<double>(), none);
}

/// \brief `tetrahedralize()` as the mesher of `deform_surface_through_mesher()`: what
/// `deform_surface_through_volume()` passes.
struct Tetgen_mesher
{
  /// \brief Runs `tetrahedralize(surface, out, np)`.
  /// \tparam TriangleMesh,Point,NamedParameters as `tetrahedralize()`'s.
  /// \param surface the closed triangle surface.
  /// \param out receives the tetrahedral mesh, surface vertex `get(vertex_index_map, v)` first.
  /// \param np the named parameters of `tetrahedralize()`.
  /// \return `tetrahedralize()`'s report.
  template <class TriangleMesh, class Point, class NamedParameters>
  Tetrahedralization_report operator()(const TriangleMesh& surface, Tetrahedral_mesh_3<Point>& out,
                                       const NamedParameters& np) const
  {
    return tetrahedralize(surface, out, np);
  }
};

} // namespace ARAP

#endif // ARAP_TETRAHEDRALIZE_H
