// Time to a converged shape: CGAL::Surface_mesh_deformation's plain iterations against ours (plain,
// Anderson, L-BFGS and Newton), on the Botsch08 models. For each, the rounds and seconds needed to
// come within 1e-3 and 1e-4 of the bounding-box diagonal of the converged shape. Prints two Markdown
// tables (the rows also go to stderr as they are measured).
//
// The converged shape is ours with Newton rounds (Acceleration::newton) run until the relative energy
// change is below 1e-13 (plain iterations, CGAL's included, would need tens of thousands of rounds
// to get there); the tables also give how far a method still is when its budget ran out.
//
// Usage: convergence [--models bar,cactus,cylinder,plane] [--energy spokes|spokes-and-rims]
//                    [--budget SECONDS] [--max-rounds N] [--plain-budget SECONDS] [--plain-rounds N]
//        convergence --defaults [--models bar,cactus,cylinder,plane,cactus+loop]
//                    [--energy spokes|spokes-and-rims|sr-arap] [--accelerate automatic|newton-krylov|...]
//                    [--no-cgal]
//
// --defaults prints one table instead: our default run (Acceleration::automatic with the distance
// rule at ARAP::recommended_converge_to, at most 1000 rounds; --accelerate another acceleration) and
// CGAL's deform(1000, 1e-5), each
// with its rounds, seconds and largest distance to the converged shape over the diagonal (--no-cgal:
// ours alone). A model
// name ending in +loop is that model Loop-subdivided once. With sr-arap, which has no Newton rounds,
// the converged shape is the local-global map's fixed point (Anderson's rounds to an estimate of 1e-9),
// and CGAL's run is SRE_ARAP's.
//
// --plain-budget and --plain-rounds (default: --budget and --max-rounds) let ours plain run further
// than CGAL: its rounds equal CGAL's, so the rounds it needs are CGAL's too, and CGAL's time is
// then those rounds at CGAL's measured seconds per round (the table prints that bound).
#include "benchmark_support.h"

#include <ARAP/Surface_deformation_3.h>
#include <ARAP/Energies/CGAL_energy_tags.h>
#include <ARAP/Solver/Option_names.h>

#include <CGAL/Surface_mesh_deformation.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

using namespace arap_benchmark;

