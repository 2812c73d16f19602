// The distance stopping rule (Solver_options::converge_to) on hand-made terms: a rigid motion of
// the constraints converges in one round and the next confirms it; the stopping round does not
// depend on the scale or the numbering of the points; each stop reason is reported.
#include <ARAP/Solver/Local_global_solver.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <vector>

#include "lattice_block.h"

#include "cgal_free.h"

namespace {

typedef ARAP::Local_global_solver<> Solver;
using namespace lattice_block;

const ARAP::Acceleration every_acceleration[] = {ARAP::Acceleration::none, ARAP::Acceleration::anderson,
                                                 ARAP::Acceleration::lbfgs, ARAP::Acceleration::newton,
                                                 ARAP::Acceleration::newton_krylov, ARAP::Acceleration::automatic};

TEST(Stopping_rule, a_translation_of_every_constraint_converges_in_one_round)
{
  const Block b = make_block(identity_labels(), 1.0);
  const Eigen::Vector3d shift(0.3, -2.0, 0.7);
  Solver::Positions start = b.rest;
  for(std::size_t c = 0; c < start.size(); ++c)
    if(!b.is_free[c])
      start[c] += shift;
  for(ARAP::Acceleration a : every_acceleration)
  {
    Solver::Positions q;
    const ARAP::Run_report r = run_block(b, start, a, 1e-8, 100, 0, &q);
    ASSERT_TRUE(r.status);
    // The first round lands on the rigid image; the second moves nothing, which the rule reads.
    EXPECT_EQ(r.iterations, 2u) << "acceleration " << int(a);
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(r.stop, ARAP::Stop_reason::distance_rule);
    EXPECT_LE(r.estimated_distance, 1e-8);
    EXPECT_LE(r.gradient_norm, 1e-12);
    ASSERT_EQ(r.distance_trace.size(), 2u);
    EXPECT_TRUE(std::isinf(r.distance_trace[0])); // one round gives no rate
    for(std::size_t c = 0; c < q.size(); ++c)
      EXPECT_LE((q[c] - (b.rest[c] + shift)).norm(), 1e-12);
  }
}

TEST(Stopping_rule, a_rigid_motion_started_at_its_rotations_converges_in_one_round)
{
  const Block b = make_block(identity_labels(), 1.0);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.2, 1, 0.3).normalized()).toRotationMatrix();
  Solver::Positions start = b.rest;
  for(std::size_t c = 0; c < start.size(); ++c)
    if(!b.is_free[c])
      start[c] = turn * b.rest[c];
  ARAP::Solver_options options;
  options.converge_to = 1e-8;
  Solver solver(options);
  ASSERT_TRUE(solver.factor(b.terms, b.rest, b.is_free));
  Solver::Positions q = start;
  Solver::Rotations R(b.terms.num_cells(), turn);
  const ARAP::Run_report r = solver.run(q, R, 100, 0);
  ASSERT_TRUE(r.status);
  EXPECT_EQ(r.iterations, 2u);
  EXPECT_EQ(r.stop, ARAP::Stop_reason::distance_rule);
  for(std::size_t c = 0; c < q.size(); ++c)
    EXPECT_LE((q[c] - turn * b.rest[c]).norm(), 1e-12);
}

TEST(Stopping_rule, scaled_and_relabelled_blocks_stop_at_the_same_round)
{
  // A relabelling that interleaves the layers, so that neither the points nor the cells keep their order.
  std::vector<std::uint32_t> shuffled = identity_labels();
  for(std::uint32_t k = 0; k < shuffled.size(); ++k)
    shuffled[k] = (k * 37u) % 96u;
  for(ARAP::Acceleration a : every_acceleration)
  {
    unsigned rounds[3];
    double distances[3];
    int v = 0;
    for(const auto& [labels, scale] : {std::pair<std::vector<std::uint32_t>, double>{identity_labels(), 1.0},
                                       {identity_labels(), 250.0},
                                       {shuffled, 1.0}})
    {
      const Block b = make_block(labels, scale);
      const ARAP::Run_report r = run_block(b, bent_targets(b, scale), a, 1e-5, 5000, 0);
      ASSERT_TRUE(r.status);
      EXPECT_EQ(r.stop, ARAP::Stop_reason::distance_rule);
      rounds[v] = r.iterations;
      distances[v] = r.estimated_distance;
      ++v;
    }
    EXPECT_GT(rounds[0], 3u) << "acceleration " << int(a);
    EXPECT_EQ(rounds[1], rounds[0]) << "scaled, acceleration " << int(a);
    EXPECT_EQ(rounds[2], rounds[0]) << "relabelled, acceleration " << int(a);
    // The estimates agree to their rounding: after Newton steps they reach round-off (1e-14 to 1e-9
    // here, where the summation order of a relabelling shows), three orders below the bound.
    EXPECT_NEAR(distances[1], distances[0], 1e-6 * distances[0] + 1e-8);
    EXPECT_NEAR(distances[2], distances[0], 1e-6 * distances[0] + 1e-8);
  }
}

