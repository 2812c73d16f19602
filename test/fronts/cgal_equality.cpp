// Equality with CGAL::Surface_mesh_deformation, the oracle: on every Botsch08 model and every energy,
// ours and CGAL's, driven through the same calls, stay within 1e-8 of the bounding-box diagonal.
#include "support/surface_models.h"

#include <ARAP/Surface_deformation_3.h>
#include <ARAP/Energies/CGAL_energy_tags.h>

#include <CGAL/Surface_mesh_deformation.h>

#include <Eigen/Geometry>

#include <ostream>
#include <string>
#include <vector>

using namespace arap_test;

namespace {

constexpr double relative_tolerance = 1e-8;

template <CGAL::Deformation_algorithm_tag tag>
struct Pair
{
  typedef CGAL::Surface_mesh_deformation<Mesh, CGAL::Default, CGAL::Default, tag> Cgal;
  typedef ARAP::Surface_deformation_3<Mesh, typename ARAP::Energy_tag_of<tag>::type> Ours;

  const Model& model;
  Mesh cgal_mesh, our_mesh;
  Cgal cgal;
  Ours ours;
  double diagonal;

  explicit Pair(const Model& m)
    : model(m), cgal_mesh(m.mesh), our_mesh(m.mesh), cgal(cgal_mesh), ours(our_mesh), diagonal(bbox_diagonal(m.mesh))
  {}

  void select_model()
  {
    select(cgal, model, cgal_mesh);
    select(ours, model, our_mesh);
  }
  void target_model()
  {
    set_targets(cgal, model, cgal_mesh);
    set_targets(ours, model, our_mesh);
  }
  void deform(unsigned iterations, double tolerance)
  {
    cgal.deform(iterations, tolerance);
    ASSERT_TRUE(ours.deform(iterations, tolerance)) << ours.last_report().message;
  }
  double relative_deviation() const { return max_deviation(positions(cgal_mesh), positions(our_mesh)) / diagonal; }

