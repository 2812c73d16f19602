// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The library's fronts behind Live_deformation: ARAP::Surface_deformation_3 for the surface energies,
// ARAP::Volume_deformation_3 for a tetrahedral mesh file and for the tet-* energies on a closed
// surface, through the tetrahedral mesh TetGen or Mesh_3 makes of its inside (once, in a child
// process, as arap_deform does: a crash of the mesher ends the child, not the server). The fronts are
// made as the tool makes them (make_front() of front_run.h), so that a session and `arap_deform` with
// the same settings run the same deformation.

#include "studio_mesh.h"
#include "studio_mesh_data.h"

#include "child_meshing.h"
#include "front_run.h"
#include "options.h"

#include <ARAP/Surface_deformation_3.h>
#include <ARAP/Volume_deformation_3.h>
#include <ARAP/Energies/Edge_weights.h>
#include <ARAP/Meshing/mesh_3_tetrahedralize.h>
#include <ARAP/Solver/Option_names.h>
#if defined(ARAP_TETGEN_ENABLED)
#include <ARAP/Meshing/tetrahedralize.h>
#endif

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <cmath>
#include <optional>
#include <type_traits>

namespace arap_studio {

namespace {

template <class Enum>
Enum value_of(const ARAP::Option_names<Enum>& names, const std::string& name, const char* what)
{
  if(const Enum* v = ARAP::find_option(names, name))
    return *v;
  throw Studio_error(std::string("unknown ") + what + " " + name);
}

// The tool's options for these settings: what make_front() and set_up_front() read.
arap_tool::Options tool_options(const Deformation_settings& s)
{
  arap_tool::Options o;
  o.energy = s.energy;
  o.alpha = s.alpha;
  o.converge_to = s.converge_to;
  o.tolerance = s.tolerance;
  o.iterations = s.iterations;
  o.mesher = s.mesher;
  o.accelerate = value_of(ARAP::acceleration_names(), s.acceleration, "acceleration");
  o.weights = value_of(ARAP::edge_weights_names(), s.weights, "weights");
  o.verbosity = arap_tool::Verbosity::quiet;
  return o;
}

// One front on its own copy of the mesh (`Mesh_type`, at rest when made). `vertices` is the number of
// the session's vertices, the first of the front's mesh (through the volume, the interior vertices
// follow them and are always free).
template <class Deformation, class Mesh_type>
class Front_deformation final : public Live_deformation
{
public:
  Front_deformation(Mesh_type mesh, std::size_t vertices, const arap_tool::Options& o,
                    const std::vector<std::size_t>& copies, std::string description)
    : m_mesh(std::move(mesh)), m_vertices(vertices), m_tolerance(o.tolerance), m_description(std::move(description))
  {
    arap_tool::make_front(o, m_mesh, std::vector<double>(), m_front, copies);
    m_front->set_acceleration(o.accelerate);
    m_front->set_converge_to(o.converge_to);
    m_front->set_negative_weights(o.negative_weights);
    m_front->set_unconstrained_parts(o.unconstrained_parts);
    m_roi.assign(total(), 0);
    m_control.assign(total(), 0);
  }

