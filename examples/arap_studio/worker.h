// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_STUDIO_WORKER_H
#define ARAP_STUDIO_WORKER_H

// The deformation thread (doc/studio.md, Threads and the live update): it owns the Live_deformation,
// takes what the I/O thread posts into its mailbox (a mutex and a condition variable; targets
// coalesce), re-preprocesses when the selection or the settings changed, runs rounds within the frame
// budget while a drag moves the handles and on to the stopping rule once they stop, and publishes each
// update through a callback, which must not block (the server posts it to its I/O thread). Without a
// thread (`threaded` false: the fuzz target, some tests) `run_once()` does one turn of the loop in the
// caller's thread, and the settle after a drag follows at once (there is no pause to wait for).

#include "studio_mesh.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace arap_studio {

struct Publication
{
  std::uint32_t update = 0;
  std::uint64_t edit = 0; // the newest edit of the session the deformation has taken (Worker::post_*)
  std::shared_ptr<const std::vector<double>> positions; // null: unchanged since the last publication
  std::shared_ptr<const std::vector<double>> rest;      // set when the rest shape changed
  std::string phase;                                    // doc/studio.md, status
  unsigned rounds = 0, total_rounds = 0;
  std::optional<double> distance, energy;
  bool converged = false;
  std::string reason;
  double server_ms = 0, preprocess_ms = 0, updates_per_second = 0;
  // A `settings` request that could not be applied (its id), or applied.
  std::optional<std::string> settings_error;
  std::optional<std::int64_t> settings_id;
  std::optional<Deformation_settings> settings; // the settings in force, when they changed
  std::string description;
  // A load: the new mesh (with the settings in force), or why it could not be loaded (the session
  // then goes on as it was), and the id of the request.
  std::shared_ptr<const Loaded_mesh> loaded;
  std::optional<std::string> load_error;
  std::optional<std::int64_t> load_id;
  // The rigidity error of every vertex (Worker::post_overlay), with the positions of an update or on
  // its own (`rigidity_only`: nothing else is set but `update`).
  std::shared_ptr<const std::vector<double>> rigidity;
  bool rigidity_only = false;
  // A job's result (Worker::post_job): its id, and its reply or why it failed. Nothing else is set.
  std::optional<std::int64_t> job_id;
  std::optional<std::string> job_reply, job_error;
};

class Worker
{
public:

  typedef std::function<void(Publication)> Publish;

  Worker(Publish publish, bool threaded);
  ~Worker();
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  // A new session on `mesh` (already read) or on the file at `path` (read in the deformation thread:
  // a large file does not hold up the I/O thread), with the default settings of its kind. Commands
  // posted before it are dropped. `cleanup` runs after the file was read (an upload's folder).
  void post_load(std::shared_ptr<const Loaded_mesh> mesh, std::optional<std::int64_t> id);
  void post_load(const std::string& path, const std::string& name, std::optional<std::int64_t> id,
                 std::function<void()> cleanup);
  // Each edit carries the session's edit number, which the publications after it echo.
  void post_selection(std::vector<std::uint32_t> roi, std::vector<std::uint32_t> controls, std::uint64_t edit);
  // `dragging`: a move of a drag that goes on (a `transform` without `end`): it gets plain rounds
  // within the frame budget, and the settle waits until no move came for `rest_ms`. Any other change
  // of the targets (the release, a reset, a load) settles at once.
  void post_targets(std::vector<std::uint32_t> controls, std::vector<double> xyz, std::uint64_t edit,
                    bool dragging = false);

  // How long the handles must stay still, in a drag, before the settle starts: about four frames at
  // 60 Hz, so that a drag whose moves come at the page's frame rate never settles between two moves
  // (a cut settle wasted its work); or two of the drag's updates, when they take longer.
  static constexpr double rest_ms = 60;
  void post_settings(const Deformation_settings& s, std::optional<std::int64_t> id, std::uint64_t edit);
  void post_reset(std::uint64_t edit);
  void post_overwrite(std::uint64_t edit);
  // Work that must not hold up the I/O thread (a save: the files' texts and their writing), run on
  // the deformation thread in its turn; what it returns is published. It must not touch the
  // deformation's state.
  void post_job(std::function<Publication()> job);
  // Whether every update publishes the rigidity errors too (doc/studio.md, overlay); turned on, the
  // errors of the shape as it is are published at once. No edit: the shape stays as it is.
  void post_overlay(bool rigidity);

  // One turn of the loop, in the calling thread (without a thread). \return whether there was work.
  bool run_once();
  // Whether the last update left work to do (not converged, not stopped).
  bool active() const;

private:
  struct Command
  {
    enum Kind { selection, targets, change_settings, reset, overwrite, load, job, overlay } kind;
    explicit Command(Kind k) : kind(k) {}
    std::vector<std::uint32_t> a, b; // selection: roi, controls; targets: controls
    std::vector<double> xyz;
    Deformation_settings new_settings;
    std::optional<std::int64_t> id;
    std::shared_ptr<const Loaded_mesh> mesh; // load: read already, or
    std::string path, name;                  // to read
    std::function<void()> cleanup;
    std::uint64_t edit = 0;
    bool dragging = false; // targets: a move of a drag that goes on
    std::chrono::steady_clock::time_point posted = std::chrono::steady_clock::now();
    std::function<Publication()> work; // job
    bool rigidity = false;             // overlay
  };
  void load(Command& c);
  void post(Command c);
  void loop();
  void turn(std::deque<Command> commands);
  void guarded_turn(std::deque<Command> commands);
  // `changed`: the targets, the selection or the settings changed since the last update (plain rounds
  // within the frame budget); else the settle. `dragging`: the change is a drag's move.
  void update(bool changed, bool dragging);
  void publish_status(const std::string& phase, const std::string& reason);
  void publish(Publication p);
  std::shared_ptr<const std::vector<double>> rigidity_errors();

  Publish m_publish;
  bool m_threaded;
  mutable std::mutex m_mutex;
  std::condition_variable m_wake;
  std::deque<Command> m_mailbox;
  bool m_stop = false;
  bool m_active = false; // guarded by m_mutex
  // Guarded by m_mutex: after a drag's update, the time before which the threaded loop waits for the
  // next move rather than settle (the last move's time plus rest_ms).
  std::chrono::steady_clock::time_point m_settle_at;
  // Set when a command is posted, cleared when the deformation thread takes the mailbox: the
  // interrupt of the running update reads it without the mutex.
  std::atomic<bool> m_pending{false};

  // The deformation thread's own state.
  std::shared_ptr<const Loaded_mesh> m_mesh;
  std::vector<double> m_rest;
  Deformation_settings m_settings;
  std::unique_ptr<Live_deformation> m_deformation;
  std::vector<std::uint32_t> m_roi, m_controls, m_target_ids;
  std::vector<double> m_targets;
  bool m_need_preprocess = false, m_failed = false;
  bool m_rigidity = false; // the overlay is on: updates publish the rigidity errors
  std::uint32_t m_update = 0;
  std::uint64_t m_edit = 0;
  unsigned m_total_rounds = 0;
  double m_preprocess_ms = 0;
  // A drag round's milliseconds and an update's besides its rounds (positions, publication), as the
  // last drag updates took them (0: not measured since the last preprocessing): what fits the budget.
  double m_round_ms = 0, m_overhead_ms = 0;
  std::chrono::steady_clock::time_point m_last_move;
  std::deque<std::chrono::steady_clock::time_point> m_recent; // updates of the last second
  std::thread m_thread;
};

} // namespace arap_studio

#endif // ARAP_STUDIO_WORKER_H