namespace {

template <class D>
void setup(D& d, const Problem& p, const Mesh& m)
{
  select(d, p, m);
  target(d, p, m);
  d.preprocess();
}

struct Reach
{
  long rounds[2] = {-1, -1};
  double seconds[2] = {NAN, NAN};
  double final_distance = NAN;
  long rounds_run = 0;
  double seconds_run = 0; // over the rounds run
};

const double thresholds[2] = {1e-3, 1e-4};

// Plain iterations step by step: the same rounds as one deform(N, 0) call (tolerance 0), timed without
// the distance measurements in between.
template <class D>
Reach plain_trajectory(D& d, const Mesh& m, const Mesh& reference, double diagonal, double budget, long max_rounds)
{
  Reach r;
  double elapsed = 0;
  for(long k = 1; k <= max_rounds && elapsed < budget; ++k)
  {
    const auto t0 = std::chrono::steady_clock::now();
    d.deform(1, 0);
    elapsed += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double dist = max_distance(m, reference) / diagonal;
    r.final_distance = dist;
    r.rounds_run = k;
    r.seconds_run = elapsed;
    for(int t = 0; t < 2; ++t)
      if(r.rounds[t] < 0 && dist <= thresholds[t])
      {
        r.rounds[t] = k;
        r.seconds[t] = elapsed;
      }
    if(r.rounds[1] >= 0)
      break;
  }
  return r;
}

// An accelerated run keeps a history within one deform call, so each budget is a fresh run from the
// rest shape; budgets grow by 10% so that the reported rounds are within 10% of the least
// sufficient. The runs stop once one takes longer than `budget` seconds, or all of them together
// three times that.
template <class Tag>
Reach accelerated_reach(const Problem& p, const Mesh& reference, ARAP::Acceleration a, double budget, long max_rounds)
{
  Reach r;
  double total = 0;
  for(long k = 5; k <= max_rounds; k = std::max(k + 1, long(k * 1.1)))
  {
    Mesh m = p.mesh;
    ARAP::Surface_deformation_3<Mesh, Tag> d(m, ARAP::parameters::acceleration(a));
    setup(d, p, m);
    const auto t0 = std::chrono::steady_clock::now();
    d.deform(unsigned(k), 0);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double dist = max_distance(m, reference) / p.diagonal();
    r.final_distance = dist;
    r.rounds_run = k;
    for(int t = 0; t < 2; ++t)
      if(r.rounds[t] < 0 && dist <= thresholds[t])
      {
        r.rounds[t] = k;
        r.seconds[t] = s;
      }
    total += s;
    if(r.rounds[1] >= 0 || s > budget || total > 3 * budget)
      break;
  }
  return r;
}

std::string cell(const Reach& r, int t)
{
  char buf[64];
  if(r.rounds[t] < 0)
    std::snprintf(buf, sizeof buf, "not in %ld (%.1e)", r.rounds_run, r.final_distance);
  else
    std::snprintf(buf, sizeof buf, "%ld / %.2f s", r.rounds[t], r.seconds[t]);
  return buf;
}

// CGAL's time over ours. When CGAL did not get there within its budget but ours did, CGAL's time is
// taken from ours plain, whose rounds equal CGAL's: the rounds ours plain needed ("~") or, if it did
// not get there either, the rounds it ran (">"), at CGAL's measured seconds per round.
std::string ratio(const Reach& cgal, const Reach& plain, const Reach& ours, int t)
{
  char buf[48];
  if(ours.rounds[t] < 0)
    return "n/a";
  if(cgal.rounds[t] >= 0)
    std::snprintf(buf, sizeof buf, "%.1f", cgal.seconds[t] / ours.seconds[t]);
  else
  {
    const double per_round = cgal.seconds_run / double(cgal.rounds_run);
    const bool reached = plain.rounds[t] >= 0;
    const double rounds = double(reached ? plain.rounds[t] : plain.rounds_run);
    std::snprintf(buf, sizeof buf, "%s%.0f", reached ? "~" : "> ", rounds * per_round / ours.seconds[t]);
  }
  return buf;
}

std::vector<std::string> rows[2];
std::vector<std::string> default_rows;

template <class F>
double seconds_of(const F& f)
{
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The processor time of the process (every thread's) that f takes: on a loaded machine the wall
// time says more about the other processes than about f.
template <class F>
double cpu_seconds_of(const F& f)
{
  const std::clock_t t0 = std::clock();
  f();
  return double(std::clock() - t0) / CLOCKS_PER_SEC;
}

// Which second-order rounds a run took: "3 Newton", "12 truncated Newton, 85 CG", or "plain".
std::string rounds_of(const ARAP::Run_report& run)
{
  std::string s;
  if(run.newton_rounds > 0)
    s += std::to_string(run.newton_rounds) + " Newton";
  if(run.newton_krylov_rounds > 0)
    s += (s.empty() ? "" : ", ") + std::to_string(run.newton_krylov_rounds) + " truncated Newton, " +
         std::to_string(run.cg_iterations) + " CG";
  return s.empty() ? "first-order" : s;
}

// Our default run and CGAL's stop at its tolerance 1e-5, against the converged shape.
template <CGAL::Deformation_algorithm_tag tag>
void run_defaults(const Problem& p, ARAP::Acceleration acceleration, bool with_cgal)
{
  typedef typename ARAP::Energy_tag_of<tag>::type Tag;
  Mesh reference = p.mesh;
  if constexpr(Tag::smooth_rotations)
  {
    // SR-ARAP has no Newton rounds: the reference is the map's fixed point, Anderson's rounds run to
    // an estimate of 1e-9 (the test of the default run checks that their plain residual is then
    // below 1e-10 of the diagonal).
    ARAP::Surface_deformation_3<Mesh, Tag> d(reference, ARAP::parameters::acceleration(
                                                          ARAP::Acceleration::anderson, ARAP::parameters::converge_to(1e-9)));
    setup(d, p, reference);
    d.deform(50000, 0);
  }
  else
  {
    ARAP::Surface_deformation_3<Mesh, Tag> d(reference, ARAP::parameters::acceleration(ARAP::Acceleration::newton));
    setup(d, p, reference);
    d.deform(200000, 1e-13);
  }
  Mesh ours = p.mesh;
  ARAP::Surface_deformation_3<Mesh, Tag> d(
    ours, ARAP::parameters::acceleration(acceleration, ARAP::parameters::converge_to(ARAP::recommended_converge_to)));
  setup(d, p, ours);
  double ours_cpu = 0;
  const double ours_seconds = seconds_of([&] { ours_cpu = cpu_seconds_of([&] { d.deform(1000, 0); }); });
  const ARAP::Run_report& run = d.last_run();
  Mesh cgal_mesh = p.mesh;
  double cgal_cpu = NAN, cgal_seconds = NAN;
  unsigned cgal_rounds = 0;
  if(with_cgal)
  {
    CGAL::Surface_mesh_deformation<Mesh, CGAL::Default, CGAL::Default, tag> c(cgal_mesh);
    setup(c, p, cgal_mesh);
    cgal_seconds = seconds_of([&] { cgal_cpu = cpu_seconds_of([&] { c.deform(1000, 1e-5); }); });
    // CGAL's deform() does not say how many rounds it ran: count them by the energy rule's own stop,
    // running ours plain (whose rounds equal CGAL's) with the same arguments.
    Mesh plain_mesh = p.mesh;
    // SR-ARAP's plain rounds are CGAL's in CGAL's order.
    ARAP::Surface_deformation_3<Mesh, Tag> plain(
      plain_mesh, ARAP::parameters::smooth_rotation_update(Tag::smooth_rotations ? ARAP::Smooth_rotation_update::gauss_seidel
                                                                                 : ARAP::Smooth_rotation_update::jacobi));
    setup(plain, p, plain_mesh);
    plain.deform(1000, 1e-5);
    cgal_rounds = plain.last_run().iterations;
  }
  const double ours_distance = max_distance(ours, reference) / p.diagonal();
  const double cgal_distance = with_cgal ? max_distance(cgal_mesh, reference) / p.diagonal() : NAN;
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "| %s | %s | %zu | %u (%s) / %.2f s (%.2f s CPU) | %s | %.1e | %.1e | %u / %.2f s (%.2f s CPU) | %.1e | "
                "%.1f | %.1f |",
                p.name.c_str(), Tag::name(), std::size_t(num_vertices(p.mesh)), run.iterations, rounds_of(run).c_str(),
                ours_seconds, ours_cpu, ARAP::to_string(run.stop), run.estimated_distance, ours_distance,
                cgal_rounds, cgal_seconds, cgal_cpu, cgal_distance, cgal_seconds / ours_seconds,
                cgal_cpu / ours_cpu);
  default_rows.push_back(buf);
  std::fprintf(stderr, "%s\n", buf);
}

template <CGAL::Deformation_algorithm_tag tag>
void run(const Problem& p, double budget, long max_rounds, double plain_budget, long plain_rounds)
{
  typedef typename ARAP::Energy_tag_of<tag>::type Tag;
  Mesh reference = p.mesh;
  long reference_rounds = 0;
  {
    ARAP::Surface_deformation_3<Mesh, Tag> d(reference, ARAP::parameters::acceleration(ARAP::Acceleration::newton));
    setup(d, p, reference);
    d.deform(200000, 1e-13);
    reference_rounds = long(d.last_run().iterations);
  }
  Reach cgal, plain;
  {
    Mesh m = p.mesh;
    CGAL::Surface_mesh_deformation<Mesh, CGAL::Default, CGAL::Default, tag> d(m);
    setup(d, p, m);
    cgal = plain_trajectory(d, m, reference, p.diagonal(), budget, max_rounds);
  }
  {
    Mesh m = p.mesh;
    ARAP::Surface_deformation_3<Mesh, Tag> d(m);
    setup(d, p, m);
    plain = plain_trajectory(d, m, reference, p.diagonal(), plain_budget, plain_rounds);
  }
  const Reach anderson = accelerated_reach<Tag>(p, reference, ARAP::Acceleration::anderson, budget, max_rounds);
  const Reach lbfgs = accelerated_reach<Tag>(p, reference, ARAP::Acceleration::lbfgs, budget, max_rounds);
  const Reach newton = accelerated_reach<Tag>(p, reference, ARAP::Acceleration::newton, budget, max_rounds);
  for(int t = 0; t < 2; ++t)
  {
    char buf[1024];
    std::snprintf(buf, sizeof buf, "| %s | %s | %zu | %ld | %s | %s | %s | %s | %s | %s | %s | %s |", p.name.c_str(),
                  Tag::name(), std::size_t(num_vertices(p.mesh)), reference_rounds, cell(cgal, t).c_str(),
                  cell(plain, t).c_str(), cell(anderson, t).c_str(), cell(lbfgs, t).c_str(), cell(newton, t).c_str(),
                  ratio(cgal, plain, anderson, t).c_str(), ratio(cgal, plain, lbfgs, t).c_str(),
                  ratio(cgal, plain, newton, t).c_str());
    rows[t].push_back(buf);
    std::fprintf(stderr, "%s\n", buf);
  }
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> models{"bar", "cactus", "cylinder", "plane"};
  std::string energy = "spokes-and-rims";
  double budget = 90;
  long max_rounds = 20000;
  double plain_budget = -1;
  long plain_rounds = -1;
  bool defaults = false, with_cgal = true;
  ARAP::Acceleration acceleration = ARAP::Acceleration::automatic;
  for(int i = 1; i < argc; i += 2)
  {
    const std::string a = argv[i];
    if(a == "--defaults" || a == "--no-cgal")
    {
      (a == "--defaults" ? defaults : with_cgal) = a == "--defaults";
      --i;
      continue;
    }
    if(i + 1 >= argc)
    {
      std::fprintf(stderr, "%s needs a value\n", a.c_str());
      return 2;
    }
    const std::string v = argv[i + 1];
    if(a == "--models")
      models = split(v);
    else if(a == "--energy")
      energy = v;
    else if(a == "--accelerate")
    {
      const ARAP::Acceleration* found = ARAP::find_option(ARAP::acceleration_names(), v);
      if(!found)
      {
        std::fprintf(stderr, "--accelerate: %s is not one of %s\n", v.c_str(),
                     ARAP::option_list(ARAP::acceleration_names()).c_str());
        return 2;
      }
      acceleration = *found;
    }
    else if(a == "--budget")
      budget = std::stod(v);
    else if(a == "--max-rounds")
      max_rounds = std::stol(v);
    else if(a == "--plain-budget")
      plain_budget = std::stod(v);
    else if(a == "--plain-rounds")
      plain_rounds = std::stol(v);
    else
    {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  if(plain_budget < 0)
    plain_budget = budget;
  if(plain_rounds < 0)
    plain_rounds = max_rounds;
  if(defaults)
  {
    for(const std::string& name : models)
    {
      const bool loop = name.size() > 5 && name.compare(name.size() - 5, 5, "+loop") == 0;
      Problem p = load(loop ? name.substr(0, name.size() - 5) : name);
      if(loop)
        subdivide(p);
      if(energy == "spokes")
        run_defaults<CGAL::ORIGINAL_ARAP>(p, acceleration, with_cgal);
      else if(energy == "sr-arap")
        run_defaults<CGAL::SRE_ARAP>(p, acceleration, with_cgal);
      else
        run_defaults<CGAL::SPOKES_AND_RIMS>(p, acceleration, with_cgal);
    }
    std::printf("\n| model | energy | vertices | ours default: rounds / seconds | stop | estimated distance | "
                "distance | CGAL 1e-5: rounds / seconds | distance | CGAL / ours | CGAL / ours, CPU |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
    for(const std::string& row : default_rows)
      std::printf("%s\n", row.c_str());
    return 0;
  }
  for(const std::string& name : models)
  {
    const Problem p = load(name);
    if(energy == "spokes")
      run<CGAL::ORIGINAL_ARAP>(p, budget, max_rounds, plain_budget, plain_rounds);
    else
      run<CGAL::SPOKES_AND_RIMS>(p, budget, max_rounds, plain_budget, plain_rounds);
  }
  for(int t = 0; t < 2; ++t)
  {
    std::printf("\nTo %s of the diagonal (rounds / seconds):\n\n", t == 0 ? "1e-3" : "1e-4");
    std::printf("| model | energy | vertices | reference rounds | CGAL | ours plain | ours Anderson | ours L-BFGS | "
                "ours Newton | CGAL / Anderson | CGAL / L-BFGS | CGAL / Newton |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for(const std::string& row : rows[t])
      std::printf("%s\n", row.c_str());
  }
  return 0;
}
