// Interactive use: after the first deform, each drag moves the handles a little and deforms again
// from the last solution, reusing the factorization. Prints the per-drag latency (ours and CGAL's) on
// the Botsch08 plane and on the Loop-subdivided cactus, as a Markdown table, and ours "to
// converged": the same drags, each from the converged shape of the one before, run by the library's
// answer policy (ARAP::to_the_answer_policy: Acceleration::automatic to the distance rule).
//
// Usage: drag_latency [--levels L] [--drags D] [--rounds K] [--no-cgal]
//   --levels L  the cactus Loop-subdivided L times (default 4: 1.35M vertices)
//   --rounds K  local-global rounds per drag (default 5)
#include "benchmark_support.h"

#include <ARAP/Solver/Solver_options.h>
#include <ARAP/Surface_deformation_3.h>

#include <CGAL/Surface_mesh_deformation.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

using namespace arap_benchmark;

namespace {

// The vertices the drags translate: the problem's controls.
std::vector<Mesh::Vertex_index> control_vertices(const Problem& p, const Mesh& m)
{
  std::vector<Mesh::Vertex_index> handles;
  for(auto v : vertices(m))
    if(p.selection[v.idx()] == Status::control)
      handles.push_back(v);
  return handles;
}

template <class D>
double drag_seconds(D& d, const Problem& p, const Mesh& m, unsigned drags, unsigned rounds)
{
  select(d, p, m);
  const std::vector<Mesh::Vertex_index> handles = control_vertices(p, m);
  d.preprocess();
  d.deform(rounds, 0); // the first deform, outside the timing
  double total = 0;
  for(unsigned k = 0; k < drags; ++k)
  {
    const auto t0 = std::chrono::steady_clock::now();
    d.translate(handles.begin(), handles.end(), Eigen::Vector3d(0.002, 0.001, 0.003));
    d.deform(rounds, 0);
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return total / drags;
}

struct To_converged
{
  double seconds = 0; // per drag
  double rounds = 0;  // per drag
  bool every_drag_converged = true;
};

// The drags of drag_seconds(), each run to the distance rule from the converged shape of the last.
To_converged converged_drags(const Problem& p, unsigned drags)
{
  Mesh m = p.mesh;
  ARAP::Surface_deformation_3<Mesh> d(m);
  const ARAP::Run_policy policy = ARAP::to_the_answer_policy;
  d.set_acceleration(policy.acceleration);
  d.set_converge_to(policy.converge_to);
  select(d, p, m);
  const std::vector<Mesh::Vertex_index> handles = control_vertices(p, m);
  d.preprocess();
  d.deform(policy.iterations, policy.tolerance); // the converged shape the drags start from, untimed
  To_converged r;
  for(unsigned k = 0; k < drags; ++k)
  {
    const auto t0 = std::chrono::steady_clock::now();
    d.translate(handles.begin(), handles.end(), Eigen::Vector3d(0.002, 0.001, 0.003));
    d.deform(policy.iterations, policy.tolerance);
    r.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.rounds += d.last_run().iterations;
    r.every_drag_converged = r.every_drag_converged && d.last_run().stop == ARAP::Stop_reason::distance_rule;
  }
  r.seconds /= drags;
  r.rounds /= drags;
  return r;
}

void row(const Problem& p, unsigned drags, unsigned rounds, bool with_cgal)
{
  Mesh ours_mesh = p.mesh;
  ARAP::Surface_deformation_3<Mesh> ours(ours_mesh);
  const double t_ours = drag_seconds(ours, p, ours_mesh, drags, rounds);
  double t_cgal = std::nan("");
  if(with_cgal)
  {
    Mesh cgal_mesh = p.mesh;
    CGAL::Surface_mesh_deformation<Mesh> cgal(cgal_mesh);
    t_cgal = drag_seconds(cgal, p, cgal_mesh, drags, rounds);
  }
  const To_converged c = converged_drags(p, drags);
  std::printf("| %s | %zu | %u | %.4f | %.4f | %.1f | %.4f (%.1f rounds%s) |\n", p.name.c_str(),
              std::size_t(num_vertices(p.mesh)), rounds, t_cgal, t_ours, t_cgal / t_ours, c.seconds, c.rounds,
              c.every_drag_converged ? "" : ", not every drag converged");
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  unsigned levels = 4, drags = 5, rounds = 5;
  bool with_cgal = true;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--levels" && i + 1 < argc)
      levels = unsigned(std::stoul(argv[++i]));
    else if(a == "--drags" && i + 1 < argc)
      drags = unsigned(std::stoul(argv[++i]));
    else if(a == "--rounds" && i + 1 < argc)
      rounds = unsigned(std::stoul(argv[++i]));
    else if(a == "--no-cgal")
      with_cgal = false;
    else
    {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  std::printf("| mesh | vertices | rounds per drag | CGAL s per drag | ours s per drag | ratio | ours to converged, s per drag |\n"
              "|---|---|---|---|---|---|---|\n");
  for(const char* name : {"plane", "cactus"})
  {
    Problem p = load(name);
    if(p.name == "cactus")
      for(unsigned l = 0; l < levels; ++l)
        subdivide(p);
    row(p, drags, rounds, with_cgal);
  }
  return 0;
}
