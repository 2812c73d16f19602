// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "worker.h"

#include <algorithm>
#include <cmath>

namespace arap_studio {

namespace {

double ms_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

} // namespace

Worker::Worker(Publish publish, bool threaded) : m_publish(std::move(publish)), m_threaded(threaded)
{
  if(m_threaded)
    m_thread = std::thread([this] { loop(); });
}

Worker::~Worker()
{
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_stop = true;
  }
  m_wake.notify_all();
  if(m_thread.joinable())
    m_thread.join();
}

void Worker::post_load(std::shared_ptr<const Loaded_mesh> mesh, std::optional<std::int64_t> id)
{
  Command c(Command::load);
  c.id = id;
  c.mesh = std::move(mesh);
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_mailbox.clear();
  }
  post(std::move(c));
}

void Worker::post_load(const std::string& path, const std::string& name, std::optional<std::int64_t> id,
                       std::function<void()> cleanup)
{
  Command c(Command::load);
  c.id = id;
  c.path = path;
  c.name = name;
  c.cleanup = std::move(cleanup);
  post(std::move(c));
}

void Worker::load(Command& c)
{
  Publication p;
  p.load_id = c.id;
  std::shared_ptr<const Loaded_mesh> mesh = c.mesh;
  try
  {
    if(!mesh)
    {
      // The cleanup runs whatever happens: the uploaded file is read or refused, then removed.
      struct Cleanup
      {
        std::function<void()>& f;
        ~Cleanup()
        {
          if(f)
            f();
        }
      } cleanup{c.cleanup};
      mesh = std::make_shared<const Loaded_mesh>(load_mesh(c.path, c.name));
    }
    const Deformation_settings settings = default_settings(mesh->tetrahedral);
    std::unique_ptr<Live_deformation> made = make_deformation(*mesh, mesh->rest, settings);
    m_mesh = mesh;
    m_rest = mesh->rest;
    m_settings = settings;
    m_deformation = std::move(made);
    m_roi.clear();
    m_controls.clear();
    m_target_ids.clear();
    m_targets.clear();
    m_need_preprocess = false;
    m_failed = false;
    m_total_rounds = 0;
    m_update = 0;
    m_edit = 0;
    p.loaded = mesh;
    p.settings = settings;
    p.positions = std::make_shared<const std::vector<double>>(m_rest);
    p.rest = p.positions;
    p.phase = "stopped";
  }
  catch(const Studio_error& e)
  {
    p.load_error = e.what();
  }
  catch(const std::bad_alloc&)
  {
    p.load_error = c.name + ": out of memory reading the mesh";
  }
  p.update = m_update;
  publish(std::move(p));
}

void Worker::post(Command c)
{
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    // Targets coalesce: only the newest reaches the next update.
    if(c.kind == Command::targets && !m_mailbox.empty() && m_mailbox.back().kind == Command::targets)
      m_mailbox.back() = std::move(c);
    else
      m_mailbox.push_back(std::move(c));
    m_pending.store(true, std::memory_order_relaxed);
  }
  m_wake.notify_one();
}

void Worker::post_selection(std::vector<std::uint32_t> roi, std::vector<std::uint32_t> controls, std::uint64_t edit)
{
  Command c(Command::selection);
  c.a = std::move(roi);
  c.b = std::move(controls);
  c.edit = edit;
  post(std::move(c));
}

void Worker::post_targets(std::vector<std::uint32_t> controls, std::vector<double> xyz, std::uint64_t edit,
                          bool dragging)
{
  Command c(Command::targets);
  c.a = std::move(controls);
  c.xyz = std::move(xyz);
  c.edit = edit;
  c.dragging = dragging;
  post(std::move(c));
}

void Worker::post_settings(const Deformation_settings& s, std::optional<std::int64_t> id, std::uint64_t edit)
{
  Command c(Command::change_settings);
  c.new_settings = s;
  c.id = id;
  c.edit = edit;
  post(std::move(c));
}

void Worker::post_reset(std::uint64_t edit)
{
  Command c(Command::reset);
  c.edit = edit;
  post(std::move(c));
}

void Worker::post_job(std::function<Publication()> job)
{
  Command c(Command::job);
  c.work = std::move(job);
  post(std::move(c));
}

