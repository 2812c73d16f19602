// Properties of the surface deformation that need no oracle: genericity over mesh types, closed-form
// invariants, bad input, the one-off function, the readers, and the solver on hand-made terms.
#include "test_support.h"

#include <ARAP/Local_global_solver.h>
#include <ARAP/internal/Large_array.h>
#include <ARAP/internal/Sweep_schedule.h>
#include <ARAP/Surface_deformation_3.h>
#include <ARAP/deform_surface.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#ifdef ARAP_TEST_OPENMESH
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <CGAL/boost/graph/graph_traits_PolyMesh_ArrayKernelT.h>
#endif

#include <Eigen/Geometry>

#include <atomic>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <thread>
#include <tuple>

using namespace arap_test;

namespace {

const std::string genericity_model = "cactus";

// A user point map over storage outside the mesh, indexed by vertex index.
struct Index_map
{
  typedef Mesh::Vertex_index key_type;
  typedef Point value_type;
  typedef Point& reference;
  typedef boost::lvalue_property_map_tag category;
  Point* base;
  friend Point& get(const Index_map& m, key_type v) { return m.base[v.idx()]; }
  friend void put(const Index_map& m, key_type v, const Point& p) { m.base[v.idx()] = p; }
};

// Runs the same deformation on any FaceGraph read from the model's OFF file, and returns the positions
// in file order. Vertex i of the file is the i-th vertex of `vertices(g)` for every model used here.
template <class Graph, class EnergyTag = ARAP::Spokes_and_rims_tag, class Vpm = CGAL::Default, class NP>
std::vector<Point> deform_any(Graph& g, const NP& np)
{
  const Model& m = model(genericity_model);
  typedef typename boost::graph_traits<Graph>::vertex_descriptor V;
  std::vector<V> vs(vertices(g).begin(), vertices(g).end());
  EXPECT_EQ(vs.size(), num_vertices(m.mesh));
  ARAP::Surface_deformation_3<Graph, EnergyTag, Vpm> d(g, np);
  typedef typename ARAP::Surface_deformation_3<Graph, EnergyTag, Vpm>::Point P;
  for(std::size_t i = 0; i < vs.size(); ++i)
  {
    if(m.is_roi(i))
      d.insert_roi_vertex(vs[i]);
    if(m.is_control(i))
      d.insert_control_vertex(vs[i]);
  }
  for(std::size_t i = 0; i < vs.size(); ++i)
    if(m.is_control(i))
    {
      const Point t = m.target(m.mesh.point(Mesh::Vertex_index(static_cast<unsigned>(i))));
      d.set_target_position(vs[i], P(t.x(), t.y(), t.z()));
    }
  EXPECT_TRUE(d.deform(10, 0)) << d.last_report().message;
  auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                get(CGAL::vertex_point, g));
  std::vector<Point> out;
  for(V v : vs)
  {
    const auto& p = get(vpm, v);
    out.emplace_back(CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2]));
  }
  return out;
}

template <class Graph, class NP = CGAL::parameters::Default_named_parameters>
void read_off(Graph& g, const NP& np = CGAL::parameters::default_values())
{
  std::ifstream in(data_path("botsch08/" + genericity_model + ".off"));
  ASSERT_TRUE(CGAL::IO::read_OFF(in, g, np));
}

std::vector<Point> reference_positions()
{
  static std::vector<Point> ref;
  if(ref.empty())
  {
    Mesh m = model(genericity_model).mesh;
    ref = deform_any(m, CGAL::parameters::default_values());
  }
  return ref;
}

void expect_same_as_reference(const std::vector<Point>& p)
{
  EXPECT_LE(max_deviation(reference_positions(), p) / bbox_diagonal(model(genericity_model).mesh), 1e-12);
}

TEST(Genericity, polyhedron_without_ids)
{
  CGAL::Polyhedron_3<K> g;
  read_off(g);
  expect_same_as_reference(deform_any(g, CGAL::parameters::default_values()));
}

TEST(Genericity, polyhedron_with_ids)
{
  CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> g;
  read_off(g);
  expect_same_as_reference(deform_any(g, CGAL::parameters::default_values()));
}

TEST(Genericity, polyhedron_epick_with_user_vertex_index_map)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
  typedef CGAL::Polyhedron_3<Epick> Poly;
  Poly g;
  read_off(g);
  std::map<boost::graph_traits<Poly>::vertex_descriptor, std::size_t> ids;
  std::size_t n = 0;
  // Reverse numbering: any bijection onto [0, n) must do.
  for(auto v : vertices(g))
    ids[v] = num_vertices(g) - 1 - n++;
  expect_same_as_reference(deform_any(g, CGAL::parameters::vertex_index_map(boost::make_assoc_property_map(ids))));
}

#ifdef ARAP_TEST_OPENMESH
// CGAL's OpenMesh vertex_point map rounds every written point to float, so the test reads and writes
// OpenMesh's double points through a map of its own; the graph itself goes through CGAL's graph traits.
struct Traits_3d : OpenMesh::DefaultTraits
{
  typedef OpenMesh::Vec3d Point;
};
typedef OpenMesh::PolyMesh_ArrayKernelT<Traits_3d> Open_mesh;

struct Open_mesh_point_map
{
  typedef boost::graph_traits<Open_mesh>::vertex_descriptor key_type;
  typedef Point value_type;
  typedef Point reference;
  typedef boost::read_write_property_map_tag category;
  Open_mesh* mesh;
  friend Point get(const Open_mesh_point_map& m, key_type v)
  {
    const OpenMesh::Vec3d& p = m.mesh->point(v);
    return Point(p[0], p[1], p[2]);
  }
  friend void put(const Open_mesh_point_map& m, key_type v, const Point& p)
  {
    m.mesh->set_point(v, OpenMesh::Vec3d(p.x(), p.y(), p.z()));
  }
};

TEST(Genericity, openmesh)
{
  Open_mesh g;
  Open_mesh_point_map vpm{&g};
  read_off(g, CGAL::parameters::vertex_point_map(vpm));
  expect_same_as_reference(deform_any<Open_mesh, ARAP::Spokes_and_rims_tag, Open_mesh_point_map>(
    g, CGAL::parameters::vertex_point_map(vpm)));
}
#endif

TEST(Genericity, custom_vertex_point_map)
{
  // Positions kept outside the mesh, in a vector indexed by vertex index; the mesh's own points are
  // garbage and must be neither read nor written.
  Mesh g = model(genericity_model).mesh;
  std::vector<Point> storage = positions(g);
  for(auto v : vertices(g))
    g.point(v) = Point(1e300, 0, 0);
  Index_map map{storage.data()};
  const std::vector<Point> out = deform_any<Mesh, ARAP::Spokes_and_rims_tag, Index_map>(g, CGAL::parameters::vertex_point_map(map));
  expect_same_as_reference(out);
  expect_same_as_reference(storage);
  for(auto v : vertices(g))
    EXPECT_EQ(g.point(v).x(), 1e300);
}

// Points written back go through the geometric traits' Construct_point_3 when one is given.
struct Counting_traits
{
  struct Construct_point_3
  {
    int* calls;
    Point operator()(double x, double y, double z) const
    {
      ++*calls;
      return Point(x, y, z);
    }
  };
  int* calls;
  Construct_point_3 construct_point_3_object() const { return Construct_point_3{calls}; }
};

TEST(Genericity, geom_traits_constructs_the_written_points)
{
  Mesh g = model(genericity_model).mesh;
  int calls = 0;
  expect_same_as_reference(deform_any(g, CGAL::parameters::geom_traits(Counting_traits{&calls})));
  std::size_t roi = 0;
  for(auto v : vertices(g))
    roi += model(genericity_model).is_roi(v.idx()) || model(genericity_model).is_control(v.idx());
  EXPECT_GE(std::size_t(calls), roi);
}

// --- Closed forms and invariants -------------------------------------------------------------------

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

