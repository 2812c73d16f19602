// The surface front over other FaceGraph models (Polyhedron_3 with and without ids, OpenMesh), user
// vertex point and index maps, geometric traits, and CGAL's closest rotation traits: all give the
// result of the default Surface_mesh set-up.
#include "support/surface_models.h"

#include <ARAP/Surface_deformation_3.h>

#include <CGAL/Deformation_Eigen_closest_rotation_traits_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#ifdef ARAP_TEST_OPENMESH
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <CGAL/boost/graph/graph_traits_PolyMesh_ArrayKernelT.h>
#endif

#include <fstream>
#include <map>
#include <string>
#include <vector>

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

TEST(Genericity, accepts_a_cgal_closest_rotation_traits_model)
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

} // namespace
