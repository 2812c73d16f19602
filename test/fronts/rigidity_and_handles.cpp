// The seed's whole energy: rigidity weights per cell and handle energies (soft control vertices,
// soft control points on faces), against the default energy, the hard controls and invariants.
#include "fronts/grids.h"
#include "support/one_ring_residual.h"
#include "support/surface_models.h"

#include <ARAP/Surface_deformation_3.h>

#include <Eigen/SVD>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

using namespace arap_test;

namespace {

typedef ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_and_rims_tag> Handles_deformation;

// The model deformed with its handles soft (weight w > 0) or hard (w == 0), for `iterations` rounds.
std::vector<Point> deform_with_handles(const Model& m, double w, unsigned iterations, ARAP::Run_report* run = nullptr)
{
  Mesh g = m.mesh;
  Handles_deformation d(g);
  for(auto v : vertices(g))
  {
    if(m.is_roi(v.idx()))
      d.insert_roi_vertex(v);
    if(m.is_control(v.idx()))
    {
      if(w > 0)
        d.insert_soft_control_vertex(v, w);
      else
        d.insert_control_vertex(v);
    }
  }
  set_targets(d, m, g);
  d.set_record_energy(run != nullptr);
  EXPECT_TRUE(d.deform(iterations, 0.0)) << d.last_report().message;
  if(run)
    *run = d.last_run();
  return positions(g);
}

} // namespace

TEST(Rigidity, uniform_weights_equal_the_default_to_the_bit)
{
  const Model& m = model("cactus");
  Mesh a = m.mesh, b = m.mesh;
  std::vector<double> ones(num_vertices(b), 1.0);
  auto ones_map = CGAL::make_property_map(ones);
  Handles_deformation da(a), db(b, ARAP::parameters::cell_weight_map(ones_map));
  select(da, m, a);
  select(db, m, b);
  set_targets(da, m, a);
  set_targets(db, m, b);
  ASSERT_TRUE(da.deform(20, 0.0));
  ASSERT_TRUE(db.deform(20, 0.0)) << db.last_report().message;
  EXPECT_TRUE(same_bits(positions(a), positions(b)));
}

TEST(Rigidity, bad_weights_are_clear_errors_and_zero_is_allowed)
{
  const Model& m = model("cactus");
  for(double bad : {-1.0, std::numeric_limits<double>::quiet_NaN()})
  {
    Mesh g = m.mesh;
    std::vector<double> w(num_vertices(g), 1.0);
    for(auto v : vertices(g))
      if(m.is_roi(v.idx()))
      {
        w[v.idx()] = bad;
        break;
      }
    Handles_deformation d(g, ARAP::parameters::cell_weight_map(CGAL::make_property_map(w)));
    select(d, m, g);
    EXPECT_FALSE(d.preprocess());
    EXPECT_NE(d.last_report().message.find("rigidity weight"), std::string::npos) << d.last_report().message;
  }
  // A few cells that do not care about their rotation: the region stays anchored by the others.
  Mesh g = m.mesh;
  std::vector<double> w(num_vertices(g), 1.0);
  std::size_t zeros = 0;
  for(auto v : vertices(g))
    if(m.is_roi(v.idx()) && v.idx() % 7 == 0)
    {
      w[v.idx()] = 0.0;
      ++zeros;
    }
  ASSERT_GT(zeros, 0u);
  Handles_deformation d(g, ARAP::parameters::cell_weight_map(CGAL::make_property_map(w)));
  select(d, m, g);
  set_targets(d, m, g);
  EXPECT_TRUE(d.deform(10, 0.0)) << d.last_report().message;
  EXPECT_TRUE(all_finite(g));
}

TEST(Rigidity, a_stiff_region_keeps_its_shape_better)
{
  const Model& m = model("bar");
  // The stiff region: the ROI's vertices in the middle third of its extent along the bar's longest axis.
  CGAL::Bbox_3 box;
  for(auto v : vertices(m.mesh))
    box += m.mesh.point(v).bbox();
  int axis = 0;
  for(int k = 1; k < 3; ++k)
    if(box.max(k) - box.min(k) > box.max(axis) - box.min(axis))
      axis = k;
  const double lo = box.min(axis) + (box.max(axis) - box.min(axis)) / 3, hi = box.max(axis) - (box.max(axis) - box.min(axis)) / 3;
  std::vector<vertex_descriptor> stiff;
  std::vector<double> w(num_vertices(m.mesh), 1.0);
  for(auto v : vertices(m.mesh))
    if(m.is_roi(v.idx()) && m.mesh.point(v)[axis] > lo && m.mesh.point(v)[axis] < hi)
    {
      stiff.push_back(v);
      w[v.idx()] = 100.0;
    }
  ASSERT_FALSE(stiff.empty());
  auto deformed = [&](bool weighted) {
    Mesh g = m.mesh;
    std::vector<double> ones(num_vertices(g), 1.0);
    Handles_deformation d(g, ARAP::parameters::cell_weight_map(CGAL::make_property_map(weighted ? w : ones)));
    select(d, m, g);
    set_targets(d, m, g);
    d.set_acceleration(ARAP::Acceleration::anderson);
    EXPECT_TRUE(d.deform(200, 1e-8));
    return g;
  };
  const double uniform = one_ring_residual(m.mesh, deformed(false), stiff);
  const double weighted = one_ring_residual(m.mesh, deformed(true), stiff);
  std::printf("stiff middle's own residual: uniform %.3e, weight 100 %.3e\n", uniform, weighted);
  EXPECT_LT(weighted, 0.5 * uniform);
}

