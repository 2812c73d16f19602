// internal::Sweep_schedule, which lets threads share the Gauss-Seidel sweep of the smooth rotations:
// the order it gives keeps the sweep's dependencies, and its windows fall where the levels allow.
#include <ARAP/Solver/internal/Sweep_schedule.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "cgal_free.h"

namespace {

// The sweep's order keeps every pair (a before b), a chunk holds no pair, and running it on threads
// gives, bit for bit, the Gauss-Seidel sweep in index order: each item reads the new values of its
// lower neighbours and the old ones of its higher neighbours.
TEST(Solver, sweep_schedule_keeps_the_order_of_the_sweep_in_index_order)
{
  const std::size_t n = 20000, window = 1000, chunk = 16;
  std::mt19937 random(7);
  std::vector<std::vector<std::uint32_t>> neighbours(n);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  auto link = [&](std::size_t a, std::size_t b) {
    neighbours[a].push_back(std::uint32_t(b));
    neighbours[b].push_back(std::uint32_t(a));
    pairs.emplace_back(std::uint32_t(std::min(a, b)), std::uint32_t(std::max(a, b)));
  };
  // A 100 x 200 grid in row order, plus long-range links back and forth across windows.
  for(std::size_t i = 0; i < n; ++i)
  {
    if(i % 200 != 199)
      link(i, i + 1);
    if(i + 200 < n)
      link(i, i + 200);
    if(i % 97 == 0)
      link(i, random() % n);
  }
  pairs.erase(std::remove_if(pairs.begin(), pairs.end(), [](const auto& p) { return p.first == p.second; }), pairs.end());
  const ARAP::internal::Sweep_schedule schedule(n, pairs, window, chunk);
  ASSERT_EQ(schedule.items().size(), n);
  ASSERT_EQ(schedule.num_windows(), n / window);
  std::vector<std::size_t> slot(n, n);
  for(std::size_t s = 0; s < n; ++s)
  {
    ASSERT_EQ(slot[schedule.items()[s]], n) << "item listed twice";
    slot[schedule.items()[s]] = s;
  }
  for(const auto& p : pairs)
    EXPECT_LT(slot[p.first], slot[p.second]);

  std::vector<double> start(n);
  for(std::size_t i = 0; i < n; ++i)
    start[i] = std::sin(double(i));
  auto update = [&](std::size_t i, const std::vector<double>& x) {
    double sum = 0.5 * x[i];
    for(std::uint32_t j : neighbours[i])
      sum += 0.1 * x[j];
    return std::tanh(sum);
  };
  std::vector<double> expected = start;
  for(std::size_t i = 0; i < n; ++i)
    expected[i] = update(i, expected);
  for(unsigned threads : {1u, 2u, 3u, 0u})
  {
    std::vector<double> x = start;
    std::atomic<bool> chunk_has_a_pair{false}, chunk_too_long{false};
    schedule.run(threads, [&](std::size_t begin, std::size_t end, const auto& wait) {
      if(end - begin > chunk)
        chunk_too_long = true;
      const auto first = schedule.items().begin() + std::ptrdiff_t(begin), last = schedule.items().begin() + std::ptrdiff_t(end);
      for(auto i = first; i != last; ++i)
        for(std::uint32_t j : neighbours[*i])
          if(std::find(first, last, j) != last)
            chunk_has_a_pair = true;
      wait();
      double value[64];
      for(std::size_t s = begin; s < end; ++s)
        value[s - begin] = update(schedule.items()[s], x);
      for(std::size_t s = begin; s < end; ++s)
        x[schedule.items()[s]] = value[s - begin];
    });
    EXPECT_FALSE(chunk_has_a_pair) << threads << " threads";
    EXPECT_FALSE(chunk_too_long) << threads << " threads";
    EXPECT_TRUE(std::equal(x.begin(), x.end(), expected.begin())) << threads << " threads";
  }
}

// On a triangulated grid numbered row by row, a window cut in the middle of a row starts behind the
// levels of that row's remainder in the window before; the schedule cuts its windows at the starts of
// rows (173 items per row, 18 windows of about 961 items), near their nominal size, as many as asked.
TEST(Solver, sweep_schedule_cuts_its_windows_at_the_starts_of_rows_of_a_grid)
{
  const std::size_t width = 173, rows = 100, n = width * rows, window = 1000, chunk = 32;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for(std::size_t i = 0; i < n; ++i)
  {
    if(i % width != width - 1)
      pairs.emplace_back(std::uint32_t(i), std::uint32_t(i + 1));
    if(i + width < n)
      pairs.emplace_back(std::uint32_t(i), std::uint32_t(i + width));
    if(i % width != width - 1 && i + width + 1 < n)
      pairs.emplace_back(std::uint32_t(i), std::uint32_t(i + width + 1));
  }
  for(unsigned threads : {1u, 2u, 3u})
  {
    const ARAP::internal::Sweep_schedule schedule(n, pairs, window, chunk, threads);
    // 17 windows of 1000 rounded up to a multiple of the threads.
    const std::size_t count = (17 + threads - 1) / threads * threads;
    ASSERT_EQ(schedule.num_windows(), count) << threads << " threads";
    EXPECT_EQ(schedule.window_begin(0), 0u);
    for(std::size_t w = 1; w < count; ++w)
    {
      // Each window ends within an eighth of its share of the items left to it and the windows after.
      const std::size_t first = schedule.window_begin(w - 1), begin = schedule.window_begin(w);
      const double share = double(n - first) / double(count - (w - 1));
      EXPECT_EQ(begin % width, 0u) << "window " << w << " of " << count;
      EXPECT_NEAR(double(begin - first), share, share / 8 + 1.0) << "window " << w - 1;
    }
  }
}

} // namespace
