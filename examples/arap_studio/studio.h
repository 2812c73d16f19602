// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_STUDIO_STUDIO_H
#define ARAP_STUDIO_STUDIO_H

// The message handler of doc/studio.md: a request from a page is decoded, checked, applied to the
// session and passed to the deformation thread; the worker's publications become status, state and
// positions for every page. It runs on the I/O thread only (the server posts the publications to
// it), and knows nothing of sockets: each page is a Page whose queue the server drains, so that the
// fuzz target and the tests drive it without a network.

#include "protocol.h"
#include "session.h"
#include "studio_mesh.h"
#include "worker.h"

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace arap_studio {

struct Outgoing
{
  bool binary = false;
  std::string data;
};

// What one page was sent, and what is due to it.
struct Page
{
  bool greeted = false;
  std::deque<Outgoing> queue;        // replies and states, in order
  bool positions_due = false;        // a live positions frame, built when the writer gets to it
  bool exact_due = false;            // ... holding every vertex that differs at all (a converged update)
  std::optional<std::string> status; // the newest status, sent after the positions
  std::vector<double> sent;          // the positions it has (3 per vertex)
  std::vector<std::uint32_t> sent_codes;
  bool rigidity = false;             // the overlay is on: a rigidity frame follows each update's positions
  bool rigidity_due = false;
  std::function<void()> wake;        // the server starts writing if it is not
};

struct Studio_config
{
  std::string out_dir;         // absolute; the only folder written
  std::string upload_parent;   // where upload folders are made (the system's temporary folder)
};

class Studio
{
public:
  // `worker` is owned by the caller and outlives this object; its publications must reach
  // on_publication() on the thread that calls handle().
  Studio(Studio_config config, std::shared_ptr<const Loaded_mesh> mesh, Worker& worker);

  void handle(Page& page, const std::string& text);
  void on_publication(Publication p);
  void add_page(std::shared_ptr<Page> page);
  void remove_page(const Page* page);

  // The next message for `page` (queue, then positions, then status); nullopt if nothing is due.
  std::optional<Outgoing> next_message(Page& page);

  // Starting selection and transform (the command line's --sel and --def). \throws Studio_error.
  void load_selection_text(const std::string& text, const std::string& name);
  void load_transform_text(const std::string& text, std::size_t group, const std::string& name);
  // The command line's --energy, checked as a `settings` message. \throws Studio_error.
  void set_energy(const std::string& energy);

  const Session& session() const { return m_session; }
  const Loaded_mesh& mesh() const { return *m_mesh; }
  std::uint32_t update() const { return m_update; }
  bool converged() const { return m_converged; }

private:
  void apply(Page& page, const Request& r);
  void greet(Page& page);
  void send_state_to_all();
  void send_state(Page& page);
  void post_selection();
  // `dragging`: the targets of a drag's move that goes on (Worker::post_targets()).
  void post_targets(bool dragging = false);
  void reply(Page& page, Outgoing o);
  void reply_error(Page& page, const Protocol_error& e);
  void broadcast_status(const Publication& p);
  void start_session(std::shared_ptr<const Loaded_mesh> mesh, const Deformation_settings& settings);
  std::string mesh_message() const;
  std::string state_message(bool selection_frame) const;
  void save(Page& page, const Request& r);
  // The overlay (studio_overlay.cpp): a page's switch, the worker's errors, the frame due to a page.
  void set_overlay(Page& page, const Request& r);
  void post_overlay();
  void take_rigidity(const Publication& p);
  std::optional<Outgoing> rigidity_frame(Page& page);
  void load_mesh_upload(Page& page, const Request& r);
  Vec3 bbox_center() const;
  // A request the worker answers later (settings, load_mesh): its id and its page.
  struct Pending
  {
    std::optional<std::int64_t> id;
    const Page* page;
  };
  std::int64_t remember(std::map<std::int64_t, Pending>& pending, const Request& r, const Page& page);
  Page* requester(std::map<std::int64_t, Pending>& pending, std::optional<std::int64_t> seq,
                  std::optional<std::int64_t>& id);

  Studio_config m_config;
  std::shared_ptr<const Loaded_mesh> m_mesh;
  Worker& m_worker;
  Session m_session;
  Deformation_settings m_settings;  // in force: what the deformation thread last published
  Deformation_settings m_requested; // the newest `settings` request's, the base of the next
  std::vector<std::shared_ptr<Page>> m_pages;
  std::shared_ptr<const std::vector<double>> m_positions;
  std::shared_ptr<const std::vector<double>> m_rigidity; // the newest errors, while a page has the overlay on
  std::uint32_t m_rigidity_update = 0;
  bool m_rigidity_posted = false; // what the worker was last told
  std::uint32_t m_update = 0;
  std::uint64_t m_edit = 0; // edits posted to the deformation; `state` and `status` carry it
  bool m_converged = false;
  bool m_rest_is_file = true; // the rest shape is the file's (no overwrite_initial_geometry yet)
  std::string m_last_status;
  std::map<std::int64_t, Pending> m_pending_settings, m_pending_loads, m_pending_saves;
  std::int64_t m_next_pending = 0;
  bool m_loading = false; // an upload is being read: the session waits for it
};

// The mesh's file name reduced to [A-Za-z0-9_-], for the names of saved files.
std::string file_stem(const std::string& name);

} // namespace arap_studio

#endif // ARAP_STUDIO_STUDIO_H
