// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The library's fronts behind Live_deformation: ARAP::Surface_deformation_3 for the surface energies,
// ARAP::Volume_deformation_3 for a tetrahedral mesh file and for the tet-* energies on a surface,
// through the tetrahedral mesh TetGen or Mesh_3 makes of its inside or through its alpha wrap
// (solid_meshing.h). The fronts are made as the tool makes them (make_front() of front_run.h), so
// that a session and `arap_deform` with the same settings run the same deformation.

#include "solid_meshing.h"
#include "studio_mesh.h"
#include "studio_mesh_data.h"

#include "child_meshing.h"
#include "front_run.h"
#include "options.h"

#include <ARAP/Surface_deformation_3.h>
#include <ARAP/Volume_deformation_3.h>
#include <ARAP/Energies/Edge_weights.h>
#include <ARAP/Solver/Option_names.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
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
    : m_mesh(std::move(mesh)), m_vertices(vertices), m_tolerance(o.tolerance), m_converge_to(o.converge_to),
      m_acceleration(o.accelerate), m_description(std::move(description))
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

  Round_report run(unsigned rounds, Run_mode mode, std::function<bool()> interrupt) override
  {
    Round_report r;
    const bool drag = mode == Run_mode::drag;
    m_front->set_record_energy(!drag);
    // A drag's rounds are plain and have no rule (converge_to 0 and tolerance 0: the solver computes
    // no energy for them); the settings' acceleration and rule come back for the settle.
    m_front->set_acceleration(drag ? ARAP::Acceleration::none : m_acceleration);
    m_front->set_converge_to(drag ? 0.0 : m_converge_to);
    // Inside rounds too: a settle's truncated Newton solve may take seconds on a large mesh, and a new
    // move must not wait for it (the cut round is dropped; the next update goes on from the last).
    m_front->set_interrupt(std::move(interrupt), true);
    const bool ok = m_front->deform(rounds, drag ? 0.0 : m_tolerance);
    m_front->set_interrupt({}); // it refers to the caller's state
    if(!ok)
    {
      const ARAP::Deformation_report& f = m_front->last_report();
      r.ok = false;
      r.message = std::string("deformation failed (") + ARAP::to_string(f.status) + "): " + f.message;
      return r;
    }
    const ARAP::Run_report& run = m_front->last_run();
    r.rounds = run.iterations;
    r.converged = run.converged;
    r.interrupted = run.stop == ARAP::Stop_reason::interrupted;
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

  void rigidity_errors(std::vector<double>& per_vertex) override
  {
    per_vertex = m_front->rigidity_errors();
    per_vertex.resize(m_vertices); // through the volume, the interior vertices follow the session's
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
  double m_tolerance, m_converge_to;
  ARAP::Acceleration m_acceleration;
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
  Round_report run(unsigned rounds, Run_mode mode, std::function<bool()> interrupt) override
  {
    return m_inner->run(rounds, mode, std::move(interrupt));
  }
  void positions(std::vector<double>& xyz) const override { m_inner->positions(xyz); }
  void rigidity_errors(std::vector<double>& per_vertex) override { m_inner->rigidity_errors(per_vertex); }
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


// Through the solid of the alpha wrap, as ARAP::deform_surface_in_wrap() deforms it, kept live: a
// tetrahedral vertex is a control if a control of the surface is it, fixed if a fixed vertex of the
// surface is it, free otherwise (the wrap's own vertices and TetGen's included) while the ROI is not
// empty; a part of the solid that nothing holds stays in place (Unconstrained_parts::keep, the
// tool's). A surface vertex TetGen did not insert (embedded) follows its tetrahedron when free and
// goes to its target when a control; one in no face and outside the wrap (isolated) stays.
template <class Deformation>
class Wrap_through final : public Live_deformation
{
public:
  Wrap_through(Wrap_solid& solid, const std::vector<double>& rest, const arap_tool::Options& o, std::string description)
    : m_solid(solid), m_rest(rest)
  {
    const std::size_t m = solid.volume.number_of_vertices();
    m_inner = std::make_unique<Front_deformation<Deformation, arap_tool::Tet_mesh>>(solid.volume, m, o,
                                                                                    std::vector<std::size_t>(),
                                                                                    std::move(description));
    m_embedding.assign(solid.vertex_of.size(), nullptr);
    for(const ARAP::Wrap_embedding& e : solid.report.embedded)
      m_embedding[e.input_vertex] = &e;
    m_in_roi.assign(solid.vertex_of.size(), 0);
    m_is_control.assign(solid.vertex_of.size(), 0);
  }

  void set_selection(const std::vector<std::uint32_t>& roi, const std::vector<std::uint32_t>& controls) override
  {
    const std::size_t n = m_solid.vertex_of.size(), m = m_solid.volume.number_of_vertices();
    std::vector<char> listed(n, 0), is_control(n, 0);
    for(const std::vector<std::uint32_t>* list : {&roi, &controls})
      for(std::uint32_t v : *list)
      {
        if(v >= n)
          throw Studio_error("vertex " + std::to_string(v) + " is not a vertex of the mesh");
        listed[v] = 1;
      }
    for(std::uint32_t v : controls)
      is_control[v] = 1;
    // Roles per tetrahedral vertex, as deform_surface_in_wrap() gives them: 0 free, 1 fixed, 2 control.
    const bool any = !roi.empty() || !controls.empty();
    std::vector<char> role(m, 0);
    for(std::size_t v = 0; v < n; ++v)
      if(m_solid.vertex_of[v] != none && !listed[v])
        role[m_solid.vertex_of[v]] = 1;
    for(std::size_t v = 0; v < n; ++v)
      if(is_control[v] && m_solid.vertex_of[v] != none)
        role[m_solid.vertex_of[v]] = 2;
    std::vector<std::uint32_t> tet_roi, tet_controls;
    for(std::size_t t = 0; t < m; ++t)
    {
      if(role[t] == 2)
        tet_controls.push_back(std::uint32_t(t));
      else if(role[t] == 0 && any)
        tet_roi.push_back(std::uint32_t(t));
    }
    m_inner->set_selection(tet_roi, tet_controls);
    m_in_roi = listed;
    m_is_control = is_control;
    m_embedded_target.clear();
  }

  bool preprocess(std::string& message) override { return m_inner->preprocess(message); }

  void set_targets(const std::vector<std::uint32_t>& controls, const std::vector<double>& xyz) override
  {
    std::vector<std::uint32_t> tet_controls;
    std::vector<double> tet_xyz;
    for(std::size_t k = 0; k < controls.size(); ++k)
    {
      const std::size_t t = m_solid.vertex_of.at(controls[k]);
      if(t == none)
      {
        m_embedded_target[controls[k]] = {xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]};
        continue;
      }
      // Two controls at one tetrahedral vertex (the wrap merges coincident points): the last wins.
      tet_controls.push_back(std::uint32_t(t));
      tet_xyz.insert(tet_xyz.end(), {xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]});
    }
    m_inner->set_targets(tet_controls, tet_xyz);
  }

  Round_report run(unsigned rounds, Run_mode mode, std::function<bool()> interrupt) override
  {
    return m_inner->run(rounds, mode, std::move(interrupt));
  }

  void positions(std::vector<double>& xyz) const override
  {
    std::vector<double> tet;
    m_inner->positions(tet);
    const std::size_t n = m_solid.vertex_of.size();
    xyz.assign(m_rest.begin(), m_rest.begin() + std::ptrdiff_t(3 * n));
    for(std::size_t v = 0; v < n; ++v)
    {
      const std::size_t t = m_solid.vertex_of[v];
      if(t != none)
        std::copy(tet.begin() + std::ptrdiff_t(3 * t), tet.begin() + std::ptrdiff_t(3 * t + 3),
                  xyz.begin() + std::ptrdiff_t(3 * v));
      else if(m_is_control[v] && m_embedded_target.count(v))
        std::copy(m_embedded_target.at(v).begin(), m_embedded_target.at(v).end(), xyz.begin() + std::ptrdiff_t(3 * v));
      else if(m_in_roi[v] && m_embedding[v])
      {
        const ARAP::Wrap_embedding& e = *m_embedding[v];
        for(int j = 0; j < 3; ++j)
        {
          double c = 0;
          for(std::size_t k = 0; k < 4; ++k)
            c += e.weights[k] * tet[3 * e.tet[k] + std::size_t(j)];
          xyz[3 * v + std::size_t(j)] = c;
        }
      }
    }
  }

  // A surface vertex has its tetrahedral vertex's error; one TetGen did not insert, while it follows
  // its tetrahedron, the largest of the tetrahedron's corners; an isolated one 0.
  void rigidity_errors(std::vector<double>& per_vertex) override
  {
    std::vector<double> tet;
    m_inner->rigidity_errors(tet);
    const std::size_t n = m_solid.vertex_of.size();
    per_vertex.assign(n, 0.0);
    for(std::size_t v = 0; v < n; ++v)
    {
      if(m_solid.vertex_of[v] != none)
        per_vertex[v] = tet[m_solid.vertex_of[v]];
      else if(m_in_roi[v] && !m_is_control[v] && m_embedding[v])
        for(std::size_t corner : m_embedding[v]->tet)
          per_vertex[v] = std::max(per_vertex[v], tet[corner]);
    }
  }

  void reset() override
  {
    m_inner->reset();
    m_embedded_target.clear();
  }
  void overwrite_initial_geometry() override
  {
    std::vector<double> now;
    positions(now);
    m_inner->overwrite_initial_geometry();
    m_solid.volume = m_inner->mesh(); // a later switch starts from this shape
    m_rest = std::move(now);
  }
  std::string description() const override { return m_inner->description(); }

private:
  static constexpr std::size_t none = std::size_t(-1);
  Wrap_solid& m_solid;
  std::vector<double> m_rest; // the surface's, for the vertices the solid does not move
  std::unique_ptr<Front_deformation<Deformation, arap_tool::Tet_mesh>> m_inner;
  std::vector<const ARAP::Wrap_embedding*> m_embedding;
  std::vector<char> m_in_roi, m_is_control;
  std::map<std::size_t, std::array<double, 3>> m_embedded_target;
};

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
  // A tet-* energy on a surface: through its inside when it is a closed triangle surface, else (open,
  // polygon faces, sheets meeting at a vertex) through its alpha wrap, as arap_deform.
  if(!mesh.closed || data.repair.copies() > 0)
  {
    if(settings.mesher == "cgal")
      throw Studio_error(mesh.name + ": " + settings.energy + " deforms this surface (" +
                         (mesh.polygon_faces ? "polygon faces" : !mesh.closed ? "open" : "sheets meeting at a vertex") +
                         ") through its alpha wrap, which TetGen meshes: choose the mesher tetgen, or a surface "
                         "energy (" + arap_tool::energy_names_of(ARAP::Energy_family::surface) + ")");
    if(!data.wrap || !at_rest(*data.wrap, rest))
      data.wrap = wrap_solid(mesh, rest);
    const ARAP::Wrap_report& w = data.wrap->report;
    const std::string description = "alpha wrap (alpha " + std::to_string(w.alpha) + ", offset " +
                                    std::to_string(w.offset) + "), TetGen: " +
                                    std::to_string(data.wrap->volume.number_of_vertices()) + " vertices, " +
                                    std::to_string(data.wrap->volume.number_of_cells()) + " tetrahedra";
    arap_tool::with_energy(ARAP::Volume_energies(), settings.energy, [&](auto tag) {
      typedef ARAP::Volume_deformation_3<arap_tool::Tet_mesh, decltype(tag)> Deformation;
      made = std::make_unique<Wrap_through<Deformation>>(*data.wrap, rest, o, description);
    });
    return made;
  }
  if(!data.volume || data.volume_mesher != settings.mesher || !at_rest(*data.volume, rest))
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