TEST(Accelerated, smooth_rotations_run_anderson_for_lbfgs_and_newton)
{
  const Model& m = model("cactus");
  std::vector<Mesh> results;
  for(ARAP::Acceleration a : {ARAP::Acceleration::anderson, ARAP::Acceleration::lbfgs, ARAP::Acceleration::newton})
  {
    Mesh g = m.mesh;
    ARAP::Surface_deformation_3<Mesh, ARAP::SR_ARAP_tag> d(g, ARAP::parameters::acceleration(a));
    select(d, m, g);
    set_targets(d, m, g);
    ASSERT_TRUE(d.deform(60, 0));
    EXPECT_EQ(d.last_run().newton_rounds, 0u);
    results.push_back(g);
  }
  EXPECT_EQ(max_deviation(positions(results[0]), positions(results[1])), 0.0);
  EXPECT_EQ(max_deviation(positions(results[0]), positions(results[2])), 0.0);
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

// The sweep's order keeps every pair (a before b), a chunk holds no pair, and running it on threads
// gives, bit for bit, the Gauss-Seidel sweep in index order: each item reads the new values of its
// lower neighbours and the old ones of its higher neighbours.
TEST(Solver, sweep_schedule_keeps_the_order_of_the_sweep_in_index_order)
{
  const std::size_t n = 20000, window = 1000, chunk = 16;
  std::mt19937 random(7);
  std::vector<std::vector<std::uint32_t>> neighbours(n);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  auto link = [&](std::size_t a, std::size_t b) {
    neighbours[a].push_back(std::uint32_t(b));
    neighbours[b].push_back(std::uint32_t(a));
    pairs.emplace_back(std::uint32_t(std::min(a, b)), std::uint32_t(std::max(a, b)));
  };
  // A 100 x 200 grid in row order, plus long-range links back and forth across windows.
  for(std::size_t i = 0; i < n; ++i)
  {
    if(i % 200 != 199)
      link(i, i + 1);
    if(i + 200 < n)
      link(i, i + 200);
    if(i % 97 == 0)
      link(i, random() % n);
  }
  pairs.erase(std::remove_if(pairs.begin(), pairs.end(), [](const auto& p) { return p.first == p.second; }), pairs.end());
  const ARAP::internal::Sweep_schedule schedule(n, pairs, window, chunk);
  ASSERT_EQ(schedule.items().size(), n);
  ASSERT_EQ(schedule.num_windows(), n / window);
  std::vector<std::size_t> slot(n, n);
  for(std::size_t s = 0; s < n; ++s)
  {
    ASSERT_EQ(slot[schedule.items()[s]], n) << "item listed twice";
    slot[schedule.items()[s]] = s;
  }
  for(const auto& p : pairs)
    EXPECT_LT(slot[p.first], slot[p.second]);

  std::vector<double> start(n);
  for(std::size_t i = 0; i < n; ++i)
    start[i] = std::sin(double(i));
  auto update = [&](std::size_t i, const std::vector<double>& x) {
    double sum = 0.5 * x[i];
    for(std::uint32_t j : neighbours[i])
      sum += 0.1 * x[j];
    return std::tanh(sum);
  };
  std::vector<double> expected = start;
  for(std::size_t i = 0; i < n; ++i)
    expected[i] = update(i, expected);
  for(unsigned threads : {1u, 2u, 3u, 0u})
  {
    std::vector<double> x = start;
    std::atomic<bool> chunk_has_a_pair{false}, chunk_too_long{false};
    schedule.run(threads, [&](std::size_t begin, std::size_t end, const auto& wait) {
      if(end - begin > chunk)
        chunk_too_long = true;
      const auto first = schedule.items().begin() + std::ptrdiff_t(begin), last = schedule.items().begin() + std::ptrdiff_t(end);
      for(auto i = first; i != last; ++i)
        for(std::uint32_t j : neighbours[*i])
          if(std::find(first, last, j) != last)
            chunk_has_a_pair = true;
      wait();
      double value[64];
      for(std::size_t s = begin; s < end; ++s)
        value[s - begin] = update(schedule.items()[s], x);
      for(std::size_t s = begin; s < end; ++s)
        x[schedule.items()[s]] = value[s - begin];
    });
    EXPECT_FALSE(chunk_has_a_pair) << threads << " threads";
    EXPECT_FALSE(chunk_too_long) << threads << " threads";
    EXPECT_TRUE(std::equal(x.begin(), x.end(), expected.begin())) << threads << " threads";
  }
}

// On a triangulated grid numbered row by row, a window cut in the middle of a row starts behind the
// levels of that row's remainder in the window before; the schedule cuts its windows at the starts of
// rows (173 items per row, 18 windows of about 961 items), near their nominal size, as many as asked.
TEST(Solver, sweep_schedule_cuts_its_windows_at_the_starts_of_rows_of_a_grid)
{
  const std::size_t width = 173, rows = 100, n = width * rows, window = 1000, chunk = 32;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for(std::size_t i = 0; i < n; ++i)
  {
    if(i % width != width - 1)
      pairs.emplace_back(std::uint32_t(i), std::uint32_t(i + 1));
    if(i + width < n)
      pairs.emplace_back(std::uint32_t(i), std::uint32_t(i + width));
    if(i % width != width - 1 && i + width + 1 < n)
      pairs.emplace_back(std::uint32_t(i), std::uint32_t(i + width + 1));
  }
  for(unsigned threads : {1u, 2u, 3u})
  {
    const ARAP::internal::Sweep_schedule schedule(n, pairs, window, chunk, threads);
    // 17 windows of 1000 rounded up to a multiple of the threads.
    const std::size_t count = (17 + threads - 1) / threads * threads;
    ASSERT_EQ(schedule.num_windows(), count) << threads << " threads";
    EXPECT_EQ(schedule.window_begin(0), 0u);
    for(std::size_t w = 1; w < count; ++w)
    {
      // Each window ends within an eighth of its share of the items left to it and the windows after.
      const std::size_t first = schedule.window_begin(w - 1), begin = schedule.window_begin(w);
      const double share = double(n - first) / double(count - (w - 1));
      EXPECT_EQ(begin % width, 0u) << "window " << w << " of " << count;
      EXPECT_NEAR(double(begin - first), share, share / 8 + 1.0) << "window " << w - 1;
    }
  }
}

// The cotangent Laplacian of the spokes-and-rims terms is zero on linear functions at interior vertices
// of a flat, irregular triangulation (its weights are not clamped, unlike CGAL's spokes weights).
TEST(Builders, spokes_and_rims_laplacian_reproduces_linear_functions)
{
  Mesh g;
  CGAL::make_grid(8, 8, g, [](std::size_t i, std::size_t j) {
    const double jitter = 0.3 * std::sin(double(7 * i + 13 * j));
    return Point(double(i) + jitter, double(j) + 0.5 * jitter * std::cos(double(i)), 0);
  }, true);
  std::vector<Mesh::Vertex_index> points(vertices(g).begin(), vertices(g).end());
  std::vector<Eigen::Vector3d> rest;
  for(auto v : points)
    rest.emplace_back(g.point(v).x(), g.point(v).y(), 0);
  auto local = [](Mesh::Vertex_index v) { return std::uint32_t(v.idx()); };
  auto user = [](Mesh::Vertex_index v) { return std::size_t(v.idx()); };
  ARAP::internal::Surface_region<Mesh, decltype(local), decltype(user)> region{&points, points.size(), &rest, local, user};
  ARAP::Energy_terms terms;
  ASSERT_TRUE(ARAP::build_surface_energy<ARAP::Spokes_and_rims_tag>(
    g, region, get(CGAL::vertex_point, g), CGAL::Weights::Single_cotangent_weight<Mesh>(), 0, 0, terms));
  std::vector<double> lf(points.size(), 0.0);
  auto f = [&](std::uint32_t i) { return 2.0 * rest[i].x() - 3.0 * rest[i].y() + 1.0; };
  double largest_weight = 0;
  for(const ARAP::Weighted_edge& e : terms.edges)
  {
    lf[e.i] += e.w * (f(e.i) - f(e.j));
    lf[e.j] -= e.w * (f(e.i) - f(e.j));
    largest_weight = (std::max)(largest_weight, std::abs(e.w));
  }
  std::size_t interior = 0;
  for(auto v : points)
    if(!is_border(v, g))
    {
      ++interior;
      EXPECT_NEAR(lf[v.idx()], 0.0, 1e-12 * largest_weight) << "vertex " << v.idx();
    }
  EXPECT_GT(interior, 20u);
}

// --- The solver alone, on hand-made terms -----------------------------------------------------------

TEST(Solver, chain_follows_a_rigid_motion_of_its_ends)
{
  // A bent chain of 6 points, one cell per point holding its two chain edges; ends constrained.
  ARAP::Energy_terms terms;
  terms.num_points = 6;
  for(std::uint32_t c = 0; c < 6; ++c)
  {
    if(c > 0)
      terms.edges.push_back(ARAP::Weighted_edge{c, c - 1, 1.0});
    if(c < 5)
      terms.edges.push_back(ARAP::Weighted_edge{c, c + 1, 1.0});
    terms.close_cell();
  }
  ARAP::Local_global_solver<>::Positions rest;
  for(int i = 0; i < 6; ++i)
    rest.emplace_back(i, 0.3 * i * i, 0.1 * i);
  std::vector<char> is_free{0, 1, 1, 1, 1, 0};
  ARAP::Local_global_solver<> solver;
  ASSERT_TRUE(solver.factor(terms, rest, is_free));
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.0, Eigen::Vector3d(0, 0, 1)).toRotationMatrix();
  ARAP::Local_global_solver<>::Positions q = rest;
  q[0] = R * rest[0];
  q[5] = R * rest[5];
  ARAP::Local_global_solver<>::Rotations rotations(6, Eigen::Matrix3d::Identity());
  // Two points and their images leave a rotation about their axis free; the chain must still keep
  // every length, and land on the rigid image when it starts there.
  for(int i = 1; i < 5; ++i)
    q[i] = R * rest[i];
  rotations.assign(6, R);
  const ARAP::Run_report r = solver.run(q, rotations, 5, 0, true);
  ASSERT_TRUE(r.status);
  for(int i = 0; i < 6; ++i)
    EXPECT_LE((q[i] - R * rest[i]).norm(), 1e-12);
  EXPECT_LE(r.energy_trace.back(), 1e-20);
}

