// The four volume energies on TetGen meshes of a closed Botsch08 model, from about 10k to 500k
// vertices: TetGen time, preprocess time, time per plain iteration with the default threads and with
// one, peak memory, and the least-squares exponent of the time per iteration against the number of
// vertices. Prints Markdown tables. CGAL has no volume ARAP, so there is nothing to compare with.
//
// Usage: volume_scaling [--models cactus,cylinder] [--sizes 10000,40000,150000,500000]
//                       [--max-vertices N] [--energies tet-spokes,tet-spokes-and-rims,tet-elements,tet-sr-arap]
//                       [--iterations K] [--large-iterations K2]
//   --sizes S,...         target numbers of tetrahedral vertices; each gets a TetGen volume bound (-a)
//   --max-vertices N      skip the target sizes above N
//   --iterations K        plain iterations timed per run, tolerance 0 (default 20)
//   --large-iterations K2 iterations above 250k tetrahedral vertices (default K)
//
// Roles, as ARAP::deform_surface_through_volume gives them: the ROI and handle surface vertices of the
// .sel file keep their index in the tetrahedral mesh (tetrahedralize() keeps surface vertex i as
// tetrahedral vertex i), every interior vertex is free, the other surface vertices are fixed. The
// handles go to the .def transform of their rest positions. Each run is timed twice from the rest
// shape with the same factorization, after one untimed warm-up iteration: default threads (every
// core), then one thread (the solver's `threads` option, `set_threads(1)`). The two results are
// compared, as the result must not depend on the threads.
//
// Columns besides the times: the factorization the solver chose (an LU fallback would show here), the
// share of negative term weights, the largest vertex displacement over the bounding-box diagonal
// (the handles' own displacement for a sane run; NaN or more for a broken one), the largest
// difference between the default-threads and the 1-thread results, the process's peak resident
// memory so far, and "other load": the cores other processes kept busy during the timed iterations
// (from /proc/stat), since the timings mean little on a loaded machine. Exits with 1 and a message
// if TetGen fails (bar and plane are open surfaces: TetGen refuses them), 2 on a bad argument.
#include "benchmark_support.h"

#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_3.h>
#include <ARAP/Volume_deformation_3.h>
#include <ARAP/Meshing/tetrahedralize.h>
#include <ARAP/Energies/Volume_energy_tags.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

using namespace arap_benchmark;

