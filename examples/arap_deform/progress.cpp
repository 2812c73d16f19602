// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <unistd.h>

namespace arap_tool {

namespace {

// A log gets a line at least this often, a terminal's line is redrawn at most this often.
constexpr double log_period_seconds = 5;
constexpr double redraw_period_seconds = 0.1;

double seconds_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

} // namespace

Progress_display::Progress_display(Verbosity verbosity, unsigned budget)
  : m_mode(verbosity == Verbosity::quiet     ? Mode::silent
           : verbosity == Verbosity::verbose ? Mode::every
           : ::isatty(STDERR_FILENO)         ? Mode::in_place
                                             : Mode::periodic),
    m_step((std::max)(1u, budget / 10)),
    m_start(std::chrono::steady_clock::now()),
    m_last_line(m_start)
{}

std::function<void(unsigned, double)> Progress_display::callback()
{
  if(m_mode == Mode::silent)
    return {};
  m_start = m_last_line = std::chrono::steady_clock::now();
  return [this](unsigned iteration, double energy) { update(iteration, energy); };
}

void Progress_display::update(unsigned iteration, double energy)
{
  const double change = iteration > 1 && energy != 0 ? std::abs((m_last_energy - energy) / energy)
                                                     : std::numeric_limits<double>::quiet_NaN();
  m_last_energy = energy;
  const auto now = std::chrono::steady_clock::now();
  switch(m_mode)
  {
    case Mode::silent: return;
    case Mode::every: print(iteration, energy, change, false); return;
    case Mode::in_place:
      if(iteration == 1 || seconds_between(m_last_line, now) >= redraw_period_seconds)
      {
        m_last_line = now;
        print(iteration, energy, change, true);
      }
      return;
    case Mode::periodic:
      if(iteration >= m_next || seconds_between(m_last_line, now) >= log_period_seconds)
      {
        m_last_line = now;
        m_next = (iteration / m_step + 1) * m_step;
        print(iteration, energy, change, false);
      }
      return;
  }
}

void Progress_display::print(unsigned iteration, double energy, double change, bool in_place)
{
  std::fflush(stdout); // what TetGen printed (sent to stderr) comes first
  char line[160];
  int n = std::isfinite(energy) ? std::snprintf(line, sizeof(line), "iteration %u energy %.6e", iteration, energy)
                                : std::snprintf(line, sizeof(line), "iteration %u", iteration);
  if(m_mode != Mode::every && n > 0 && std::size_t(n) < sizeof(line))
  {
    if(std::isfinite(change))
      n += std::snprintf(line + n, sizeof(line) - std::size_t(n), " change %.2e", change);
    std::snprintf(line + n, sizeof(line) - std::size_t(n), " %.1f s",
                  seconds_between(m_start, std::chrono::steady_clock::now()));
  }
  if(in_place)
  {
    // Back to the start of the line, then the text, then the rest of the previous text erased.
    std::fprintf(stderr, "\r%s\033[K", line);
    std::fflush(stderr);
    m_shown = true;
  }
  else
    std::fprintf(stderr, "%s\n", line);
}

void Progress_display::finish()
{
  if(!m_shown)
    return;
  std::fputs("\r\033[K", stderr);
  std::fflush(stderr);
  m_shown = false;
}

} // namespace arap_tool
