// Ours beside CGAL::Surface_mesh_deformation, in one process, on the Botsch08 models and on
// Loop-subdivided cactus meshes: preprocess time, time per iteration, their ratios, and the largest
// deviation between the two results. Prints a Markdown table.
//
// Usage: compare_cgal [--levels L] [--iterations K] [--energies spokes,spokes-and-rims,sr-arap]
//                     [--models bar,cactus,cylinder,plane] [--no-cgal] [--threads T]
//   --levels L      also the cactus Loop-subdivided 1..L times (4 gives 1.35M vertices)
//   --iterations K  iterations timed per run (tolerance 0); fewer are run above 500k vertices
// Preprocessing is the best of 3 runs on fresh copies of the mesh (1 run above 500k vertices), for
// CGAL and ours alike.
//   --no-cgal       ours only (to measure our peak memory alone)
#include "benchmark_support.h"

#include <ARAP/Surface_deformation_3.h>
#include <ARAP/Energies/CGAL_energy_tags.h>

#include <CGAL/Surface_mesh_deformation.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

using namespace arap_benchmark;

namespace {

struct Timing
{
  double preprocess = 0, per_iteration = 0;
};

// One run: preprocess, then `iterations` iterations (none if 0).
template <class Deformation>
Timing time_run(Deformation& d, const Problem& p, const Mesh& mesh, unsigned iterations)
{
  Timing t;
  select(d, p, mesh);
  auto t0 = std::chrono::steady_clock::now();
  if(!d.preprocess())
    throw std::runtime_error(p.name + ": preprocess failed");
  t.preprocess = seconds_since(t0);
  if(iterations == 0)
    return t;
  target(d, p, mesh);
  t0 = std::chrono::steady_clock::now();
  d.deform(iterations, 0);
  t.per_iteration = seconds_since(t0) / iterations;
  return t;
}

// `repeats` runs of `run(mesh, iterations)` on fresh copies of the mesh: the preprocessing time is the
// best of them (the first preprocessing of a process also pays for page faults and thread start-up),
// the iterations are those of the last run, whose mesh is `result`.
template <class Run>
Timing best_of(const Run& run, const Problem& p, Mesh& result, unsigned iterations, unsigned repeats)
{
  double best = std::numeric_limits<double>::infinity();
  for(unsigned r = 1; r < repeats; ++r)
  {
    Mesh m = p.mesh;
    best = std::min(best, run(m, 0u).preprocess);
  }
  result = p.mesh;
  Timing t = run(result, iterations);
  t.preprocess = std::min(t.preprocess, best);
  return t;
}

template <CGAL::Deformation_algorithm_tag tag>
void compare(const Problem& p, unsigned iterations, bool with_cgal, unsigned threads)
{
  typedef typename ARAP::Energy_tag_of<tag>::type Tag;
  const std::size_t n = num_vertices(p.mesh);
  const unsigned repeats = n > 500000 ? 1 : 3;
  if(n > 500000)
    iterations = std::max(2u, iterations / 5);
  Mesh ours_mesh, cgal_mesh;
  const Timing ours = best_of(
    [&](Mesh& m, unsigned k) {
      ARAP::Surface_deformation_3<Mesh, Tag> d(m, ARAP::parameters::threads(threads));
      if(tag == CGAL::SRE_ARAP)
        d.set_smooth_rotation_update(ARAP::Smooth_rotation_update::gauss_seidel);
      return time_run(d, p, m, k);
    },
    p, ours_mesh, iterations, repeats);
  Timing cgal;
  double deviation = std::nan("");
  if(with_cgal)
  {
    cgal = best_of(
      [&](Mesh& m, unsigned k) {
        CGAL::Surface_mesh_deformation<Mesh, CGAL::Default, CGAL::Default, tag> d(m);
        return time_run(d, p, m, k);
      },
      p, cgal_mesh, iterations, repeats);
    deviation = max_distance(ours_mesh, cgal_mesh) / p.diagonal();
  }
  std::printf("| %s | %s | %zu | %u | %.3f | %.3f | %.1f | %.4f | %.4f | %.1f | %.1e | %.2f |\n", p.name.c_str(),
              Tag::name(), n, iterations, cgal.preprocess, ours.preprocess, cgal.preprocess / ours.preprocess,
              cgal.per_iteration, ours.per_iteration, cgal.per_iteration / ours.per_iteration, deviation,
              peak_rss_gib());
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  unsigned levels = 0, iterations = 20, threads = 0;
  bool with_cgal = true;
  std::vector<std::string> energies{"spokes", "spokes-and-rims", "sr-arap"};
  std::vector<std::string> models{"bar", "cactus", "cylinder", "plane"};
  if(!parse_arguments("compare_cgal", argc, argv, [&](const std::string& a, const auto& value) {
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
        return false;
      return true;
    }))
    return 2;

  std::vector<Problem> problems;
  for(const std::string& m : models)
    problems.push_back(load(m));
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