// Anderson's rounds on the positions and the rotations (a smoothness term) weigh the rotations by
// the diagonal: a scaled block runs the same rounds, and a relabelled one too (the Jacobi order reads
// the previous rotations, whatever the numbering), both to the same stop.
TEST(Stopping_rule, scaled_and_relabelled_smooth_blocks_stop_at_the_same_round)
{
  std::vector<std::uint32_t> shuffled = identity_labels();
  for(std::uint32_t k = 0; k < shuffled.size(); ++k)
    shuffled[k] = (k * 37u) % 96u;
  unsigned rounds[3];
  Solver::Positions results[3];
  int v = 0;
  for(const auto& [labels, scale] : {std::pair<std::vector<std::uint32_t>, double>{identity_labels(), 1.0},
                                     {identity_labels(), 250.0},
                                     {shuffled, 1.0}})
  {
    const Block b = make_block(labels, scale, 2.0);
    ASSERT_TRUE(b.terms.has_smoothness());
    const ARAP::Run_report r = run_block(b, bent_targets(b, scale), ARAP::Acceleration::automatic, 1e-6, 5000, 0, &results[v]);
    ASSERT_TRUE(r.status);
    EXPECT_EQ(r.stop, ARAP::Stop_reason::distance_rule);
    rounds[v] = r.iterations;
    ++v;
  }
  EXPECT_GT(rounds[0], 3u);
  EXPECT_EQ(rounds[1], rounds[0]) << "scaled";
  EXPECT_EQ(rounds[2], rounds[0]) << "relabelled";
  const Block b = make_block(identity_labels(), 1.0);
  const double diagonal = ARAP::internal::bounding_box_diagonal(b.rest);
  for(std::size_t k = 0; k < b.rest.size(); ++k)
  {
    EXPECT_LE((results[1][k] / 250.0 - results[0][k]).norm(), 1e-9 * diagonal) << k;
    EXPECT_LE((results[2][shuffled[k]] - results[0][k]).norm(), 1e-9 * diagonal) << k;
  }
}

TEST(Stopping_rule, the_estimate_bounds_the_distance_to_the_minimum)
{
  const Block b = make_block(identity_labels(), 1.0);
  const Solver::Positions start = bent_targets(b, 1.0);
  Solver::Positions minimum, q;
  ASSERT_TRUE(run_block(b, start, ARAP::Acceleration::newton, 0, 5000, 1e-15, &minimum).status);
  const double diagonal = ARAP::internal::bounding_box_diagonal(b.rest);
  for(ARAP::Acceleration a : every_acceleration)
  {
    const ARAP::Run_report r = run_block(b, start, a, 1e-4, 5000, 0, &q);
    double distance = 0;
    for(std::size_t c = 0; c < q.size(); ++c)
      distance = std::max(distance, (q[c] - minimum[c]).norm() / diagonal);
    EXPECT_EQ(r.stop, ARAP::Stop_reason::distance_rule);
    EXPECT_LE(distance, 1e-4) << "acceleration " << int(a) << ", " << r.iterations << " rounds";
  }
}

