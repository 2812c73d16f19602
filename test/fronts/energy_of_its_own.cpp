// An energy declared in this file alone, as doc/extending.md says a user declares one: its tag and its
// cell builders in its own namespace, nothing else. The fronts take it on both weight paths (the
// mesh's cotangent weights and the intrinsic Delaunay ones), the builders check its cells against its
// tag, and the volume front refuses it (test/fronts/wrong_family.cpp, built to fail).
#include "fronts/grids.h"
#include "support/surface_models.h"

#include <ARAP/Surface_deformation_3.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace my_energies {

// Spokes with every weight doubled: twice the spokes energy, so the same minimiser.
struct Double_spokes_tag
{
  static constexpr const char* name() { return "double-spokes"; }
  static constexpr const char* summary() { return "spokes, every weight doubled"; }
  static constexpr ARAP::Energy_family family = ARAP::Energy_family::surface;
  static constexpr ARAP::Rotation_cells cells = ARAP::Rotation_cells::vertices;
  static constexpr bool smooth_rotations = false;
  template <class TriangleMesh>
  using Default_weights = CGAL::Weights::Cotangent_weight<TriangleMesh>;
};

template <class Context>
std::size_t add_surface_cell(Double_spokes_tag, const Context& cell, std::size_t c, ARAP::Energy_terms& terms)
{
  return cell.for_each_spoke(c, [&](std::uint32_t j, double w) {
    terms.edges.push_back(ARAP::Weighted_edge{std::uint32_t(c), j, 2 * w});
  });
}

template <class TriangleMesh>
std::size_t terms_of_halfedge(Double_spokes_tag, typename boost::graph_traits<TriangleMesh>::halfedge_descriptor,
                              const TriangleMesh&)
{
  return 1;
}

// A tag that declares smooth rotations and a cell builder that gives none: the builders refuse it.
struct Undeclared_smoothness_tag : Double_spokes_tag
{
  static constexpr const char* name() { return "undeclared-smoothness"; }
  static constexpr bool smooth_rotations = true;
};

template <class Context>
std::size_t add_surface_cell(Undeclared_smoothness_tag, const Context& cell, std::size_t c, ARAP::Energy_terms& terms)
{
  return add_surface_cell(Double_spokes_tag(), cell, c, terms);
}

template <class TriangleMesh>
std::size_t terms_of_halfedge(Undeclared_smoothness_tag, typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                              const TriangleMesh& tm)
{
  return terms_of_halfedge(Double_spokes_tag(), h, tm);
}

} // namespace my_energies

namespace {

using namespace arap_test;

// A bent, irregular grid (obtuse triangles, so that the intrinsic Delaunay weights differ from the
// cotangent ones), its first column fixed and its last one moved up and turned.
const std::size_t n = 8;

Mesh irregular_grid()
{
  Mesh g;
  CGAL::make_grid(n, n, g, [](std::size_t i, std::size_t j) {
    return Point(double(i) + 0.35 * std::sin(double(5 * i + 11 * j)), double(j) + 0.3 * std::cos(double(3 * i * j)),
                 0.2 * double((i * j) % 3));
  }, true);
  return g;
}

template <class Tag>
std::vector<Point> bend(ARAP::Edge_weights weights)
{
  Mesh g = irregular_grid();
  ARAP::Surface_deformation_3<Mesh, Tag> d(g, ARAP::parameters::weights(weights));
  for(auto v : vertices(g))
  {
    const std::size_t i = v.idx() % (n + 1);
    if(i > 0)
      d.insert_roi_vertex(v);
    if(i == n)
      d.insert_control_vertex(v);
  }
  EXPECT_TRUE(d.preprocess()) << d.last_report().message;
  for(auto v : vertices(g))
    if(v.idx() % (n + 1) == n)
    {
      const Point p = g.point(v);
      d.set_target_position(v, Point(p.x() - 0.3 * p.z(), p.y(), p.z() + 2.5));
    }
  d.deform(200, 0);
  return positions(g);
}

TEST(Energy_of_its_own, runs_on_both_weight_paths_as_the_energy_it_scales)
{
  for(ARAP::Edge_weights w : {ARAP::Edge_weights::cotangent, ARAP::Edge_weights::intrinsic_delaunay})
  {
    const std::vector<Point> spokes = bend<ARAP::Spokes_tag>(w);
    const std::vector<Point> doubled = bend<my_energies::Double_spokes_tag>(w);
    // The free vertices followed the handles: a real bend, not the rest shape.
    EXPECT_GT(max_deviation(spokes, positions(irregular_grid())), 1.0) << ARAP::option_name(ARAP::edge_weights_names(), w);
    EXPECT_LT(max_deviation(spokes, doubled), 1e-10) << ARAP::option_name(ARAP::edge_weights_names(), w);
  }
}

TEST(Energy_of_its_own, whose_cells_contradict_its_tag_is_refused_by_the_builders)
{
  for(ARAP::Edge_weights w : {ARAP::Edge_weights::cotangent, ARAP::Edge_weights::intrinsic_delaunay})
  {
    Mesh g = grid();
    ARAP::Surface_deformation_3<Mesh, my_energies::Undeclared_smoothness_tag> d(g, ARAP::parameters::weights(w));
    for(auto v : vertices(g))
      d.insert_roi_vertex(v);
    d.insert_control_vertex(*vertices(g).begin());
    try
    {
      d.preprocess();
      ADD_FAILURE() << "the builders took cells without the smoothness their tag declares";
    }
    catch(const std::logic_error& e)
    {
      EXPECT_NE(std::string(e.what()).find("undeclared-smoothness"), std::string::npos) << e.what();
    }
  }
}

} // namespace
