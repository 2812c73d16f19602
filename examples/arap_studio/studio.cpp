// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "studio.h"

#include <ARAP/IO/Botsch08.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <system_error>

#include <unistd.h>

namespace arap_studio {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string dump(const json& j)
{
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

json matrix_json(const std::array<double, 16>& m)
{
  return json(std::vector<double>(m.begin(), m.end()));
}

json settings_json(const Deformation_settings& s)
{
  return json{{"energy", s.energy},         {"alpha", s.alpha},           {"weights", s.weights},
              {"acceleration", s.acceleration}, {"mesher", s.mesher},     {"frame_budget_ms", s.frame_budget_ms},
              {"converge_to", s.converge_to}, {"tolerance", s.tolerance}, {"iterations", s.iterations}};
}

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

Protocol_error refusal(const std::string& message)
{
  return Protocol_error{message, "", std::nullopt};
}

} // namespace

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

void Studio::post_targets()
{
  m_converged = false;
  const std::vector<Vec3> targets = m_session.targets();
  std::vector<double> xyz;
  xyz.reserve(3 * targets.size());
  for(const Vec3& t : targets)
    xyz.insert(xyz.end(), t.begin(), t.end());
  m_worker.post_targets(m_session.control_vertices(), std::move(xyz), ++m_edit);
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
      post_targets();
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

std::optional<Outgoing> Studio::next_message(Page& page)
{
  if(!page.queue.empty())
  {
    Outgoing o = std::move(page.queue.front());
    page.queue.pop_front();
    return o;
  }
  if(page.positions_due)
  {
    page.positions_due = false;
    const bool exact = page.exact_due;
    page.exact_due = false;
    const std::vector<double>& xyz = *m_positions;
    if(page.sent.size() != xyz.size())
      page.sent.assign(xyz.size(), std::numeric_limits<double>::quiet_NaN());
    // A coordinate that moved more than the threshold sends its vertex; NaN (never sent) always does.
    const double threshold = exact ? 0.0 : 1e-7 * m_mesh->diagonal;
    const std::vector<Run> runs = runs_where(xyz.size() / 3, [&](std::size_t v) {
      for(std::size_t k = 3 * v; k < 3 * v + 3; ++k)
        if(!(std::abs(xyz[k] - page.sent[k]) <= threshold))
          return exact ? xyz[k] != page.sent[k] : true;
      return false;
    });
    for(const Run& r : runs)
      std::copy(xyz.begin() + 3 * std::ptrdiff_t(r.first), xyz.begin() + 3 * std::ptrdiff_t(r.first + r.count),
                page.sent.begin() + 3 * std::ptrdiff_t(r.first));
    if(!runs.empty())
      return Outgoing{true, encode_positions(frame_positions_f32, m_update, xyz, runs)};
  }
  if(page.status)
  {
    Outgoing o{false, std::move(*page.status)};
    page.status.reset();
    return o;
  }
  return std::nullopt;
}

std::string Studio::mesh_message() const
{
  const Loaded_mesh& m = *m_mesh;
  json energies = json::array();
  for(const Energy_entry& e : energy_entries(m))
    energies.push_back({{"name", e.name},
                        {"family", e.family},
                        {"smooth_rotations", e.smooth_rotations},
                        {"summary", e.summary},
                        {"available", e.available}});
  json meshers = json::array();
  for(const std::string& name : mesher_names())
    if(name != "tetgen" || tetgen_available())
      meshers.push_back(name);
  const json j{{"type", "mesh"},
               {"name", m.name},
               {"vertices", m.vertices()},
               {"triangles", m.triangles.size() / 3},
               {"polygon_faces", m.polygon_faces},
               {"tetrahedral", m.tetrahedral},
               {"interior_vertices", m.interior_count},
               {"diagonal", m.diagonal},
               {"bbox", m.bbox},
               {"energies", energies},
               {"weights", weights_names()},
               {"accelerations", acceleration_names()},
               {"meshers", meshers},
               {"defaults", settings_json(default_settings(m.tetrahedral))},
               {"limits",
                {{"max_message_bytes", max_message_bytes},
                 {"max_upload_bytes", max_upload_bytes},
                 {"max_groups", max_groups},
                 {"max_undo", max_undo}}}};
  return dump(j);
}

void Studio::greet(Page& page)
{
  page.greeted = true;
  page.queue.clear();
  reply(page, Outgoing{false, mesh_message()});
  reply(page, Outgoing{true, encode_triangles(m_mesh->triangles)});
  page.sent = *m_positions;
  reply(page, Outgoing{true, encode_positions(frame_positions_f32, m_update, page.sent,
                                              {Run{0, std::uint32_t(page.sent.size() / 3)}})});
  page.positions_due = false;
  page.sent_codes.clear();
  send_state(page);
  if(!m_last_status.empty())
    page.status = m_last_status;
  if(page.wake)
    page.wake();
}

std::string Studio::state_message(bool selection_frame) const
{
  json groups = json::array();
  for(std::size_t g = 0; g < m_session.groups(); ++g)
  {
    std::size_t count = 0;
    for(std::uint8_t c : m_session.codes())
      count += c == code_control + g;
    const Vec3 center = m_session.center(g);
    groups.push_back({{"vertices", count}, {"matrix", matrix_json(m_session.matrix(g))}, {"center", center}});
  }
  const json j{{"type", "state"},
               {"groups", groups},
               {"roi", m_session.roi_count()},
               {"controls", m_session.control_count()},
               {"settings", settings_json(m_settings)},
               {"undo", m_session.undo_steps()},
               {"redo", m_session.redo_steps()},
               {"selection_frame", selection_frame},
               {"edit", m_edit}};
  return dump(j);
}

void Studio::send_state(Page& page)
{
  const std::vector<std::uint32_t> codes = m_session.reported_codes();
  if(page.sent_codes.size() != codes.size())
    page.sent_codes.assign(codes.size(), 0xffffffffu);
  const std::vector<Run> runs =
    runs_where(codes.size(), [&](std::size_t v) { return codes[v] != page.sent_codes[v]; });
  reply(page, Outgoing{false, state_message(!runs.empty())});
  if(!runs.empty())
  {
    reply(page, Outgoing{true, encode_selection(codes, runs)});
    page.sent_codes = codes;
  }
}

void Studio::send_state_to_all()
{
  for(const std::shared_ptr<Page>& page : m_pages)
    if(page->greeted)
      send_state(*page);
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
