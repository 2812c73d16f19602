// Closed forms and invariants of the surface front, on the Botsch08 models: rigid motions are
// reproduced, the energy never rises, relabelling changes nothing but labels, and a uniformly scaled
// input gives the scaled result.
#include "support/surface_models.h"

#include <ARAP/Surface_deformation_3.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <numeric>
#include <random>
#include <string>
#include <vector>

using namespace arap_test;

namespace {

// A rigid motion of every constrained vertex has zero energy, so the iteration must reach it. The ROI
// is the whole mesh; the controls are the model's fixed part, its handles and every third free vertex,
// so that plain local-global converges in a few hundred rounds.
template <class EnergyTag>
void rigid_motion_is_reproduced(unsigned iterations, ARAP::Smooth_rotation_update update = ARAP::Smooth_rotation_update::jacobi)
{
  const Model& m = model("cactus");
  Mesh g = m.mesh;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(0.3, -0.2, 0.7);
  auto motion = [&](const Point& p) {
    const Eigen::Vector3d q = R * Eigen::Vector3d(p.x(), p.y(), p.z()) + t;
    return Point(q.x(), q.y(), q.z());
  };
  auto constrained = [&](vertex_descriptor v) { return !m.is_roi(v.idx()) || v.idx() % 3 == 0; };
  ARAP::Surface_deformation_3<Mesh, EnergyTag> d(g);
  d.set_smooth_rotation_update(update);
  std::size_t free = 0;
  for(auto v : vertices(g))
  {
    d.insert_roi_vertex(v);
    if(constrained(v))
      d.insert_control_vertex(v);
    else
      ++free;
  }
  ASSERT_GT(free, num_vertices(g) / 3);
  for(auto v : vertices(g))
    if(constrained(v))
      d.set_target_position(v, motion(m.mesh.point(v)));
  ASSERT_TRUE(d.deform(iterations, 0)) << d.last_report().message;
  double dev = 0;
  for(auto v : vertices(g))
    dev = (std::max)(dev, std::sqrt(CGAL::squared_distance(g.point(v), motion(m.mesh.point(v)))));
  EXPECT_LE(dev / bbox_diagonal(m.mesh), 1e-9) << EnergyTag::name();
}

TEST(Invariants, rigid_motion_spokes) { rigid_motion_is_reproduced<ARAP::Spokes_tag>(300); }
TEST(Invariants, rigid_motion_spokes_and_rims) { rigid_motion_is_reproduced<ARAP::Spokes_and_rims_tag>(300); }
TEST(Invariants, rigid_motion_sr_arap)
{
  // The smoothness term couples the rotations across the mesh, which slows plain iterations down.
  rigid_motion_is_reproduced<ARAP::SR_ARAP_tag>(2000, ARAP::Smooth_rotation_update::jacobi);
  rigid_motion_is_reproduced<ARAP::SR_ARAP_tag>(1000, ARAP::Smooth_rotation_update::gauss_seidel);
}

// Each global step minimises the energy over positions and each local step over rotations, so the
// energy after each round never exceeds the one before.
template <class EnergyTag>
void energy_never_rises(const std::string& name)
{
  const Model& m = model(name);
  Mesh g = m.mesh;
  ARAP::Surface_deformation_3<Mesh, EnergyTag> d(g);
  select(d, m, g);
  set_targets(d, m, g);
  d.set_record_energy(true);
  ASSERT_TRUE(d.deform(60, 0));
  const std::vector<double>& e = d.last_run().energy_trace;
  ASSERT_EQ(e.size(), 60u);
  for(std::size_t k = 1; k < e.size(); ++k)
    EXPECT_LE(e[k], e[k - 1] * (1 + 1e-12)) << name << " " << EnergyTag::name() << " round " << k;
  EXPECT_LT(e.back(), e.front());
}

TEST(Invariants, energy_never_rises_spokes)
{
  for(const char* n : {"bar", "cactus", "cylinder"})
    energy_never_rises<ARAP::Spokes_tag>(n);
}
TEST(Invariants, energy_never_rises_spokes_and_rims)
{
  for(const char* n : {"bar", "cactus", "cylinder"})
    energy_never_rises<ARAP::Spokes_and_rims_tag>(n);
}

// Relabelling: the cactus with its vertices and faces shuffled, the same selection shuffled alike,
// gives the same positions under the new labels.
template <class EnergyTag>
double relabelling_deviation(ARAP::Smooth_rotation_update update)
{
  const Model& m = model("cactus");
  const std::size_t n = num_vertices(m.mesh);
  std::vector<std::size_t> perm(n); // new index of old vertex i
  std::iota(perm.begin(), perm.end(), 0);
  std::mt19937 rng(7);
  std::shuffle(perm.begin(), perm.end(), rng);
  std::vector<std::size_t> inverse(n);
  for(std::size_t i = 0; i < n; ++i)
    inverse[perm[i]] = i;

  Mesh shuffled;
  for(std::size_t k = 0; k < n; ++k)
    shuffled.add_vertex(m.mesh.point(Mesh::Vertex_index(unsigned(inverse[k]))));
  std::vector<Mesh::Face_index> faces(m.mesh.faces().begin(), m.mesh.faces().end());
  std::shuffle(faces.begin(), faces.end(), rng);
  for(auto f : faces)
  {
    std::vector<Mesh::Vertex_index> vs;
    for(auto v : vertices_around_face(halfedge(f, m.mesh), m.mesh))
      vs.push_back(Mesh::Vertex_index(unsigned(perm[v.idx()])));
    shuffled.add_face(vs);
  }

  Mesh original = m.mesh;
  ARAP::Surface_deformation_3<Mesh, EnergyTag> a(original), b(shuffled);
  a.set_smooth_rotation_update(update);
  b.set_smooth_rotation_update(update);
  // Selection order shuffled too: insertion order must not matter either.
  for(std::size_t k = 0; k < n; ++k)
  {
    const std::size_t i = inverse[k];
    if(m.is_roi(i))
      b.insert_roi_vertex(Mesh::Vertex_index(unsigned(k)));
    if(m.is_control(i))
      b.insert_control_vertex(Mesh::Vertex_index(unsigned(k)));
  }
  select(a, m, original);
  for(std::size_t i = 0; i < n; ++i)
    if(m.is_control(i))
    {
      const Point t = m.target(m.mesh.point(Mesh::Vertex_index(unsigned(i))));
      a.set_target_position(Mesh::Vertex_index(unsigned(i)), t);
      b.set_target_position(Mesh::Vertex_index(unsigned(perm[i])), t);
    }
  EXPECT_TRUE(a.deform(50, 0));
  EXPECT_TRUE(b.deform(50, 0));
  double dev = 0;
  for(std::size_t i = 0; i < n; ++i)
    dev = (std::max)(dev, std::sqrt(CGAL::squared_distance(original.point(Mesh::Vertex_index(unsigned(i))),
                                                           shuffled.point(Mesh::Vertex_index(unsigned(perm[i]))))));
  return dev / bbox_diagonal(m.mesh);
}

TEST(Invariants, relabelling_changes_nothing_but_labels)
{
  EXPECT_LE(relabelling_deviation<ARAP::Spokes_tag>(ARAP::Smooth_rotation_update::jacobi), 1e-10);
  EXPECT_LE(relabelling_deviation<ARAP::Spokes_and_rims_tag>(ARAP::Smooth_rotation_update::jacobi), 1e-10);
}

// SR-ARAP's Jacobi update reads only the previous rotations, so it is order independent; CGAL's
// Gauss-Seidel order is not, and the test would see it (checked below so that this test can fail).
TEST(Sr_arap, jacobi_is_independent_of_vertex_order)
{
  EXPECT_LE(relabelling_deviation<ARAP::SR_ARAP_tag>(ARAP::Smooth_rotation_update::jacobi), 1e-10);
  EXPECT_GT(relabelling_deviation<ARAP::SR_ARAP_tag>(ARAP::Smooth_rotation_update::gauss_seidel), 1e-10);
}

// Every threshold is relative, so a uniformly scaled input gives the scaled result, round by round.
// (Anderson's trajectory is not compared: its accept-or-fall-back decisions compare energies that can
// be equal to rounding, and a scale that is not a power of two rounds differently.)
TEST(Invariants, uniform_scale_gives_the_scaled_result)
{
  const Model& m = model("cactus");
  const double diag = bbox_diagonal(m.mesh);
  for(ARAP::Acceleration acceleration : {ARAP::Acceleration::none})
  {
    std::vector<Point> reference;
    for(double scale : {1.0, 1e6, 1e-6, 1e30, 1e-30})
    {
      Mesh g = m.mesh;
      for(auto v : vertices(g))
        g.point(v) = Point(scale * g.point(v).x(), scale * g.point(v).y(), scale * g.point(v).z());
      ARAP::Surface_deformation_3<Mesh, ARAP::SR_ARAP_tag> d(g, ARAP::parameters::acceleration(acceleration));
      select(d, m, g);
      for(auto v : vertices(g))
        if(m.is_control(v.idx()))
        {
          const Point t = m.target(m.mesh.point(v));
          d.set_target_position(v, Point(scale * t.x(), scale * t.y(), scale * t.z()));
        }
      ASSERT_TRUE(d.deform(30, 0)) << d.last_report().message;
      std::vector<Point> unscaled;
      for(auto v : vertices(g))
        unscaled.emplace_back(g.point(v).x() / scale, g.point(v).y() / scale, g.point(v).z() / scale);
      if(scale == 1.0)
        reference = unscaled;
      else
        EXPECT_LE(max_deviation(reference, unscaled) / diag, 1e-9) << "scale " << scale << " acceleration " << int(acceleration);
    }
  }
}

} // namespace
