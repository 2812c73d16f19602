// internal::Large_array, the storage of the solver's big arrays: contents kept across growth, copy
// and shrinking, and large blocks on huge page boundaries.
#include <ARAP/Solver/internal/Large_array.h>

#include <gtest/gtest.h>

#include <cstdint>

#include "cgal_free.h"

namespace {

TEST(Solver, large_arrays_keep_their_contents_and_put_large_blocks_on_huge_page_boundaries)
{
  // 8 MB: above the 4 MiB from which blocks are aligned for huge pages; then grown and shrunk.
  ARAP::internal::Large_array<double> a;
  a.resize(1u << 20);
  for(std::size_t k = 0; k < a.size(); ++k)
    a[k] = double(k);
#if defined(__linux__)
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a.data()) % (std::uintptr_t(2) << 20), 0u);
#endif
  a.resize(3u << 20);
  a.push_back(-1.0);
  ARAP::internal::Large_array<double> b = a;
  b.resize(10);
  b.shrink_to_fit();
  for(std::size_t k = 0; k < (1u << 20); ++k)
    ASSERT_EQ(a[k], double(k));
  EXPECT_EQ(a.back(), -1.0);
  for(std::size_t k = 0; k < b.size(); ++k)
    EXPECT_EQ(b[k], double(k));
  // Small blocks come from the ordinary allocator.
  ARAP::internal::Large_array<int> small(100, 7);
  EXPECT_EQ(small[99], 7);
}

} // namespace
