// A CGAL::Polyhedron_3 deformed through a custom vertex point map: the polyhedron keeps its rest
// shape, and the deformation writes a separate array of points (a "pose"), as an animation system
// that keeps one rest mesh and many poses would. The region and the handle come from the Botsch08
// selection and transform files (ARAP/IO/Botsch08.h).
//
//   ex_polyhedron_point_map [MESH.off [MESH.sel MESH.def]]   (default: the Botsch08 cactus)
//
// Returns 0 if: the polyhedron's own points did not change, the handles of the pose are at their
// targets, the pose's vertices outside the region are the rest positions, and the pose is finite.

#include <ARAP/IO/Botsch08.h>
#include <ARAP/Surface_deformation_3.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#ifndef ARAP_DATA_DIR
#define ARAP_DATA_DIR "data"
#endif

typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Polyhedron_3<Kernel, CGAL::Polyhedron_items_with_id_3> Polyhedron;
typedef boost::graph_traits<Polyhedron>::vertex_descriptor vertex_descriptor;

int main(int argc, char** argv)
{
  const std::string stem = ARAP_DATA_DIR "/botsch08/cactus";
  const std::string mesh_path = argc > 1 ? argv[1] : stem + ".off";
  const std::string sel_path = argc > 3 ? argv[2] : stem + ".sel";
  const std::string def_path = argc > 3 ? argv[3] : stem + ".def";

  Polyhedron polyhedron;
  if(!CGAL::IO::read_polygon_mesh(mesh_path, polyhedron) || !CGAL::is_triangle_mesh(polyhedron))
  {
    std::cerr << "cannot read a triangle mesh from " << mesh_path << '\n';
    return 1;
  }
  //! [point map]
  // Vertex ids 0..n-1 in the file's order; they index the pose.
  CGAL::set_halfedgeds_items_id(polyhedron);
  typedef boost::property_map<Polyhedron, CGAL::vertex_index_t>::const_type Vertex_index_map;
  const Vertex_index_map vim = get(CGAL::vertex_index, polyhedron);

  // The pose starts as a copy of the rest shape; the deformation reads and writes only the pose.
  std::vector<Point> pose;
  for(vertex_descriptor v : vertices(polyhedron))
    pose.push_back(v->point());
  const std::vector<Point> rest = pose;
  typedef boost::iterator_property_map<std::vector<Point>::iterator, Vertex_index_map> Pose_map;
  const Pose_map pose_map(pose.begin(), vim);

  ARAP::Surface_deformation_3<Polyhedron, ARAP::Spokes_and_rims_tag, Pose_map> deformation(
    polyhedron, CGAL::parameters::vertex_point_map(pose_map).vertex_index_map(vim));
  //! [point map]

  const std::vector<ARAP::IO::Selection_status> selection = ARAP::IO::read_selection(sel_path, pose.size());
  const Eigen::Matrix4d transform = ARAP::IO::read_transform(def_path);
  std::vector<vertex_descriptor> handles;
  for(vertex_descriptor v : vertices(polyhedron))
  {
    const ARAP::IO::Selection_status s = selection[get(vim, v)];
    if(s != ARAP::IO::Selection_status::fixed)
      deformation.insert_roi_vertex(v);
    if(s == ARAP::IO::Selection_status::control)
    {
      deformation.insert_control_vertex(v);
      handles.push_back(v);
    }
  }
  if(!deformation.preprocess())
  {
    std::cerr << "preprocess failed: " << deformation.last_report().message << '\n';
    return 1;
  }
  std::vector<Point> targets;
  for(vertex_descriptor h : handles)
  {
    const Point& p = h->point();
    const Eigen::Vector4d t = transform * Eigen::Vector4d(p.x(), p.y(), p.z(), 1);
    targets.emplace_back(t.x(), t.y(), t.z());
    deformation.set_target_position(h, targets.back());
  }
  if(!deformation.deform(200, 1e-6))
  {
    std::cerr << "deform failed: " << deformation.last_report().message << '\n';
    return 1;
  }
  std::cout << deformation.roi_vertices().size() << " ROI vertices, " << handles.size() << " handles, "
            << deformation.last_run().iterations << " iterations\n";

  int failures = 0;
  auto check = [&](bool ok, const char* what) {
    std::cout << (ok ? "ok:     " : "FAILED: ") << what << '\n';
    failures += ok ? 0 : 1;
  };
  bool rest_kept = true, outside_kept = true, finite = true, moved = false;
  for(vertex_descriptor v : vertices(polyhedron))
  {
    const Point& p = pose[get(vim, v)];
    rest_kept = rest_kept && v->point() == rest[get(vim, v)]; // touched only through the pose map
    if(!deformation.is_roi_vertex(v))
      outside_kept = outside_kept && p == v->point();
    else
      moved = moved || p != v->point();
    finite = finite && std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
  }
  double handle_error = 0;
  for(std::size_t k = 0; k < handles.size(); ++k)
    handle_error = (std::max)(handle_error, std::sqrt(CGAL::squared_distance(pose[get(vim, handles[k])], targets[k])));
  check(rest_kept, "the polyhedron's points are the rest shape");
  check(handle_error < 1e-12, "the handles of the pose are at their targets");
  check(outside_kept, "the pose is the rest shape outside the region");
  check(moved && finite, "the region moved, and every coordinate is finite");
  return failures == 0 ? 0 : 1;
}
