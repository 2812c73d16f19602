// SR-ARAP's two update orders, run to convergence on the Botsch08 models: how far apart are the
// shapes they reach, and how many rounds does each take? Prints a Markdown table.
//
// Usage: sr_update_orders [DATA_DIR] [MAX_ITERATIONS] [TOLERANCE]
#include <ARAP/IO/Botsch08.h>
#include <ARAP/Surface_deformation_3.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

typedef CGAL::Simple_cartesian<double>::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;

int main(int argc, char** argv)
{
  const std::string data = argc > 1 ? argv[1] : ARAP_DATA_DIR;
  const unsigned max_iterations = argc > 2 ? unsigned(std::stoul(argv[2])) : 3000;
  const double tolerance = argc > 3 ? std::stod(argv[3]) : 1e-9;
  std::printf("| model | vertices | gauss-seidel rounds | jacobi rounds | gauss-seidel s | jacobi s | max distance / diagonal |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for(const char* name : {"bar", "cactus", "cylinder", "plane"})
  {
    const std::string base = data + "/botsch08/" + name;
    Mesh rest;
    if(!CGAL::IO::read_polygon_mesh(base + ".off", rest))
      return 1;
    const auto sel = ARAP::IO::read_selection(base + ".sel", num_vertices(rest));
    const Eigen::Matrix4d T = ARAP::IO::read_transform(base + ".def");
    Mesh result[2] = {rest, rest};
    unsigned rounds[2];
    double seconds[2];
    for(int k = 0; k < 2; ++k)
    {
      ARAP::Surface_deformation_3<Mesh, ARAP::SR_ARAP_tag> d(result[k]);
      d.set_smooth_rotation_update(k == 0 ? ARAP::Smooth_rotation_update::gauss_seidel
                                          : ARAP::Smooth_rotation_update::jacobi);
      for(auto v : vertices(rest))
      {
        if(sel[v.idx()] == ARAP::IO::Selection_status::roi)
          d.insert_roi_vertex(v);
        if(sel[v.idx()] == ARAP::IO::Selection_status::control)
          d.insert_control_vertex(v);
      }
      for(auto v : vertices(rest))
        if(sel[v.idx()] == ARAP::IO::Selection_status::control)
        {
          const Point& p = rest.point(v);
          const Eigen::Vector4d q = T * Eigen::Vector4d(p.x(), p.y(), p.z(), 1);
          d.set_target_position(v, Point(q[0], q[1], q[2]));
        }
      const auto t0 = std::chrono::steady_clock::now();
      if(!d.deform(max_iterations, tolerance))
      {
        std::fprintf(stderr, "%s: %s\n", name, d.last_report().message.c_str());
        return 1;
      }
      seconds[k] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rounds[k] = d.last_run().iterations;
    }
    CGAL::Bbox_3 box;
    double dist = 0;
    for(auto v : vertices(rest))
    {
      box += rest.point(v).bbox();
      dist = std::max(dist, std::sqrt(CGAL::squared_distance(result[0].point(v), result[1].point(v))));
    }
    const double diag = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                  CGAL::square(box.zmax() - box.zmin()));
    std::printf("| %s | %zu | %u | %u | %.2f | %.2f | %.2e |\n", name, std::size_t(num_vertices(rest)), rounds[0],
                rounds[1], seconds[0], seconds[1], dist / diag);
    std::fflush(stdout);
  }
  return 0;
}
