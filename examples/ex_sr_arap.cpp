// Smooth rotations (SR-ARAP, Levi & Gotsman 2015) against spokes and rims on the Botsch08 cylinder's
// 120 degree bend, and Anderson acceleration.
//
//   ex_sr_arap [MESH.off MESH.sel MESH.def]      (default: the Botsch08 cylinder)
//
// Returns 0 if: both energies put the handles at their targets; SR-ARAP's sharpest crease (the
// largest angle between the normals of two neighbouring triangles in the region) is smaller than
// that of spokes and rims, which is what the smoothness term is for; SR-ARAP with alpha = 0 is the
// spokes energy (to 1e-8 of the diagonal); and Anderson acceleration reaches the tolerance in fewer
// iterations than the plain iteration (on spokes and rims).

#include <ARAP/IO/Botsch08.h>
#include <ARAP/Surface_deformation_3.h>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#ifndef ARAP_DATA_DIR
#define ARAP_DATA_DIR "data"
#endif

typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;

namespace {

struct Problem
{
  Mesh rest;
  std::vector<vertex_descriptor> roi, handles;
  std::vector<Point> targets;
};

// Sets the deformation's region and handles, then deforms; returns the run's iteration count.
template <class Deformation>
unsigned deform(Deformation& deformation, const Problem& problem, unsigned iterations, double tolerance)
{
  deformation.insert_roi_vertices(problem.roi.begin(), problem.roi.end());
  deformation.insert_control_vertices(problem.handles.begin(), problem.handles.end());
  for(std::size_t k = 0; k < problem.handles.size(); ++k)
    deformation.set_target_position(problem.handles[k], problem.targets[k]);
  if(!deformation.deform(iterations, tolerance))
  {
    std::cerr << "deformation failed: " << deformation.last_report().message << '\n';
    std::exit(1);
  }
  return deformation.last_run().iterations;
}

// The largest change, in degrees, of the angle between the normals of two triangles sharing an
// edge at a vertex of the region: how sharply the deformation creases the surface.
double sharpest_crease(const Mesh& mesh, const Problem& problem)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<bool> in_roi(num_vertices(mesh), false);
  for(vertex_descriptor v : problem.roi)
    in_roi[v] = true;
  auto angle = [](const Mesh& m, Mesh::Halfedge_index h) {
    const Kernel::Vector_3 n1 = PMP::compute_face_normal(face(h, m), m);
    const Kernel::Vector_3 n2 = PMP::compute_face_normal(face(opposite(h, m), m), m);
    return std::acos((std::max)(-1.0, (std::min)(1.0, n1 * n2))) * 180 / CGAL_PI;
  };
  double worst = 0;
  for(auto e : edges(mesh))
  {
    const auto h = halfedge(e, mesh);
    if(is_border_edge(h, mesh) || !(in_roi[source(h, mesh)] || in_roi[target(h, mesh)]))
      continue;
    worst = (std::max)(worst, std::abs(angle(mesh, h) - angle(problem.rest, h)));
  }
  return worst;
}

double max_distance(const Mesh& a, const Mesh& b)
{
  double d = 0;
  for(vertex_descriptor v : vertices(a))
    d = (std::max)(d, std::sqrt(CGAL::squared_distance(a.point(v), b.point(v))));
  return d;
}

} // namespace