TEST(Soft_handles, growing_weights_converge_to_the_hard_result)
{
  const Model& m = model("cactus");
  const std::vector<Point> hard = deform_with_handles(m, 0.0, 60);
  const double diagonal = bbox_diagonal(m.mesh);
  double last = std::numeric_limits<double>::infinity();
  for(double w : {1.0, 10.0, 100.0, 1000.0})
  {
    const double deviation = max_deviation(deform_with_handles(m, w, 60), hard) / diagonal;
    std::printf("soft handles of weight %g: %.3e of the diagonal from the hard result\n", w, deviation);
    EXPECT_LT(deviation, last);
    last = deviation;
  }
  EXPECT_LT(last, 1e-3);
}

TEST(Soft_handles, a_small_weight_lags_and_the_energy_never_rises)
{
  const Model& m = model("cactus");
  ARAP::Run_report run;
  Mesh rest = m.mesh;
  // The handles of the cactus are a large rigid piece whose arm bends easily: all of them together
  // pull hard, and a weight of 1e-4 of the cells' diagonal is what leaves them visibly behind.
  const std::vector<Point> soft = deform_with_handles(m, 1e-4, 40, &run);
  double lag = 0, travel = 0;
  for(auto v : vertices(rest))
    if(m.is_control(v.idx()))
    {
      const Point t = m.target(rest.point(v));
      lag = std::max(lag, std::sqrt(CGAL::squared_distance(soft[v.idx()], t)));
      travel = std::max(travel, std::sqrt(CGAL::squared_distance(rest.point(v), t)));
    }
  std::printf("soft handles of weight 1e-4: lag %.3e for a travel of %.3e\n", lag, travel);
  EXPECT_GT(lag, 0.1 * travel);
  ASSERT_EQ(run.energy_trace.size(), 40u);
  ASSERT_EQ(run.handle_trace.size(), 40u);
  for(std::size_t k = 1; k < run.energy_trace.size(); ++k)
    EXPECT_LE(run.energy_trace[k], run.energy_trace[k - 1] * (1 + 1e-12)) << "round " << k + 1;
  EXPECT_GT(run.handle_trace.back(), 0.0);
  EXPECT_LT(run.handle_trace.back(), run.energy_trace.back());
}

// The accelerations minimise the whole energy: with soft handles and rigidity weights they reach
// the same shape, and their accepted energies never rise.
TEST(Soft_handles, every_acceleration_reaches_the_same_minimum_of_the_whole_energy)
{
  const Model& m = model("cactus");
  std::vector<double> w(num_vertices(m.mesh), 1.0);
  for(auto v : vertices(m.mesh))
    if(v.idx() % 3 == 0)
      w[v.idx()] = 4.0;
  std::vector<std::vector<Point>> results;
  std::vector<double> energies;
  for(ARAP::Acceleration a : {ARAP::Acceleration::anderson, ARAP::Acceleration::lbfgs, ARAP::Acceleration::newton,
                              ARAP::Acceleration::newton_krylov})
  {
    Mesh g = m.mesh;
    Handles_deformation d(g, ARAP::parameters::cell_weight_map(CGAL::make_property_map(w)));
    for(auto v : vertices(g))
    {
      if(m.is_roi(v.idx()))
        d.insert_roi_vertex(v);
      if(m.is_control(v.idx()))
        d.insert_soft_control_vertex(v, 1.0);
    }
    set_targets(d, m, g);
    d.set_acceleration(a);
    d.set_record_energy(true);
    ASSERT_TRUE(d.deform(5000, 1e-13)) << d.last_report().message;
    EXPECT_TRUE(d.last_run().converged) << int(a);
    const std::vector<double>& trace = d.last_run().energy_trace;
    for(std::size_t k = 1; k < trace.size(); ++k)
      ASSERT_LE(trace[k], trace[k - 1] * (1 + 1e-12)) << int(a) << " round " << k + 1;
    EXPECT_GT(d.last_run().handle_trace.back(), 0.0);
    results.push_back(positions(g));
    energies.push_back(trace.back());
  }
  // As for the hard handles (acceleration.cpp): a relative energy change of 1e-13 leaves each method
  // within about 1e-6 of the diagonal of the minimum.
  const double diagonal = bbox_diagonal(m.mesh);
  for(std::size_t k = 1; k < results.size(); ++k)
  {
    EXPECT_LT(max_deviation(results[k], results[0]) / diagonal, 1e-5) << k;
    EXPECT_NEAR(energies[k], energies[0], 1e-9 * energies[0]) << k;
  }
}

