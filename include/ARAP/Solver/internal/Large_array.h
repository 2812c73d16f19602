// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_LARGE_ARRAY_H
#define ARAP_INTERNAL_LARGE_ARRAY_H

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace ARAP {
namespace internal {

/// The size of a transparent huge page on x86-64 and most Linux systems.
constexpr std::size_t huge_page = std::size_t(2) << 20;

/// Offers the 2 MiB-aligned pages inside `[p, p + bytes)`, allocated elsewhere and not yet touched,
/// to the kernel as transparent huge pages (as `Large_allocator` does for its own blocks).
inline void advise_huge_pages(void* p, std::size_t bytes) noexcept
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(p) + huge_page - 1) / huge_page * huge_page;
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(p) + bytes) / huge_page * huge_page;
  if(end > begin)
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

/// \brief The allocator of the solver's largest arrays (the Cholesky factor's entries): elements are
/// left uninitialised by `resize()`, and on Linux blocks of 4 MiB and more are aligned to 2 MiB and
/// offered to the kernel as transparent huge pages.
///
/// Both are about the first touch of memory, which dominates the preprocessing of large meshes on
/// virtual machines, where a page fault costs more than the arithmetic that fills the page (see
/// doc/benchmarks.md): a zero-filling `resize()` touches every page on one thread before the
/// parallel factorization writes it again, and a huge page takes one fault instead of 512. Where
/// huge pages are disabled (`never`), `madvise` fails harmlessly and the pages are ordinary ones.
template <class T>
class Large_allocator
{
  static_assert(std::is_trivially_copyable<T>::value, "large arrays hold plain numbers");

public:
  typedef T value_type;

  Large_allocator() = default;
  template <class U>
  Large_allocator(const Large_allocator<U>&) noexcept
  {
  }

  T* allocate(std::size_t n)
  {
    if(n > std::size_t(-1) / sizeof(T))
      throw std::bad_alloc();
    const std::size_t bytes = n * sizeof(T);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if(bytes >= huge_threshold)
    {
      const std::size_t rounded = (bytes + huge_page - 1) / huge_page * huge_page;
      void* p = std::aligned_alloc(huge_page, rounded);
      if(p == nullptr)
        throw std::bad_alloc();
      advise_huge_pages(p, rounded); // advice only: on failure the pages stay ordinary
      return static_cast<T*>(p);
    }
#endif
    return std::allocator<T>().allocate(n);
  }

  void deallocate(T* p, std::size_t n) noexcept
  {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if(n * sizeof(T) >= huge_threshold)
    {
      std::free(p);
      return;
    }
#endif
    std::allocator<T>().deallocate(p, n);
  }

  /// Default-initialisation: `resize(n)` leaves the new elements as the memory had them.
  template <class U>
  void construct(U* p) noexcept
  {
    ::new(static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args)
  {
    ::new(static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }

  template <class U>
  bool operator==(const Large_allocator<U>&) const noexcept
  {
    return true;
  }
  template <class U>
  bool operator!=(const Large_allocator<U>&) const noexcept
  {
    return false;
  }

private:
  static constexpr std::size_t huge_threshold = std::size_t(4) << 20;
};

/// A vector whose `resize()` does not initialise, in `Large_allocator`'s memory.
template <class T>
using Large_array = std::vector<T, Large_allocator<T>>;

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_LARGE_ARRAY_H
