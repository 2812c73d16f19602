// Writes a Botsch08 problem Loop-subdivided L times, as compare_cgal makes it (benchmark_support.h:
// a new vertex takes the lowest status of its old neighbours, the .def is the model's), as
// STEM.off, STEM.sel and STEM.def, so that the tool and the studio take the large meshes too
// (benchmark/studio_drag.sh on the 337k-vertex cactus).
//
// Usage: subdivided_problem MODEL LEVELS STEM   (e.g. subdivided_problem cactus 3 /tmp/cactus_l3)
#include "benchmark_support.h"

#include <fstream>
#include <iomanip>
#include <iostream>

using namespace arap_benchmark;

int main(int argc, char** argv)
{
  if(argc != 4)
  {
    std::cerr << "usage: subdivided_problem MODEL LEVELS STEM\n";
    return 2;
  }
  try
  {
    Problem p = load(argv[1]);
    for(unsigned l = 0, levels = unsigned(std::stoul(argv[2])); l < levels; ++l)
      subdivide(p);
    const std::string stem = argv[3];
    if(!CGAL::IO::write_polygon_mesh(stem + ".off", p.mesh, CGAL::parameters::stream_precision(17)))
      throw std::runtime_error("cannot write " + stem + ".off");
    std::ofstream sel(stem + ".sel"), def(stem + ".def");
    sel << "# " << p.name << ": per vertex status (0 fixed, 1 region of interest, 2 handle)\n";
    for(Status s : p.selection)
      sel << int(s) << '\n';
    def << "# " << p.name << ": the model's handle transform\n" << std::setprecision(17);
    for(int row = 0; row < 4; ++row)
      def << p.transform(row, 0) << ' ' << p.transform(row, 1) << ' ' << p.transform(row, 2) << ' '
          << p.transform(row, 3) << '\n';
    if(!sel || !def)
      throw std::runtime_error("cannot write " + stem + ".sel or .def");
    std::cout << p.name << ": " << num_vertices(p.mesh) << " vertices, " << num_faces(p.mesh) << " faces\n";
  }
  catch(const std::exception& e)
  {
    std::cerr << "subdivided_problem: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
