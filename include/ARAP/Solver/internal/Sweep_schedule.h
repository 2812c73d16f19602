// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_SWEEP_SCHEDULE_H
#define ARAP_INTERNAL_SWEEP_SCHEDULE_H

#include <ARAP/Solver/internal/parallel.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <thread>
#include <utility>
#include <vector>

namespace ARAP {
namespace internal {

/// \brief An order of a Gauss-Seidel sweep over items `0..n-1` that gives what the sweep in index
/// order gives, with room for threads and for batches of independent items.
///
/// The sweep is defined by pairs (a, b), a < b: b reads a's output, so a must go first (in index
/// order, item b reads the new value of a and a the old value of b). Any order that keeps every pair
/// in that order gives the same result as index order. This one cuts the items into windows of
/// consecutive indices (which keeps the items of a window close in memory, as meshes number
/// neighbours closely), orders each window by levels of its own pairs (the items of a level read none
/// of each other's outputs), and cuts each level into chunks of at most `chunk` items. A chunk is a
/// batch of independent items.
///
/// `run()` gives whole windows to threads, one at a time from a shared counter, and runs a window's
/// chunks in order. Before a chunk reads the outputs of earlier windows, it waits until the items
/// it reads from are done, so two threads go through neighbouring windows at once, the later one
/// some levels behind. How many depends on where a window starts: its first item is on its first
/// level, but it reads items of the window before that may be on a late level there (a mesh numbered
/// row by row, cut in the middle of a row, starts the next window behind the levels of the previous
/// row's remainder). So the items are cut into as many windows of about equal size as `window`
/// gives, each ending within an eighth of its size of its nominal end where the next item's level in
/// the window, as a share of the window's levels so far, is the smallest (at the start of a row: the
/// lag the next window starts with), counting the distance to the nominal end as a share too.
class Sweep_schedule
{
public:
  Sweep_schedule() = default;

  /// \param n the number of items.
  /// \param pairs every (a, b) with a < b such that b reads a's output; repeats are allowed.
  /// \param window items per window, give or take an eighth.
  /// \param chunk items per chunk at most.
  /// \param threads the number of threads `run()` will be given (a hint for the number of windows).
  Sweep_schedule(std::size_t n, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs,
                 std::size_t window, std::size_t chunk, unsigned threads = 1)
  {
    m_window_chunks.push_back(0);
    m_chunk_begin.push_back(0);
    m_wait_offsets.push_back(0);
    if(n == 0)
      return;
    // Predecessors of each item, as a compressed list.
    std::vector<std::size_t> offsets(n + 1, 0);
    for(const auto& p : pairs)
      ++offsets[std::size_t(p.second) + 1];
    for(std::size_t i = 0; i < n; ++i)
      offsets[i + 1] += offsets[i];
    std::vector<std::uint32_t> before(pairs.size());
    {
      std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
      for(const auto& p : pairs)
        before[fill[p.second]++] = p.first;
    }
    // Levels within each window: one more than the highest level of the predecessors in the window.
    // They are computed a window at a time, up to the furthest place it may end, so that its end can
    // be chosen from them; the items past its end are done again for the next window.
    std::vector<std::uint32_t> level(n, 0);
    std::vector<std::uint32_t> window_of(n);
    std::vector<std::size_t> window_first;
    // As many windows as `window` gives, rounded up to a multiple of `threads`, of about equal size,
    // so that the threads get equal shares (with 2 threads, 9 windows take as long as 10).
    window = std::max<std::size_t>(window, 1);
    const std::size_t parts = std::max<std::size_t>(threads, 1);
    const std::size_t count =
      std::min(n, std::max<std::size_t>(1, (((n + window / 2) / window + parts - 1) / parts) * parts));
    for(std::size_t first = 0; first < n;)
    {
      const std::size_t left = count - std::min(window_first.size(), count - 1); // this one included
      // At least one item, so that every window takes some (more threads than items).
      const std::size_t size = std::max<std::size_t>(1, (n - first) / left), slack = size / 8, nominal = first + size;
      const std::size_t reach = left == 1 ? n : std::min(n, nominal + slack);
      std::uint32_t highest = 0; // the highest level in [first, b)
      std::size_t end = reach;
      double best = std::numeric_limits<double>::infinity();
      for(std::size_t b = first; b < reach; ++b)
      {
        std::uint32_t l = 0;
        for(std::size_t k = offsets[b]; k < offsets[b + 1]; ++k)
          if(const std::size_t a = before[k]; a >= first)
            l = std::max(l, level[a] + 1);
        level[b] = l;
        // Ending the window before b, the next one waits for level l here before its first item:
        // that share of this window's levels, plus the distance to the nominal end in window sizes.
        if(left > 1 && b + slack >= nominal)
          if(const double score = double(l) / (double(highest) + 1.0) +
                                  std::abs(double(b) - double(nominal)) / double(size);
             score < best)
          {
            best = score;
            end = b;
          }
        highest = std::max(highest, l);
      }
      for(std::size_t b = first; b < end; ++b)
        window_of[b] = std::uint32_t(window_first.size());
      window_first.push_back(first);
      first = end;
    }
    window_first.push_back(n);
    // Slots: window after window, each by level, by index within a level.
    m_items.resize(n);
    std::vector<std::size_t> slot(n);
    std::vector<std::size_t> level_count;
    for(std::size_t w = 0; w + 1 < window_first.size(); ++w)
    {
      const std::size_t first = window_first[w], last = window_first[w + 1];
      std::uint32_t levels = 0;
      for(std::size_t i = first; i < last; ++i)
        levels = std::max(levels, level[i] + 1);
      level_count.assign(std::size_t(levels) + 1, 0);
      for(std::size_t i = first; i < last; ++i)
        ++level_count[std::size_t(level[i]) + 1];
      for(std::size_t l = 0; l < levels; ++l)
        level_count[l + 1] += level_count[l];
      for(std::size_t l = 0; l < levels; ++l)
      {
        // Chunks of this level.
        for(std::size_t begin = first + level_count[l]; begin < first + level_count[l + 1]; begin += chunk)
          m_chunk_begin.push_back(std::min(begin + chunk, first + level_count[l + 1]));
      }
      std::vector<std::size_t> fill(level_count.begin(), level_count.end() - 1);
      for(std::size_t i = first; i < last; ++i)
      {
        slot[i] = first + fill[level[i]]++;
        m_items[slot[i]] = std::uint32_t(i);
      }
      m_window_chunks.push_back(m_chunk_begin.size() - 1);
    }
    // What each chunk waits for: per earlier window, the highest slot + 1 it reads from there.
    std::vector<std::pair<std::uint32_t, std::size_t>> needs;
    for(std::size_t c = 0; c + 1 < m_chunk_begin.size(); ++c)
    {
      needs.clear();
      for(std::size_t s = m_chunk_begin[c]; s < m_chunk_begin[c + 1]; ++s)
      {
        const std::size_t b = m_items[s];
        for(std::size_t k = offsets[b]; k < offsets[b + 1]; ++k)
          if(const std::size_t a = before[k]; window_of[a] != window_of[b])
            needs.emplace_back(window_of[a], slot[a] + 1);
      }
      std::sort(needs.begin(), needs.end());
      for(std::size_t k = 0; k < needs.size(); ++k)
        if(k + 1 == needs.size() || needs[k + 1].first != needs[k].first)
          m_waits.push_back(needs[k]); // the largest slot of that window, sorted last
      m_wait_offsets.push_back(m_waits.size());
    }
  }