void Worker::post_overlay(bool rigidity)
{
  Command c(Command::overlay);
  c.rigidity = rigidity;
  post(std::move(c));
}

// The errors of the shape the deformation holds: 0 everywhere while it is at rest or waits for a
// preprocessing (which the next update does, publishing the errors after it).
std::shared_ptr<const std::vector<double>> Worker::rigidity_errors()
{
  std::vector<double> errors(m_mesh->vertices(), 0.0);
  if(!m_need_preprocess && !m_failed && !(m_roi.empty() && m_controls.empty()))
    m_deformation->rigidity_errors(errors);
  return std::make_shared<const std::vector<double>>(std::move(errors));
}

void Worker::post_overwrite(std::uint64_t edit)
{
  Command c(Command::overwrite);
  c.edit = edit;
  post(std::move(c));
}

bool Worker::active() const
{
  std::lock_guard<std::mutex> lock(m_mutex);
  return m_active;
}

void Worker::loop()
{
  std::unique_lock<std::mutex> lock(m_mutex);
  while(true)
  {
    m_wake.wait(lock, [this] { return m_stop || !m_mailbox.empty() || m_active; });
    if(m_stop)
      return;
    if(m_mailbox.empty() && std::chrono::steady_clock::now() < m_settle_at)
    {
      // A drag's handles stopped a moment ago: the next move, if it comes soon, takes over.
      m_wake.wait_until(lock, m_settle_at, [this] { return m_stop || !m_mailbox.empty(); });
      continue;
    }
    std::deque<Command> commands;
    commands.swap(m_mailbox);
    m_pending.store(false, std::memory_order_relaxed);
    lock.unlock();
    guarded_turn(std::move(commands));
    lock.lock();
  }
}

bool Worker::run_once()
{
  std::deque<Command> commands;
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    if(m_mailbox.empty() && !m_active)
      return false;
    commands.swap(m_mailbox);
    m_pending.store(false, std::memory_order_relaxed);
  }
  guarded_turn(std::move(commands));
  return true;
}

void Worker::guarded_turn(std::deque<Command> commands)
{
  // Nothing a page sends may end the thread: a failure is published, and the deformation waits for
  // the next change.
  try
  {
    turn(std::move(commands));
    return;
  }
  catch(const std::bad_alloc&)
  {
    publish_status("failed", "out of memory");
  }
  catch(const std::exception& e)
  {
    publish_status("failed", e.what());
  }
  m_failed = true;
  std::lock_guard<std::mutex> lock(m_mutex);
  m_active = false;
}

void Worker::publish(Publication p)
{
  // With the overlay on, every new shape comes with its errors.
  if(m_rigidity && p.positions && !p.rigidity)
    p.rigidity = rigidity_errors();
  p.edit = m_edit;
  m_publish(std::move(p));
}

void Worker::publish_status(const std::string& phase, const std::string& reason)
{
  Publication p;
  p.update = m_update;
  p.phase = phase;
  p.reason = reason;
  p.total_rounds = m_total_rounds;
  p.preprocess_ms = m_preprocess_ms;
  publish(std::move(p));
}