  void expect_equal(const std::string& step)
  {
    const double d = relative_deviation();
    EXPECT_LE(d, relative_tolerance) << model.name << ": " << step;
    ASSERT_TRUE(all_finite(our_mesh));
  }
};

struct Case
{
  std::string model;
  CGAL::Deformation_algorithm_tag tag;
};

const char* tag_name(CGAL::Deformation_algorithm_tag tag)
{
  return tag == CGAL::ORIGINAL_ARAP ? "spokes" : tag == CGAL::SPOKES_AND_RIMS ? "spokes_and_rims" : "sre_arap";
}

// GoogleTest prints the parameter of a failing case, and of every case it lists: without this, the
// bytes of the struct.
void PrintTo(const Case& c, std::ostream* out) { *out << c.model << " " << tag_name(c.tag); }

std::string case_name(const testing::TestParamInfo<Case>& info)
{
  return info.param.model + "_" + tag_name(info.param.tag);
}

template <CGAL::Deformation_algorithm_tag tag>
void equal_after_iterations(const Model& model)
{
  Pair<tag> p(model);
  if constexpr(tag == CGAL::SRE_ARAP)
    p.ours.set_smooth_rotation_update(ARAP::Smooth_rotation_update::gauss_seidel);
  p.select_model();
  ASSERT_TRUE(p.cgal.preprocess());
  ASSERT_TRUE(p.ours.preprocess()) << p.ours.last_report().message;
  p.target_model();
  // deform() continues from the last solution in both, so 1 + 4 + 45 rounds are 1, 5 and 50 rounds.
  p.deform(1, 0);
  p.expect_equal("1 iteration");
  p.deform(4, 0);
  p.expect_equal("5 iterations");
  // The plane (40k vertices, CGAL's rounds 10-20x ours) stops here: its size runs the paths the
  // other models do not (the supernodal factorization, every thread's share of the local step) in
  // the first five rounds, and 50 rounds and CGAL's stopping rule, whose bugs do not depend on the
  // size, are checked on the other three models.
  if(model.name == "plane")
    return;
  p.deform(45, 0);
  p.expect_equal("50 iterations");

  // From the rest shape again: CGAL's stopping rule must stop both at the same shape.
  p.cgal.reset();
  p.ours.reset();
  p.expect_equal("reset");
  p.target_model();
  p.deform(1000, 1e-4);
  p.expect_equal("deform(1000, 1e-4)");
}

class Equal_to_cgal : public testing::TestWithParam<Case>
{};

TEST_P(Equal_to_cgal, after_1_5_50_iterations_and_to_tolerance)
{
  const Model& m = model(GetParam().model);
  switch(GetParam().tag)
  {
    case CGAL::ORIGINAL_ARAP: equal_after_iterations<CGAL::ORIGINAL_ARAP>(m); break;
    case CGAL::SPOKES_AND_RIMS: equal_after_iterations<CGAL::SPOKES_AND_RIMS>(m); break;
    case CGAL::SRE_ARAP: equal_after_iterations<CGAL::SRE_ARAP>(m); break;
  }
}

std::vector<Case> all_cases()
{
  std::vector<Case> cases;
  for(const char* m : {"bar", "cactus", "cylinder", "plane"})
    for(CGAL::Deformation_algorithm_tag t : {CGAL::ORIGINAL_ARAP, CGAL::SPOKES_AND_RIMS, CGAL::SRE_ARAP})
      cases.push_back(Case{m, t});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Botsch08, Equal_to_cgal, testing::ValuesIn(all_cases()), case_name);

// SR-ARAP in Gauss-Seidel order is CGAL's SRE_ARAP for every alpha, and alpha scales a real term:
// the results for alpha 0 and 2 differ.
class Sr_arap_alpha : public testing::TestWithParam<std::string>
{};

TEST_P(Sr_arap_alpha, gauss_seidel_equals_cgal_for_every_alpha)
{
  const Model& m = model(GetParam());
  std::vector<Point> alpha0;
  for(double alpha : {0.0, 0.02, 0.2, 2.0})
  {
    Pair<CGAL::SRE_ARAP> p(m);
    p.cgal.set_sre_arap_alpha(alpha);
    p.ours.set_sre_arap_alpha(alpha);
    p.ours.set_smooth_rotation_update(ARAP::Smooth_rotation_update::gauss_seidel);
    p.select_model();
    p.target_model();
    p.deform(1, 0);
    p.expect_equal("alpha " + std::to_string(alpha) + ", 1 iteration");
    p.deform(4, 0);
    p.expect_equal("alpha " + std::to_string(alpha) + ", 5 iterations");
    if(m.name != "plane") // as in Equal_to_cgal: the plane's size matters in the first rounds only
    {
      p.deform(45, 0);
      p.expect_equal("alpha " + std::to_string(alpha) + ", 50 iterations");
    }
    if(alpha == 0.0)
      alpha0 = positions(p.our_mesh);
    if(alpha == 2.0)
    {
      EXPECT_GT(max_deviation(alpha0, positions(p.our_mesh)) / p.diagonal, 1e-4);
    }
  }
}

// With alpha = 0 the smoothness term vanishes and SR-ARAP is CGAL's SRE_ARAP skeleton: spokes.
TEST(Sr_arap, alpha_zero_is_spokes)
{
  const Model& m = model("cylinder");
  Mesh a = m.mesh, b = m.mesh;
  ARAP::Surface_deformation_3<Mesh, ARAP::SR_ARAP_tag> sr(a);
  ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_tag> spokes(b);
  sr.set_sre_arap_alpha(0);
  select(sr, m, a);
  select(spokes, m, b);
  set_targets(sr, m, a);
  set_targets(spokes, m, b);
  ASSERT_TRUE(sr.deform(30, 0));
  ASSERT_TRUE(spokes.deform(30, 0));
  EXPECT_LE(max_deviation(positions(a), positions(b)) / bbox_diagonal(m.mesh), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Botsch08, Sr_arap_alpha, testing::Values("bar", "cactus", "cylinder", "plane"),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });

// A session: target updates, translate and rotate, several deform calls, reset, a control inserted
// outside the ROI, a ROI change and a new preprocess; equal to CGAL at every step.
template <CGAL::Deformation_algorithm_tag tag>
void session(const Model& model)
{
  Pair<tag> p(model);
  p.select_model();
  p.target_model();
  p.deform(3, 0);
  p.expect_equal("first deform");

  std::vector<vertex_descriptor> handles;
  for(auto v : vertices(p.our_mesh))
    if(model.is_control(v.idx()))
      handles.push_back(v);
  const Eigen::Vector3d shift(0.01 * p.diagonal, -0.02 * p.diagonal, 0.005 * p.diagonal);
  p.cgal.translate(handles.begin(), handles.end(), shift);
  p.ours.translate(handles.begin(), handles.end(), shift);
  p.deform(5, 1e-3);
  p.expect_equal("after translate");

  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 1, 0.1).normalized()));
  const Point c = p.ours.target_position(handles.front());
  const Eigen::Vector3d center(c.x(), c.y(), c.z());
  p.cgal.rotate(handles.begin(), handles.end(), center, q);
  p.ours.rotate(handles.begin(), handles.end(), center, q);
  p.deform(7, 0);
  p.expect_equal("after rotate");

  p.cgal.set_target_position(handles[0], model.mesh.point(handles[0]));
  p.ours.set_target_position(handles[0], model.mesh.point(handles[0]));
  p.deform(4, 0);
  p.expect_equal("after one target back to rest");

  p.cgal.reset();
  p.ours.reset();
  p.expect_equal("after reset");
  EXPECT_LE(max_deviation(positions(p.our_mesh), positions(model.mesh)), 0.0);

  // Shrink the ROI (drop every tenth free vertex), add a control vertex outside the ROI, preprocess.
  std::size_t k = 0;
  vertex_descriptor outside;
  for(auto v : vertices(p.our_mesh))
  {
    if(model.is_roi(v.idx()) && (k++ % 10 == 0))
    {
      p.cgal.erase_roi_vertex(v);
      EXPECT_TRUE(p.ours.erase_roi_vertex(v));
    }
    if(model.selection[v.idx()] == ARAP::IO::Selection_status::fixed)
      outside = v;
  }
  EXPECT_FALSE(p.ours.is_roi_vertex(outside));
  p.cgal.insert_control_vertex(outside);
  EXPECT_TRUE(p.ours.insert_control_vertex(outside));
  EXPECT_TRUE(p.ours.is_roi_vertex(outside));
  EXPECT_EQ(p.cgal.roi_vertices().size(), p.ours.roi_vertices().size());
  ASSERT_TRUE(p.cgal.preprocess());
  ASSERT_TRUE(p.ours.preprocess());
  p.target_model();
  const Point moved(model.mesh.point(outside).x() + 0.01 * p.diagonal, model.mesh.point(outside).y(),
                    model.mesh.point(outside).z());
  p.cgal.set_target_position(outside, moved);
  p.ours.set_target_position(outside, moved);
  p.deform(20, 1e-4);
  p.expect_equal("after ROI change");

  // Controls changed only: same region, new factorization.
  p.cgal.erase_control_vertex(outside);
  p.ours.erase_control_vertex(outside);
  p.deform(10, 0);
  p.expect_equal("after erasing a control");

  // After overwrite_initial_geometry the current shape is the rest shape, and the targets are where
  // the handles are: it is the energy's minimum, so deforming again must not move anything.
  // (CGAL is no oracle here: it keeps stale weights for edges between two ring vertices.)
  const std::vector<Point> before = positions(p.our_mesh);
  p.ours.overwrite_initial_geometry();
  ASSERT_TRUE(p.ours.deform(5, 0));
  EXPECT_LE(max_deviation(before, positions(p.our_mesh)) / p.diagonal, relative_tolerance);
}

TEST(Session, spokes_equal_to_cgal_at_every_step) { session<CGAL::ORIGINAL_ARAP>(model("cactus")); }
TEST(Session, spokes_and_rims_equal_to_cgal_at_every_step) { session<CGAL::SPOKES_AND_RIMS>(model("cactus")); }
TEST(Session, open_bar_spokes_and_rims) { session<CGAL::SPOKES_AND_RIMS>(model("bar")); }

} // namespace
