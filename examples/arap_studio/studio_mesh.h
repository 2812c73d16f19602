// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_STUDIO_STUDIO_MESH_H
#define ARAP_STUDIO_STUDIO_MESH_H

// The mesh of a session, read with arap_deform's readers and checks (mesh_input.cpp), and the live
// deformation on it (live_deformation.cpp, and solid_meshing.cpp for the solids it deforms through):
// the only places that see CGAL and the library's fronts. What the rest of the studio needs is here as plain arrays.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace arap_studio {

// A mesh that cannot be read, or a deformation that cannot be set up: the message says why, as the
// tool says it.
struct Studio_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

struct Mesh_data; // the CGAL mesh or the tetrahedral mesh (mesh_input.cpp)

struct Loaded_mesh
{
  std::string name;          // the file's name, as shown
  std::string path;          // where it was read (an upload's temporary file is gone by then)
  bool tetrahedral = false;  // a tetrahedral mesh file, shown by its boundary
  bool polygon_faces = false;
  bool closed = false;       // a closed triangle surface (tet-* energies through the volume)
  std::size_t file_vertices = 0; // vertices of the file (a repair appends copies after them)
  std::vector<std::size_t> copy_of; // by vertex, the file's vertex it copies (empty without a repair)
  std::vector<double> rest;  // 3 per vertex
  std::vector<std::uint32_t> triangles; // what the page draws (polygon faces as fans, a tet mesh's boundary)
  // With polygon faces, the corners of each face, whose fan from its first corner is the next
  // size - 2 triangles: what the page's wireframe draws the faces' own edges from. Else empty.
  std::vector<std::uint32_t> face_sizes;
  std::vector<char> interior; // by vertex: inside a tetrahedral mesh (empty for a surface)
  std::size_t interior_count = 0;
  double diagonal = 0;
  std::vector<double> bbox;  // xmin ymin zmin xmax ymax zmax
  std::shared_ptr<Mesh_data> data;

  std::size_t vertices() const { return rest.size() / 3; }
};

// Reads `path` as arap_deform reads MESH (`display_name` stands for the path in messages).
// \throws Studio_error.
Loaded_mesh load_mesh(const std::string& path, const std::string& display_name);

// The deformation settings of doc/studio.md (`settings`).
struct Deformation_settings
{
  std::string energy, weights, acceleration, mesher;
  double alpha = 0, converge_to = 0, tolerance = 0, frame_budget_ms = 12;
  unsigned iterations = 0;
};

// The defaults, where arap_deform takes them; `tetrahedral` picks the default volume energy.
Deformation_settings default_settings(bool tetrahedral);

// The energies as the tool lists them, and whether each can deform `mesh`.
struct Energy_entry
{
  std::string name, summary, family;
  bool smooth_rotations = false, available = false;
};
std::vector<Energy_entry> energy_entries(const Loaded_mesh& mesh);
bool tetgen_available();

// What one call of `run()` did.
struct Round_report
{
  bool ok = true;
  std::string message;         // on failure
  unsigned rounds = 0;
  bool converged = false;
  bool interrupted = false;    // the interrupt cut the rounds short
  std::string stop;            // the library's stop reason
  double distance = 0;         // estimated distance over the diagonal (infinite after one round)
  double energy = 0;           // last round's energy, when recorded
  bool energy_recorded = false;
};

// Which rounds a call of Live_deformation::run() makes.
enum class Run_mode
{
  // While the handles move: plain local-global rounds warm-started from the last solution, with no
  // stopping rule and no energy. Each costs one solve with the kept factorization, so the worker can
  // fit them to the frame budget; an accelerated round (a truncated Newton round is several
  // conjugate-gradient steps) cannot be cut and overshoots it.
  drag,
  // Once they stop: the configured acceleration to the configured stopping rule (the distance rule
  // by default), recording the energy.
  settle
};

// The library's front on the session's mesh, behind one interface for every energy.
class Live_deformation
{
public:
  virtual ~Live_deformation() = default;
  // The free vertices (controls excluded or not: they are controls anyway) and the controls.
  virtual void set_selection(const std::vector<std::uint32_t>& roi, const std::vector<std::uint32_t>& controls) = 0;
  // \return false with `message` if preprocessing fails; the deformation then keeps its shape.
  virtual bool preprocess(std::string& message) = 0;
  virtual void set_targets(const std::vector<std::uint32_t>& controls, const std::vector<double>& xyz) = 0;
  // At most `rounds` rounds in one call of the front's deform(), so that the acceleration keeps its
  // history through them; `interrupt` (may be empty) is asked between rounds, from the second on,
  // whether to stop there (Solver_options::interrupt). `mode` says which rounds (Run_mode).
  virtual Round_report run(unsigned rounds, Run_mode mode, std::function<bool()> interrupt) = 0;
  // Every vertex of the session's mesh, 3 doubles each.
  virtual void positions(std::vector<double>& xyz) const = 0;
  // Every vertex of the session's mesh, its rigidity error (ARAP::Deformation_front::rigidity_errors()).
  virtual void rigidity_errors(std::vector<double>& per_vertex) = 0;
  virtual void reset() = 0;
  virtual void overwrite_initial_geometry() = 0;
  virtual std::string description() const = 0; // for notices: the factorization, the meshing
};

// The deformation of `mesh` from `rest` (3 per vertex) with `settings`. Through the volume, the
// tetrahedral mesh is made once per mesher and kept in `mesh.data` (with its rest positions updated
// by overwrite_initial_geometry()). \throws Studio_error (an energy that does not apply, a surface
// the mesher cannot mesh).
std::unique_ptr<Live_deformation> make_deformation(const Loaded_mesh& mesh, const std::vector<double>& rest,
                                                   const Deformation_settings& settings);

// Texts of the saved files (doc/studio.md, Saved files): a surface in `format` (off, obj, ply), or a
// tetrahedral mesh (mesh, vtk, vtu, or its boundary in a surface format), with positions `xyz`.
// \throws Studio_error.
std::string mesh_file_text(const Loaded_mesh& mesh, const std::vector<double>& xyz, const std::string& format);
// The extension the tool writes the rest shape of `mesh` in for a session (".off" or ".mesh").
std::string rest_extension(const Loaded_mesh& mesh);

// The tool's atomic writes: every file complete before any replaces what was there.
// \throws Studio_error.
struct Output_text
{
  std::string path, text;
};
void write_output_files(const std::vector<Output_text>& files);

} // namespace arap_studio

#endif // ARAP_STUDIO_STUDIO_MESH_H
