// The driver of the CGAL programs that port.cmake gathers in one translation unit: it runs one of
// them in a working folder of its own, or compares the meshes that two runs wrote.
//
//   <exe> run <name> <work folder> [<data folder>]   runs program <name> in a fresh <work folder>, with
//                                                     a copy of <data folder> as its data/; its exit code
//   <exe> compare <oracle folder> <our folder> <tol>  every .off in the oracle folder against the one of
//                                                     the same name in ours: same faces, every vertex
//                                                     within <tol> times the oracle's bounding-box diagonal
#ifndef ARAP_TEST_CGAL_EXAMPLES_DRIVER_H
#define ARAP_TEST_CGAL_EXAMPLES_DRIVER_H

#include <CGAL/IO/OFF.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <set>
#include <string>
#include <vector>

namespace arap_cgal_programs_driver {

struct Program
{
  const char* name;
  std::function<int(int, char**)> run;
  std::vector<std::string> arguments;
};

inline std::function<int(int, char**)> entry(int (*f)()) { return [f](int, char**) { return f(); }; }
inline std::function<int(int, char**)> entry(int (*f)(int, char**)) { return f; }

inline int usage()
{
  std::cerr << "usage: run <name> <work folder> [<data folder>] | compare <oracle folder> <our folder> <tolerance>\n";
  return 2;
}

template <std::size_t N>
int run_program(const Program (&programs)[N], const std::string& name, const std::filesystem::path& work,
                const std::filesystem::path& data)
{
  namespace fs = std::filesystem;
  const Program* program = nullptr;
  for(const Program& p : programs)
    if(name == p.name)
      program = &p;
  if(!program)
  {
    std::cerr << "no program named " << name << " in this executable\n";
    return 2;
  }
  fs::remove_all(work);
  fs::create_directories(work);
  if(!data.empty())
    fs::copy(data, work / "data", fs::copy_options::recursive);
  fs::current_path(work);
  std::vector<std::string> strings{program->name};
  strings.insert(strings.end(), program->arguments.begin(), program->arguments.end());
  std::vector<char*> argv;
  for(std::string& s : strings)
    argv.push_back(s.data());
  argv.push_back(nullptr);
  return program->run(static_cast<int>(strings.size()), argv.data());
}

typedef CGAL::Simple_cartesian<double>::Point_3 Point;

inline bool read_off(const std::filesystem::path& file, std::vector<Point>& points,
                     std::vector<std::vector<std::size_t>>& faces)
{
  std::ifstream in(file);
  return in && CGAL::IO::read_OFF(in, points, faces);
}

inline int compare(const std::filesystem::path& oracle, const std::filesystem::path& ours, double tolerance)
{
  namespace fs = std::filesystem;
  std::set<std::string> oracle_files, our_files;
  for(const fs::directory_entry& e : fs::directory_iterator(oracle))
    if(e.path().extension() == ".off")
      oracle_files.insert(e.path().filename().string());
  for(const fs::directory_entry& e : fs::directory_iterator(ours))
    if(e.path().extension() == ".off")
      our_files.insert(e.path().filename().string());
  if(oracle_files != our_files)
  {
    std::cerr << "the two runs wrote different meshes: " << oracle_files.size() << " by CGAL, " << our_files.size()
              << " by ours\n";
    return 1;
  }
  if(oracle_files.empty())
    std::cout << "neither run writes a mesh: both ran to their end\n";
  int status = 0;
  for(const std::string& name : oracle_files)
  {
    std::vector<Point> p, q;
    std::vector<std::vector<std::size_t>> f, g;
    if(!read_off(oracle / name, p, f) || !read_off(ours / name, q, g))
    {
      std::cerr << name << ": cannot read it as OFF\n";
      return 1;
    }
    if(p.size() != q.size() || f != g)
    {
      std::cerr << name << ": different vertex counts or faces\n";
      return 1;
    }
    const CGAL::Bbox_3 box = CGAL::bbox_3(p.begin(), p.end());
    const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                      CGAL::square(box.zmax() - box.zmin()));
    double deviation = 0;
    for(std::size_t i = 0; i < p.size(); ++i)
      deviation = (std::max)(deviation, std::sqrt(CGAL::squared_distance(p[i], q[i])));
    const bool ok = deviation <= tolerance * diagonal;
    std::cout << name << ": " << p.size() << " vertices, largest deviation " << deviation / diagonal
              << " of the diagonal (tolerance " << tolerance << ")" << (ok ? "" : ": FAILED") << "\n";
    if(!ok)
      status = 1;
  }
  return status;
}

template <std::size_t N>
int run(const Program (&programs)[N], int argc, char** argv)
{
  const std::string command = argc > 1 ? argv[1] : "";
  if(command == "run" && (argc == 4 || argc == 5))
    return run_program(programs, argv[2], argv[3], argc == 5 ? argv[4] : "");
  if(command == "compare" && argc == 5)
    return compare(argv[2], argv[3], std::atof(argv[4]));
  return usage();
}

} // namespace arap_cgal_programs_driver

#endif // ARAP_TEST_CGAL_EXAMPLES_DRIVER_H