namespace {

typedef ARAP::Tetrahedral_mesh_3<Point> Tet_mesh;

// Interior vertices per unit of (enclosed volume / maximum tetrahedron volume): the first guess for a
// model, measured on the cactus with the default radius-edge ratio 2 and the surface preserved (the
// enclosed volume, not the bounding box's, so that the guess holds for the cylinder too, which fills
// its box four times as much). Later sizes extrapolate from what TetGen did at the previous ones.
const double initial_vertices_per_volume_ratio = 0.22;
const std::size_t large = 250000;

// CPU seconds the whole machine and this process have used so far: their difference over an interval
// is the work of the other processes then, to tell a loaded machine from a slow run.
struct Cpu_clock
{
  double machine = 0, self = 0;
  static Cpu_clock now()
  {
    Cpu_clock c;
    std::ifstream stat("/proc/stat");
    std::string cpu;
    double user = 0, nice = 0, system = 0, idle = 0, iowait = 0, irq = 0, softirq = 0, steal = 0;
    if(stat >> cpu >> user >> nice >> system >> idle >> iowait >> irq >> softirq >> steal)
      c.machine = (user + nice + system + irq + softirq + steal) / double(sysconf(_SC_CLK_TCK));
    rusage u;
    getrusage(RUSAGE_SELF, &u);
    c.self = double(u.ru_utime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec) + double(u.ru_stime.tv_sec) +
             1e-6 * double(u.ru_stime.tv_usec);
    return c;
  }
  // The average number of cores the other processes kept busy since `start`, over `wall` seconds.
  static double others(const Cpu_clock& start, double wall)
  {
    const Cpu_clock end = now();
    return std::max(0.0, (end.machine - start.machine) - (end.self - start.self)) / wall;
  }
};

struct Row
{
  std::string model, energy;
  std::size_t vertices = 0, tets = 0;
  unsigned iterations = 0;
  double tetgen = 0, preprocess = 0, per_iteration = 0, per_iteration_1 = 0;
  double displacement = 0, thread_deviation = 0, rss = 0, other_load = 0;
  std::string factorization;
  double negative_share = 0;
};

double max_displacement(const Tet_mesh& a, const Tet_mesh& b)
{
  double d = 0;
  for(std::size_t i = 0; i < a.number_of_vertices(); ++i)
    d = std::max(d, std::sqrt(CGAL::squared_distance(a.point(i), b.point(i))));
  return d;
}

Point transformed(const Problem& p, const Point& q)
{
  const Eigen::Vector4d t = p.transform * Eigen::Vector4d(q.x(), q.y(), q.z(), 1);
  return Point(t[0], t[1], t[2]);
}

template <class Tag>
Row run(const Problem& p, const Tet_mesh& rest, std::size_t surface_vertices, unsigned iterations)
{
  Tet_mesh mesh = rest;
  ARAP::Volume_deformation_3<Tet_mesh, Tag> d(mesh);
  for(std::size_t i = 0; i < surface_vertices; ++i)
  {
    if(p.selection[i] == Status::roi)
      d.insert_roi_vertex(i);
    if(p.selection[i] == Status::control)
      d.insert_control_vertex(i);
  }
  for(std::size_t i = surface_vertices; i < mesh.number_of_vertices(); ++i)
    d.insert_roi_vertex(i);

  Row row;
  row.model = p.name;
  row.energy = Tag::name();
  row.vertices = mesh.number_of_vertices();
  row.tets = mesh.number_of_cells();
  row.iterations = iterations;
  auto t0 = std::chrono::steady_clock::now();
  if(!d.preprocess())
    throw std::runtime_error(p.name + ", " + Tag::name() + ": preprocess failed: " + d.last_report().message);
  row.preprocess = seconds_since(t0);
  row.factorization = d.solver().factorization();
  const ARAP::Weight_summary& w = d.solver().weights();
  row.negative_share = w.terms ? double(w.negative) / double(w.terms) : 0.0;

  // From the rest shape, with the handles at their targets; returns the seconds per iteration.
  double busy = 0, wall = 0;
  auto deform = [&](unsigned k) {
    d.reset();
    for(std::size_t i = 0; i < surface_vertices; ++i)
      if(p.selection[i] == Status::control)
        d.set_target_position(i, transformed(p, rest.point(i)));
    const Cpu_clock cpu = Cpu_clock::now();
    const auto start = std::chrono::steady_clock::now();
    if(!d.deform(k, 0))
      throw std::runtime_error(p.name + ", " + Tag::name() + ": deform failed: " + d.last_report().message);
    const double s = seconds_since(start);
    busy += Cpu_clock::others(cpu, s) * s;
    wall += s;
    return s / k;
  };
  deform(1); // warm-up: first touch of the solver's buffers, TBB's thread pool
  busy = wall = 0;
  row.per_iteration = deform(iterations);
  const Tet_mesh deformed = mesh;
  d.set_threads(1);
  row.per_iteration_1 = deform(iterations);
  row.other_load = busy / wall;

  CGAL::Bbox_3 box;
  for(const Point& q : rest.points())
    box += q.bbox();
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  row.displacement = max_displacement(rest, deformed) / diagonal;
  row.thread_deviation = max_displacement(deformed, mesh) / diagonal;
  row.rss = peak_rss_gib();
  return row;
}

Row run(const std::string& energy, const Problem& p, const Tet_mesh& rest, std::size_t surface_vertices,
        unsigned iterations)
{
  if(energy == ARAP::Tet_spokes_tag::name())
    return run<ARAP::Tet_spokes_tag>(p, rest, surface_vertices, iterations);
  if(energy == ARAP::Tet_spokes_and_rims_tag::name())
    return run<ARAP::Tet_spokes_and_rims_tag>(p, rest, surface_vertices, iterations);
  if(energy == ARAP::Tet_elements_tag::name())
    return run<ARAP::Tet_elements_tag>(p, rest, surface_vertices, iterations);
  return run<ARAP::Tet_SR_ARAP_tag>(p, rest, surface_vertices, iterations);
}

// The least-squares slope of log(y) against log(x).
double exponent(const std::vector<double>& x, const std::vector<double>& y)
{
  const std::size_t n = x.size();
  if(n < 2)
    return std::nan("");
  double mx = 0, my = 0;
  for(std::size_t i = 0; i < n; ++i)
  {
    mx += std::log(x[i]) / double(n);
    my += std::log(y[i]) / double(n);
  }
  double sxy = 0, sxx = 0;
  for(std::size_t i = 0; i < n; ++i)
  {
    sxy += (std::log(x[i]) - mx) * (std::log(y[i]) - my);
    sxx += (std::log(x[i]) - mx) * (std::log(x[i]) - mx);
  }
  return sxx > 0 ? sxy / sxx : std::nan("");
}

} // namespace

