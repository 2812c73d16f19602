// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The studio's session: requests checked and applied, the deformation thread's publications
// passed on, uploads and the start-up files (its messages: studio_messages.cpp; saving:
// studio_save.cpp).
#include "studio.h"
#include "studio_json.h"

#include <ARAP/IO/Botsch08.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <system_error>

namespace arap_studio {

using namespace studio_json;
namespace fs = std::filesystem;

std::string file_stem(const std::string& name)
{
  std::string stem = fs::path(name).stem().string();
  std::string out;
  for(char c : stem)
    if(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')
      out.push_back(c);
  if(out.empty())
    out = "mesh";
  return out.substr(0, 64);
}

Studio::Studio(Studio_config config, std::shared_ptr<const Loaded_mesh> mesh, Worker& worker)
  : m_config(std::move(config)), m_worker(worker)
{
  start_session(std::move(mesh), default_settings(false));
}

void Studio::start_session(std::shared_ptr<const Loaded_mesh> mesh, const Deformation_settings& settings)
{
  m_mesh = std::move(mesh);
  m_settings = settings.energy.empty() ? default_settings(m_mesh->tetrahedral) : settings;
  if(m_mesh->tetrahedral && m_settings.energy.compare(0, 4, "tet-") != 0)
    m_settings = default_settings(true);
  m_requested = m_settings;
  m_session.start(m_mesh->rest, m_mesh->interior);
  m_positions = std::make_shared<const std::vector<double>>(m_mesh->rest);
  m_update = 0;
  m_edit = 0;
  m_converged = false;
  m_rest_is_file = true;
  m_rigidity.reset();
  for(const std::shared_ptr<Page>& p : m_pages)
  {
    p->sent.clear();
    p->sent_codes.clear();
    p->positions_due = p->exact_due = false;
    p->status.reset();
    if(p->greeted)
      greet(*p);
  }
}

void Studio::add_page(std::shared_ptr<Page> page) { m_pages.push_back(std::move(page)); }

void Studio::remove_page(const Page* page)
{
  m_pages.erase(std::remove_if(m_pages.begin(), m_pages.end(), [page](const auto& p) { return p.get() == page; }),
                m_pages.end());
  post_overlay();
}

void Studio::reply(Page& page, Outgoing o)
{
  page.queue.push_back(std::move(o));
  if(page.wake)
    page.wake();
}

void Studio::reply_error(Page& page, const Protocol_error& e)
{
  reply(page, Outgoing{false, encode_error(e)});
}

Vec3 Studio::bbox_center() const
{
  const std::vector<double>& b = m_mesh->bbox;
  return {(b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2};
}

void Studio::handle(Page& page, const std::string& text)
{
  Request r;
  try
  {
    r = decode_request(text, m_mesh->vertices());
  }
  catch(const Protocol_error& e)
  {
    reply_error(page, e);
    return;
  }
  Protocol_error context{"", name_of(r.type), r.id};
  try
  {
    if(!page.greeted && r.type != Request_type::hello)
      throw refusal("send hello first");
    // Until an upload is read, the ids of this session's mesh may not be the next one's.
    if(m_loading && r.type != Request_type::hello && r.type != Request_type::get_positions)
      throw refusal("a mesh is being loaded; wait for its mesh message");
    apply(page, r);
  }
  catch(Protocol_error& e)
  {
    e.request = context.request;
    e.id = context.id;
    reply_error(page, e);
  }
  catch(const Studio_error& e)
  {
    context.message = e.what();
    reply_error(page, context);
  }
  catch(const ARAP::IO::Format_error& e)
  {
    context.message = e.what();
    reply_error(page, context);
  }
  catch(const std::bad_alloc&)
  {
    context.message = "out of memory";
    reply_error(page, context);
  }
}

void Studio::post_selection()
{
  m_converged = false;
  m_worker.post_selection(m_session.roi_vertices(), m_session.control_vertices(), ++m_edit);
}

void Studio::post_targets(bool dragging)
{
  m_converged = false;
  const std::vector<Vec3> targets = m_session.targets();
  std::vector<double> xyz;
  xyz.reserve(3 * targets.size());
  for(const Vec3& t : targets)
    xyz.insert(xyz.end(), t.begin(), t.end());
  m_worker.post_targets(m_session.control_vertices(), std::move(xyz), ++m_edit, dragging);
}

void Studio::apply(Page& page, const Request& r)
{
  auto selection_changed = [this] {
    post_selection();
    post_targets();
    send_state_to_all();
  };
  switch(r.type)
  {
    case Request_type::hello:
      greet(page);
      return;
    case Request_type::select:
      m_session.select(r.mode, r.vertices, std::size_t(r.group.value_or(0)), r.stroke);
      selection_changed();
      return;
    case Request_type::select_all_roi:
      m_session.select_all_roi();
      selection_changed();
      return;
    case Request_type::clear_selection:
      m_session.clear_selection();
      selection_changed();
      return;
    case Request_type::new_group:
      m_session.new_group();
      send_state_to_all();
      return;
    case Request_type::delete_group:
      m_session.delete_group(std::size_t(*r.group));
      selection_changed();
      return;
    case Request_type::transform:
    {
      const std::size_t undo = m_session.undo_steps(), redo = m_session.redo_steps();
      m_session.transform(std::size_t(*r.group), r.matrix, r.end, m_mesh->diagonal, bbox_center());
      // A move of a drag that goes on gets the drag's rounds; its end (the mouse-up) settles.
      post_targets(!r.end);
      // The dragging page knows its matrix: the others hear of it with the undo step or the end.
      if(r.end || undo != m_session.undo_steps() || redo != m_session.redo_steps())
        send_state_to_all();
      return;
    }
    case Request_type::settings:
    {
      // On top of the newest request, not of the settings in force: a request still on its way to
      // the deformation thread is not undone by the next.
      Deformation_settings s = m_requested;
      const Settings_change& c = r.settings;
      if(c.energy)
      {
        bool available = false, known = false;
        for(const Energy_entry& e : energy_entries(*m_mesh))
          if(e.name == *c.energy)
          {
            known = true;
            available = e.available;
          }
        if(!known)
          throw refusal("unknown energy \"" + *c.energy + "\"; mesh.energies lists them");
        if(!available)
          throw refusal("energy " + *c.energy + " does not apply to " + m_mesh->name +
                        (m_mesh->tetrahedral ? " (a tetrahedral mesh: choose a tet-* energy)"
                                             : " (the tet-* energies need TetGen for a surface that is not closed)"));
        s.energy = *c.energy;
      }
      if(c.mesher && *c.mesher == "tetgen" && !tetgen_available())
        throw refusal("this build has no TetGen support; the mesher is cgal");
      s.weights = c.weights.value_or(s.weights);
      s.acceleration = c.acceleration.value_or(s.acceleration);
      s.mesher = c.mesher.value_or(s.mesher);
      s.alpha = c.alpha.value_or(s.alpha);
      s.frame_budget_ms = c.frame_budget_ms.value_or(s.frame_budget_ms);
      s.converge_to = c.converge_to.value_or(s.converge_to);
      s.tolerance = c.tolerance.value_or(s.tolerance);
      s.iterations = c.iterations.value_or(s.iterations);
      m_converged = false;
      // The reply comes with the worker's publication: the switch may mesh, and may fail.
      m_worker.post_settings(s, remember(m_pending_settings, r, page), ++m_edit);
      m_requested = s;
      return;
    }
    case Request_type::reset:
      m_session.reset();
      m_worker.post_reset(++m_edit);
      post_targets();
      send_state_to_all();
      return;
    case Request_type::overwrite_initial_geometry:
      m_session.overwrite_initial_geometry();
      m_worker.post_overwrite(++m_edit);
      post_targets();
      m_rest_is_file = false;
      send_state_to_all();
      return;
    case Request_type::undo:
    case Request_type::redo:
      if(!(r.type == Request_type::undo ? m_session.undo() : m_session.redo()))
        throw refusal(r.type == Request_type::undo ? "nothing to undo" : "nothing to redo");
      selection_changed();
      return;
    case Request_type::load_selection:
    {
      std::istringstream in(r.text);
      const std::vector<ARAP::IO::Selection_status> status =
        ARAP::IO::read_selection(in, m_mesh->file_vertices, "the selection");
      std::vector<std::uint8_t> codes(m_mesh->vertices(), code_fixed);
      for(std::size_t v = 0; v < codes.size(); ++v)
        // A repaired mesh's copies (after the file's vertices) take their originals' statuses.
        codes[v] = std::uint8_t(status[v < status.size() ? v : m_mesh->copy_of.at(v)]);
      m_session.load_selection(codes);
      selection_changed();
      return;
    }
    case Request_type::load_transform:
    {
      if(std::size_t(*r.group) >= m_session.groups())
        throw refusal(m_session.groups() == 0 ? std::string("there is no control group: paint controls or load a "
                                                            "selection first")
                                              : "group " + std::to_string(*r.group) + " does not exist");
      std::istringstream in(r.text);
      const Eigen::Matrix4d t = ARAP::IO::read_transform(in, "the transform");
      std::array<double, 16> m;
      for(int col = 0; col < 4; ++col)
        for(int row = 0; row < 4; ++row)
          m[std::size_t(4 * col + row)] = t(row, col);
      m_session.transform(std::size_t(*r.group), m, true, m_mesh->diagonal, bbox_center());
      post_targets();
      send_state_to_all();
      return;
    }
    case Request_type::load_mesh:
      load_mesh_upload(page, r);
      return;
    case Request_type::save:
      save(page, r);
      return;
    case Request_type::overlay:
      set_overlay(page, r);
      return;
    case Request_type::get_positions:
    {
      json j{{"type", "positions"}, {"id", r.id ? json(*r.id) : json(nullptr)}, {"update", m_update},
             {"precision", r.precision}};
      reply(page, Outgoing{false, dump(j)});
      const std::vector<double>& xyz = *m_positions;
      reply(page, Outgoing{true, encode_positions(r.precision == "f64" ? frame_positions_f64 : frame_positions_f32,
                                                  m_update, xyz, {Run{0, std::uint32_t(xyz.size() / 3)}})});
      return;
    }
  }
}

void Studio::load_mesh_upload(Page& page, const Request& r)
{
  std::string ext = fs::path(r.name).extension().string();
  for(char& c : ext)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  static const char* const accepted[] = {".off", ".obj", ".ply", ".stl", ".mesh", ".node", ".vtk", ".vtu"};
  if(std::find_if(std::begin(accepted), std::end(accepted), [&](const char* a) { return ext == a; }) == std::end(accepted))
    throw refusal("cannot read " + r.name + ": unsupported format '" + ext +
                  "'; use .off, .obj, .ply, .stl, .mesh, .node (with its .ele), .vtk or .vtu");
  if(ext == ".node" && r.ele.empty())
    throw refusal(r.name + " is a TetGen .node file: send its .ele as 'ele'");
  std::string pattern = (fs::path(m_config.upload_parent) / "arap_studio_upload.XXXXXX").string();
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if(!::mkdtemp(buffer.data()))
    throw refusal("cannot make a folder for the upload in " + m_config.upload_parent + ": " + std::strerror(errno));
  const fs::path folder(buffer.data());
  auto cleanup = [folder] {
    std::error_code ec;
    fs::remove_all(folder, ec);
  };
  try
  {
    const fs::path file = folder / ("upload" + ext);
    {
      std::ofstream out(file, std::ios::binary);
      out.write(r.data.data(), std::streamsize(r.data.size()));
      if(!out)
        throw refusal("cannot write the upload to " + file.string());
    }
    if(ext == ".node")
    {
      std::ofstream out(folder / "upload.ele", std::ios::binary);
      out.write(r.ele.data(), std::streamsize(r.ele.size()));
      if(!out)
        throw refusal("cannot write the upload's .ele");
    }
    m_worker.post_load(file.string(), r.name, remember(m_pending_loads, r, page), cleanup);
    m_loading = true;
  }
  catch(...)
  {
    cleanup();
    throw;
  }
}

std::int64_t Studio::remember(std::map<std::int64_t, Pending>& pending, const Request& r, const Page& page)
{
  pending[m_next_pending] = Pending{r.id, &page};
  return m_next_pending++;
}

Page* Studio::requester(std::map<std::int64_t, Pending>& pending, std::optional<std::int64_t> seq,
                        std::optional<std::int64_t>& id)
{
  if(!seq)
    return nullptr;
  const auto it = pending.find(*seq);
  if(it == pending.end())
    return nullptr;
  const Pending p = it->second;
  pending.erase(it);
  id = p.id;
  for(const std::shared_ptr<Page>& page : m_pages)
    if(page.get() == p.page)
      return page.get();
  return nullptr;
}

void Studio::on_publication(Publication p)
{
  if(p.rigidity_only)
  {
    take_rigidity(p);
    return;
  }
  if(p.job_id)
  {
    std::optional<std::int64_t> id;
    if(Page* page = requester(m_pending_saves, p.job_id, id))
    {
      if(p.job_error)
        reply_error(*page, Protocol_error{*p.job_error, "save", id});
      else
        reply(*page, Outgoing{false, std::move(*p.job_reply)});
    }
    return;
  }
  if(p.loaded || p.load_error)
  {
    std::optional<std::int64_t> id;
    Page* page = requester(m_pending_loads, p.load_id, id);
    if(p.load_id)
      m_loading = false;
    if(p.load_error)
    {
      if(page)
        reply_error(*page, Protocol_error{*p.load_error, "load_mesh", id});
      return;
    }
    // The mesh the studio started with comes back as it was given: the session (a --sel, a --def)
    // stays; an upload starts a new one.
    if(p.loaded != m_mesh)
      start_session(p.loaded, *p.settings);
    else
    {
      m_settings = *p.settings;
      if(m_pending_settings.empty())
        m_requested = m_settings;
    }
    m_update = p.update;
    if(p.positions)
      m_positions = p.positions;
    if(p.rigidity)
      take_rigidity(p);
    return;
  }
  if(p.settings_error || p.settings)
  {
    std::optional<std::int64_t> id;
    Page* page = requester(m_pending_settings, p.settings_id, id);
    if(p.settings_error && page)
      reply_error(*page, Protocol_error{*p.settings_error, "settings", id});
    else if(p.settings_error)
      std::cerr << "arap_studio: error: " << *p.settings_error << std::endl;
    if(p.settings)
    {
      m_settings = *p.settings;
      send_state_to_all();
    }
    if(m_pending_settings.empty())
      m_requested = m_settings; // a refused switch leaves the settings in force as the base
  }
  if(p.rest)
  {
    m_session.set_rest(*p.rest);
  }
  m_update = p.update;
  if(p.positions)
  {
    m_positions = p.positions;
    m_session.set_current(*p.positions);
  }
  if(p.rigidity)
    take_rigidity(p);
  m_converged = p.converged;
  broadcast_status(p);
}

void Studio::broadcast_status(const Publication& p)
{
  auto optional = [](const std::optional<double>& x) { return x ? json(*x) : json(nullptr); };
  const json j{{"type", "status"},
               {"update", p.update},
               {"edit", p.edit},
               {"phase", p.phase},
               {"rounds", p.rounds},
               {"total_rounds", p.total_rounds},
               {"distance", optional(p.distance)},
               {"energy", optional(p.energy)},
               {"converged", p.converged},
               {"reason", p.reason},
               {"server_ms", p.server_ms},
               {"preprocess_ms", p.preprocess_ms},
               {"updates_per_second", p.updates_per_second}};
  m_last_status = dump(j);
  const bool exact = p.converged || p.phase == "stopped";
  for(const std::shared_ptr<Page>& page : m_pages)
  {
    if(!page->greeted)
      continue;
    if(p.positions)
    {
      page->positions_due = true;
      page->exact_due = page->exact_due || exact;
    }
    page->status = m_last_status;
    if(page->wake)
      page->wake();
  }
}

void Studio::load_selection_text(const std::string& text, const std::string& name)
{
  Page none;
  none.greeted = true;
  Request r;
  r.type = Request_type::load_selection;
  r.text = text;
  try
  {
    apply(none, r);
  }
  catch(const Protocol_error& e)
  {
    throw Studio_error(name + ": " + e.message);
  }
  catch(const ARAP::IO::Format_error& e)
  {
    throw Studio_error(std::string(e.what()));
  }
}

void Studio::set_energy(const std::string& energy)
{
  Page none;
  none.greeted = true;
  Request r;
  r.type = Request_type::settings;
  r.settings.energy = energy;
  try
  {
    apply(none, r);
  }
  catch(const Protocol_error& e)
  {
    throw Studio_error("--energy " + energy + ": " + e.message);
  }
}

void Studio::load_transform_text(const std::string& text, std::size_t group, const std::string& name)
{
  Page none;
  none.greeted = true;
  Request r;
  r.type = Request_type::load_transform;
  r.text = text;
  r.group = std::int64_t(group);
  try
  {
    apply(none, r);
  }
  catch(const Protocol_error& e)
  {
    throw Studio_error(name + ": " + e.message);
  }
  catch(const ARAP::IO::Format_error& e)
  {
    throw Studio_error(std::string(e.what()));
  }
}

} // namespace arap_studio