// A run keeps its arrays in the solver for the next one (Run_scratch): a second run from the same
// start, a run after a failed one, and two runs at once on one solver from two threads (one of them
// in arrays of its own) each give, bit for bit, what the first run gave; the failed run leaves its
// inputs as they were.
TEST(Solver, runs_give_the_same_bits_again_after_a_failure_and_two_at_once)
{
  const std::uint32_t width = 60, n = width * width;
  ARAP::Energy_terms terms;
  terms.num_points = n;
  for(std::uint32_t c = 0; c < n; ++c)
  {
    const std::uint32_t i = c / width, j = c % width;
    for(std::uint32_t d : {c - 1, c + 1, c - width, c + width})
      if((d == c - 1 && j > 0) || (d == c + 1 && j + 1 < width) || (d == c - width && i > 0) ||
         (d == c + width && i + 1 < width))
        terms.edges.push_back(ARAP::Weighted_edge{c, d, 1.0 + 0.1 * std::sin(double(c + d))});
    terms.close_cell();
  }
  using Solver = ARAP::Local_global_solver<>;
  Solver::Positions rest, start;
  std::vector<char> is_free(n, 1);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, 0, 0)).toRotationMatrix();
  for(std::uint32_t c = 0; c < n; ++c)
  {
    const double x = double(c % width), y = double(c / width);
    rest.emplace_back(x, y, 0.3 * std::sin(0.2 * x + 0.1 * y));
    const bool last_row = c / width == width - 1;
    is_free[c] = (c / width == 0 || last_row) ? 0 : 1;
    start.push_back(last_row ? Eigen::Vector3d(turn * rest.back() + Eigen::Vector3d(0, 0, 5)) : rest.back());
  }
  const auto same = [](const auto& a, const auto& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
  };
  for(ARAP::Acceleration acceleration : {ARAP::Acceleration::none, ARAP::Acceleration::anderson})
  {
    ARAP::Solver_options options;
    options.acceleration = acceleration;
    Solver solver(options);
    ASSERT_TRUE(solver.factor(terms, rest, is_free));
    const Solver::Rotations identity(n, Eigen::Matrix3d::Identity());
    auto run = [&](Solver::Positions& q, Solver::Rotations& R) { return solver.run(q, R, 15, 0); };
    Solver::Positions first_q = start;
    Solver::Rotations first_R = identity;
    ASSERT_TRUE(run(first_q, first_R).status);
    EXPECT_GT((first_q[n / 2] - rest[n / 2]).norm(), 0.1); // the middle moved

    Solver::Positions q = start;
    Solver::Rotations R = identity;
    ASSERT_TRUE(run(q, R).status);
    EXPECT_TRUE(same(q, first_q) && same(R, first_R)) << "second run, acceleration " << int(acceleration);

    Solver::Positions bad = start;
    bad[n - 1].x() = std::numeric_limits<double>::quiet_NaN();
    Solver::Positions bad_kept = bad;
    R = identity;
    EXPECT_EQ(run(bad, R).status.status, ARAP::Deformation_status::non_finite_result);
    EXPECT_TRUE(std::equal(bad.begin(), bad.end() - 1, bad_kept.begin()) && std::isnan(bad[n - 1].x()) &&
                same(R, identity));
    q = start;
    R = identity;
    ASSERT_TRUE(run(q, R).status);
    EXPECT_TRUE(same(q, first_q) && same(R, first_R)) << "after a failed run, acceleration " << int(acceleration);

    Solver::Positions q1 = start, q2 = start;
    Solver::Rotations R1 = identity, R2 = identity;
    bool ok1 = false, ok2 = false;
    std::thread other([&] { ok1 = bool(run(q1, R1).status); });
    ok2 = bool(run(q2, R2).status);
    other.join();
    EXPECT_TRUE(ok1 && ok2);
    EXPECT_TRUE(same(q1, first_q) && same(R1, first_R) && same(q2, first_q) && same(R2, first_R))
      << "two at once, acceleration " << int(acceleration);
  }
}

