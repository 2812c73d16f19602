// Writes a Botsch08 problem Loop-subdivided L times, as compare_cgal and drag_latency make it
// (benchmark_support.h: the old vertices keep their status, a new one takes the lowest of its old
// neighbours'), so that programs reading files (arap_studio, benchmark/studio_drag.mjs) run the
// meshes the library benchmarks run.
//
// Usage: loop_problem MODEL LEVELS OUT_STEM   (writes OUT_STEM.off, OUT_STEM.sel, OUT_STEM.def)
#include "benchmark_support.h"

#include <fstream>
#include <iomanip>

using namespace arap_benchmark;

int main(int argc, char** argv)
{
  if(argc != 4)
  {
    std::fprintf(stderr, "usage: loop_problem MODEL LEVELS OUT_STEM (MODEL: bar, cactus, cylinder, plane)\n");
    return 2;
  }
  Problem p = load(argv[1]);
  const unsigned levels = unsigned(std::stoul(argv[2]));
  for(unsigned l = 0; l < levels; ++l)
    subdivide(p);
  const std::string stem = argv[3];
  if(!CGAL::IO::write_polygon_mesh(stem + ".off", p.mesh, CGAL::parameters::stream_precision(17)))
  {
    std::fprintf(stderr, "cannot write %s.off\n", stem.c_str());
    return 1;
  }
  std::ofstream sel(stem + ".sel");
  sel << "# per vertex status: 0=fixed, 1=deformable-region, 2=handle\n# " << p.selection.size() << " vertices\n";
  for(Status s : p.selection)
    sel << int(s) << '\n';
  std::ofstream def(stem + ".def");
  def << "# 4x4 handle transformation matrix\n" << std::setprecision(17);
  for(int r = 0; r < 4; ++r)
    def << p.transform(r, 0) << ' ' << p.transform(r, 1) << ' ' << p.transform(r, 2) << ' ' << p.transform(r, 3) << '\n';
  if(!sel || !def)
  {
    std::fprintf(stderr, "cannot write %s.sel or %s.def\n", stem.c_str(), stem.c_str());
    return 1;
  }
  std::printf("%s: %zu vertices, %zu faces\n", p.name.c_str(), std::size_t(num_vertices(p.mesh)), std::size_t(num_faces(p.mesh)));
  return 0;
}
