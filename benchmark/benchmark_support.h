// What the benchmarks share: the Botsch08 problems, their Loop-subdivided versions, and the setup of
// a deformation object (ours or CGAL's) from a problem.
#ifndef ARAP_BENCHMARK_SUPPORT_H
#define ARAP_BENCHMARK_SUPPORT_H

#include <ARAP/IO/Botsch08.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace arap_benchmark {

typedef CGAL::Simple_cartesian<double>::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef ARAP::IO::Selection_status Status;

struct Problem
{
  std::string name;
  Mesh mesh;
  std::vector<Status> selection;
  Eigen::Matrix4d transform;

  double diagonal() const
  {
    CGAL::Bbox_3 box;
    for(auto v : vertices(mesh))
      box += mesh.point(v).bbox();
    return std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                     CGAL::square(box.zmax() - box.zmin()));
  }
};

inline Problem load(const std::string& name)
{
  Problem p;
  p.name = name;
  const std::string base = std::string(ARAP_DATA_DIR) + "/botsch08/" + name;
  if(!CGAL::IO::read_polygon_mesh(base + ".off", p.mesh))
    throw std::runtime_error("cannot read " + base + ".off");
  p.selection = ARAP::IO::read_selection(base + ".sel", num_vertices(p.mesh));
  p.transform = ARAP::IO::read_transform(base + ".def");
  return p;
}

// Loop subdivision keeps the old vertices' indices and appends the new ones; a new vertex takes the
// lowest status of its old neighbours, so that handles do not grow into the free region.
inline void subdivide(Problem& p)
{
  const std::size_t old = num_vertices(p.mesh);
  CGAL::Subdivision_method_3::Loop_subdivision(p.mesh, CGAL::parameters::number_of_iterations(1));
  std::vector<Status> s(num_vertices(p.mesh), Status::control);
  for(auto v : vertices(p.mesh))
  {
    if(v.idx() < old)
    {
      s[v.idx()] = p.selection[v.idx()];
      continue;
    }
    for(auto u : vertices_around_target(halfedge(v, p.mesh), p.mesh))
      if(u.idx() < old && p.selection[u.idx()] < s[v.idx()])
        s[v.idx()] = p.selection[u.idx()];
  }
  p.selection = s;
  p.name += "+loop";
}

/// Inserts the problem's ROI and handles into `d` (any object with CGAL's deformation API).
template <class Deformation>
void select(Deformation& d, const Problem& p, const Mesh& mesh)
{
  for(auto v : vertices(mesh))
  {
    if(p.selection[v.idx()] == Status::roi)
      d.insert_roi_vertex(v);
    if(p.selection[v.idx()] == Status::control)
      d.insert_control_vertex(v);
  }
}

/// Sets every handle's target: the problem's transform of its rest position.
template <class Deformation>
void target(Deformation& d, const Problem& p, const Mesh& mesh)
{
  for(auto v : vertices(mesh))
    if(p.selection[v.idx()] == Status::control)
    {
      const Point& q = p.mesh.point(v);
      const Eigen::Vector4d t = p.transform * Eigen::Vector4d(q.x(), q.y(), q.z(), 1);
      d.set_target_position(v, Point(t[0], t[1], t[2]));
    }
}

inline double max_distance(const Mesh& a, const Mesh& b)
{
  double d = 0;
  for(auto v : vertices(a))
    d = std::max(d, std::sqrt(CGAL::squared_distance(a.point(v), b.point(v))));
  return d;
}

/// Wall time since `t0`, in seconds.
inline double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The process's peak resident memory so far (its high-water mark, never lowered), in GiB.
inline double peak_rss_gib()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / (1024.0 * 1024.0);
}

inline std::vector<std::string> split(const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while(std::getline(in, item, ','))
    out.push_back(item);
  return out;
}

// Calls handle(name, value) for every command-line argument, where value() reads the next argument as
// the option's value. A missing or malformed value, or an argument handle does not know (it returns
// false), is reported on stderr as "<tool>: <problem>", and the result is false.
template <class Handle>
bool parse_arguments(const char* tool, int argc, char** argv, const Handle& handle)
{
  try
  {
    for(int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if(i + 1 >= argc)
          throw std::runtime_error(a + " needs a value");
        return argv[++i];
      };
      if(!handle(a, value))
        throw std::runtime_error("unknown argument " + a);
    }
    return true;
  }
  catch(const std::exception& e)
  {
    std::fprintf(stderr, "%s: %s\n", tool, e.what());
    return false;
  }
}

} // namespace arap_benchmark

#endif