TEST(Solver, detects_an_unconstrained_component)
{
  ARAP::Energy_terms terms;
  terms.num_points = 4;
  // Points 0-1 linked, 2-3 linked, no edge between the pairs; only point 0 constrained.
  terms.edges = {{0, 1, 1.0}, {2, 3, 1.0}};
  terms.cell_offsets = {0, 1, 2};
  ARAP::Local_global_solver<>::Positions rest{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  ARAP::Local_global_solver<> solver;
  const ARAP::Deformation_report r = solver.factor(terms, rest, {0, 1, 1, 1});
  EXPECT_EQ(r.status, ARAP::Deformation_status::unconstrained_region);
  EXPECT_TRUE(r.index == 2 || r.index == 3);
}

TEST(Solver, negative_weights_are_counted_and_an_indefinite_laplacian_falls_back_to_lu)
{
  // Point 0 fixed, 1 and 2 free; the free-free weight -5 makes the reduced Laplacian
  // [[1 - 5, 5], [5, 1 - 5]] indefinite: Cholesky must refuse it, and the solver says so.
  ARAP::Energy_terms terms;
  terms.num_points = 3;
  terms.edges = {{1, 0, 1.0}, {1, 2, -5.0}, {2, 0, 1.0}, {2, 1, -5.0}};
  terms.cell_offsets = {0, 0, 2, 4};
  ARAP::Local_global_solver<>::Positions rest{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  ARAP::Local_global_solver<> keep;
  ASSERT_TRUE(keep.factor(terms, rest, {0, 1, 1}));
  EXPECT_TRUE(keep.fell_back_to_lu());
  EXPECT_STREQ(keep.factorization(), "eigen-sparse-lu");
  EXPECT_EQ(keep.weights().terms, 4u);
  EXPECT_EQ(keep.weights().negative, 2u);
  EXPECT_EQ(keep.weights().clamped, 0u);
  EXPECT_EQ(keep.weights().most_negative, -5.0);
  // The LU solve still solves the system: the rest pose with identity rotations stays put.
  ARAP::Local_global_solver<>::Positions q = rest;
  ARAP::Local_global_solver<>::Rotations rotations(3, Eigen::Matrix3d::Identity());
  ASSERT_TRUE(keep.global_step(q, rotations));
  for(int i = 0; i < 3; ++i)
    EXPECT_LE((q[i] - rest[i]).norm(), 1e-12);

  // Clamped, the free points hang on their positive edges only: Cholesky again.
  ARAP::Solver_options options;
  options.negative_weights = ARAP::Negative_weights::clamp;
  ARAP::Local_global_solver<> clamp(options);
  ASSERT_TRUE(clamp.factor(terms, rest, {0, 1, 1}));
  EXPECT_FALSE(clamp.fell_back_to_lu());
  EXPECT_EQ(clamp.weights().negative, 2u);
  EXPECT_EQ(clamp.weights().clamped, 2u);
  // Clamping can cut a free point off: then it is an unconstrained region, not a silent solve.
  ARAP::Energy_terms cut;
  cut.num_points = 3;
  cut.edges = {{1, 0, 1.0}, {2, 1, -1.0}};
  cut.cell_offsets = {0, 0, 1, 2};
  EXPECT_EQ(clamp.factor(cut, rest, {0, 1, 1}).status, ARAP::Deformation_status::unconstrained_region);
}

TEST(Solver, accepts_a_cgal_closest_rotation_traits_model)
{
  // The same problem with CGAL's SVD traits (its Matrix is Eigen's, through the generic path too).
  const Model& m = model("cylinder");
  struct Svd_traits : CGAL::Deformation_Eigen_closest_rotation_traits_3
  {};
  struct Traits : ARAP::Surface_deformation_traits<Mesh, ARAP::Spokes_and_rims_tag>
  {
    typedef Svd_traits Closest_rotation_traits;
  };
  Mesh a = m.mesh, b = m.mesh;
  ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_and_rims_tag, CGAL::Default, Traits> with_cgal(a);
  ARAP::Surface_deformation_3<Mesh> ours(b);
  select(with_cgal, m, a);
  select(ours, m, b);
  set_targets(with_cgal, m, a);
  set_targets(ours, m, b);
  ASSERT_TRUE(with_cgal.deform(20, 0));
  ASSERT_TRUE(ours.deform(20, 0));
  EXPECT_LE(max_deviation(positions(a), positions(b)) / bbox_diagonal(m.mesh), 1e-9);
}

// --- Closest rotations --------------------------------------------------------------------------------

namespace {

// Sets the kernels' instruction set for the life of the guard.
struct Kernel_isa_guard
{
  explicit Kernel_isa_guard(ARAP::internal::Kernel_isa isa) { ARAP::internal::kernel_isa_choice() = isa; }
  ~Kernel_isa_guard() { ARAP::internal::kernel_isa_choice() = ARAP::internal::Kernel_isa::automatic; }
};

// The rotation maximising trace(R m), from a full SVD: the reference.
Eigen::Matrix3d svd_rotation(const Eigen::Matrix3d& m)
{
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d u = svd.matrixU();
  if((svd.matrixV() * u.transpose()).determinant() < 0)
    u.col(2) *= -1;
  return svd.matrixV() * u.transpose();
}

Eigen::Matrix3d random_rotation(std::mt19937& random, double max_angle)
{
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> angle(0, max_angle);
  const Eigen::Vector3d axis = Eigen::Vector3d(normal(random), normal(random), normal(random)).normalized();
  return Eigen::AngleAxisd(angle(random), axis).toRotationMatrix();
}

} // namespace

TEST(Rotations, warm_started_and_batched_rotations_are_the_closest_rotation)
{
  // Covariances of every kind the local step meets: generic, reflected (det < 0), flat (rank two, as
  // on a planar one-ring), nearly flat, and rank one (collinear, no unique answer: only a rotation is
  // asked for).
  const double pi = std::acos(-1.0);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> uniform(-1, 1), log_scale(-3, 3);
  std::vector<Eigen::Matrix3d> m, starts;
  std::vector<bool> unique;
  for(int k = 0; k < 400; ++k)
  {
    const Eigen::Matrix3d U = random_rotation(random, pi), V = random_rotation(random, pi);
    Eigen::Vector3d s(1.0, 0.2 + 0.8 * std::abs(uniform(random)), std::abs(uniform(random)));
    const int kind = k % 5;
    if(kind == 1)
      s.z() = -s.z();
    if(kind == 2)
      s.z() = 0;
    if(kind == 3)
      s.z() = 1e-9;
    if(kind == 4)
      s.y() = s.z() = 0;
    m.push_back(std::pow(10.0, log_scale(random)) * U * s.asDiagonal() * V.transpose());
    unique.push_back(kind != 4);
    // Starts near the answer (the local step's case), far from it, and the identity.
    const Eigen::Matrix3d answer = svd_rotation(m.back());
    const int start = (k / 5) % 3;
    starts.push_back(start == 0 ? Eigen::Matrix3d(random_rotation(random, 0.1) * answer)
                                : start == 1 ? random_rotation(random, pi) : Eigen::Matrix3d::Identity());
  }
  const ARAP::Closest_rotation_traits_3 traits;
  auto expect_rotation = [](const Eigen::Matrix3d& R, std::size_t k) {
    EXPECT_LE((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14) << k;
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14) << k;
  };
  std::vector<Eigen::Matrix3d> warm(m.size());
  for(std::size_t k = 0; k < m.size(); ++k)
  {
    Eigen::Matrix3d R;
    traits.compute_close_rotation(m[k], R);
    warm[k] = starts[k];
    traits.compute_close_rotation_from(m[k], warm[k]);
    expect_rotation(R, k);
    expect_rotation(warm[k], k);
    if(unique[k])
    {
      const Eigen::Matrix3d reference = svd_rotation(m[k]);
      EXPECT_LE((R - reference).cwiseAbs().maxCoeff(), 1e-12) << k;
      EXPECT_LE((warm[k] - reference).cwiseAbs().maxCoeff(), 1e-12) << k;
    }
    else
    {
      // Any rotation taking the one direction of m to its image is a maximiser.
      const Eigen::Matrix3d reference = svd_rotation(m[k]);
      EXPECT_NEAR((warm[k] * m[k]).trace(), (reference * m[k]).trace(), 1e-12 * m[k].norm()) << k;
    }
  }
  // Batched: the same rotations as one cell at a time (with the same instruction set: the AVX2 copy
  // rounds differently, which ill-conditioned cells amplify), and bitwise the same however the cells
  // are grouped (the local step splits them among threads), with either copy.
  std::vector<Eigen::Matrix3d> whole = starts, baseline = starts;
  traits.compute_close_rotations_from(m.size(), m.data(), whole.data());
  {
    const Kernel_isa_guard guard(ARAP::internal::Kernel_isa::baseline);
    traits.compute_close_rotations_from(m.size(), m.data(), baseline.data());
  }
  for(std::size_t k = 0; k < m.size(); ++k)
  {
    expect_rotation(whole[k], k);
    expect_rotation(baseline[k], k);
    EXPECT_LE((baseline[k] - warm[k]).cwiseAbs().maxCoeff(), 1e-14) << k;
    if(unique[k])
    {
      EXPECT_LE((whole[k] - svd_rotation(m[k])).cwiseAbs().maxCoeff(), 1e-12) << k;
    }
  }
  for(const auto isa : {ARAP::internal::Kernel_isa::automatic, ARAP::internal::Kernel_isa::baseline})
  {
    const Kernel_isa_guard guard(isa);
    const std::vector<Eigen::Matrix3d>& reference = isa == ARAP::internal::Kernel_isa::automatic ? whole : baseline;
    for(std::size_t group : {1u, 3u, 5u, 7u, 32u})
    {
      std::vector<Eigen::Matrix3d> pieces = starts;
      for(std::size_t first = 1; first < m.size(); first += group)
        traits.compute_close_rotations_from(std::min(group, m.size() - first), m.data() + first,
                                            pieces.data() + first);
      traits.compute_close_rotations_from(1, m.data(), pieces.data());
      for(std::size_t k = 0; k < m.size(); ++k)
        for(int e = 0; e < 9; ++e)
          ASSERT_EQ(pieces[k].data()[e], reference[k].data()[e]) << "group " << group << ", cell " << k;
    }
  }
}

namespace {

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

} // namespace

TEST(Solver, gauss_seidel_gives_the_same_bits_with_its_fitting_covariances_first_or_per_batch)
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

TEST(Rotations, the_avx2_copy_of_the_local_step_computes_what_the_baseline_computes)
{
  if(!ARAP::internal::processor_has_avx2_fma())
    GTEST_SKIP() << "no AVX2 copy in this build, or no AVX2 and FMA on this processor";
  using ARAP::internal::Kernel_isa;
  // Batched rotations: the same to rounding (the copies may contract products into fused multiply-adds).
  std::mt19937 random(5);
  std::uniform_real_distribution<double> uniform(-1, 1);
  std::vector<Eigen::Matrix3d> m(203), starts(203);
  for(std::size_t k = 0; k < m.size(); ++k)
  {
    for(int e = 0; e < 9; ++e)
      m[k].data()[e] = uniform(random);
    starts[k] = random_rotation(random, k % 2 ? 0.2 : 3.0) * svd_rotation(m[k]);
  }
  const ARAP::Closest_rotation_traits_3 traits;
  std::vector<Eigen::Matrix3d> baseline = starts, avx2 = starts;
  {
    const Kernel_isa_guard guard(Kernel_isa::baseline);
    traits.compute_close_rotations_from(m.size(), m.data(), baseline.data());
  }
  ASSERT_TRUE(ARAP::internal::use_avx2_copy());
  traits.compute_close_rotations_from(m.size(), m.data(), avx2.data());
  for(std::size_t k = 0; k < m.size(); ++k)
  {
    EXPECT_LE((avx2[k] - baseline[k]).cwiseAbs().maxCoeff(), 1e-13) << k;
    EXPECT_LE((avx2[k] - svd_rotation(m[k])).cwiseAbs().maxCoeff(), 1e-12) << k;
  }
  // Whole deformations, through both local steps (Gauss-Seidel sweep, independent cells).
  const double diagonal = bbox_diagonal(model("cylinder").mesh);
  EXPECT_LE(max_deviation(deformed_with<ARAP::SR_ARAP_tag>(Kernel_isa::baseline, 30),
                          deformed_with<ARAP::SR_ARAP_tag>(Kernel_isa::automatic, 30)) / diagonal,
            1e-11);
  EXPECT_LE(max_deviation(deformed_with<ARAP::Spokes_and_rims_tag>(Kernel_isa::baseline, 30),
                          deformed_with<ARAP::Spokes_and_rims_tag>(Kernel_isa::automatic, 30)) / diagonal,
            1e-11);
}

namespace {

// Factors U (given by its upper triangle) and solves U x = b on `threads` threads; returns the relative
// residual and, through `rows`, the solution in the factor's row order, through `method` the
// factorization's name; `sparse`, `ordering` and `beside` are given to the factorization.
double solve_and_residual(const Eigen::SparseMatrix<double>& U, const Eigen::MatrixXd& b, unsigned threads,
                          std::vector<ARAP::internal::Padded_row3>& rows, std::size_t* bins = nullptr,
                          std::string* method = nullptr,
                          ARAP::internal::Spd_factorization::Sparse_method sparse =
                            ARAP::internal::Spd_factorization::Sparse_method::by_flops,
                          ARAP::internal::Spd_factorization::Sparse_ordering ordering =
                            ARAP::internal::Spd_factorization::Sparse_ordering::by_flops,
                          const std::function<void()>& beside = std::function<void()>())
{
  const Eigen::Index n = U.rows();
  ARAP::internal::Spd_factorization f;
  if(!f.compute(U, threads, sparse, ordering, beside))
    return std::numeric_limits<double>::infinity();
  if(bins)
    *bins = f.parallel_bins();
  if(method)
    *method = f.name();
  rows.assign(std::size_t(n), {});
  for(Eigen::Index u = 0; u < n; ++u)
    rows[f.position()[std::size_t(u)]] = {{b(u, 0), b(u, 1), b(u, 2), 0.0}};
  f.solve_in_place(rows);
  Eigen::MatrixXd X(n, 3);
  for(Eigen::Index u = 0; u < n; ++u)
    for(int c = 0; c < 3; ++c)
      X(u, c) = rows[f.position()[std::size_t(u)]].v[c];
  const Eigen::SparseMatrix<double> A = U.selfadjointView<Eigen::Upper>();
  return (A * X - b).norm() / b.norm();
}

} // namespace

TEST(Solver, parallel_factorization_and_solves_solve_the_system_and_do_not_depend_on_the_thread_count)
{
  // A triangulated 150 x 150 grid Laplacian, plus a small diagonal shift: large enough for the
  // elimination tree to be split into parallel bins, for the factorization and for the solves.
  const int N = 150, n = N * N;
  std::vector<Eigen::Triplet<double>> t;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> weight(0.5, 2.0);
  std::vector<double> diagonal(std::size_t(n), 1e-3);
  const int steps[3][2] = {{1, 0}, {0, 1}, {1, 1}};
  for(int i = 0; i < N; ++i)
    for(int j = 0; j < N; ++j)
      for(const auto& s : steps)
        if(i + s[0] < N && j + s[1] < N)
        {
          const int a = i * N + j, b = (i + s[0]) * N + j + s[1];
          const double w = weight(random);
          t.emplace_back(a, b, -w);
          diagonal[std::size_t(a)] += w;
          diagonal[std::size_t(b)] += w;
        }
  for(int a = 0; a < n; ++a)
    t.emplace_back(a, a, diagonal[std::size_t(a)]);
  Eigen::SparseMatrix<double> U(n, n);
  U.setFromTriplets(t.begin(), t.end());
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, 3);

  // Both ways of factoring a sparse factor: the up-looking one (the default at this size), and
  // CHOLMOD's supernodal one with its columns read in place (the default above 400 flops per factor
  // entry); and the up-looking one on METIS's ordering (tried above 400 flops per AMD factor entry,
  // about a million vertices, and kept if its fill is lower).
  typedef ARAP::internal::Spd_factorization::Sparse_method Sparse_method;
  typedef ARAP::internal::Spd_factorization::Sparse_ordering Sparse_ordering;
  const std::tuple<Sparse_method, Sparse_ordering, std::string> methods[] = {
    {Sparse_method::by_flops, Sparse_ordering::by_flops, ARAP::internal::Spd_factorization::default_name()},
    {Sparse_method::up_looking, Sparse_ordering::amd, ARAP::internal::Spd_factorization::default_name()},
#if defined(ARAP_HAS_CHOLMOD)
    {Sparse_method::supernodal, Sparse_ordering::by_flops, "cholmod-supernodal"},
    {Sparse_method::up_looking, Sparse_ordering::metis, "cholmod-metis-up-looking"},
#endif
  };
  for(const auto& [sparse, ordering, expected] : methods)
  {
    std::vector<std::vector<ARAP::internal::Padded_row3>> solutions;
    for(unsigned threads : {1u, 2u, 3u, 0u})
    {
      std::vector<ARAP::internal::Padded_row3> x;
      std::size_t bins = 0;
      std::string method;
      // The caller's work beside the factorization runs once and leaves the factor as it is.
      std::atomic<int> beside_runs{0};
      std::vector<double> beside_output;
      const auto beside = [&] {
        ++beside_runs;
        beside_output.assign(std::size_t(n), 1.0);
      };
      EXPECT_LE(solve_and_residual(U, b, threads, x, &bins, &method, sparse, ordering, beside), 1e-12) << threads << " threads";
      EXPECT_EQ(beside_runs.load(), 1) << threads << " threads, " << expected;
      EXPECT_EQ(beside_output.size(), std::size_t(n));
      EXPECT_EQ(method, expected);
      if(threads != 1 && ARAP::internal::default_thread_count() > 1)
      {
        EXPECT_GE(bins, 2u) << threads << " threads, " << expected;
      }
      solutions.push_back(x);
    }
    // Every row, of the factor and of the solution, is computed by the same operations whichever
    // thread runs it.
    for(std::size_t s = 1; s < solutions.size(); ++s)
      for(int k = 0; k < n; ++k)
        for(int c = 0; c < 3; ++c)
          ASSERT_EQ(solutions[s][std::size_t(k)].v[c], solutions[0][std::size_t(k)].v[c]) << expected;
  }

  // A 3D grid (27-point neighbourhood, 8,000 unknowns): a dense factor as tetrahedral meshes give,
  // which the CHOLMOD build keeps and solves with CHOLMOD.
  {
    const int M = 20, m3 = M * M * M;
    std::vector<Eigen::Triplet<double>> t3;
    std::vector<double> d3(std::size_t(m3), 1e-3);
    for(int i = 0; i < M; ++i)
      for(int j = 0; j < M; ++j)
        for(int k = 0; k < M; ++k)
          for(int s = 1; s < 8; ++s)
          {
            const int di = s & 1, dj = (s >> 1) & 1, dk = (s >> 2) & 1;
            if(i + di >= M || j + dj >= M || k + dk >= M)
              continue;
            const int a = (i * M + j) * M + k, c = ((i + di) * M + j + dj) * M + k + dk;
            const double w = weight(random);
            t3.emplace_back(a, c, -w);
            d3[std::size_t(a)] += w;
            d3[std::size_t(c)] += w;
          }
    for(int a = 0; a < m3; ++a)
      t3.emplace_back(a, a, d3[std::size_t(a)]);
    Eigen::SparseMatrix<double> U3(m3, m3);
    U3.setFromTriplets(t3.begin(), t3.end());
    const Eigen::MatrixXd b3 = Eigen::MatrixXd::Random(m3, 3);
    std::vector<ARAP::internal::Padded_row3> x;
    std::string method;
    EXPECT_LE(solve_and_residual(U3, b3, 0, x, nullptr, &method), 1e-12);
#if defined(ARAP_HAS_CHOLMOD)
    EXPECT_EQ(method, "cholmod-supernodal");
#endif
  }

  // Not positive definite: refused, so that the solver can fall back to LU.
  Eigen::SparseMatrix<double> indefinite = U;
  indefinite.coeffRef(n / 2, n / 2) = -1.0;
  ARAP::internal::Spd_factorization f;
  EXPECT_FALSE(f.compute(indefinite, 0));
  // The caller's work beside it runs once also when the factorization fails, at once or midway, and
  // when there is nothing to factor.
  for(const auto& [sparse, ordering, expected] : methods)
  {
    std::atomic<int> beside_runs{0};
    const auto beside = [&] { ++beside_runs; };
    ARAP::internal::Spd_factorization g;
    EXPECT_FALSE(g.compute(indefinite, 0, sparse, ordering, beside)) << expected;
    EXPECT_EQ(beside_runs.load(), 1) << expected;
    EXPECT_FALSE(g.compute(Eigen::SparseMatrix<double>(-U), 0, sparse, ordering, beside)) << expected;
    EXPECT_EQ(beside_runs.load(), 2) << expected;
    EXPECT_TRUE(g.compute(Eigen::SparseMatrix<double>(0, 0), 0, sparse, ordering, beside)) << expected;
    EXPECT_EQ(beside_runs.load(), 3) << expected;
  }
}

TEST(Solver, large_arrays_keep_their_contents_and_put_large_blocks_on_huge_page_boundaries)
{
  // 8 MB: above the 4 MiB from which blocks are aligned for huge pages; then grown and shrunk.
  ARAP::internal::Large_array<double> a;
  a.resize(1u << 20);
  for(std::size_t k = 0; k < a.size(); ++k)
    a[k] = double(k);
#if defined(__linux__)
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a.data()) % (std::uintptr_t(2) << 20), 0u);
#endif
  a.resize(3u << 20);
  a.push_back(-1.0);
  ARAP::internal::Large_array<double> b = a;
  b.resize(10);
  b.shrink_to_fit();
  for(std::size_t k = 0; k < (1u << 20); ++k)
    ASSERT_EQ(a[k], double(k));
  EXPECT_EQ(a.back(), -1.0);
  for(std::size_t k = 0; k < b.size(); ++k)
    EXPECT_EQ(b[k], double(k));
  // Small blocks come from the ordinary allocator.
  ARAP::internal::Large_array<int> small(100, 7);
  EXPECT_EQ(small[99], 7);
}

