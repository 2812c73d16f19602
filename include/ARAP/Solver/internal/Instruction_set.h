// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_INSTRUCTION_SET_H
#define ARAP_INTERNAL_INSTRUCTION_SET_H

// The local step's kernels (covariances, batched closest rotations) are compiled twice on x86-64 with
// GCC or Clang: for the instruction set the including program is built for, and for AVX2 with FMA,
// picked at run time when the processor has them. A package built for the baseline x86-64 (SSE2, as
// Debian builds) then runs them with 4-wide vectors and fused multiply-adds where it can
// (doc/acceleration.md, "The closest rotation").
//
// ARAP_TARGET_AVX2 marks the AVX2 copy of a function; ARAP_FORCE_INLINE marks the code it must carry
// inlined (a function that is called instead of inlined runs the baseline code). Define
// ARAP_NO_RUNTIME_DISPATCH to compile the baseline only. Built with -mavx2 -mfma (or -march=native on
// such a processor), the baseline is the AVX2 code, and there is no second copy.

#if defined(__GNUC__) && defined(__x86_64__) && !(defined(__AVX2__) && defined(__FMA__)) && \
  !defined(ARAP_NO_RUNTIME_DISPATCH)
#define ARAP_HAS_AVX2_COPY 1
#define ARAP_TARGET_AVX2 __attribute__((target("avx2,fma")))
#else
#define ARAP_HAS_AVX2_COPY 0
#define ARAP_TARGET_AVX2
#endif

#if defined(__GNUC__)
#define ARAP_FORCE_INLINE inline __attribute__((always_inline))
#else
#define ARAP_FORCE_INLINE inline
#endif

namespace ARAP {
namespace internal {

/// Which copy of the dispatched kernels runs.
enum class Kernel_isa
{
  automatic, ///< AVX2 with FMA if there is such a copy and the processor has them, the baseline otherwise
  baseline   ///< the instruction set the program was compiled for
};

/// The choice every dispatched kernel reads; `Kernel_isa::automatic` unless changed (tests compare the
/// copies). Changing it while a deformation runs on another thread is a data race.
inline Kernel_isa& kernel_isa_choice()
{
  static Kernel_isa choice = Kernel_isa::automatic;
  return choice;
}

/// Whether the processor runs AVX2 and FMA instructions (false where there is no AVX2 copy).
inline bool processor_has_avx2_fma()
{
#if ARAP_HAS_AVX2_COPY
  static const bool has = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }();
  return has;
#else
  return false;
#endif
}

/// Whether the dispatched kernels run their AVX2 copy now.
inline bool use_avx2_copy() { return kernel_isa_choice() != Kernel_isa::baseline && processor_has_avx2_fma(); }

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_INSTRUCTION_SET_H