void Worker::turn(std::deque<Command> commands)
{
  bool dragging = false, changed = false;
  // Whether the shape was still converging: a command that changes nothing (an upload that fails to
  // read, settings that cannot be applied) must not run rounds on a converged shape, which would
  // move it by round-off and so not leave the session as it was.
  bool was_active;
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    was_active = m_active;
  }
  for(Command& c : commands)
  {
    if(c.kind == Command::load)
    {
      load(c);
      dragging = changed = false;
      continue;
    }
    if(c.kind == Command::job)
    {
      // A job is no edit: it leaves the deformation where it was (moving or settling).
      m_publish(c.work());
      continue;
    }
    if(!m_deformation)
      continue;
    if(c.kind == Command::overlay)
    {
      // No edit either: the errors of the shape as it is.
      m_rigidity = c.rigidity;
      if(m_rigidity)
      {
        Publication p;
        p.update = m_update;
        p.rigidity = rigidity_errors();
        p.rigidity_only = true;
        publish(std::move(p));
      }
      continue;
    }
    m_edit = std::max(m_edit, c.edit);
    switch(c.kind)
    {
      case Command::load:
      case Command::job:
      case Command::overlay:
        break;
      case Command::selection:
        m_roi = std::move(c.a);
        m_controls = std::move(c.b);
        m_deformation->set_selection(m_roi, m_controls);
        m_need_preprocess = true;
        changed = true;
        break;
      case Command::targets:
        m_target_ids = std::move(c.a);
        m_targets = std::move(c.xyz);
        // The newest targets decide: a drag's move, or a change to settle at once.
        dragging = c.dragging;
        if(dragging)
          m_last_move = c.posted;
        changed = true;
        break;
      case Command::change_settings:
      {
        Publication p;
        p.settings_id = c.id;
        try
        {
          if(!m_mesh->tetrahedral && c.new_settings.energy.compare(0, 4, "tet-") == 0)
            publish_status("meshing", "");
          std::unique_ptr<Live_deformation> made = make_deformation(*m_mesh, m_rest, c.new_settings);
          made->set_selection(m_roi, m_controls);
          m_deformation = std::move(made);
          m_settings = c.new_settings;
          m_need_preprocess = true;
          m_failed = false;
          p.settings = m_settings;
          changed = true;
        }
        catch(const Studio_error& e)
        {
          p.settings_error = e.what();
        }
        catch(const std::exception& e)
        {
          p.settings_error = std::string("the settings cannot be applied: ") + e.what();
        }
        p.update = m_update;
        p.phase = "stopped";
        p.total_rounds = m_total_rounds;
        publish(std::move(p));
        break;
      }
      case Command::reset:
        m_deformation->reset();
        changed = true;
        break;
      case Command::overwrite:
      {
        m_deformation->overwrite_initial_geometry();
        std::vector<double> xyz;
        m_deformation->positions(xyz);
        m_rest = xyz;
        m_need_preprocess = true;
        Publication p;
        p.update = ++m_update;
        p.positions = std::make_shared<const std::vector<double>>(xyz);
        p.rest = p.positions;
        p.phase = "stopped";
        publish(std::move(p));
        changed = true;
        break;
      }
    }
  }
  if(!m_deformation)
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_active = false;
    return;
  }
  if(!changed && !was_active)
    return;
  if(changed)
  {
    m_total_rounds = 0;
    m_failed = false;
  }
  if(m_failed || (m_roi.empty() && m_controls.empty()))
  {
    // Nothing to deform: the shape is the rest shape (a selection emptied sends the vertices back).
    if(changed && !m_failed)
    {
      Publication p;
      p.update = ++m_update;
      p.positions = std::make_shared<const std::vector<double>>(m_rest);
      p.phase = "stopped";
      p.reason = "the region of interest is empty";
      publish(std::move(p));
      // A later selection starts from rest: the front's vertices that left the ROI went back there.
      m_deformation->set_selection({}, {});
    }
    std::lock_guard<std::mutex> lock(m_mutex);
    m_active = false;
    return;
  }
  update(changed, dragging);
}