// --- Weights ----------------------------------------------------------------------------------------

TEST(Weights, user_weight_map_with_cotangents_equals_default_and_uniform_differs)
{
  const Model& m = model("cylinder");
  Mesh a = m.mesh, b = m.mesh, c = m.mesh;
  std::map<Mesh::Halfedge_index, double> w;
  CGAL::Weights::Single_cotangent_weight<Mesh> cot;
  for(auto h : halfedges(a))
    w[h] = cot(h, a, get(CGAL::vertex_point, a));
  typedef ARAP::Weight_map_calculator<boost::associative_property_map<std::map<Mesh::Halfedge_index, double>>> From_map;
  struct Map_traits : ARAP::Surface_deformation_traits<Mesh, ARAP::Spokes_and_rims_tag>
  {
    typedef From_map Weight_calculator;
  };
  struct Uniform_traits : ARAP::Surface_deformation_traits<Mesh, ARAP::Spokes_and_rims_tag>
  {
    typedef ARAP::Uniform_weight Weight_calculator;
  };
  ARAP::Surface_deformation_3<Mesh> def(a);
  ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_and_rims_tag, CGAL::Default, Map_traits> from_map(
    b, CGAL::parameters::weight_calculator(From_map(boost::make_assoc_property_map(w))));
  ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_and_rims_tag, CGAL::Default, Uniform_traits> uniform(c);
  select(def, m, a);
  select(from_map, m, b);
  select(uniform, m, c);
  set_targets(def, m, a);
  set_targets(from_map, m, b);
  set_targets(uniform, m, c);
  ASSERT_TRUE(def.deform(10, 0));
  ASSERT_TRUE(from_map.deform(10, 0));
  ASSERT_TRUE(uniform.deform(10, 0));
  const double diag = bbox_diagonal(m.mesh);
  EXPECT_LE(max_deviation(positions(a), positions(b)) / diag, 1e-13);
  EXPECT_GT(max_deviation(positions(a), positions(c)) / diag, 1e-4);
}

