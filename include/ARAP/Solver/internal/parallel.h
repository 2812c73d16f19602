// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_PARALLEL_H
#define ARAP_INTERNAL_PARALLEL_H

#include <cstddef>

#if defined(ARAP_HAS_TBB)
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>
#endif

namespace ARAP {
namespace internal {

#if defined(ARAP_HAS_TBB)
// Runs `run` in the default arena (threads == 0) or in one limited to `threads` threads.
template <class Run>
void in_arena(unsigned threads, const Run& run)
{
  if(threads == 0)
    run();
  else
  {
    tbb::task_arena arena(static_cast<int>(threads));
    arena.execute(run);
  }
}
#endif

/// Runs `body(begin, end)` over `[0, n)` in chunks, on `threads` threads (0: all the machine has,
/// 1: the calling thread only). Every chunk writes disjoint outputs, so the result never depends on
/// the number of threads.
template <class Body>
void parallel_chunks(std::size_t n, unsigned threads, const Body& body)
{
#if defined(ARAP_HAS_TBB)
  // Below this many items thread start-up costs more than it saves.
  const std::size_t grain = 512;
  if(threads != 1 && n > 2 * grain)
  {
    in_arena(threads, [&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                        [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
    });
    return;
  }
#else
  (void)threads;
#endif
  body(std::size_t(0), n);
}

/// Runs `body(k)` for every `k` in `[0, count)`, each as a task of its own (for a few large pieces of
/// work of about equal size), on `threads` threads as `parallel_chunks` does.
template <class Body>
void parallel_tasks(std::size_t count, unsigned threads, const Body& body)
{
#if defined(ARAP_HAS_TBB)
  if(threads != 1 && count > 1)
  {
    in_arena(threads, [&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          for(std::size_t k = r.begin(); k < r.end(); ++k)
                            body(k);
                        },
                        tbb::simple_partitioner());
    });
    return;
  }
#else
  (void)threads;
#endif
  for(std::size_t k = 0; k < count; ++k)
    body(k);
}

/// Number of threads `parallel_chunks` uses for `threads == 0`.
inline unsigned default_thread_count()
{
#if defined(ARAP_HAS_TBB)
  return static_cast<unsigned>(tbb::this_task_arena::max_concurrency());
#else
  return 1;
#endif
}

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_PARALLEL_H