  void set_selection(const std::vector<std::uint32_t>& roi, const std::vector<std::uint32_t>& controls) override
  {
    std::vector<char> in_roi(total(), 0), is_control(total(), 0);
    for(const std::vector<std::uint32_t>* list : {&roi, &controls})
      for(std::uint32_t v : *list)
        if(v >= m_vertices)
          throw Studio_error("vertex " + std::to_string(v) + " is not a vertex of the mesh");
    for(std::uint32_t v : roi)
      in_roi[v] = 1;
    for(std::uint32_t v : controls)
      in_roi[v] = is_control[v] = 1;
    // Through the volume every interior vertex is free while the ROI is not empty.
    const bool any = !roi.empty() || !controls.empty();
    for(std::size_t v = m_vertices; v < total(); ++v)
      in_roi[v] = any;
    std::size_t leaving = 0;
    for(std::size_t v = 0; v < total(); ++v)
      leaving += m_roi[v] && !in_roi[v];
    // erase_roi_vertex() searches the ROI: beyond a few erasures, one clear and the insertions are
    // cheaper (the positions and rotations of what stays carry over either way).
    if(leaving > 64)
    {
      m_front->clear_roi_vertices();
      m_roi.assign(total(), 0);
      m_control.assign(total(), 0);
    }
    for(std::size_t v = 0; v < total(); ++v)
    {
      if(m_roi[v] && !in_roi[v])
        m_front->erase_roi_vertex(vertex(v));
      else if(m_control[v] && !is_control[v])
        m_front->erase_control_vertex(vertex(v));
    }
    for(std::size_t v = 0; v < total(); ++v)
    {
      if(is_control[v] && !m_control[v])
        m_front->insert_control_vertex(vertex(v));
      else if(in_roi[v] && !m_roi[v])
        m_front->insert_roi_vertex(vertex(v));
    }
    m_roi = std::move(in_roi);
    m_control = std::move(is_control);
  }

  bool preprocess(std::string& message) override
  {
    if(m_front->preprocess())
      return true;
    const ARAP::Deformation_report& r = m_front->last_report();
    message = std::string("preprocessing failed (") + ARAP::to_string(r.status) + "): " + r.message;
    return false;
  }

  void set_targets(const std::vector<std::uint32_t>& controls, const std::vector<double>& xyz) override
  {
    for(std::size_t k = 0; k < controls.size(); ++k)
      m_front->set_target_position(vertex(controls[k]), Point(xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]));
  }

  Round_report run(unsigned rounds, bool record_energy) override
  {
    Round_report r;
    m_front->set_record_energy(record_energy);
    if(!m_front->deform(rounds, m_tolerance))
    {
      const ARAP::Deformation_report& f = m_front->last_report();
      r.ok = false;
      r.message = std::string("deformation failed (") + ARAP::to_string(f.status) + "): " + f.message;
      return r;
    }
    const ARAP::Run_report& run = m_front->last_run();
    r.rounds = run.iterations;
    r.converged = run.converged;
    r.stop = ARAP::to_string(run.stop);
    r.distance = run.estimated_distance;
    r.energy_recorded = !run.energy_trace.empty();
    if(r.energy_recorded)
      r.energy = run.energy_trace.back();
    return r;
  }

  void positions(std::vector<double>& xyz) const override
  {
    xyz.resize(3 * m_vertices);
    for(std::size_t v = 0; v < m_vertices; ++v)
    {
      const Point& p = point(v);
      xyz[3 * v] = p.x();
      xyz[3 * v + 1] = p.y();
      xyz[3 * v + 2] = p.z();
    }
  }

  void reset() override { m_front->reset(); }
  void overwrite_initial_geometry() override { m_front->overwrite_initial_geometry(); }
  std::string description() const override
  {
    return m_description + "; " + m_front->solver().factorization();
  }

  const Mesh_type& mesh() const { return m_mesh; }

private:
  typedef arap_tool::Point Point;
  static constexpr bool surface = std::is_same<Mesh_type, arap_tool::Mesh>::value;

  std::size_t total() const
  {
    if constexpr(surface)
      return num_vertices(m_mesh);
    else
      return m_mesh.number_of_vertices();
  }
  auto vertex(std::size_t v) const
  {
    if constexpr(surface)
      return arap_tool::Vertex(static_cast<arap_tool::Mesh::size_type>(v));
    else
      return v;
  }
  const Point& point(std::size_t v) const
  {
    if constexpr(surface)
      return m_mesh.point(vertex(v));
    else
      return m_mesh.point(v);
  }