// --- Bad input: a defined status, no NaN, the mesh untouched ----------------------------------------

template <class Deformation>
void expect_failure(Deformation& d, const Mesh& g, ARAP::Deformation_status status, const std::string& fragment)
{
  const std::vector<Point> before = positions(g);
  EXPECT_FALSE(d.preprocess());
  EXPECT_EQ(d.last_report().status, status) << d.last_report().message;
  EXPECT_NE(d.last_report().message.find(fragment), std::string::npos) << d.last_report().message;
  EXPECT_FALSE(d.deform(5, 0));
  EXPECT_TRUE(same_bits(before, positions(g)));
}

// make_grid(n, n) has (n + 1)^2 vertices, row by row.
Mesh::Vertex_index interior_vertex(std::size_t n = 6) { return Mesh::Vertex_index(unsigned(2 * (n + 1) + 2)); }

Mesh grid(std::size_t n = 6)
{
  Mesh g;
  CGAL::make_grid(n, n, g, [](std::size_t i, std::size_t j) { return Point(double(i), double(j), 0.1 * double(i * j % 3)); }, true);
  return g;
}

TEST(Weights, obtuse_triangles_give_negative_spokes_and_rims_weights_which_clamp_removes)
{
  // A grid of right isosceles triangles has no obtuse angle; pushing one interior vertex towards a
  // neighbour makes obtuse angles around it.
  for(bool obtuse : {false, true})
  {
    Mesh g;
    CGAL::make_grid(6, 6, g, [](std::size_t i, std::size_t j) { return Point(double(i), double(j), 0); }, true);
    if(obtuse)
      g.point(interior_vertex()) = g.point(interior_vertex()) + K::Vector_3(0.45, 0.4, 0.3);
    for(ARAP::Negative_weights mode : {ARAP::Negative_weights::keep, ARAP::Negative_weights::clamp})
    {
      Mesh h = g;
      ARAP::Surface_deformation_3<Mesh> d(h, ARAP::parameters::negative_weights(mode));
      for(auto v : vertices(h))
        if(!is_border(v, h))
          d.insert_roi_vertex(v);
      d.insert_control_vertex(Mesh::Vertex_index(24));
      d.set_target_position(Mesh::Vertex_index(24), Point(3, 3, 1));
      ASSERT_TRUE(d.deform(20, 0)) << d.last_report().message;
      EXPECT_TRUE(all_finite(h));
      const ARAP::Weight_summary& w = d.solver().weights();
      EXPECT_GT(w.terms, 0u);
      if(!obtuse)
        EXPECT_EQ(w.negative, 0u);
      else
      {
        EXPECT_GT(w.negative, 0u);
        EXPECT_LT(w.most_negative, 0.0);
      }
      EXPECT_EQ(w.clamped, mode == ARAP::Negative_weights::clamp ? w.negative : 0u);
    }
  }
  // Changing the mode refactors: the clamped energy gives another shape.
  Mesh g;
  CGAL::make_grid(6, 6, g, [](std::size_t i, std::size_t j) { return Point(double(i), double(j), 0); }, true);
  g.point(interior_vertex()) = g.point(interior_vertex()) + K::Vector_3(0.45, 0.4, 0.3);
  ARAP::Surface_deformation_3<Mesh> d(g);
  for(auto v : vertices(g))
    if(!is_border(v, g))
      d.insert_roi_vertex(v);
  d.insert_control_vertex(Mesh::Vertex_index(24));
  d.set_target_position(Mesh::Vertex_index(24), Point(3, 3, 1));
  ASSERT_TRUE(d.deform(20, 0));
  const std::vector<Point> kept = positions(g);
  d.reset();
  d.set_negative_weights(ARAP::Negative_weights::clamp);
  d.set_target_position(Mesh::Vertex_index(24), Point(3, 3, 1));
  ASSERT_TRUE(d.deform(20, 0));
  EXPECT_GT(d.solver().weights().clamped, 0u);
  EXPECT_GT(max_deviation(kept, positions(g)), 1e-6);
}

