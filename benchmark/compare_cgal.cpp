// Ours beside CGAL::Surface_mesh_deformation, in one process, on the Botsch08 models and on
// Loop-subdivided cactus meshes: preprocess time, time per iteration, their ratios, and the largest
// deviation between the two results. Prints a Markdown table.
//
// Usage: compare_cgal [--levels L] [--iterations K] [--energies spokes,spokes-and-rims,sr-arap]
//                     [--models bar,cactus,cylinder,plane] [--no-cgal] [--threads T]
//   --levels L      also the cactus Loop-subdivided 1..L times (4 gives 1.35M vertices)
//   --iterations K  iterations timed per run (tolerance 0); fewer are run above 500k vertices
//   --no-cgal       ours only (to measure our peak memory alone)
#include <ARAP/IO/Botsch08.h>
#include <ARAP/Surface_deformation_3.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_deformation.h>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Simple_cartesian<double> K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef ARAP::IO::Selection_status Status;

namespace {

struct Problem
{
  std::string name;
  Mesh mesh;
  std::vector<Status> selection;
  Eigen::Matrix4d transform;
};

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double peak_rss_gib()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / (1024.0 * 1024.0);
}

// Loop subdivision keeps the old vertices' indices and appends the new ones; a new vertex takes the
// lowest status of its old neighbours, so that handles do not grow into the free region.
void subdivide(Problem& p)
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

template <class Deformation>
void setup(Deformation& d, const Problem& p, const Mesh& mesh)
{
  for(auto v : vertices(mesh))
  {
    if(p.selection[v.idx()] == Status::roi)
      d.insert_roi_vertex(v);
    if(p.selection[v.idx()] == Status::control)
      d.insert_control_vertex(v);
  }
}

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

struct Timing
{
  double preprocess = 0, per_iteration = 0;
};

template <class Deformation>
Timing time_run(Deformation& d, const Problem& p, const Mesh& mesh, unsigned iterations)
{
  Timing t;
  setup(d, p, mesh);
  auto t0 = std::chrono::steady_clock::now();
  if(!d.preprocess())
    throw std::runtime_error(p.name + ": preprocess failed");
  t.preprocess = seconds_since(t0);
  target(d, p, mesh);
  t0 = std::chrono::steady_clock::now();
  d.deform(iterations, 0);
  t.per_iteration = seconds_since(t0) / iterations;
  return t;
}

template <CGAL::Deformation_algorithm_tag tag>
void compare(const Problem& p, unsigned iterations, bool with_cgal, unsigned threads)
{
  typedef typename ARAP::Energy_tag_of<tag>::type Tag;
  const std::size_t n = num_vertices(p.mesh);
  if(n > 500000)
    iterations = std::max(2u, iterations / 5);
  Mesh ours_mesh = p.mesh;
  Timing ours, cgal;
  {
    ARAP::Surface_deformation_3<Mesh, Tag> d(ours_mesh, ARAP::parameters::threads(threads));
    if(tag == CGAL::SRE_ARAP)
      d.set_smooth_rotation_update(ARAP::Smooth_rotation_update::gauss_seidel);
    ours = time_run(d, p, ours_mesh, iterations);
  }
  double deviation = std::nan("");
  if(with_cgal)
  {
    Mesh cgal_mesh = p.mesh;
    CGAL::Surface_mesh_deformation<Mesh, CGAL::Default, CGAL::Default, tag> d(cgal_mesh);
    cgal = time_run(d, p, cgal_mesh, iterations);
    CGAL::Bbox_3 box;
    deviation = 0;
    for(auto v : vertices(p.mesh))
    {
      box += p.mesh.point(v).bbox();
      deviation = std::max(deviation, std::sqrt(CGAL::squared_distance(ours_mesh.point(v), cgal_mesh.point(v))));
    }
    deviation /= std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                           CGAL::square(box.zmax() - box.zmin()));
  }
  std::printf("| %s | %s | %zu | %u | %.3f | %.3f | %.1f | %.4f | %.4f | %.1f | %.1e | %.2f |\n", p.name.c_str(),
              Tag::name(), n, iterations, cgal.preprocess, ours.preprocess, cgal.preprocess / ours.preprocess,
              cgal.per_iteration, ours.per_iteration, cgal.per_iteration / ours.per_iteration, deviation,
              peak_rss_gib());
  std::fflush(stdout);
}

std::vector<std::string> split(const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while(std::getline(in, item, ','))
    out.push_back(item);
  return out;
}

} // namespace

int main(int argc, char** argv)
{
  unsigned levels = 0, iterations = 20, threads = 0;
  bool with_cgal = true;
  std::vector<std::string> energies{"spokes", "spokes-and-rims", "sr-arap"};
  std::vector<std::string> models{"bar", "cactus", "cylinder", "plane"};
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc)
        throw std::runtime_error(a + " needs a value");
      return argv[++i];
    };
    if(a == "--levels")
      levels = unsigned(std::stoul(value()));
    else if(a == "--iterations")
      iterations = unsigned(std::stoul(value()));
    else if(a == "--threads")
      threads = unsigned(std::stoul(value()));
    else if(a == "--energies")
      energies = split(value());
    else if(a == "--models")
      models = split(value());
    else if(a == "--no-cgal")
      with_cgal = false;
    else
    {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }

  std::vector<Problem> problems;
  for(const std::string& m : models)
  {
    Problem p;
    p.name = m;
    const std::string base = std::string(ARAP_DATA_DIR) + "/botsch08/" + m;
    if(!CGAL::IO::read_polygon_mesh(base + ".off", p.mesh))
      return 1;
    p.selection = ARAP::IO::read_selection(base + ".sel", num_vertices(p.mesh));
    p.transform = ARAP::IO::read_transform(base + ".def");
    problems.push_back(p);
  }
  if(levels > 0)
  {
    Problem p = problems.front();
    for(const Problem& q : problems)
      if(q.name == "cactus")
        p = q;
    for(unsigned l = 1; l <= levels; ++l)
    {
      subdivide(p);
      problems.push_back(p);
    }
  }

  std::printf("| model | energy | vertices | iterations | CGAL preprocess s | ours preprocess s | ratio | CGAL s/iteration "
              "| ours s/iteration | ratio | max deviation / diagonal | peak RSS GiB |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for(const Problem& p : problems)
    for(const std::string& e : energies)
    {
      if(e == "spokes")
        compare<CGAL::ORIGINAL_ARAP>(p, iterations, with_cgal, threads);
      else if(e == "spokes-and-rims")
        compare<CGAL::SPOKES_AND_RIMS>(p, iterations, with_cgal, threads);
      else if(e == "sr-arap")
        compare<CGAL::SRE_ARAP>(p, iterations, with_cgal, threads);
      else
      {
        std::fprintf(stderr, "unknown energy %s\n", e.c_str());
        return 2;
      }
    }
  return 0;
}