  Mesh_type m_mesh;
  std::size_t m_vertices;
  double m_tolerance;
  std::string m_description;
  std::optional<Deformation> m_front;
  std::vector<char> m_roi, m_control;
};

// Through the volume: keeps the rest positions of the volume it deforms in the mesh's cache, so that
// a later switch (another tet-* energy, alpha) starts from the shape overwrite_initial_geometry() made.
template <class Deformation>
class Volume_through final : public Live_deformation
{
public:
  Volume_through(std::unique_ptr<Front_deformation<Deformation, arap_tool::Tet_mesh>> inner, Mesh_data& data)
    : m_inner(std::move(inner)), m_data(data)
  {
  }
  void set_selection(const std::vector<std::uint32_t>& roi, const std::vector<std::uint32_t>& controls) override
  {
    m_inner->set_selection(roi, controls);
  }
  bool preprocess(std::string& message) override { return m_inner->preprocess(message); }
  void set_targets(const std::vector<std::uint32_t>& controls, const std::vector<double>& xyz) override
  {
    m_inner->set_targets(controls, xyz);
  }
  Round_report run(unsigned rounds, bool record_energy) override { return m_inner->run(rounds, record_energy); }
  void positions(std::vector<double>& xyz) const override { m_inner->positions(xyz); }
  void reset() override { m_inner->reset(); }
  void overwrite_initial_geometry() override
  {
    m_inner->overwrite_initial_geometry();
    if(m_data.volume)
      *m_data.volume = m_inner->mesh();
  }
  std::string description() const override { return m_inner->description(); }

private:
  std::unique_ptr<Front_deformation<Deformation, arap_tool::Tet_mesh>> m_inner;
  Mesh_data& m_data;
};

// The tetrahedral mesh of the inside of `mesh` at `rest`, by `mesher`, in a child process.
arap_tool::Tet_mesh mesh_inside(const Loaded_mesh& mesh, const std::vector<double>& rest, const std::string& mesher)
{
#if defined(ARAP_TETGEN_ENABLED)
  // TetGen's checks of the surface (self-intersections) need exact predicates: the tool meshes an
  // EPICK copy, vertex for vertex, and so does the studio.
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Exact_point;
  typedef CGAL::Surface_mesh<Exact_point> Exact_mesh;
  Exact_mesh surface;
  CGAL::copy_face_graph(mesh.data->surface, surface);
  for(Exact_mesh::Vertex_index v : vertices(surface))
    surface.point(v) = Exact_point(rest[3 * v.idx()], rest[3 * v.idx() + 1], rest[3 * v.idx() + 2]);
  const std::string name = mesher == "cgal" ? "Mesh_3" : "TetGen";
  const std::string context = mesh.name + ": the inside for the tet-* energies: ";
  try
  {
    arap_tool::Meshing_result meshed = arap_tool::mesh_in_child(
      context, name, mesher == "cgal" ? "try the mesher tetgen, or a surface energy" : "try a surface energy", true,
      false, [&](arap_tool::Meshing_result& m) {
        if(mesher == "cgal")
          m.meshing = ARAP::Mesh_3_mesher()(surface, m.volume, CGAL::parameters::default_values());
        else
          m.meshing = ARAP::Tetgen_mesher()(surface, m.volume, CGAL::parameters::default_values());
      });
    if(meshed.meshing.surface_vertices != mesh.vertices() || meshed.volume.number_of_vertices() < mesh.vertices())
      throw Studio_error(context + name + " did not keep the surface's vertices first");
    return std::move(meshed.volume);
  }
  catch(const arap_tool::Tool_error& e)
  {
    throw Studio_error(e.message);
  }
  catch(const ARAP::Tetrahedralization_error& e)
  {
    throw Studio_error(context + "cannot tetrahedralize the inside: " + e.what());
  }
  catch(const std::invalid_argument& e)
  {
    throw Studio_error(context + e.what());
  }
#else
  (void)rest;
  (void)mesher;
  throw Studio_error(mesh.name + ": this build has no TetGen support, which the studio needs to mesh the inside "
                                 "in a child process; choose a surface energy");
#endif
}

} // namespace

