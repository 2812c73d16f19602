// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_PROGRESS_H
#define ARAP_DEFORM_PROGRESS_H

// The progress of the iterations on stderr (progress.cpp): on a terminal one line updated in place
// and cleared at the end; in a log a line at the first iteration, then one per tenth of the budget
// or per 5 seconds, whichever comes first; every iteration with --verbose; nothing with --quiet.

#include "tool.h"

#include <chrono>
#include <functional>

namespace arap_tool {

class Progress_display
{
public:
  // `budget`: the --iterations limit, from which the periodic lines are spaced.
  Progress_display(Verbosity verbosity, unsigned budget);
  ~Progress_display() { finish(); }
  Progress_display(const Progress_display&) = delete;
  Progress_display& operator=(const Progress_display&) = delete;

  // What the solver calls after each round; empty with --quiet (then no energy is computed for it).
  std::function<void(unsigned, double)> callback();

  // Clears the line a terminal shows, so that the summary replaces it.
  void finish();

private:
  void update(unsigned iteration, double energy);
  void print(unsigned iteration, double energy, double change, bool in_place);

  enum class Mode
  {
    silent,
    in_place,
    periodic,
    every
  } m_mode;
  unsigned m_step;     // periodic: iterations between lines
  unsigned m_next = 1; // periodic: the next iteration due
  double m_last_energy = 0;
  bool m_shown = false; // in_place: a line is on the terminal
  std::chrono::steady_clock::time_point m_start, m_last_line;
};

} // namespace arap_tool

#endif // ARAP_DEFORM_PROGRESS_H
