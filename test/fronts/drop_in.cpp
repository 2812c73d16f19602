// ARAP::Surface_mesh_deformation, the drop-in for CGAL::Surface_mesh_deformation: every public
// member CGAL documents exists with CGAL's signature (checked at compile time against CGAL's class),
// and an interactive session, driven through CGAL's API only, gives CGAL's shapes at every step.
#include "support/surface_models.h"

#include <ARAP/Surface_mesh_deformation.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Surface_mesh_deformation.h>
#include <CGAL/Weights/cotangent_weights.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

using namespace arap_test;

namespace drop_in_test {

// Compiles only if class K has each of CGAL's documented public members with CGAL's exact signature
// (return type, parameters, const-ness): a static_cast of a member pointer to another signature is
// ill-formed. Instantiated for CGAL's class too, so that the list itself is CGAL's.
template <class K>
constexpr bool has_cgal_members()
{
  typedef typename K::vertex_descriptor V;
  typedef typename K::Point P;
  typedef typename std::vector<V>::iterator It;
  typedef Eigen::Vector3d Vect;
  typedef Eigen::Quaterniond Quat;
  (void)static_cast<void (K::*)()>(&K::clear_roi_vertices);
  (void)static_cast<void (K::*)()>(&K::clear_control_vertices);
  (void)static_cast<bool (K::*)(V)>(&K::insert_control_vertex);
  (void)static_cast<void (K::*)(It, It)>(&K::template insert_control_vertices<It>);
  (void)static_cast<bool (K::*)(V)>(&K::erase_control_vertex);
  (void)static_cast<void (K::*)(It, It)>(&K::template insert_roi_vertices<It>);
  (void)static_cast<bool (K::*)(V)>(&K::insert_roi_vertex);
  (void)static_cast<bool (K::*)(V)>(&K::erase_roi_vertex);
  (void)static_cast<bool (K::*)()>(&K::preprocess);
  (void)static_cast<void (K::*)(V, const P&)>(&K::set_target_position);
  (void)static_cast<void (K::*)(V, const Vect&)>(&K::template translate<Vect>);
  (void)static_cast<void (K::*)(It, It, const Vect&)>(&K::template translate<It, Vect>);
  (void)static_cast<void (K::*)(V, const Vect&, const Quat&)>(&K::template rotate<Quat, Vect>);
  (void)static_cast<void (K::*)(It, It, const Vect&, const Quat&)>(&K::template rotate<It, Vect, Quat>);
  (void)static_cast<const P& (K::*)(V)>(&K::target_position);
  (void)static_cast<void (K::*)()>(&K::deform);
  (void)static_cast<void (K::*)(unsigned int, double)>(&K::deform);
  (void)static_cast<void (K::*)()>(&K::reset);
  (void)static_cast<void (K::*)()>(&K::overwrite_initial_geometry);
  (void)static_cast<unsigned int (K::*)()>(&K::iterations);
  (void)static_cast<double (K::*)()>(&K::tolerance);
  (void)static_cast<void (K::*)(unsigned int)>(&K::set_iterations);
  (void)static_cast<void (K::*)(double)>(&K::set_tolerance);
  (void)static_cast<const typename K::Roi_vertex_range& (K::*)() const>(&K::roi_vertices);
  (void)static_cast<bool (K::*)(V) const>(&K::is_roi_vertex);
  (void)static_cast<bool (K::*)(V) const>(&K::is_control_vertex);
  (void)static_cast<const typename K::Triangle_mesh& (K::*)() const>(&K::triangle_mesh);
  (void)static_cast<const typename K::Triangle_mesh& (K::*)() const>(&K::halfedge_graph);
  (void)static_cast<void (K::*)(double)>(&K::set_sre_arap_alpha);
  return true;
}

// CGAL's constructors, and no copy.
template <class K>
constexpr bool has_cgal_constructors()
{
  typedef typename K::Triangle_mesh TM;
  return std::is_constructible<K, TM&>::value && std::is_constructible<K, TM&, typename K::Vertex_index_map>::value &&
         std::is_constructible<K, TM&, typename K::Vertex_index_map, typename K::Hedge_index_map>::value &&
         std::is_constructible<K, TM&, typename K::Vertex_index_map, typename K::Hedge_index_map,
                               typename K::Vertex_point_map>::value &&
         std::is_constructible<K, TM&, typename K::Vertex_index_map, typename K::Hedge_index_map,
                               typename K::Vertex_point_map, typename K::Weight_calculator>::value &&
         !std::is_copy_constructible<K>::value;
}

// CGAL's typedefs, equal to CGAL's but for the closest-rotation traits (ours by default, any model
// of the same concept accepted).
template <class C, class A>
constexpr bool same_types()
{
  return std::is_same<typename C::Triangle_mesh, typename A::Triangle_mesh>::value &&
         std::is_same<typename C::Halfedge_graph, typename A::Halfedge_graph>::value &&
         std::is_same<typename C::Vertex_index_map, typename A::Vertex_index_map>::value &&
         std::is_same<typename C::Hedge_index_map, typename A::Hedge_index_map>::value &&
         std::is_same<typename C::Weight_calculator, typename A::Weight_calculator>::value &&
         std::is_same<typename C::Sparse_linear_solver, typename A::Sparse_linear_solver>::value &&
         std::is_same<typename C::Vertex_point_map, typename A::Vertex_point_map>::value &&
         std::is_same<typename C::vertex_descriptor, typename A::vertex_descriptor>::value &&
         std::is_same<typename C::halfedge_descriptor, typename A::halfedge_descriptor>::value &&
         std::is_same<typename C::Point, typename A::Point>::value &&
         std::is_same<typename C::Roi_vertex_range, typename A::Roi_vertex_range>::value;
}

template <class TM, class VIM, class HIM, CGAL::Deformation_algorithm_tag tag>
constexpr bool same_api()
{
  typedef CGAL::Surface_mesh_deformation<TM, VIM, HIM, tag> C;
  typedef ARAP::Surface_mesh_deformation<TM, VIM, HIM, tag> A;
  return has_cgal_members<C>() && has_cgal_members<A>() && has_cgal_constructors<C>() &&
         has_cgal_constructors<A>() && same_types<C, A>();
}

typedef CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> Polyhedron;
typedef boost::graph_traits<Polyhedron>::vertex_descriptor Polyhedron_vertex;
typedef boost::graph_traits<Polyhedron>::halfedge_descriptor Polyhedron_halfedge;
typedef boost::associative_property_map<std::map<Polyhedron_vertex, std::size_t>> Vertex_map;
typedef boost::associative_property_map<std::map<Polyhedron_halfedge, std::size_t>> Halfedge_map;

static_assert(same_api<Mesh, CGAL::Default, CGAL::Default, CGAL::SPOKES_AND_RIMS>(), "CGAL's API, spokes and rims");
static_assert(same_api<Mesh, CGAL::Default, CGAL::Default, CGAL::ORIGINAL_ARAP>(), "CGAL's API, original ARAP");
static_assert(same_api<Mesh, CGAL::Default, CGAL::Default, CGAL::SRE_ARAP>(), "CGAL's API, SRE-ARAP");
static_assert(same_api<Polyhedron, Vertex_map, Halfedge_map, CGAL::ORIGINAL_ARAP>(), "CGAL's API, user index maps");
static_assert(std::is_same<ARAP::Surface_mesh_deformation<Mesh>,
                           ARAP::Surface_mesh_deformation<Mesh, CGAL::Default, CGAL::Default, CGAL::SPOKES_AND_RIMS,
                                                          CGAL::Default, CGAL::Default, CGAL::Default,
                                                          CGAL::Default>>::value,
              "CGAL's defaults");

constexpr double relative_tolerance = 1e-8;

// A drag: the handle of the cactus (its Botsch08 controls) moved by `steps` cumulative translations
// along a loop, `deform()` with CGAL's defaults after each, then a rotation, a reset, a smaller ROI,
// `overwrite_initial_geometry()` and more drags; CGAL's class and ours see the same calls.
template <CGAL::Deformation_algorithm_tag tag>
void drag_session(const Model& model, int steps)
{
  Mesh cgal_mesh = model.mesh, our_mesh = model.mesh;
  CGAL::Surface_mesh_deformation<Mesh, CGAL::Default, CGAL::Default, tag> cgal(cgal_mesh);
  ARAP::Surface_mesh_deformation<Mesh, CGAL::Default, CGAL::Default, tag> ours(our_mesh);
  EXPECT_EQ(ours.iterations(), cgal.iterations());
  EXPECT_EQ(ours.tolerance(), cgal.tolerance());
  const double diagonal = bbox_diagonal(model.mesh);
  double largest = 0;
  auto expect_equal = [&](const std::string& step) {
    ASSERT_TRUE(all_finite(our_mesh)) << step;
    const double d = max_deviation(positions(cgal_mesh), positions(our_mesh)) / diagonal;
    largest = (std::max)(largest, d);
    EXPECT_LE(d, relative_tolerance) << step;
  };

  std::vector<vertex_descriptor> handle;
  for(auto v : vertices(model.mesh))
  {
    if(model.is_roi(v.idx()))
    {
      cgal.insert_roi_vertex(v);
      ours.insert_roi_vertex(v);
    }
    if(model.is_control(v.idx()))
      handle.push_back(v);
  }
  cgal.insert_control_vertices(handle.begin(), handle.end());
  ours.insert_control_vertices(handle.begin(), handle.end());
  ASSERT_EQ(cgal.preprocess(), ours.preprocess());
  ASSERT_EQ(ours.roi_vertices(), cgal.roi_vertices());

  Eigen::Vector3d previous(0, 0, 0);
  for(int i = 1; i <= steps; ++i)
  {
    const double t = 2 * 3.141592653589793 * i / steps;
    const Eigen::Vector3d offset = 0.15 * diagonal * Eigen::Vector3d(std::sin(t), 0.5 * (1 - std::cos(t)), 0.3 * std::sin(2 * t));
    cgal.translate(handle.begin(), handle.end(), offset - previous);
    ours.translate(handle.begin(), handle.end(), offset - previous);
    previous = offset;
    cgal.deform();
    ours.deform();
    expect_equal("drag step " + std::to_string(i));
    const Point& c = cgal.target_position(handle.front());
    const Point& a = ours.target_position(handle.front());
    EXPECT_LE(std::sqrt(CGAL::squared_distance(c, a)) / diagonal, 1e-15) << "target at step " << i;
  }

  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.3, 1, -0.2).normalized()));
  const Eigen::Vector3d center(our_mesh.point(handle.front()).x(), our_mesh.point(handle.front()).y(),
                               our_mesh.point(handle.front()).z());
  cgal.rotate(handle.begin(), handle.end(), center, q);
  ours.rotate(handle.begin(), handle.end(), center, q);
  cgal.deform(20, 0);
  ours.deform(20, 0);
  expect_equal("rotation, 20 iterations");

  cgal.reset();
  ours.reset();
  expect_equal("reset");

  // A smaller ROI: every seventh free vertex out (back to rest at the next preprocess in both).
  std::size_t k = 0;
  for(auto v : vertices(model.mesh))
    if(model.is_roi(v.idx()) && k++ % 7 == 0)
    {
      EXPECT_EQ(cgal.erase_roi_vertex(v), ours.erase_roi_vertex(v));
    }
  cgal.set_iterations(10);
  ours.set_iterations(10);
  cgal.set_tolerance(0);
  ours.set_tolerance(0);
  cgal.translate(handle.begin(), handle.end(), Eigen::Vector3d(0, 0.1 * diagonal, 0));
  ours.translate(handle.begin(), handle.end(), Eigen::Vector3d(0, 0.1 * diagonal, 0));
  cgal.deform();
  ours.deform();
  expect_equal("smaller ROI");

  cgal.set_sre_arap_alpha(0.2);
  ours.set_sre_arap_alpha(0.2);
  cgal.deform(5, 1e-4);
  ours.deform(5, 1e-4);
  expect_equal("alpha 0.2");
  std::cout << "largest deviation from CGAL over the session: " << largest << " of the diagonal; the handle moved "
            << max_deviation(positions(model.mesh), positions(our_mesh)) / diagonal << " of it\n";
}

