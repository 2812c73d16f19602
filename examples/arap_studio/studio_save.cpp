// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// Saving: the deformed mesh, the selection, the session as the files and the arap_deform command
// that reproduce it; made and written on the deformation thread.
#include "studio.h"
#include "studio_json.h"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <sstream>

namespace arap_studio {

using namespace studio_json;
namespace fs = std::filesystem;

namespace {

// A .def as the Botsch08 files have it: the matrix row by row, every digit a double holds.
std::string def_text(const std::array<double, 16>& m)
{
  std::ostringstream os;
  os << "# 4x4 handle transformation matrix (arap_studio)\n" << std::setprecision(17);
  for(int row = 0; row < 4; ++row)
    os << m[std::size_t(row)] << ' ' << m[std::size_t(4 + row)] << ' ' << m[std::size_t(8 + row)] << ' '
       << m[std::size_t(12 + row)] << '\n';
  return os.str();
}

// The targets file of arap_deform's --targets: every control with its target, 17 digits.
std::string targets_text(const std::vector<std::uint32_t>& controls, const std::vector<Vec3>& targets)
{
  std::ostringstream os;
  os << "# vertex x y z: the target of every handle vertex (arap_studio)\n" << std::setprecision(17);
  for(std::size_t k = 0; k < controls.size(); ++k)
    os << controls[k] << ' ' << targets[k][0] << ' ' << targets[k][1] << ' ' << targets[k][2] << '\n';
  return os.str();
}

} // namespace

void Studio::save(Page& page, const Request& r)
{
  const std::string format = r.format.empty() ? "off" : r.format;
  if(!m_mesh->tetrahedral && format != "off" && format != "obj" && format != "ply")
    throw refusal("format " + format + " is for tetrahedral meshes; save a surface as off, obj or ply");
  // What the files say is taken here, as the page saw it when it asked (the copies are of arrays; the
  // fits are least squares over the controls); the texts are made and written on the deformation
  // thread, so that a large mesh does not hold up the socket.
  struct Job
  {
    std::shared_ptr<const Loaded_mesh> mesh;
    std::shared_ptr<const std::vector<double>> positions;
    std::string what, format, out_dir;
    std::optional<std::int64_t> id, seq;
    std::vector<std::uint32_t> codes, controls;
    std::vector<double> rest;
    std::vector<Vec3> targets;
    std::vector<std::optional<std::array<double, 16>>> group_fits;
    std::optional<std::array<double, 16>> all_fit;
    Deformation_settings settings;
  };
  auto job = std::make_shared<Job>();
  job->mesh = m_mesh;
  job->positions = m_positions;
  job->what = r.what;
  job->format = format;
  job->out_dir = m_config.out_dir;
  job->id = r.id;
  job->codes = m_session.reported_codes();
  job->settings = m_settings;
  if(r.what == "session")
  {
    job->rest = m_session.rest();
    job->controls = m_session.control_vertices();
    job->targets = m_session.targets();
    const double tolerance = 1e-12 * m_mesh->diagonal;
    for(std::size_t g = 0; g < m_session.groups(); ++g)
      job->group_fits.push_back(m_session.rest_transform(g, tolerance));
    job->all_fit = m_session.rest_transform(m_session.groups(), tolerance);
  }
  job->seq = remember(m_pending_saves, r, page);
  m_worker.post_job([job] {
    Publication p;
    p.job_id = job->seq;
    const Loaded_mesh& m = *job->mesh;
    const std::string stem = file_stem(m.name);
    try
    {
      std::vector<Output_text> files;
      json note = nullptr, command = nullptr;
      if(job->what == "mesh" || job->what == "session")
        files.push_back({stem + "_deformed." + (job->what == "mesh" ? job->format : std::string("off")),
                         mesh_file_text(m, *job->positions, job->what == "mesh" ? job->format : "off")});
      if(job->what == "selection" || job->what == "session")
      {
        std::ostringstream sel;
        // The session's .sel goes with its rest mesh (every vertex, a repair's copies too); the
        // selection alone with the file that was read (its vertices only).
        const std::size_t count = job->what == "session" ? job->codes.size() : m.file_vertices;
        sel << "# per vertex status: 0=fixed, 1=deformable-region, 2=handle (arap_studio)\n# " << count
            << " vertices\n";
        for(std::size_t v = 0; v < count; ++v)
          sel << (std::min)(job->codes[v], std::uint32_t(2)) << '\n';
        files.push_back({stem + "_studio.sel", sel.str()});
      }
      if(job->what == "session")
      {
        const std::string rest_name = stem + "_studio_rest" + rest_extension(m);
        files.push_back({rest_name, mesh_file_text(m, job->rest, m.tetrahedral ? "mesh" : "off")});
        for(std::size_t g = 0; g < job->group_fits.size(); ++g)
          if(job->group_fits[g])
            files.push_back({stem + "_studio_g" + std::to_string(g) + ".def", def_text(*job->group_fits[g])});
        if(job->controls.empty())
          note = "there is no control vertex: nothing moves";
        else
        {
          // One matrix for every control: the .def says it; otherwise (groups moved differently,
          // controls painted after the shape moved) the target of each control, --targets.
          std::string handles;
          if(job->all_fit)
          {
            files.push_back({stem + "_studio.def", def_text(*job->all_fit)});
            handles = " --def " + stem + "_studio.def";
          }
          else
          {
            files.push_back({stem + "_studio.targets", targets_text(job->controls, job->targets)});
            handles = " --targets " + stem + "_studio.targets";
          }
          const Deformation_settings d = default_settings(m.tetrahedral);
          const Deformation_settings& s = job->settings;
          std::ostringstream c;
          c << std::setprecision(17) << "arap_deform " << rest_name << " --sel " << stem << "_studio.sel" << handles
            << " --energy " << s.energy;
          bool smooth = false;
          for(const Energy_entry& e : energy_entries(m))
            if(e.name == s.energy)
              smooth = e.smooth_rotations;
          if(smooth && s.alpha != d.alpha)
            c << " --alpha " << s.alpha;
          if(s.weights != d.weights && s.energy.compare(0, 4, "tet-") != 0)
            c << " --weights " << s.weights;
          if(s.acceleration != d.acceleration)
            c << " --accelerate " << s.acceleration;
          if(s.tolerance != d.tolerance || s.converge_to == 0)
            c << " --tolerance " << s.tolerance;
          if(s.converge_to != d.converge_to || s.tolerance != d.tolerance)
            c << " --converge-to " << s.converge_to;
          if(s.iterations != d.iterations)
            c << " --iterations " << s.iterations;
          if(s.mesher != d.mesher && !m.tetrahedral && s.energy.compare(0, 4, "tet-") == 0)
            c << " --mesher " << s.mesher;
          c << " --out " << stem << "_studio_deformed" << (m.tetrahedral ? ".mesh" : ".off");
          command = c.str();
          files.push_back({stem + "_studio.sh", "#!/bin/sh\n# Reproduces the studio's shape with arap_deform.\ncd "
                                                "\"$(dirname \"$0\")\" && exec " + c.str() + "\n"});
          note = "arap_deform runs from the rest shape to its stopping rule, the studio from where the drag left it: "
                 "the shapes agree within the distance rule's bound (converge_to of the diagonal)";
        }
      }
      std::vector<Output_text> paths;
      for(const Output_text& f : files)
        paths.push_back({(fs::path(job->out_dir) / f.path).string(), f.text});
      write_output_files(paths);
      json list = json::array();
      for(const Output_text& f : files)
        list.push_back({{"name", f.path}, {"text", f.text}});
      const json j{{"type", "file"}, {"id", job->id ? json(*job->id) : json(nullptr)}, {"what", job->what},
                   {"folder", job->out_dir}, {"files", list}, {"command", command}, {"note", note}};
      p.job_reply = dump(j);
    }
    catch(const Studio_error& e)
    {
      p.job_error = e.what();
    }
    catch(const std::exception& e) // out of memory, say: the session goes on
    {
      p.job_error = std::string("the files cannot be made: ") + e.what();
    }
    return p;
  });
}

} // namespace arap_studio
