// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The solids of solid_meshing.h: the meshers in arap_deform's child process (mesh_in_child()), their
// results checked against the surface before a front is built on them.

#include "solid_meshing.h"
#include "studio_mesh_data.h"

#include "meshers.h"

#include <CGAL/boost/graph/copy_face_graph.h>

#include <stdexcept>
#include <utility>

namespace arap_studio {

namespace {

bool same_point(const arap_tool::Point& p, const std::vector<double>& rest, std::size_t v)
{
  return p.x() == rest[3 * v] && p.y() == rest[3 * v + 1] && p.z() == rest[3 * v + 2];
}

#if defined(ARAP_TETGEN_ENABLED)
// f()'s result, its meshing failures as the studio's errors: the tool's own (already in words, with
// the context), a mesher's refusal (`meshing`: what could not be tetrahedralized), a bad argument.
template <class F>
auto as_studio_errors(const std::string& context, const std::string& meshing, F&& f)
{
  try
  {
    return f();
  }
  catch(const arap_tool::Tool_error& e)
  {
    throw Studio_error(e.message);
  }
  catch(const ARAP::Tetrahedralization_error& e)
  {
    throw Studio_error(context + "cannot tetrahedralize " + meshing + ": " + e.what());
  }
  catch(const std::invalid_argument& e)
  {
    throw Studio_error(context + e.what());
  }
}
#endif

} // namespace

bool at_rest(const arap_tool::Tet_mesh& volume, const std::vector<double>& rest)
{
  for(std::size_t v = 0; v < rest.size() / 3; ++v)
    if(!same_point(volume.point(v), rest, v))
      return false;
  return true;
}
bool at_rest(const Wrap_solid& solid, const std::vector<double>& rest)
{
  for(std::size_t v = 0; v < solid.vertex_of.size(); ++v)
    if(solid.vertex_of[v] != std::size_t(-1) && !same_point(solid.volume.point(solid.vertex_of[v]), rest, v))
      return false;
  return true;
}

std::shared_ptr<Wrap_solid> wrap_solid(const Loaded_mesh& mesh, const std::vector<double>& rest)
{
  const std::string context = mesh.name + ": the tet-* energies through the alpha wrap: ";
#if defined(ARAP_TETGEN_ENABLED)
  arap_tool::Mesh surface = mesh.data->surface;
  for(arap_tool::Vertex v : vertices(surface))
    surface.point(v) = arap_tool::Point(rest[3 * v.idx()], rest[3 * v.idx() + 1], rest[3 * v.idx() + 2]);
  return as_studio_errors(context, "the wrap", [&] {
    arap_tool::Meshing_result meshed = arap_tool::mesh_in_child(
      context, "the alpha wrap or TetGen", "try a surface energy", true, true, [&](arap_tool::Meshing_result& m) {
        m.wrap = arap_tool::wrap_and_mesh(surface, m.volume, m.vertex_of, 0, 0, std::string());
      });
    if(meshed.vertex_of.size() != mesh.vertices())
      throw Studio_error(context + "the wrap's vertex mapping does not fit the surface");
    auto solid = std::make_shared<Wrap_solid>();
    solid->volume = std::move(meshed.volume);
    solid->vertex_of = std::move(meshed.vertex_of);
    solid->report = std::move(meshed.wrap);
    for(std::size_t t : solid->vertex_of)
      if(t != std::size_t(-1) && t >= solid->volume.number_of_vertices())
        throw Studio_error(context + "the wrap's vertex mapping does not fit its tetrahedral mesh");
    for(const ARAP::Wrap_embedding& e : solid->report.embedded)
      for(std::size_t t : e.tet)
        if(e.input_vertex >= mesh.vertices() || t >= solid->volume.number_of_vertices())
          throw Studio_error(context + "an embedded vertex does not fit the meshes");
    return solid;
  });
#else
  (void)rest;
  throw Studio_error(context + "this build has no TetGen support, which meshes the wrap; choose a surface energy");
#endif
}

arap_tool::Tet_mesh mesh_inside(const Loaded_mesh& mesh, const std::vector<double>& rest, const std::string& mesher)
{
#if defined(ARAP_TETGEN_ENABLED)
  // An exact-predicates copy, vertex for vertex, as the tool meshes (meshers.h).
  typedef arap_tool::Exact_mesh Exact_mesh;
  typedef Exact_mesh::Point Exact_point;
  Exact_mesh surface;
  CGAL::copy_face_graph(mesh.data->surface, surface);
  for(Exact_mesh::Vertex_index v : vertices(surface))
    surface.point(v) = Exact_point(rest[3 * v.idx()], rest[3 * v.idx() + 1], rest[3 * v.idx() + 2]);
  const std::string name = mesher == "cgal" ? "Mesh_3" : "TetGen";
  const std::string context = mesh.name + ": the inside for the tet-* energies: ";
  return as_studio_errors(context, "the inside", [&] {
    arap_tool::Meshing_result meshed = arap_tool::mesh_in_child(
      context, name, mesher == "cgal" ? "try the mesher tetgen, or a surface energy" : "try a surface energy", true,
      false, [&](arap_tool::Meshing_result& m) { m.meshing = arap_tool::mesh_the_inside(surface, m.volume, mesher, std::string()); });
    if(meshed.meshing.surface_vertices != mesh.vertices() || meshed.volume.number_of_vertices() < mesh.vertices())
      throw Studio_error(context + name + " did not keep the surface's vertices first");
    return std::move(meshed.volume);
  });
#else
  (void)rest;
  (void)mesher;
  throw Studio_error(mesh.name + ": this build has no TetGen support, which the studio needs to mesh the inside "
                                 "in a child process; choose a surface energy");
#endif
}

} // namespace arap_studio
