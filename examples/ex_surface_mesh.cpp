// A CGAL::Surface_mesh, a region of interest made of the k-ring around a handle vertex, one
// deformation, then an interactive drag loop that moves the handle in small steps and runs a few
// iterations per step on the same factorization.
//
//   ex_surface_mesh [MESH.off]      (default: the Botsch08 cylinder of the source tree)
//
// Returns 0 if every check passes: the handle reaches its target, nothing outside the ROI moves, no
// coordinate is NaN, edge lengths in the ROI change little, and the dragged shape, once converged,
// is the shape a one-off deformation to the final target converges to.

#include <ARAP/Surface_deformation_3.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/selection.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#ifndef ARAP_DATA_DIR
#define ARAP_DATA_DIR "data"
#endif

typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;

namespace {

int failures = 0;
void check(bool ok, const std::string& what)
{
  std::cout << (ok ? "ok:     " : "FAILED: ") << what << '\n';
  failures += ok ? 0 : 1;
}

double diagonal(const Mesh& mesh)
{
  const CGAL::Bbox_3 b = CGAL::bbox_3(mesh.points().begin(), mesh.points().end());
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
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
  const std::string path = argc > 1 ? argv[1] : ARAP_DATA_DIR "/botsch08/cylinder.off";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(path, mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "cannot read a triangle mesh from " << path << '\n';
    return 1;
  }
  const Mesh rest = mesh;
  const double diag = diagonal(mesh);

  // The handle: the vertex nearest the top of the bounding box's axis.
  const CGAL::Bbox_3 box = CGAL::bbox_3(mesh.points().begin(), mesh.points().end());
  const Point top(0.5 * (box.xmin() + box.xmax()), 0.5 * (box.ymin() + box.ymax()), box.zmax());
  const vertex_descriptor handle = *std::min_element(vertices(mesh).begin(), vertices(mesh).end(),
    [&](vertex_descriptor a, vertex_descriptor b) {
      return CGAL::squared_distance(mesh.point(a), top) < CGAL::squared_distance(mesh.point(b), top);
    });

  //! [k-ring ROI]
  // Controls: the handle vertex and its 2-ring, so that the handle is a patch, not a spike.
  // CGAL::expand_vertex_selection adds the vertices within k edges of a selection and reports them.
  Mesh::Property_map<vertex_descriptor, bool> selected =
    mesh.add_property_map<vertex_descriptor, bool>("v:selected", false).first;
  std::vector<vertex_descriptor> controls{handle};
  put(selected, handle, true);
  CGAL::expand_vertex_selection(std::vector<vertex_descriptor>{handle}, mesh, 2, selected,
                                std::back_inserter(controls));

  // The region of interest: 20 more rings around the controls. Vertices next to it stay fixed.
  std::vector<vertex_descriptor> roi = controls;
  CGAL::expand_vertex_selection(controls, mesh, 20, selected, std::back_inserter(roi));

  ARAP::Surface_deformation_3<Mesh> deformation(mesh); // spokes and rims, cotangent weights
  deformation.insert_roi_vertices(roi.begin(), roi.end());
  deformation.insert_control_vertices(controls.begin(), controls.end());
  if(!deformation.preprocess()) // builds the energy and factors the system
  {
    std::cerr << "preprocess failed: " << deformation.last_report().message << '\n';
    return 1;
  }
  const Vector move(0.05 * diag, 0, 0); // push the handle sideways by 5% of the diagonal
  deformation.translate(controls.begin(), controls.end(), move);
  deformation.deform(50, 1e-5);
  //! [k-ring ROI]
  std::cout << roi.size() << " ROI vertices, " << controls.size() << " controls, "
            << deformation.last_run().iterations << " iterations\n";

  bool handle_ok = true, outside_ok = true, finite = true;
  for(vertex_descriptor c : controls)
    handle_ok = handle_ok && std::sqrt(CGAL::squared_distance(mesh.point(c), rest.point(c) + move)) < 1e-12 * diag;
  for(vertex_descriptor v : vertices(mesh))
  {
    if(!get(selected, v))
      outside_ok = outside_ok && mesh.point(v) == rest.point(v);
    finite = finite && std::isfinite(mesh.point(v).x()) && std::isfinite(mesh.point(v).y()) &&
             std::isfinite(mesh.point(v).z());
  }
  double stretch = 0;
  for(auto e : edges(mesh))
  {
    const vertex_descriptor a = source(halfedge(e, mesh), mesh), b = target(halfedge(e, mesh), mesh);
    if(get(selected, a) || get(selected, b))
      stretch = (std::max)(stretch, std::abs(std::sqrt(CGAL::squared_distance(mesh.point(a), mesh.point(b)) /
                                                       CGAL::squared_distance(rest.point(a), rest.point(b))) - 1));
  }
  std::cout << "largest relative edge-length change in the ROI: " << stretch << '\n';
  check(handle_ok, "the controls are at their targets");
  check(outside_ok, "vertices outside the ROI did not move");
  check(finite, "every coordinate is finite");
  check(stretch < 0.25, "edge lengths in the ROI changed by less than 25%");

  //! [drag loop]
  // The user drags the handle: 20 small moves, each followed by a few iterations from the previous
  // shape. Moving targets does not change the system, so preprocess() is not run again and every
  // step costs a few right-hand sides, solves and local steps.
  const Vector step(0, 0.01 * diag, 0);
  for(int i = 1; i <= 20; ++i)
  {
    const auto start = std::chrono::steady_clock::now();
    deformation.translate(controls.begin(), controls.end(), step);
    if(!deformation.deform(3, 0)) // 3 iterations, no stopping rule: a fixed cost per frame
    {
      std::cerr << "deform failed: " << deformation.last_report().message << '\n';
      return 1;
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::cout << "drag " << i << ": " << ms << " ms\n";
  }
  //! [drag loop]

  // Once the user lets go, converge; the shape is the one a single deformation to the final target
  // converges to (ARAP is not convex, but this small drag stays in one basin).
  deformation.deform(2000, 1e-9);
  Mesh once = rest;
  {
    ARAP::Surface_deformation_3<Mesh> direct(once);
    direct.insert_roi_vertices(roi.begin(), roi.end());
    direct.insert_control_vertices(controls.begin(), controls.end());
    direct.translate(controls.begin(), controls.end(), move + 20 * step);
    direct.deform(2000, 1e-9);
  }
  const double gap = max_distance(mesh, once) / diag;
  std::cout << "dragged vs one-off, converged: " << gap << " of the diagonal\n";
  check(gap < 1e-3, "the converged dragged shape is the converged one-off shape");
  return failures == 0 ? 0 : 1;
}