  /// The item at each slot, in the order of the sweep.
  const std::vector<std::uint32_t>& items() const { return m_items; }
  std::size_t num_windows() const { return m_window_chunks.size() - 1; }
  std::size_t num_chunks() const { return m_chunk_begin.size() - 1; }
  /// The first slot of window `w`, which is also its first item (a window holds consecutive items).
  std::size_t window_begin(std::size_t w) const { return m_chunk_begin[m_window_chunks[w]]; }

  /// \brief Runs `body(begin, end, wait)` on every chunk `[begin, end)` of slots, on `threads`
  /// threads (0: all, 1: the calling thread only) as `parallel_chunks` does. The body must call
  /// `wait()` before it reads the outputs of other items; what it does before may overlap with them.
  /// The result is that of running the chunks in slot order, whatever the number of threads.
  ///
  /// A thread waits only for windows taken before its own, by threads that are running them, so
  /// this cannot deadlock, even if fewer threads turn up than asked for.
  template <class Body>
  void run(unsigned threads, const Body& body) const
  {
    const std::size_t windows = num_windows();
    const auto no_wait = [] {};
    const unsigned count = threads == 0 ? default_thread_count() : threads;
    if(count <= 1 || windows <= 1)
    {
      for(std::size_t c = 0; c < num_chunks(); ++c)
        body(m_chunk_begin[c], m_chunk_begin[c + 1], no_wait);
      return;
    }
    // done[w]: the slots of window w below it are done (published after each chunk).
    std::unique_ptr<std::atomic<std::size_t>[]> done(new std::atomic<std::size_t>[windows]);
    for(std::size_t w = 0; w < windows; ++w)
      done[w].store(0, std::memory_order_relaxed);
    std::atomic<std::size_t> next{0};
    parallel_tasks(count, threads, [&](std::size_t) {
      for(std::size_t w; (w = next.fetch_add(1, std::memory_order_relaxed)) < windows;)
        for(std::size_t c = m_window_chunks[w]; c < m_window_chunks[w + 1]; ++c)
        {
          const auto wait = [&] {
            for(std::size_t k = m_wait_offsets[c]; k < m_wait_offsets[c + 1]; ++k)
              for(unsigned spins = 0; done[m_waits[k].first].load(std::memory_order_acquire) < m_waits[k].second;
                  ++spins)
                if(spins >= 64)
                  std::this_thread::yield();
          };
          body(m_chunk_begin[c], m_chunk_begin[c + 1], wait);
          done[w].store(m_chunk_begin[c + 1], std::memory_order_release);
        }
    });
  }

private:
  std::vector<std::uint32_t> m_items;       // per slot, its item
  std::vector<std::size_t> m_chunk_begin;   // per chunk, its first slot; back() is n
  std::vector<std::size_t> m_window_chunks; // per window, its first chunk; back() is the chunk count
  std::vector<std::size_t> m_wait_offsets;  // per chunk, its entries in m_waits
  std::vector<std::pair<std::uint32_t, std::size_t>> m_waits; // (window, slot + 1 that must be done there)
};

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_SWEEP_SCHEDULE_H
