// ARAP::deform_surface, the one-off function: the result of the stateful class, and an exception
// with the status on bad input, the mesh untouched.
#include "support/surface_models.h"

#include <ARAP/Surface_deformation_3.h>
#include <ARAP/deform_surface.h>

#include <limits>
#include <vector>

using namespace arap_test;

namespace {

TEST(One_off, equals_the_stateful_class_and_throws_on_bad_input)
{
  const Model& m = model("cylinder");
  Mesh a = m.mesh, b = m.mesh;
  std::vector<vertex_descriptor> roi, controls;
  std::vector<Point> targets;
  for(auto v : vertices(a))
  {
    if(m.is_roi(v.idx()) || m.is_control(v.idx()))
      roi.push_back(v);
    if(m.is_control(v.idx()))
    {
      controls.push_back(v);
      targets.push_back(m.target(m.mesh.point(v)));
    }
  }
  const ARAP::Run_report r = ARAP::deform_surface<ARAP::Spokes_tag>(
    a, roi, controls, targets, ARAP::parameters::tolerance(1e-5).number_of_iterations(40));
  EXPECT_GT(r.iterations, 1u);
  EXPECT_LE(r.iterations, 40u);
  ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_tag> d(b);
  select(d, m, b);
  set_targets(d, m, b);
  ASSERT_TRUE(d.deform(40, 1e-5));
  EXPECT_EQ(d.last_run().iterations, r.iterations);
  EXPECT_LE(max_deviation(positions(a), positions(b)), 0.0);

  Mesh c = m.mesh;
  c.point(roi[3]) = Point(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  const std::vector<Point> before = positions(c);
  try
  {
    ARAP::deform_surface(c, roi, controls, targets);
    ADD_FAILURE() << "no exception";
  }
  catch(const ARAP::Deformation_error& e)
  {
    EXPECT_EQ(e.status(), ARAP::Deformation_status::non_finite_input);
  }
  EXPECT_TRUE(same_bits(before, positions(c)));
}

} // namespace
