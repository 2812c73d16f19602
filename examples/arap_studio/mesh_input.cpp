// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The session's mesh, read by arap_deform's own readers and checks (examples/arap_deform/input.h,
// tet_mesh_files.h: the same formats, repairs and messages), and the saved files written by its
// writers.

#include "studio_mesh.h"
#include "studio_mesh_data.h"

#include "options.h"
#include "output.h"

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace arap_studio {

namespace {

// The tool's messages name the path it read; an upload's path is a temporary file the user never saw.
std::string with_name(std::string message, const std::string& path, const std::string& name)
{
  if(path == name)
    return message;
  for(std::size_t at; (at = message.find(path)) != std::string::npos;)
    message.replace(at, path.size(), name);
  return message;
}

void measure(Loaded_mesh& m)
{
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-lo[0], -lo[1], -lo[2]};
  for(std::size_t i = 0; i < m.rest.size(); ++i)
  {
    lo[i % 3] = (std::min)(lo[i % 3], m.rest[i]);
    hi[i % 3] = (std::max)(hi[i % 3], m.rest[i]);
  }
  m.bbox = {lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]};
  m.diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                         (hi[2] - lo[2]) * (hi[2] - lo[2]));
  if(!(m.diagonal > 0))
    throw Studio_error(m.name + ": the mesh has no extent (its bounding box is a point)");
}

} // namespace

Loaded_mesh load_mesh(const std::string& path, const std::string& display_name)
{
  Loaded_mesh m;
  m.name = display_name;
  m.path = path;
  m.data = std::make_shared<Mesh_data>();
  Mesh_data& d = *m.data;
  try
  {
    if(arap_tool::is_tetrahedral_mesh_file(path))
    {
      m.tetrahedral = true;
      d.tet = arap_tool::read_tet_mesh(path);
      const std::size_t n = d.tet.number_of_vertices();
      m.file_vertices = n;
      m.rest.reserve(3 * n);
      for(const arap_tool::Point& p : d.tet.points())
        m.rest.insert(m.rest.end(), {p.x(), p.y(), p.z()});
      m.interior.assign(n, 1);
      for(const auto& t : arap_tool::boundary_triangles(d.tet))
        for(std::size_t v : t)
        {
          m.triangles.push_back(std::uint32_t(v));
          m.interior[v] = 0;
        }
      m.interior_count = std::size_t(std::count(m.interior.begin(), m.interior.end(), 1));
    }
    else
    {
      std::vector<arap_tool::Point> points;
      d.surface = arap_tool::read_mesh(path, points, d.repair);
      const std::size_t n = num_vertices(d.surface);
      m.file_vertices = d.repair.repaired() ? d.repair.file_vertices : n;
      m.copy_of = d.repair.original;
      m.rest.reserve(3 * n);
      for(arap_tool::Vertex v : vertices(d.surface))
      {
        const arap_tool::Point& p = d.surface.point(v);
        m.rest.insert(m.rest.end(), {p.x(), p.y(), p.z()});
      }
      for(arap_tool::Mesh::Face_index f : faces(d.surface))
      {
        std::vector<std::uint32_t> corners;
        for(arap_tool::Vertex v : CGAL::vertices_around_face(d.surface.halfedge(f), d.surface))
          corners.push_back(std::uint32_t(v.idx()));
        m.polygon_faces = m.polygon_faces || corners.size() != 3;
        m.face_sizes.push_back(std::uint32_t(corners.size()));
        for(std::size_t k = 1; k + 1 < corners.size(); ++k)
          m.triangles.insert(m.triangles.end(), {corners[0], corners[k], corners[k + 1]});
      }
      if(!m.polygon_faces)
        m.face_sizes.clear();
      m.closed = CGAL::is_closed(d.surface) && !m.polygon_faces;
    }
  }
  catch(const arap_tool::Tool_error& e)
  {
    throw Studio_error(with_name(e.message, path, display_name));
  }
  measure(m);
  return m;
}

Deformation_settings default_settings(bool tetrahedral)
{
  // The library's defaults (Energies/, Solver/Solver_options.h): the tool's run policy, "to the
  // answer", and the family's default energy; the mesher and the weights as arap_deform starts.
  const arap_tool::Options tool;
  const ARAP::Run_policy& policy = ARAP::to_the_answer_policy;
  Deformation_settings s;
  s.energy = tetrahedral ? ARAP::Default_volume_energy::name() : ARAP::Default_surface_energy::name();
  s.weights = arap_tool::name_of(tool.weights);
  s.acceleration = ARAP::option_name(ARAP::acceleration_names(), policy.acceleration);
  s.mesher = tool.mesher;
  s.alpha = ARAP::default_sr_alpha;
  s.converge_to = policy.converge_to;
  s.tolerance = policy.tolerance;
  s.iterations = policy.iterations;
  return s;
}

bool tetgen_available()
{
#if defined(ARAP_TETGEN_ENABLED)
  return true;
#else
  return false;
#endif
}

std::vector<Energy_entry> energy_entries(const Loaded_mesh& mesh)
{
  std::vector<Energy_entry> list;
  for(const arap_tool::Energy_info& e : arap_tool::energies())
  {
    Energy_entry entry;
    entry.name = e.name;
    entry.summary = e.summary;
    entry.family = e.family == ARAP::Energy_family::volume ? "volume" : "surface";
    entry.smooth_rotations = e.smooth_rotations;
    // A tetrahedral mesh takes the volume energies; a surface takes the surface energies, and the
    // volume ones through its inside when it is a closed triangle surface (TetGen or Mesh_3), else
    // through its alpha wrap (TetGen).
    entry.available =
      mesh.tetrahedral ? entry.family == "volume" : entry.family == "surface" || mesh.closed || tetgen_available();
    list.push_back(entry);
  }
  return list;
}

std::string rest_extension(const Loaded_mesh& mesh)
{
  return mesh.tetrahedral ? ".mesh" : ".off";
}

std::string mesh_file_text(const Loaded_mesh& mesh, const std::vector<double>& xyz, const std::string& format)
{
  const std::string file = "mesh." + format;
  try
  {
    if(mesh.tetrahedral)
    {
      arap_tool::Tet_mesh tet = mesh.data->tet;
      for(std::size_t v = 0; v < tet.number_of_vertices(); ++v)
        tet.point(v) = arap_tool::Point(xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]);
      arap_tool::Options o;
      o.out = file;
      return arap_tool::tet_mesh_output_files(o, tet).front().text;
    }
    if(format != "off" && format != "obj" && format != "ply")
      throw Studio_error("format " + format + " is for tetrahedral meshes; a surface is saved as off, obj or ply");
    arap_tool::Mesh surface = mesh.data->surface;
    for(arap_tool::Vertex v : vertices(surface))
      surface.point(v) = arap_tool::Point(xyz[3 * v.idx()], xyz[3 * v.idx() + 1], xyz[3 * v.idx() + 2]);
    return arap_tool::mesh_text(surface, file);
  }
  catch(const arap_tool::Tool_error& e)
  {
    throw Studio_error(e.message);
  }
}

void write_output_files(const std::vector<Output_text>& files)
{
  std::vector<arap_tool::Output_file> out;
  for(const Output_text& f : files)
    out.push_back({f.path, f.text});
  try
  {
    arap_tool::write_files(out);
  }
  catch(const arap_tool::Tool_error& e)
  {
    throw Studio_error(e.message);
  }
}

} // namespace arap_studio