TEST(Bad_input, non_triangle_face)
{
  Mesh g;
  CGAL::make_grid(5, 5, g, [](std::size_t i, std::size_t j) { return Point(double(i), double(j), 0); }, false);
  ARAP::Surface_deformation_3<Mesh> d(g);
  for(auto v : vertices(g))
    d.insert_roi_vertex(v);
  d.insert_control_vertex(*vertices(g).begin());
  expect_failure(d, g, ARAP::Deformation_status::non_triangle_face, "not a triangle");
}

TEST(Bad_input, degenerate_triangle_in_roi)
{
  Mesh g = grid();
  // Put an interior vertex on the segment of two of its neighbours: two triangles get zero area.
  const Mesh::Vertex_index v = interior_vertex();
  ASSERT_FALSE(is_border(v, g));
  const auto h = halfedge(v, g);
  g.point(v) = CGAL::midpoint(g.point(source(h, g)), g.point(target(next(h, g), g)));
  ARAP::Surface_deformation_3<Mesh> d(g);
  for(auto u : vertices(g))
    if(!is_border(u, g))
      d.insert_roi_vertex(u);
  expect_failure(d, g, ARAP::Deformation_status::degenerate_element, "zero area");
}

TEST(Bad_input, nan_coordinate)
{
  for(double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
  {
    Mesh g = grid();
    g.point(Mesh::Vertex_index(20)) = Point(bad, 0, 0);
    ARAP::Surface_deformation_3<Mesh> d(g);
    for(auto u : vertices(g))
      if(!is_border(u, g))
        d.insert_roi_vertex(u);
    expect_failure(d, g, ARAP::Deformation_status::non_finite_input, "vertex 20");
  }
}

TEST(Bad_input, nan_target_leaves_mesh_and_state_untouched)
{
  Mesh g = grid();
  ARAP::Surface_deformation_3<Mesh> d(g);
  for(auto u : vertices(g))
    if(!is_border(u, g))
      d.insert_roi_vertex(u);
  const Mesh::Vertex_index handle = interior_vertex();
  d.insert_control_vertex(handle);
  d.set_target_position(handle, Point(2, 2, 1));
  ASSERT_TRUE(d.deform(5, 0));
  const std::vector<Point> good = positions(g);
  d.set_target_position(handle, Point(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  EXPECT_FALSE(d.deform(5, 0));
  EXPECT_EQ(d.last_report().status, ARAP::Deformation_status::non_finite_input);
  EXPECT_TRUE(same_bits(good, positions(g)));
  // The state survives: a finite target again deforms from where it was.
  d.set_target_position(handle, Point(2, 2, 1));
  EXPECT_TRUE(d.deform(5, 0));
  EXPECT_TRUE(all_finite(g));
}

TEST(Bad_input, free_region_without_constraint)
{
  // The closed cactus entirely in the ROI, no control: nothing pins it.
  Mesh g = model("cactus").mesh;
  ARAP::Surface_deformation_3<Mesh> d(g);
  for(auto v : vertices(g))
    d.insert_roi_vertex(v);
  expect_failure(d, g, ARAP::Deformation_status::unconstrained_region, "no fixed or control vertex");
}

TEST(Bad_input, one_component_without_constraint)
{
  // Two disjoint copies of a grid, all in the ROI; only the first has a control vertex.
  Mesh g = grid(), second = grid();
  for(auto v : vertices(second))
    second.point(v) = second.point(v) + K::Vector_3(10, 0, 0);
  CGAL::copy_face_graph(second, g);
  ARAP::Surface_deformation_3<Mesh> d(g);
  for(auto v : vertices(g))
    d.insert_roi_vertex(v);
  d.insert_control_vertex(Mesh::Vertex_index(0));
  expect_failure(d, g, ARAP::Deformation_status::unconstrained_region, "no fixed or control vertex");
  // The report names a vertex of the second copy, the one without a control.
  EXPECT_GE(d.last_report().index, num_vertices(second));
  EXPECT_NE(d.last_report().message.find("vertex " + std::to_string(d.last_report().index)), std::string::npos);
}

TEST(Bad_input, empty_roi)
{
  Mesh g = grid();
  ARAP::Surface_deformation_3<Mesh> d(g);
  expect_failure(d, g, ARAP::Deformation_status::empty_roi, "empty");
}

TEST(Bad_input, control_outside_roi_is_inserted_in_roi)
{
  Mesh g = grid();
  ARAP::Surface_deformation_3<Mesh> d(g);
  const Mesh::Vertex_index v = interior_vertex();
  EXPECT_FALSE(d.is_roi_vertex(v));
  EXPECT_TRUE(d.insert_control_vertex(v));
  EXPECT_TRUE(d.is_roi_vertex(v));
  EXPECT_TRUE(d.is_control_vertex(v));
  EXPECT_FALSE(d.insert_control_vertex(v));
  EXPECT_EQ(d.roi_vertices().size(), 1u);
  // A ROI of control vertices only has nothing to solve: the handle goes to its target.
  d.set_target_position(v, Point(1, 2, 3));
  ASSERT_TRUE(d.deform(3, 0));
  EXPECT_EQ(g.point(v), Point(1, 2, 3));
}

// --- Strong guarantee: a failing preprocess() or deform() after a successful deform() leaves the mesh
// as that deform() left it, and the object usable once the cause is undone.

template <class Break, class Repair>
void expect_strong_guarantee(ARAP::Surface_deformation_3<Mesh>& d, const Mesh& g, ARAP::Deformation_status status,
                             const Break& break_it, const Repair& repair, bool preprocess_fails = true)
{
  ASSERT_TRUE(d.deform(5, 0)) << d.last_report().message;
  const std::vector<Point> deformed = positions(g);
  break_it();
  EXPECT_FALSE(d.deform(5, 0));
  EXPECT_EQ(d.last_report().status, status) << d.last_report().message;
  EXPECT_TRUE(same_bits(deformed, positions(g)));
  EXPECT_EQ(d.preprocess(), !preprocess_fails); // a target is not part of preprocessing
  EXPECT_TRUE(same_bits(deformed, positions(g)));
  repair();
  EXPECT_TRUE(d.deform(5, 0)) << d.last_report().message;
  EXPECT_TRUE(all_finite(g));
}

// The ROI: the interior vertices with x < 3 of a 7 x 7 grid; the handle: vertex 16 (row 2, column 2).
void left_roi(ARAP::Surface_deformation_3<Mesh>& d, const Mesh& g)
{
  for(auto v : vertices(g))
    if(!is_border(v, g) && g.point(v).x() < 3)
      d.insert_roi_vertex(v);
  d.insert_control_vertex(interior_vertex());
  d.set_target_position(interior_vertex(), Point(2, 2, 1));
}

TEST(Strong_guarantee, degenerate_triangle_entering_the_roi)
{
  Mesh g = grid();
  // Vertex 33 (row 4, column 5) on the segment of two neighbours: its triangles are flat.
  const Mesh::Vertex_index flat(33);
  const auto h = halfedge(flat, g);
  g.point(flat) = CGAL::midpoint(g.point(source(h, g)), g.point(target(next(h, g), g)));
  ARAP::Surface_deformation_3<Mesh> d(g);
  left_roi(d, g);
  expect_strong_guarantee(d, g, ARAP::Deformation_status::degenerate_element,
                          [&] { d.insert_roi_vertex(flat); }, [&] { d.erase_roi_vertex(flat); });
}

TEST(Strong_guarantee, quad_entering_the_roi)
{
  // A 6 x 6 grid of quads, triangulated where x < 3 only.
  Mesh g;
  CGAL::make_grid(6, 6, g, [](std::size_t i, std::size_t j) { return Point(double(i), double(j), 0.1 * double(i * j % 3)); }, false);
  std::vector<Mesh::Face_index> left;
  for(auto f : faces(g))
  {
    bool all_left = true;
    for(auto v : CGAL::vertices_around_face(halfedge(f, g), g))
      all_left = all_left && g.point(v).x() < 4.5;
    if(all_left)
      left.push_back(f);
  }
  for(auto f : left)
    CGAL::Euler::split_face(halfedge(f, g), next(next(halfedge(f, g), g), g), g);
  ARAP::Surface_deformation_3<Mesh> d(g);
  left_roi(d, g);
  const Mesh::Vertex_index right(33);
  expect_strong_guarantee(d, g, ARAP::Deformation_status::non_triangle_face,
                          [&] { d.insert_roi_vertex(right); }, [&] { d.erase_roi_vertex(right); });
}

TEST(Strong_guarantee, last_control_erased_from_an_unpinned_region)
{
  // The whole grid in the ROI: the handle is all that pins it.
  Mesh g = grid();
  ARAP::Surface_deformation_3<Mesh> d(g);
  for(auto v : vertices(g))
    d.insert_roi_vertex(v);
  d.insert_control_vertex(Mesh::Vertex_index(0));
  d.set_target_position(Mesh::Vertex_index(0), Point(0, 0, 1));
  expect_strong_guarantee(d, g, ARAP::Deformation_status::unconstrained_region,
                          [&] { d.erase_control_vertex(Mesh::Vertex_index(0)); },
                          [&] {
                            d.insert_control_vertex(Mesh::Vertex_index(0));
                            d.set_target_position(Mesh::Vertex_index(0), Point(0, 0, 1));
                          });
}

TEST(Strong_guarantee, roi_cleared)
{
  Mesh g = grid();
  ARAP::Surface_deformation_3<Mesh> d(g);
  left_roi(d, g);
  expect_strong_guarantee(d, g, ARAP::Deformation_status::empty_roi, [&] { d.clear_roi_vertices(); },
                          [&] { left_roi(d, g); });
}

TEST(Strong_guarantee, non_finite_target)
{
  Mesh g = grid();
  ARAP::Surface_deformation_3<Mesh> d(g);
  left_roi(d, g);
  expect_strong_guarantee(d, g, ARAP::Deformation_status::non_finite_input,
                          [&] { d.set_target_position(interior_vertex(), Point(0, std::numeric_limits<double>::infinity(), 0)); },
                          [&] { d.set_target_position(interior_vertex(), Point(2, 2, 1)); }, false);
}

TEST(Strong_guarantee, roi_shrink_with_a_non_finite_target)
{
  // The ROI loses its x = 2 column while the target becomes NaN: the failing deform() moves nothing,
  // not even the vertices that left the ROI (they go back to rest once a deform() succeeds).
  Mesh g = grid();
  const std::vector<Point> rest = positions(g);
  ARAP::Surface_deformation_3<Mesh> d(g);
  left_roi(d, g);
  ASSERT_TRUE(d.deform(5, 0));
  const std::vector<Point> deformed = positions(g);
  std::vector<Mesh::Vertex_index> leaving;
  for(auto v : vertices(g))
    if(d.is_roi_vertex(v) && rest[v.idx()].x() == 2 && v != interior_vertex())
      leaving.push_back(v);
  ASSERT_FALSE(leaving.empty());
  bool moved = false;
  for(auto v : leaving)
  {
    moved = moved || deformed[v.idx()] != rest[v.idx()];
    d.erase_roi_vertex(v);
  }
  ASSERT_TRUE(moved);
  d.set_target_position(interior_vertex(), Point(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  EXPECT_FALSE(d.deform(5, 0));
  EXPECT_TRUE(same_bits(deformed, positions(g)));
  d.set_target_position(interior_vertex(), Point(2, 2, 1));
  ASSERT_TRUE(d.deform(5, 0)) << d.last_report().message;
  for(auto v : leaving)
    EXPECT_EQ(g.point(v), rest[v.idx()]);
}

// --- The one-off function ---------------------------------------------------------------------------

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

// --- Readers ----------------------------------------------------------------------------------------

template <class F>
std::string format_error(const F& f)
{
  try
  {
    f();
  }
  catch(const ARAP::IO::Format_error& e)
  {
    return e.what();
  }
  return "";
}

TEST(Readers, selection)
{
  std::istringstream good("# comment\n# 3 vertices\n0\n1\n2\n");
  const auto s = ARAP::IO::read_selection(good, 3);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[2], ARAP::IO::Selection_status::control);
  EXPECT_NE(format_error([] { std::istringstream in("0\n1\n"); ARAP::IO::read_selection(in, 3, "x.sel"); }).find("2 vertex statuses for a mesh of 3"), std::string::npos);
  EXPECT_NE(format_error([] { std::istringstream in("0\n1\n1\n1\n"); ARAP::IO::read_selection(in, 3, "x.sel"); }).find("x.sel:4"), std::string::npos);
  EXPECT_NE(format_error([] { std::istringstream in("0\n3\n1\n"); ARAP::IO::read_selection(in, 3, "x.sel"); }).find("'3'"), std::string::npos);
  EXPECT_NE(format_error([] { std::istringstream in("0\n-1\n1\n"); ARAP::IO::read_selection(in, 3); }).find("is not 0"), std::string::npos);
  EXPECT_NE(format_error([] { ARAP::IO::read_selection("/nonexistent/x.sel"); }).find("cannot open"), std::string::npos);
}

TEST(Readers, transform)
{
  std::istringstream good("# t\n1 0 0 1\n0 1 0 2\n0 0 1 3\n0 0 0 1\n");
  const Eigen::Matrix4d m = ARAP::IO::read_transform(good);
  EXPECT_EQ(m(1, 3), 2.0);
  auto error = [](const std::string& text) {
    return format_error([&] { std::istringstream in(text); ARAP::IO::read_transform(in, "x.def"); });
  };
  EXPECT_NE(error("1 0 0 1\n0 1 0 2\n").find("8 numbers"), std::string::npos);
  EXPECT_NE(error("1 0 0 1\n0 1 x 2\n0 0 1 3\n0 0 0 1\n").find("'x' is not a number"), std::string::npos);
  EXPECT_NE(error("1 0 0 1\n0 1 0 nan\n0 0 1 3\n0 0 0 1\n").find("not finite"), std::string::npos);
  EXPECT_NE(error("1 0 0 1\n0 0 0 2\n0 0 1 3\n0 0 0 1\n").find("singular"), std::string::npos);
  EXPECT_NE(error("1 0 0 1\n0 1 0 2\n0 0 1 3\n0 1 0 1\n").find("0 0 0 1"), std::string::npos);
  EXPECT_NE(error("1 0 0 1\n0 1 0 2\n0 0 1 3\n0 0 0 1 5\n").find("more than"), std::string::npos);
}

} // namespace