std::unique_ptr<Live_deformation> make_deformation(const Loaded_mesh& mesh, const std::vector<double>& rest,
                                                   const Deformation_settings& settings)
{
  const arap_tool::Energy_info* energy = arap_tool::find_energy(settings.energy);
  if(!energy)
    throw Studio_error("unknown energy " + settings.energy);
  const arap_tool::Options o = tool_options(settings);
  const bool volume = energy->family == ARAP::Energy_family::volume;
  Mesh_data& data = *mesh.data;
  std::unique_ptr<Live_deformation> made;

  if(mesh.tetrahedral)
  {
    if(!volume)
      throw Studio_error(mesh.name + " is a tetrahedral mesh, and " + settings.energy +
                         " deforms surfaces; choose a volume energy (" +
                         arap_tool::energy_names_of(ARAP::Energy_family::volume) + ")");
    arap_tool::Tet_mesh tet = data.tet;
    for(std::size_t v = 0; v < tet.number_of_vertices(); ++v)
      tet.point(v) = arap_tool::Point(rest[3 * v], rest[3 * v + 1], rest[3 * v + 2]);
    arap_tool::with_energy(ARAP::Volume_energies(), settings.energy, [&](auto tag) {
      typedef ARAP::Volume_deformation_3<arap_tool::Tet_mesh, decltype(tag)> Deformation;
      made = std::make_unique<Front_deformation<Deformation, arap_tool::Tet_mesh>>(
        std::move(tet), mesh.vertices(), o, std::vector<std::size_t>(), "tetrahedral mesh file");
    });
    return made;
  }
  if(!volume)
  {
    value_of(ARAP::edge_weights_names(), settings.weights, "weights");
    arap_tool::Mesh surface = data.surface;
    for(arap_tool::Vertex v : vertices(surface))
      surface.point(v) = arap_tool::Point(rest[3 * v.idx()], rest[3 * v.idx() + 1], rest[3 * v.idx() + 2]);
    arap_tool::with_energy(ARAP::Surface_energies(), settings.energy, [&](auto tag) {
      typedef ARAP::Surface_deformation_3<arap_tool::Mesh, decltype(tag)> Deformation;
      made = std::make_unique<Front_deformation<Deformation, arap_tool::Mesh>>(
        std::move(surface), mesh.vertices(), o, data.repair.original, "surface");
    });
    return made;
  }
  // A tet-* energy on a surface: through its inside.
  if(!mesh.closed)
    throw Studio_error(mesh.name + ": " + settings.energy + " deforms a closed triangle surface through its inside, "
                       "and this surface is " + (mesh.polygon_faces ? "made of polygons" : "open") +
                       "; choose a surface energy (" + arap_tool::energy_names_of(ARAP::Energy_family::surface) +
                       "), or run arap_deform, which deforms it through its alpha wrap");
  if(data.repair.copies() > 0)
    throw Studio_error(mesh.name + ": vertices where separate sheets of faces meet cannot be meshed as they are; "
                                   "choose a surface energy");
  if(!data.volume || data.volume_mesher != settings.mesher)
  {
    data.volume = mesh_inside(mesh, rest, settings.mesher);
    data.volume_mesher = settings.mesher;
  }
  const std::string description = (settings.mesher == "cgal" ? "Mesh_3: " : "TetGen: ") +
                                  std::to_string(data.volume->number_of_vertices()) + " vertices, " +
                                  std::to_string(data.volume->number_of_cells()) + " tetrahedra";
  arap_tool::with_energy(ARAP::Volume_energies(), settings.energy, [&](auto tag) {
    typedef ARAP::Volume_deformation_3<arap_tool::Tet_mesh, decltype(tag)> Deformation;
    made = std::make_unique<Volume_through<Deformation>>(
      std::make_unique<Front_deformation<Deformation, arap_tool::Tet_mesh>>(*data.volume, mesh.vertices(), o,
                                                                            std::vector<std::size_t>(), description),
      data);
  });
  return made;
}

} // namespace arap_studio