TEST(Stopping_rule, each_stop_reason_is_reported)
{
  const Block b = make_block(identity_labels(), 1.0);
  const Solver::Positions start = bent_targets(b, 1.0);
  for(ARAP::Acceleration a : every_acceleration)
  {
    // The budget runs out first: the report says how far the estimate still is.
    const ARAP::Run_report budget = run_block(b, start, a, 1e-12, 4, 0);
    EXPECT_EQ(budget.stop, ARAP::Stop_reason::budget);
    EXPECT_FALSE(budget.converged);
    EXPECT_EQ(budget.iterations, 4u);
    EXPECT_GT(budget.estimated_distance, 1e-12);
    EXPECT_TRUE(std::isfinite(budget.estimated_distance));
    EXPECT_GT(budget.gradient_norm, 0);
    // CGAL's rule, without the distance rule.
    const ARAP::Run_report energy = run_block(b, start, a, 0, 5000, 1e-3);
    EXPECT_EQ(energy.stop, ARAP::Stop_reason::energy_rule);
    EXPECT_TRUE(energy.converged);
    // The distance rule.
    const ARAP::Run_report distance = run_block(b, start, a, 1e-3, 5000, 0);
    EXPECT_EQ(distance.stop, ARAP::Stop_reason::distance_rule);
    EXPECT_TRUE(distance.converged);
    EXPECT_LE(distance.estimated_distance, 1e-3);
    // A target that makes the solve non-finite fails, and says so.
    Solver::Positions bad = start;
    bad[b.rest.size() - 1] = Eigen::Vector3d(std::numeric_limits<double>::max(), 0, 0);
    bad[b.rest.size() - 2] = Eigen::Vector3d(-std::numeric_limits<double>::max(), 0, 0);
    const ARAP::Run_report failed = run_block(b, bad, a, 1e-3, 50, 0);
    EXPECT_FALSE(failed.status);
    EXPECT_EQ(failed.stop, ARAP::Stop_reason::failed);
    EXPECT_FALSE(failed.converged);
  }
  EXPECT_STREQ(ARAP::to_string(ARAP::Stop_reason::distance_rule), "distance_rule");
}

// The interrupt stops a run between rounds, from the second on, with the shape of the rounds done:
// a run interrupted at its third call (after round 4) is the run of a budget of 4 rounds, and it is
// never asked after the last round.
TEST(Stopping_rule, an_interrupt_stops_between_rounds_with_the_rounds_done)
{
  const Block b = make_block(identity_labels(), 1.0);
  const Solver::Positions start = bent_targets(b, 1.0);
  for(ARAP::Acceleration a : every_acceleration)
  {
    unsigned calls = 0;
    Solver::Positions cut, budget;
    const ARAP::Run_report r = run_block(b, start, a, 1e-12, 5000, 0, &cut, [&] { return ++calls == 3; });
    EXPECT_EQ(r.stop, ARAP::Stop_reason::interrupted) << int(a);
    EXPECT_FALSE(r.converged) << int(a);
    EXPECT_EQ(r.iterations, 4u) << int(a);
    EXPECT_EQ(calls, 3u) << int(a);
    const ARAP::Run_report four = run_block(b, start, a, 1e-12, 4, 0, &budget);
    EXPECT_EQ(four.stop, ARAP::Stop_reason::budget) << int(a);
    double largest = 0;
    for(std::size_t k = 0; k < cut.size(); ++k)
      largest = (std::max)(largest, (cut[k] - budget[k]).norm());
    EXPECT_EQ(largest, 0.0) << int(a);
    double moved = 0;
    for(std::size_t k = 0; k < cut.size(); ++k)
      moved = (std::max)(moved, (cut[k] - start[k]).norm());
    EXPECT_GT(moved, 1e-3) << int(a);

    calls = 0;
    const ARAP::Run_report never = run_block(b, start, a, 1e-12, 4, 0, nullptr, [&] {
      ++calls;
      return false;
    });
    EXPECT_EQ(never.stop, ARAP::Stop_reason::budget) << int(a);
    EXPECT_EQ(calls, 2u) << int(a); // after rounds 2 and 3
  }
  EXPECT_STREQ(ARAP::to_string(ARAP::Stop_reason::interrupted), "interrupted");
}

