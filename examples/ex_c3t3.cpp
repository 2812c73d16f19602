// A tetrahedral mesh of a ball from CGAL's Mesh_3 (a Mesh_complex_3_in_triangulation_3), deformed
// directly with ARAP::Volume_deformation_3: the bottom cap is held in place and the top cap twisted
// by 60 degrees about the vertical axis.
//
//   ex_c3t3
//
// Returns 0 if: the top cap is at its targets, the bottom cap did not move, no tetrahedron of the
// complex is inverted, and the total volume of the tetrahedra changed by less than 10%.

#include <ARAP/Tetrahedral_mesh/C3T3_as_tetrahedral_mesh.h>
#include <ARAP/Volume_deformation_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/make_mesh_3.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <string>
#include <iostream>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Labeled_mesh_domain_3<Kernel> Domain;
typedef CGAL::Mesh_triangulation_3<Domain>::type Triangulation;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Triangulation> C3t3;
typedef CGAL::Mesh_criteria_3<Triangulation> Criteria;

namespace {

Kernel::FT unit_ball(const Point& p) { return CGAL::squared_distance(p, Point(CGAL::ORIGIN)) - 1; }

// Sum of the signed volumes of the complex's tetrahedra, and the smallest one.
std::pair<double, double> volumes(const C3t3& c3t3)
{
  double total = 0, smallest = std::numeric_limits<double>::infinity();
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
  {
    const double v = CGAL::volume(c->vertex(0)->point().point(), c->vertex(1)->point().point(),
                                  c->vertex(2)->point().point(), c->vertex(3)->point().point());
    total += v;
    smallest = (std::min)(smallest, v);
  }
  return {total, smallest};
}

} // namespace

int main()
{
  namespace params = CGAL::parameters;
  //! [c3t3]
  // A coarse mesh of the unit ball (a few hundred tetrahedra): meshing takes well under a second.
  const Domain domain = Domain::create_implicit_mesh_domain(unit_ball, Kernel::Sphere_3(CGAL::ORIGIN, 4.));
  const Criteria criteria(params::facet_angle = 25, params::facet_size = 0.3, params::facet_distance = 0.05,
                          params::cell_radius_edge_ratio = 3, params::cell_size = 0.3);
  C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude());
  //! [c3t3]
  const std::pair<double, double> before = volumes(c3t3);
  //! [c3t3 deformation]

  // The C3T3 is a TetrahedralMesh (ARAP/Tetrahedral_mesh/C3T3_as_tetrahedral_mesh.h): its cells are the cells in
  // the complex, its vertices the triangulation's, and the deformation writes the triangulation's
  // points.
  typedef ARAP::Volume_deformation_3<C3t3, ARAP::Tet_elements_tag> Deformation;
  typedef Deformation::vertex_descriptor vertex_descriptor; // Triangulation::Vertex_handle
  Deformation deformation(c3t3);

  // The ROI: every vertex of a cell in the complex (a Mesh_3 triangulation may hold others).
  std::vector<vertex_descriptor> top, bottom;
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    for(int i = 0; i < 4; ++i)
      deformation.insert_roi_vertex(c->vertex(i));
  for(vertex_descriptor v : deformation.roi_vertices())
  {
    const double z = v->point().point().z();
    if(z > 0.6)
      top.push_back(v);
    else if(z < -0.6)
      bottom.push_back(v);
  }
  //! [c3t3 deformation]
  std::vector<Point> top_rest, bottom_rest;
  for(vertex_descriptor v : top)
    top_rest.push_back(v->point().point());
  for(vertex_descriptor v : bottom)
    bottom_rest.push_back(v->point().point());
  //! [c3t3 controls]
  deformation.insert_control_vertices(top.begin(), top.end());    // moved
  deformation.insert_control_vertices(bottom.begin(), bottom.end()); // held: targets stay at rest
  if(!deformation.preprocess())
  {
    std::cerr << "preprocess failed: " << deformation.last_report().message << '\n';
    return 1;
  }
  const Eigen::Quaterniond twist(Eigen::AngleAxisd(CGAL_PI / 3, Eigen::Vector3d::UnitZ()));
  deformation.rotate(top.begin(), top.end(), Eigen::Vector3d(0, 0, 0), twist);
  if(!deformation.deform(200, 1e-6))
  {
    std::cerr << "deform failed: " << deformation.last_report().message << '\n';
    return 1;
  }
  //! [c3t3 controls]
  std::cout << c3t3.number_of_cells_in_complex() << " tetrahedra, " << deformation.roi_vertices().size()
            << " vertices (" << top.size() << " twisted, " << bottom.size() << " held), "
            << deformation.last_run().iterations << " iterations\n";

  int failures = 0;
  auto check = [&](bool ok, const std::string& what) {
    std::cout << (ok ? "ok:     " : "FAILED: ") << what << '\n';
    failures += ok ? 0 : 1;
  };
  double top_error = 0, bottom_error = 0;
  for(std::size_t k = 0; k < top.size(); ++k)
  {
    const Eigen::Vector3d p = twist * Eigen::Vector3d(top_rest[k].x(), top_rest[k].y(), top_rest[k].z());
    top_error = (std::max)(top_error, std::sqrt(CGAL::squared_distance(top[k]->point().point(), Point(p.x(), p.y(), p.z()))));
  }
  for(std::size_t k = 0; k < bottom.size(); ++k)
    bottom_error = (std::max)(bottom_error, std::sqrt(CGAL::squared_distance(bottom[k]->point().point(), bottom_rest[k])));
  const std::pair<double, double> after = volumes(c3t3);
  std::cout << "volume of the tetrahedra: " << before.first << " before, " << after.first << " after; smallest tetrahedron "
            << before.second << " before, " << after.second << " after\n";
  check(!top.empty() && !bottom.empty(), "both caps have vertices");
  check(top_error < 1e-12, "the top cap is twisted to its targets");
  check(bottom_error == 0, "the bottom cap did not move");
  check(before.second > 0 && after.second > 0, "no tetrahedron is inverted");
  check(std::abs(after.first / before.first - 1) < 0.10, "the volume changed by less than 10%");
  return failures == 0 ? 0 : 1;
}