int main(int argc, char** argv)
{
  unsigned iterations = 20, large_iterations = 0;
  std::size_t max_vertices = 0;
  std::vector<std::string> models{"cactus"};
  std::vector<std::string> energies{ARAP::Tet_spokes_tag::name(), ARAP::Tet_spokes_and_rims_tag::name(),
                                    ARAP::Tet_elements_tag::name(), ARAP::Tet_SR_ARAP_tag::name()};
  std::vector<std::size_t> sizes{10000, 40000, 150000, 500000};
  if(!parse_arguments("volume_scaling", argc, argv, [&](const std::string& a, const auto& value) {
      if(a == "--iterations")
        iterations = unsigned(std::stoul(value()));
      else if(a == "--large-iterations")
        large_iterations = unsigned(std::stoul(value()));
      else if(a == "--max-vertices")
        max_vertices = std::stoul(value());
      else if(a == "--models")
        models = split(value());
      else if(a == "--energies")
        energies = split(value());
      else if(a == "--sizes")
      {
        sizes.clear();
        for(const std::string& s : split(value()))
          sizes.push_back(std::stoul(s));
      }
      else
        return false;
      return true;
    }))
    return 2;
  for(const std::string& e : energies)
    if(e != ARAP::Tet_spokes_tag::name() && e != ARAP::Tet_spokes_and_rims_tag::name() &&
       e != ARAP::Tet_elements_tag::name() && e != ARAP::Tet_SR_ARAP_tag::name())
    {
      std::fprintf(stderr,
                   "volume_scaling: unknown energy %s (tet-spokes, tet-spokes-and-rims, tet-elements, tet-sr-arap)\n",
                   e.c_str());
      return 2;
    }
  if(iterations == 0)
  {
    std::fprintf(stderr, "volume_scaling: --iterations must be at least 1\n");
    return 2;
  }
  if(large_iterations == 0)
    large_iterations = iterations;
  if(max_vertices > 0)
    sizes.erase(std::remove_if(sizes.begin(), sizes.end(), [&](std::size_t s) { return s > max_vertices; }),
                sizes.end());
  std::sort(sizes.begin(), sizes.end());

  std::vector<Row> rows;
  try
  {
    std::printf("Default threads: every core (%u here).\n\n", std::thread::hardware_concurrency());
    std::printf("| model | energy | tet vertices | tets | iterations | TetGen s | preprocess s "
                "| s/iteration (default threads) | s/iteration (1 thread) | parallel speedup | factorization "
                "| negative weights | max displacement / diagonal | 1-thread deviation / diagonal | peak RSS GiB "
                "| other load |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    std::fflush(stdout);
    for(const std::string& m : models)
    {
      const Problem p = load(m);
      // The volume a tetrahedron bound is chosen from; an open surface has none, and TetGen refuses
      // it below.
      CGAL::Bbox_3 box;
      for(auto v : vertices(p.mesh))
        box += p.mesh.point(v).bbox();
      const double volume = CGAL::is_closed(p.mesh)
                              ? std::abs(CGAL::Polygon_mesh_processing::volume(p.mesh))
                              : (box.xmax() - box.xmin()) * (box.ymax() - box.ymin()) * (box.zmax() - box.zmin());
      const std::size_t surface = num_vertices(p.mesh);
      // (maximum volume, interior vertices) of the sizes done: the next bound is extrapolated from
      // the last two on a power law, or from the last one (or the initial guess) on 1 / volume.
      std::vector<std::pair<double, double>> done;
      for(std::size_t target : sizes)
      {
        if(target <= surface)
          throw std::runtime_error(m + ": target size " + std::to_string(target) + " is not above the " +
                                   std::to_string(surface) + " surface vertices");
        const double interior = double(target - surface);
        double a = initial_vertices_per_volume_ratio * volume / interior;
        if(done.size() == 1)
          a = done.back().first * done.back().second / interior;
        else if(done.size() >= 2)
        {
          const auto [a1, n1] = done[done.size() - 2];
          const auto [a2, n2] = done.back();
          const double beta = std::log(n2 / n1) / std::log(a1 / a2);
          a = beta > 0.5 && beta < 2 ? a2 * std::pow(n2 / interior, 1 / beta) : a2 * n2 / interior;
        }
        Tet_mesh rest;
        ARAP::Tetrahedralization_report report;
        try
        {
          report = ARAP::tetrahedralize(p.mesh, rest, ARAP::parameters::maximum_volume(a));
        }
        catch(const ARAP::Tetrahedralization_error& e)
        {
          std::fprintf(stderr, "volume_scaling: TetGen failed on %s (target %zu vertices, maximum volume %g): %s\n",
                       m.c_str(), target, a, e.what());
          return 1;
        }
        if(report.vertices > report.surface_vertices)
          done.emplace_back(a, double(report.vertices - report.surface_vertices));
        const unsigned k = report.vertices > large ? large_iterations : iterations;
        for(const std::string& e : energies)
        {
          Row row = run(e, p, rest, report.surface_vertices, k);
          row.tetgen = report.seconds;
          std::printf("| %s | %s | %zu | %zu | %u | %.2f | %.2f | %.4f | %.4f | %.2f | %s | %.1f%% | %.3f | %.1e "
                      "| %.2f | %.2f |\n",
                      row.model.c_str(), row.energy.c_str(), row.vertices, row.tets, row.iterations, row.tetgen,
                      row.preprocess, row.per_iteration, row.per_iteration_1, row.per_iteration_1 / row.per_iteration,
                      row.factorization.c_str(), 100 * row.negative_share, row.displacement, row.thread_deviation,
                      row.rss, row.other_load);
          std::fflush(stdout);
          rows.push_back(row);
        }
      }
    }
  }
  catch(const std::exception& e)
  {
    std::fprintf(stderr, "volume_scaling: %s\n", e.what());
    return 1;
  }

  // Exponents over the sizes, per model and energy; n log n over the same sizes for reference.
  std::vector<std::pair<std::string, std::string>> keys; // in the order of the table
  std::map<std::pair<std::string, std::string>, std::vector<const Row*>> series;
  for(const Row& r : rows)
  {
    if(series.count({r.model, r.energy}) == 0)
      keys.emplace_back(r.model, r.energy);
    series[{r.model, r.energy}].push_back(&r);
  }
  std::printf("\n| model | energy | sizes | exponent s/iteration (default threads) | exponent s/iteration (1 thread) "
              "| exponent preprocess | n log n over the same sizes |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for(const auto& key : keys)
  {
    const std::vector<const Row*>& s = series[key];
    std::vector<double> n, t, t1, pre, nlogn;
    for(const Row* r : s)
    {
      n.push_back(double(r->vertices));
      t.push_back(r->per_iteration);
      t1.push_back(r->per_iteration_1);
      pre.push_back(r->preprocess);
      nlogn.push_back(double(r->vertices) * std::log(double(r->vertices)));
    }
    std::printf("| %s | %s | %zu | %.2f | %.2f | %.2f | %.2f |\n", key.first.c_str(), key.second.c_str(), s.size(),
                exponent(n, t), exponent(n, t1), exponent(n, pre), exponent(n, nlogn));
  }
  return 0;
}