TEST(Soft_handles, moving_a_target_does_not_refactor_and_a_new_weight_does)
{
  Mesh g = grid();
  Handles_deformation d(g);
  for(auto v : vertices(g))
    d.insert_roi_vertex(v);
  d.insert_control_vertex(Mesh::Vertex_index(0));
  const auto v = interior_vertex();
  d.insert_soft_control_vertex(v, 1.0);
  ASSERT_TRUE(d.preprocess());
  const std::size_t factored = d.solver().factorizations();
  d.set_target_position(v, Point(2, 2, 1));
  ASSERT_TRUE(d.deform(5, 0.0));
  d.translate(v, Eigen::Vector3d(0, 0, 1));
  ASSERT_TRUE(d.deform(5, 0.0));
  EXPECT_EQ(d.solver().factorizations(), factored);
  EXPECT_EQ(d.target_position(v), Point(2, 2, 2));
  d.insert_soft_control_vertex(v, 2.0);
  ASSERT_TRUE(d.deform(5, 0.0));
  EXPECT_EQ(d.solver().factorizations(), factored + 1);
  EXPECT_THROW(d.insert_soft_control_vertex(v, -1.0), std::invalid_argument);
  EXPECT_THROW(d.insert_soft_control_vertex(v, 0.0), std::invalid_argument);
}

TEST(Soft_points, a_point_at_a_vertex_equals_a_soft_vertex_handle)
{
  const Mesh rest = grid();
  const auto v = interior_vertex();
  const Point target(3, 3, 1.5);
  auto base = [&](Mesh& g, Handles_deformation& d) {
    for(auto u : vertices(g))
      d.insert_roi_vertex(u);
    d.insert_control_vertex(Mesh::Vertex_index(0));
    d.insert_control_vertex(Mesh::Vertex_index(1));
  };
  Mesh a = rest, b = rest;
  Handles_deformation da(a), db(b);
  base(a, da);
  base(b, db);
  da.insert_soft_control_vertex(v, 5.0);
  da.set_target_position(v, target);
  // A face of v, with v's barycentric coordinate 1.
  const auto h = halfedge(v, b);
  const auto f = face(h, b);
  std::array<double, 3> bary{0, 0, 0};
  int k = 0;
  for(auto u : CGAL::vertices_around_face(halfedge(f, b), b))
  {
    if(u == v)
      bary[std::size_t(k)] = 1;
    ++k;
  }
  const std::size_t p = db.insert_soft_control_point(f, bary, 5.0);
  db.set_soft_point_target(p, target);
  ASSERT_TRUE(da.deform(30, 0.0));
  ASSERT_TRUE(db.deform(30, 0.0)) << db.last_report().message;
  EXPECT_TRUE(same_bits(positions(a), positions(b)));
  EXPECT_THROW(db.insert_soft_control_point(f, {0.5, 0.6, 0.0}, 1.0), std::invalid_argument);
  EXPECT_THROW(db.insert_soft_control_point(f, {0.5, 0.5, 0.0}, 0.0), std::invalid_argument);
}

TEST(Soft_points, a_point_in_a_face_is_pulled_towards_its_target)
{
  Mesh g = grid();
  Handles_deformation d(g);
  for(auto u : vertices(g))
    d.insert_roi_vertex(u);
  for(unsigned i = 0; i < 7; ++i)
    d.insert_control_vertex(Mesh::Vertex_index(i));
  const auto f = face(halfedge(interior_vertex(), g), g);
  const std::size_t p = d.insert_soft_control_point(f, {0.2, 0.3, 0.5}, 100.0);
  const Point start = d.soft_point_target(p);
  const Point target(start.x(), start.y(), start.z() + 2.0);
  d.set_soft_point_target(p, target);
  d.set_acceleration(ARAP::Acceleration::newton);
  ASSERT_TRUE(d.deform(200, 1e-10)) << d.last_report().message;
  Eigen::Vector3d at = Eigen::Vector3d::Zero();
  const std::array<double, 3> bary{0.2, 0.3, 0.5};
  int k = 0;
  for(auto u : CGAL::vertices_around_face(halfedge(f, g), g))
    at += bary[std::size_t(k++)] * Eigen::Vector3d(g.point(u).x(), g.point(u).y(), g.point(u).z());
  EXPECT_LT((at - Eigen::Vector3d(target.x(), target.y(), target.z())).norm(), 0.1);
  EXPECT_GT(at.z() - start.z(), 1.5);
}