int main(int argc, char** argv)
{
  const std::string stem = ARAP_DATA_DIR "/botsch08/cylinder";
  Problem problem;
  if(!CGAL::IO::read_polygon_mesh(argc > 3 ? argv[1] : stem + ".off", problem.rest))
    return 1;
  const auto selection = ARAP::IO::read_selection(argc > 3 ? argv[2] : stem + ".sel", num_vertices(problem.rest));
  const Eigen::Matrix4d transform = ARAP::IO::read_transform(argc > 3 ? argv[3] : stem + ".def");
  for(vertex_descriptor v : vertices(problem.rest))
  {
    if(selection[v] != ARAP::IO::Selection_status::fixed)
      problem.roi.push_back(v);
    if(selection[v] == ARAP::IO::Selection_status::control)
    {
      const Point& p = problem.rest.point(v);
      const Eigen::Vector4d t = transform * Eigen::Vector4d(p.x(), p.y(), p.z(), 1);
      problem.handles.push_back(v);
      problem.targets.emplace_back(t.x(), t.y(), t.z());
    }
  }
  const CGAL::Bbox_3 box = CGAL::bbox_3(problem.rest.points().begin(), problem.rest.points().end());
  const double diag = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                CGAL::square(box.zmax() - box.zmin()));

  Mesh sar = problem.rest;
  ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_and_rims_tag> plain(sar);
  deform(plain, problem, 300, 1e-6);

  //! [sr-arap]
  Mesh smooth = problem.rest;
  // alpha weighs the rotation smoothness term: 0.02 is CGAL's default; larger spreads bends further.
  ARAP::Surface_deformation_3<Mesh, ARAP::SR_ARAP_tag> sr(smooth, ARAP::parameters::sr_alpha(0.02));
  // Jacobi (default) is order-independent and parallel; Gauss_seidel reproduces CGAL's SRE_ARAP.
  sr.set_smooth_rotation_update(ARAP::Smooth_rotation_update::jacobi);
  //! [sr-arap]
  deform(sr, problem, 300, 1e-6);

  const double crease_sar = sharpest_crease(sar, problem), crease_sr = sharpest_crease(smooth, problem);
  std::cout << "sharpest crease: spokes and rims " << crease_sar << " degrees, SR-ARAP " << crease_sr << " degrees\n";

  Mesh spokes = problem.rest, sr0 = problem.rest;
  ARAP::Surface_deformation_3<Mesh, ARAP::Spokes_tag> spokes_deformation(spokes);
  ARAP::Surface_deformation_3<Mesh, ARAP::SR_ARAP_tag> sr0_deformation(sr0, ARAP::parameters::sr_alpha(0));
  deform(spokes_deformation, problem, 20, 0);
  deform(sr0_deformation, problem, 20, 0);
  const double alpha0_gap = max_distance(spokes, sr0) / diag;

  //! [anderson]
  // One deformation to a tight tolerance, plain and with Anderson acceleration.
  Mesh plain_mesh = problem.rest, fast_mesh = problem.rest;
  ARAP::Surface_deformation_3<Mesh> slow(plain_mesh);
  ARAP::Surface_deformation_3<Mesh> fast(fast_mesh, ARAP::parameters::acceleration(ARAP::Acceleration::anderson));
  const unsigned plain_iterations = deform(slow, problem, 3000, 1e-7);
  const unsigned anderson_iterations = deform(fast, problem, 3000, 1e-7);
  //! [anderson]
  std::cout << "spokes and rims to tolerance 1e-7: plain " << plain_iterations << " iterations, Anderson "
            << anderson_iterations << " iterations (" << fast.last_run().fallbacks << " fallbacks)\n";

  int failures = 0;
  auto check = [&](bool ok, const std::string& what) {
    std::cout << (ok ? "ok:     " : "FAILED: ") << what << '\n';
    failures += ok ? 0 : 1;
  };
  double handle_error = 0;
  for(std::size_t k = 0; k < problem.handles.size(); ++k)
    handle_error = (std::max)({handle_error, std::sqrt(CGAL::squared_distance(sar.point(problem.handles[k]), problem.targets[k])),
                               std::sqrt(CGAL::squared_distance(smooth.point(problem.handles[k]), problem.targets[k]))});
  check(handle_error < 1e-12 * diag, "the handles are at their targets");
  check(crease_sr < crease_sar, "SR-ARAP creases less than spokes and rims");
  std::cout << "SR-ARAP with alpha = 0 vs spokes: " << alpha0_gap << " of the diagonal\n";
  check(alpha0_gap < 1e-8, "SR-ARAP with alpha = 0 is spokes");
  check(anderson_iterations < plain_iterations, "Anderson needs fewer iterations");
  return failures == 0 ? 0 : 1;
}
