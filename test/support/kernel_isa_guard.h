// Sets the instruction set of the local step's kernels for the life of the guard, so that a test can
// run the baseline copy and the AVX2 copy side by side. Needs no CGAL: the solver tests use it too.
#ifndef ARAP_TEST_KERNEL_ISA_GUARD_H
#define ARAP_TEST_KERNEL_ISA_GUARD_H

#include <ARAP/Solver/internal/Instruction_set.h>

namespace arap_test {

struct Kernel_isa_guard
{
  explicit Kernel_isa_guard(ARAP::internal::Kernel_isa isa) { ARAP::internal::kernel_isa_choice() = isa; }
  ~Kernel_isa_guard() { ARAP::internal::kernel_isa_choice() = ARAP::internal::Kernel_isa::automatic; }
  Kernel_isa_guard(const Kernel_isa_guard&) = delete;
  Kernel_isa_guard& operator=(const Kernel_isa_guard&) = delete;
};

} // namespace arap_test

#endif