TEST(Drop_in, cactus_drag_session_original_arap) { drag_session<CGAL::ORIGINAL_ARAP>(model("cactus"), 24); }
TEST(Drop_in, cactus_drag_session_spokes_and_rims) { drag_session<CGAL::SPOKES_AND_RIMS>(model("cactus"), 24); }
TEST(Drop_in, cactus_drag_session_sre_arap) { drag_session<CGAL::SRE_ARAP>(model("cactus"), 24); }

// A weight calculator without a default constructor, in CGAL's five-argument constructor.
struct Weights_times
{
  explicit Weights_times(double s) : scale(s) {}
  double scale;
  template <class VertexPointMap>
  double operator()(boost::graph_traits<Mesh>::halfedge_descriptor h, Mesh& tm, VertexPointMap vpm)
  {
    return scale * CGAL::Weights::Cotangent_weight<Mesh>()(h, tm, vpm);
  }
};

TEST(Drop_in, weight_calculator_without_default_constructor_equals_cgal)
{
  const Model& m = model("cylinder");
  Mesh cgal_mesh = m.mesh, our_mesh = m.mesh;
  CGAL::Surface_mesh_deformation<Mesh, CGAL::Default, CGAL::Default, CGAL::ORIGINAL_ARAP, Weights_times> cgal(
    cgal_mesh, get(CGAL::vertex_index, cgal_mesh), get(CGAL::halfedge_index, cgal_mesh), get(CGAL::vertex_point, cgal_mesh),
    Weights_times(3));
  ARAP::Surface_mesh_deformation<Mesh, CGAL::Default, CGAL::Default, CGAL::ORIGINAL_ARAP, Weights_times> ours(
    our_mesh, get(CGAL::vertex_index, our_mesh), get(CGAL::halfedge_index, our_mesh), get(CGAL::vertex_point, our_mesh),
    Weights_times(3));
  select(cgal, m, cgal_mesh);
  select(ours, m, our_mesh);
  set_targets(cgal, m, cgal_mesh);
  set_targets(ours, m, our_mesh);
  cgal.deform(30, 0);
  ours.deform(30, 0);
  EXPECT_LE(max_deviation(positions(cgal_mesh), positions(our_mesh)) / bbox_diagonal(m.mesh), relative_tolerance);
}

} // namespace drop_in_test
