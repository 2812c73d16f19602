// What the implementation chooses must not change the result of the surface front: the number of
// threads, the layout of the cells' data, when the Gauss-Seidel sweep computes its fitting
// covariances, and which copy of the local step's kernels runs.
#include "support/kernel_isa_guard.h"
#include "support/surface_models.h"

#include <ARAP/Surface_deformation_3.h>

#include <cstddef>
#include <vector>

using namespace arap_test;

namespace {

// Both orders of SR-ARAP's rotation update, on the plane: 40k cells, so the Gauss-Seidel sweep spans
// several windows that threads take at once (internal::Sweep_schedule). The last run of each order
// sets it after preprocessing, so the cells' data is laid out for the other order.
TEST(Invariants, thread_count_does_not_change_the_result)
{
  const Model& m = model("plane");
  const ARAP::Smooth_rotation_update jacobi = ARAP::Smooth_rotation_update::jacobi,
                                     gauss_seidel = ARAP::Smooth_rotation_update::gauss_seidel;
  for(ARAP::Smooth_rotation_update order : {jacobi, gauss_seidel})
  {
    std::vector<std::vector<Point>> results;
    for(unsigned threads : {1u, 2u, 3u, 0u, 2u})
    {
      const bool other_layout = results.size() == 4;
      Mesh g = m.mesh;
      ARAP::Surface_deformation_3<Mesh, ARAP::SR_ARAP_tag> d(g, ARAP::parameters::threads(threads));
      d.set_smooth_rotation_update(other_layout ? (order == jacobi ? gauss_seidel : jacobi) : order);
      select(d, m, g);
      ASSERT_TRUE(d.preprocess());
      d.set_smooth_rotation_update(order);
      set_targets(d, m, g);
      ASSERT_TRUE(d.deform(10, 0));
      results.push_back(positions(g));
    }
    for(std::size_t k = 1; k < results.size(); ++k)
      EXPECT_TRUE(same_bits(results[0], results[k])) << int(order) << ", run " << k;
  }
}

// The cylinder deformed by `iterations` plain rounds of energy Tag with the kernels of `isa`.
template <class Tag>
std::vector<Point> deformed_with(ARAP::internal::Kernel_isa isa, unsigned iterations)
{
  const Kernel_isa_guard guard(isa);
  const Model& m = model("cylinder");
  Mesh g = m.mesh;
  ARAP::Surface_deformation_3<Mesh, Tag> d(g);
  d.set_smooth_rotation_update(ARAP::Smooth_rotation_update::gauss_seidel);
  select(d, m, g);
  set_targets(d, m, g);
  EXPECT_TRUE(d.deform(iterations, 0));
  return positions(g);
}

TEST(Invariants, gauss_seidel_gives_the_same_bits_with_its_fitting_covariances_first_or_per_batch)
{
  // Small meshes compute all fitting covariances before the sweep, large ones in each batch: the same
  // operations, so the same bits, for plain rounds and for Anderson's (which also ask the energies).
  const Model& m = model("cylinder");
  auto deformed = [&](std::size_t fits_first_bytes, ARAP::Acceleration a) {
    const std::size_t saved = ARAP::internal::gauss_seidel_fits_first_bytes();
    ARAP::internal::gauss_seidel_fits_first_bytes() = fits_first_bytes;
    Mesh g = m.mesh;
    ARAP::Surface_deformation_3<Mesh, ARAP::SR_ARAP_tag> d(g, ARAP::parameters::acceleration(a));
    d.set_smooth_rotation_update(ARAP::Smooth_rotation_update::gauss_seidel);
    select(d, m, g);
    set_targets(d, m, g);
    EXPECT_TRUE(d.deform(30, 0));
    ARAP::internal::gauss_seidel_fits_first_bytes() = saved;
    return positions(g);
  };
  for(const ARAP::Acceleration a : {ARAP::Acceleration::none, ARAP::Acceleration::anderson})
  {
    const std::vector<Point> first = deformed(std::size_t(-1), a), per_batch = deformed(0, a);
    ASSERT_EQ(first.size(), per_batch.size());
    for(std::size_t v = 0; v < first.size(); ++v)
      ASSERT_EQ(first[v], per_batch[v]) << v;
    EXPECT_GT(max_deviation(first, positions(m.mesh)), 0.0); // the rounds moved the mesh
  }
}

// The whole deformations, through both local steps (Gauss-Seidel sweep, independent cells), with the
// AVX2 copy of the kernels and with the baseline copy. (The batched rotations alone are compared in
// test/solver/closest_rotations.cpp.)
TEST(Invariants, the_avx2_copy_of_the_local_step_computes_what_the_baseline_computes)
{
  if(!ARAP::internal::processor_has_avx2_fma())
    GTEST_SKIP() << "no AVX2 copy in this build, or no AVX2 and FMA on this processor";
  using ARAP::internal::Kernel_isa;
  ASSERT_TRUE(ARAP::internal::use_avx2_copy());
  const double diagonal = bbox_diagonal(model("cylinder").mesh);
  EXPECT_LE(max_deviation(deformed_with<ARAP::SR_ARAP_tag>(Kernel_isa::baseline, 30),
                          deformed_with<ARAP::SR_ARAP_tag>(Kernel_isa::automatic, 30)) / diagonal,
            1e-11);
  EXPECT_LE(max_deviation(deformed_with<ARAP::Spokes_and_rims_tag>(Kernel_isa::baseline, 30),
                          deformed_with<ARAP::Spokes_and_rims_tag>(Kernel_isa::automatic, 30)) / diagonal,
            1e-11);
}

} // namespace