// Asked inside rounds too (Solver_options::interrupt_inside_rounds), the interrupt cuts a truncated
// Newton round's solve between its conjugate-gradient steps, and the run ends without that round.
// Between rounds only, an interrupt true at its fifth call stops the run after round 6; inside them it
// is asked more often (more calls than the rounds left behind, so some came from inside a solve), the
// run stops sooner, and its shape is that of a run given exactly the rounds it kept. A plain run has
// no steps inside its rounds: inside or not, the interrupt stops it after round 2.
TEST(Stopping_rule, an_interrupt_inside_rounds_cuts_a_truncated_newton_solve_and_drops_its_round)
{
  const Block b = make_block(identity_labels(), 1.0);
  const Solver::Positions start = bent_targets(b, 1.0);
  const ARAP::Acceleration nk = ARAP::Acceleration::newton_krylov;
  unsigned calls = 0;
  const ARAP::Run_report between = run_block(b, start, nk, 1e-12, 5000, 0, nullptr, [&] { return ++calls == 5; });
  EXPECT_EQ(between.iterations, 6u);
  calls = 0;
  Solver::Positions cut, kept;
  const ARAP::Run_report r = run_block(b, start, nk, 1e-12, 5000, 0, &cut, [&] { return ++calls == 5; }, true);
  ASSERT_TRUE(r.status);
  EXPECT_EQ(r.stop, ARAP::Stop_reason::interrupted);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(calls, 5u);
  EXPECT_LT(r.iterations, 6u);
  EXPECT_GE(calls, r.iterations); // at most r.iterations - 1 calls were between rounds
  const ARAP::Run_report budget = run_block(b, start, nk, 1e-12, r.iterations, 0, &kept);
  EXPECT_EQ(budget.stop, ARAP::Stop_reason::budget);
  double largest = 0;
  for(std::size_t k = 0; k < cut.size(); ++k)
    largest = (std::max)(largest, (cut[k] - kept[k]).norm());
  EXPECT_EQ(largest, 0.0);
  const ARAP::Run_report plain = run_block(b, start, ARAP::Acceleration::none, 1e-12, 5000, 0, nullptr,
                                           [] { return true; }, true);
  EXPECT_EQ(plain.iterations, 2u);
  EXPECT_EQ(plain.stop, ARAP::Stop_reason::interrupted);
}

} // namespace

// A stalled extrapolation moves the points little whatever their distance: a rate read from two such
// rounds is tiny, and the plain round's residual (half of it, less the move, is a lower bound of the
// distance for a contraction) must keep the estimate from calling that converged.
TEST(Stopping_rule, the_residual_keeps_a_stalled_round_from_a_small_estimate)
{
  const double diagonal = 4.0;
  ARAP::internal::Distance_estimate stalled(diagonal), unknown(diagonal);
  stalled.add_round(1.0, false, 1.0);
  unknown.add_round(1.0, false);
  // The second round moved 1e-6 of what the first did, though x - G(x) was 1e-2 of the diagonal long.
  stalled.add_round(1e-6, false, 0.04);
  unknown.add_round(1e-6, false);
  // Four more such rounds fill the window: the rate is then 1e-6, and the estimate tiny without the
  // residual.
  for(int k = 0; k < 4; ++k)
  {
    stalled.add_round(1e-6 * std::pow(1e-6, k + 1), false, 0.04);
    unknown.add_round(1e-6 * std::pow(1e-6, k + 1), false);
  }
  const double move = std::pow(1e-6, 5) / diagonal;
  EXPECT_LT(unknown.estimate(), 1e-30);
  EXPECT_DOUBLE_EQ(stalled.estimate(), 0.5 * 0.04 / diagonal - move);
  // A residual below twice the rate's estimate changes nothing.
  ARAP::internal::Distance_estimate small(diagonal);
  for(int k = 0; k < 6; ++k)
    small.add_round(std::pow(0.5, k), false, 1e-9);
  EXPECT_DOUBLE_EQ(small.estimate(), std::pow(0.5, 5) / diagonal * 0.5 / (1 - 0.5));
}

// The first rounds' ratios say little about the rate that follows: a large first move and a tiny
// second one must not stop the run before the window of ratios is full.
TEST(Stopping_rule, the_rate_is_unknown_until_the_window_is_full)
{
  ARAP::internal::Distance_estimate e(1.0);
  e.add_round(0.1, false);
  e.add_round(1e-4, false);
  const double max_rate = ARAP::internal::Distance_estimate::max_rate;
  EXPECT_DOUBLE_EQ(e.estimate(), 1e-4 * max_rate / (1 - max_rate));
  for(std::size_t k = 2; k < ARAP::internal::Distance_estimate::window; ++k)
    e.add_round(1e-4, false);
  EXPECT_DOUBLE_EQ(e.estimate(), 1e-4 * max_rate / (1 - max_rate));
  e.add_round(1e-4 * 0.5, false);
  // Window full: the largest of the last five ratios (1, 1, 1, 1, 0.5) is 1, counted as max_rate.
  EXPECT_DOUBLE_EQ(e.estimate(), 0.5e-4 * max_rate / (1 - max_rate));
  for(int k = 0; k < 5; ++k)
    e.add_round(0.5e-4 * std::pow(0.5, k + 1), false);
  EXPECT_DOUBLE_EQ(e.estimate(), 0.5e-4 * std::pow(0.5, 5) * 0.5 / (1 - 0.5));
}
