// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// What the studio sends a page: the mesh, the positions that changed, the state of the session.
#include "studio.h"
#include "studio_json.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace arap_studio {

using namespace studio_json;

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
  if(std::optional<Outgoing> o = rigidity_frame(page))
    return o;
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
               {"faces", m.face_sizes.size()},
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
  if(!m_mesh->face_sizes.empty())
    reply(page, Outgoing{true, encode_face_sizes(m_mesh->face_sizes)});
  page.sent = *m_positions;
  reply(page, Outgoing{true, encode_positions(frame_positions_f32, m_update, page.sent,
                                              {Run{0, std::uint32_t(page.sent.size() / 3)}})});
  page.positions_due = false;
  page.sent_codes.clear();
  send_state(page);
  page.rigidity_due = page.rigidity && m_rigidity;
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

} // namespace arap_studio
