// The accelerations of the surface front (Anderson, L-BFGS, Newton): each lowers the energy at every
// round and reaches the same shape, Newton's rounds converge quadratically, and smooth rotations run
// Anderson for all three.
#include "support/surface_models.h"

#include <ARAP/Surface_deformation_3.h>

#include <cstddef>
#include <string>
#include <vector>

using namespace arap_test;

namespace {

// Anderson, L-BFGS and Newton rounds lower the energy at every round and reach the same converged
// shape; Newton's rounds, once the Hessian is positive definite, need far fewer rounds to get there.
ARAP::Run_report accelerated_run(const Model& m, ARAP::Acceleration a, unsigned iterations, double tolerance, Mesh& g)
{
  g = m.mesh;
  ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_and_rims_tag> d(g, ARAP::parameters::acceleration(a));
  select(d, m, g);
  set_targets(d, m, g);
  d.set_record_energy(true);
  EXPECT_TRUE(d.deform(iterations, tolerance));
  const std::vector<double>& e = d.last_run().energy_trace;
  for(std::size_t k = 1; k < e.size(); ++k)
    EXPECT_LE(e[k], e[k - 1] * (1 + 1e-12)) << "acceleration " << int(a) << " round " << k;
  return d.last_run();
}

TEST(Accelerated, every_method_lowers_the_energy_and_reaches_the_same_shape)
{
  const Model& m = model("cactus");
  const double diagonal = bbox_diagonal(m.mesh);
  Mesh anderson, lbfgs, newton;
  const ARAP::Run_report ra = accelerated_run(m, ARAP::Acceleration::anderson, 5000, 1e-13, anderson);
  const ARAP::Run_report rl = accelerated_run(m, ARAP::Acceleration::lbfgs, 5000, 1e-13, lbfgs);
  const ARAP::Run_report rn = accelerated_run(m, ARAP::Acceleration::newton, 5000, 1e-13, newton);
  EXPECT_TRUE(ra.converged && rl.converged && rn.converged);
  EXPECT_EQ(ra.newton_rounds + rl.newton_rounds, 0u);
  EXPECT_GT(rn.newton_rounds, 0u);
  // A relative energy change of 1e-13 leaves each within about 1e-6 of the diagonal of the minimum
  // (measured: 4e-7 to 1e-6 between them); 1e-5 is ten times finer than the benchmark's 1e-4.
  EXPECT_LT(max_deviation(positions(lbfgs), positions(newton)) / diagonal, 1e-5);
  EXPECT_LT(max_deviation(positions(anderson), positions(newton)) / diagonal, 1e-5);
  EXPECT_NEAR(rl.energy_trace.back(), ra.energy_trace.back(), 1e-9 * ra.energy_trace.back());
  EXPECT_NEAR(rn.energy_trace.back(), ra.energy_trace.back(), 1e-9 * ra.energy_trace.back());
  // L-BFGS reaches it in fewer rounds than Anderson's plateau allows, Newton in fewer still.
  EXPECT_LT(rl.iterations, ra.iterations);
  EXPECT_LT(rn.iterations, rl.iterations);
}

// Newton's rounds converge quadratically: once they run, the energy's distance to its final value
// shrinks by far more than a constant factor per round (L-BFGS's rounds, near the same point, by
// about a constant one), which a wrong Hessian would not give.
TEST(Accelerated, newton_rounds_converge_quadratically)
{
  const Model& m = model("cactus");
  Mesh g;
  const ARAP::Run_report r = accelerated_run(m, ARAP::Acceleration::newton, 5000, 1e-13, g);
  ASSERT_GT(r.newton_rounds, 2u);
  const std::vector<double>& e = r.energy_trace;
  const double last = e.back();
  // The first gap below 1e-6 of the energy and the gap two rounds later.
  std::size_t k = 0;
  while(k + 2 < e.size() && e[k] - last > 1e-6 * last)
    ++k;
  ASSERT_LT(k + 2, e.size());
  EXPECT_LT(e[k + 2] - last, 1e-3 * (e[k] - last)) << "round " << k << " of " << e.size();
}

// Truncated Newton rounds (conjugate gradients, no factorization of the Hessian) reach exact
// Newton's minimum on a Botsch08 model to 1e-8 of the diagonal, both run to the distance rule at
// 1e-11, lowering the energy at every round, and say what they did.
TEST(Accelerated, truncated_newton_reaches_exact_newtons_shape)
{
  const Model& m = model("cylinder");
  const double diagonal = bbox_diagonal(m.mesh);
  std::vector<Point> results[2];
  ARAP::Run_report reports[2];
  int k = 0;
  for(ARAP::Acceleration a : {ARAP::Acceleration::newton, ARAP::Acceleration::newton_krylov})
  {
    Mesh g = m.mesh;
    ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_and_rims_tag> d(
      g, ARAP::parameters::acceleration(a, ARAP::parameters::converge_to(1e-11)));
    select(d, m, g);
    set_targets(d, m, g);
    d.set_record_energy(true);
    ASSERT_TRUE(d.deform(5000, 0));
    reports[k] = d.last_run();
    EXPECT_EQ(reports[k].stop, ARAP::Stop_reason::distance_rule);
    const std::vector<double>& e = reports[k].energy_trace;
    for(std::size_t r = 1; r < e.size(); ++r)
      EXPECT_LE(e[r], e[r - 1] * (1 + 1e-12)) << "acceleration " << int(a) << " round " << r;
    results[k++] = positions(g);
  }
  EXPECT_LE(max_deviation(results[0], results[1]) / diagonal, 1e-8);
  const ARAP::Run_report& r = reports[1];
  EXPECT_EQ(r.newton_rounds, 0u);
  EXPECT_GT(r.newton_krylov_rounds, r.iterations / 2);
  EXPECT_GE(r.cg_iterations, r.newton_krylov_rounds);
  EXPECT_GE(r.hessian_products, r.cg_iterations);
  // Stationary at the stop: the plain residual is within the bound.
  EXPECT_LE(r.gradient_norm, 1e-11);
}

TEST(Accelerated, smooth_rotations_run_anderson_for_lbfgs_and_newton)
{
  const Model& m = model("cactus");
  std::vector<Mesh> results;
  for(ARAP::Acceleration a : {ARAP::Acceleration::anderson, ARAP::Acceleration::lbfgs, ARAP::Acceleration::newton,
                              ARAP::Acceleration::newton_krylov})
  {
    Mesh g = m.mesh;
    ARAP::Surface_deformation_3<Mesh, ARAP::SR_ARAP_tag> d(g, ARAP::parameters::acceleration(a));
    select(d, m, g);
    set_targets(d, m, g);
    ASSERT_TRUE(d.deform(60, 0));
    EXPECT_EQ(d.last_run().newton_rounds + d.last_run().newton_krylov_rounds, 0u);
    results.push_back(g);
  }
  for(std::size_t k = 1; k < results.size(); ++k)
    EXPECT_EQ(max_deviation(positions(results[0]), positions(results[k])), 0.0);
}

// The default of the tool and the recommended one of the library (Acceleration::automatic, the
// distance rule at 1e-4) stops within 1e-4 of the diagonal of the minimum on the four Botsch08
// models. The minimum is Newton's rounds continued from the result to a relative energy change of
// 1e-13 (a second deform() goes on from the first one's positions).
TEST(Accelerated, the_default_run_stops_within_its_bound_of_the_minimum)
{
  for(const char* name : {"cactus", "cylinder", "bar", "plane"})
  {
    const Model& m = model(name);
    Mesh g = m.mesh;
    ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_and_rims_tag> d(
      g, ARAP::parameters::acceleration(ARAP::Acceleration::automatic,
                                        ARAP::parameters::converge_to(ARAP::recommended_converge_to)));
    select(d, m, g);
    set_targets(d, m, g);
    ASSERT_TRUE(d.deform(1000, 0));
    const ARAP::Run_report run = d.last_run();
    EXPECT_EQ(run.stop, ARAP::Stop_reason::distance_rule) << name;
    EXPECT_LE(run.estimated_distance, ARAP::recommended_converge_to) << name;
    const std::vector<Point> result = positions(g);
    d.set_acceleration(ARAP::Acceleration::newton);
    d.set_converge_to(0);
    ASSERT_TRUE(d.deform(5000, 1e-13));
    EXPECT_EQ(d.last_run().stop, ARAP::Stop_reason::energy_rule) << name;
    EXPECT_LE(max_deviation(result, positions(g)) / bbox_diagonal(m.mesh), ARAP::recommended_converge_to)
      << name << ": " << run.iterations << " rounds, estimated " << run.estimated_distance;
  }
}

// SR-ARAP's default run (Acceleration::automatic is Anderson's rounds on the positions and the
// rotations, the distance rule at 1e-4) stops within 1e-4 of the diagonal of the map's fixed point,
// in CGAL's order and in the parallel one. The fixed point is the same rounds continued from the
// result with the rule at 1e-9, where the plain round's residual is below 1e-10 of the diagonal: a
// residual that small, at the plain rounds' slowest contraction (measured: 1e-7 of residual for 2e-4
// of distance on the cactus), leaves the reference within 1e-6 of the fixed point.
TEST(Accelerated, sr_arap_default_run_stops_within_its_bound_of_the_fixed_point)
{
  for(const char* name : {"cactus", "cylinder", "bar"})
    for(ARAP::Smooth_rotation_update order :
        {ARAP::Smooth_rotation_update::jacobi, ARAP::Smooth_rotation_update::gauss_seidel})
    {
      const Model& m = model(name);
      Mesh g = m.mesh;
      ARAP::Surface_deformation_3<Mesh, ARAP::SR_ARAP_tag> d(
        g, ARAP::parameters::acceleration(
             ARAP::Acceleration::automatic,
             ARAP::parameters::converge_to(ARAP::recommended_converge_to, ARAP::parameters::smooth_rotation_update(order))));
      select(d, m, g);
      set_targets(d, m, g);
      ASSERT_TRUE(d.deform(1000, 0));
      const ARAP::Run_report run = d.last_run();
      const std::string what = std::string(name) + (order == ARAP::Smooth_rotation_update::jacobi ? " jacobi" : " gauss-seidel");
      const std::vector<Point> result = positions(g);
      d.set_converge_to(1e-9);
      ASSERT_TRUE(d.deform(20000, 0));
      ASSERT_EQ(d.last_run().stop, ARAP::Stop_reason::distance_rule) << what;
      ASSERT_LT(d.last_run().gradient_norm, 1e-10) << what;
      const double distance = max_deviation(result, positions(g)) / bbox_diagonal(m.mesh);
      EXPECT_LE(distance, ARAP::recommended_converge_to)
        << what << ": " << run.iterations << " rounds, estimated " << run.estimated_distance;
      // Stopped by the rule, its estimate is not below the distance; out of rounds, it says so.
      if(run.stop == ARAP::Stop_reason::distance_rule)
        EXPECT_GE(run.estimated_distance, distance) << what;
      else
        EXPECT_EQ(run.stop, ARAP::Stop_reason::budget) << what;
    }
}

} // namespace