void Worker::update(bool changed, bool dragging)
{
  const auto start = std::chrono::steady_clock::now();
  bool preprocessed = false;
  if(m_need_preprocess)
  {
    publish_status("preprocessing", "");
    std::string message;
    const auto t = std::chrono::steady_clock::now();
    if(!m_deformation->preprocess(message))
    {
      m_failed = true;
      publish_status("failed", message);
      std::lock_guard<std::mutex> lock(m_mutex);
      m_active = false;
      return;
    }
    m_preprocess_ms = ms_since(t);
    m_need_preprocess = false;
    // Another region (or energy): its rounds cost what they cost, measured again.
    m_round_ms = m_overhead_ms = 0;
    preprocessed = true;
  }
  const auto prepared = std::chrono::steady_clock::now(); // the update's own work starts here
  m_deformation->set_targets(m_target_ids, m_targets);
  const unsigned left = m_settings.iterations > m_total_rounds ? m_settings.iterations - m_total_rounds : 2u;
  unsigned rounds = left;
  std::function<bool()> interrupt;
  if(changed)
  {
    // After a change (a drag's move, and any other, so that a brush stroke or a release is answered
    // within the frame too): plain rounds, as many as the last updates' cost says fit the frame
    // budget with the update's other work (one at least, and one after a preprocessing, which spent
    // the budget already). The interrupt (asked from the second round on) stops them before a round
    // that would end past the budget, or at once when a newer move is in the mailbox.
    const double budget = m_settings.frame_budget_ms;
    double fit = 1;
    if(m_round_ms > 0 && !preprocessed)
      fit = std::floor((budget - m_overhead_ms) / m_round_ms);
    rounds = std::min(left, unsigned(std::clamp(fit, 1.0, double(left))));
    const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double, std::milli>(budget));
    interrupt = [this, deadline] {
      const auto next_end = std::chrono::steady_clock::now() +
                            std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double, std::milli>(m_round_ms));
      return m_pending.load(std::memory_order_relaxed) || next_end > deadline;
    };
  }
  else
  {
    // Once they stopped: one call of the front's deform() to the stopping rule, so that the
    // acceleration keeps its history through its rounds (many short calls would start it again at
    // each); new input cuts it short (between rounds from the second on, and inside a truncated Newton
    // round between its conjugate-gradient steps: Live_deformation::run()), and the next update takes it.
    interrupt = [this] { return m_pending.load(std::memory_order_relaxed); };
  }
  const auto t = std::chrono::steady_clock::now();
  const Round_report r =
    m_deformation->run(rounds, changed ? Run_mode::drag : Run_mode::settle, std::move(interrupt));
  const double ms = ms_since(t);
  if(!r.ok)
  {
    m_failed = true;
    publish_status("failed", r.message);
    std::lock_guard<std::mutex> lock(m_mutex);
    m_active = false;
    return;
  }
  m_total_rounds += r.rounds;

  Publication p;
  p.update = ++m_update;
  std::vector<double> xyz;
  m_deformation->positions(xyz);
  p.positions = std::make_shared<const std::vector<double>>(std::move(xyz));
  p.rounds = r.rounds;
  p.total_rounds = m_total_rounds;
  // The plain rounds after a change estimate no distance worth showing (a round or two, towards
  // targets that may move on); the settle's do.
  if(!changed && std::isfinite(r.distance))
    p.distance = r.distance;
  if(r.energy_recorded)
    p.energy = r.energy;
  const bool stopped = !r.converged && m_total_rounds >= m_settings.iterations;
  p.converged = r.converged && !changed;
  const bool converged = p.converged;
  p.phase = p.converged ? "converged" : stopped ? "stopped" : "deforming";
  p.reason = r.stop;
  p.server_ms = ms;
  p.preprocess_ms = m_preprocess_ms;
  const auto now = std::chrono::steady_clock::now();
  m_recent.push_back(now);
  while(!m_recent.empty() && now - m_recent.front() > std::chrono::seconds(1))
    m_recent.pop_front();
  p.updates_per_second = double(m_recent.size());
  publish(std::move(p));
  if(changed && r.rounds > 0)
  {
    // What the next change's update fits to the budget: the mean of this update's and the last's.
    // (A preprocessing is no part of the next updates' cost.)
    const double round = ms / r.rounds, overhead = std::max(0.0, ms_since(prepared) - ms);
    m_round_ms = m_round_ms > 0 ? 0.5 * (m_round_ms + round) : round;
    m_overhead_ms = m_overhead_ms > 0 ? 0.5 * (m_overhead_ms + overhead) : overhead;
  }
  std::lock_guard<std::mutex> lock(m_mutex);
  // After a drag's move the next move wakes the thread, or the settle starts when none came for
  // rest_ms; after another change it starts at once; after a settle's update it goes on until the
  // rule holds or the budget is spent.
  m_active = !converged && !stopped;
  // The pause that counts as a stop is rest_ms, or two of these updates when they are longer: while
  // the rounds of a large mesh run, the moves reach the mailbox in bursts (the I/O thread reads them
  // between sending frames of millions of values), and a gap of one update between two bursts is no
  // stop.
  const double rest = std::max(rest_ms, 2 * ms_since(prepared));
  m_settle_at = dragging ? m_last_move + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                           std::chrono::duration<double, std::milli>(rest))
                         : std::chrono::steady_clock::time_point();
}

} // namespace arap_studio
