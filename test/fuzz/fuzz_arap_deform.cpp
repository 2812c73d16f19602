// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// libFuzzer target: the whole input path of arap_deform (reading, checking, preprocessing, a few
// iterations, writing), run in process through arap_deform_main(); linked with the tool's sources
// (arap_use_tool_dependencies() in examples/tool_dependencies.cmake).
//
// Input: a first line "<format> <energy> [wrap]" (format off, obj, ply or stl; energy one of the
// tool's; an unknown word falls back to off / spokes-and-rims; "wrap" adds --wrap, the volume
// energies through the alpha wrap whatever the surface), then the mesh file, then a line "%%sel" and
// the selection file, then a line "%%def" and the transform file.
//
// TetGen and the alpha wrap run in process (arap_tool::set_meshing_in_process()), not in the tool's
// child process, so that their crashes are findings.
//
// What must hold, else the target aborts: the exit status is 0 (done), 3 (invalid input) or 4
// (cannot deform); never 1 (internal error), 2 (usage: the command line here is valid) or 5. On
// failure the output files that existed before are byte for byte as they were; on success the
// deformed mesh has the input's vertex count and only finite coordinates.

#include "child_meshing.h"
#include "energies.h"
#include "input.h"
#include "main.h"

#include <CGAL/IO/OFF.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

using arap_tool::Point;

struct Fuzz_case
{
  std::string format = "off";
  std::string energy = "spokes-and-rims";
  bool wrap = false;
  std::string mesh, selection, transform;
};

// Splits `text` at the first line equal to `marker`; the part after it goes to `rest`.
std::string cut_at(std::string& text, const std::string& marker)
{
  const std::string line = "\n" + marker + "\n";
  const std::size_t at = text.find(line);
  if(at == std::string::npos)
  {
    std::string all;
    all.swap(text);
    return all;
  }
  std::string head = text.substr(0, at + 1);
  text.erase(0, at + line.size());
  return head;
}

Fuzz_case parse_case(const std::uint8_t* data, std::size_t size)
{
  Fuzz_case c;
  std::string text(reinterpret_cast<const char*>(data), size);
  const std::size_t eol = text.find('\n');
  std::istringstream header(text.substr(0, eol));
  std::string format, energy, wrap;
  header >> format >> energy >> wrap;
  c.wrap = wrap == "wrap";
  if(format == "off" || format == "obj" || format == "ply" || format == "stl")
    c.format = format;
  if(arap_tool::find_energy(energy))
    c.energy = energy;
  text.erase(0, eol == std::string::npos ? text.size() : eol + 1);
  c.mesh = cut_at(text, "%%sel");
  c.selection = cut_at(text, "%%def");
  c.transform = text;
  return c;
}

void write_file(const std::string& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
  if(!out)
  {
    std::fprintf(stderr, "fuzz_arap_deform: cannot write %s\n", path.c_str());
    std::abort();
  }
}

std::string read_file(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

[[noreturn]] void fail(const std::string& why, const Fuzz_case& c)
{
  std::fprintf(stderr, "fuzz_arap_deform: %s (format %s, energy %s)\n", why.c_str(), c.format.c_str(),
               c.energy.c_str());
  std::abort();
}

const std::string& work_directory()
{
  static const std::string dir = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "fuzz_arap_deform.XXXXXX").string();
    if(!::mkdtemp(pattern.data()))
    {
      std::perror("fuzz_arap_deform: mkdtemp");
      std::abort();
    }
    return pattern;
  }();
  return dir;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
#if defined(ARAP_TETGEN_ENABLED)
  // TetGen and the alpha wrap in process, not in the tool's child: libFuzzer sees neither the
  // coverage nor the crashes of a child, and a crash there is a crash of a library user's process.
  static const bool in_process = (arap_tool::set_meshing_in_process(true), true);
  (void)in_process;
#endif
  const Fuzz_case c = parse_case(data, size);
  const std::string dir = work_directory();
  const std::string mesh = dir + "/input." + c.format, sel = dir + "/input.sel", def = dir + "/input.def";
  const std::string out = dir + "/out.off", stats = dir + "/stats.json";
  write_file(mesh, c.mesh);
  write_file(sel, c.selection);
  write_file(def, c.transform);
  const std::string previous = "an earlier output that a failed run must leave alone\n";
  write_file(out, previous);
  write_file(stats, previous);

  std::vector<std::string> args = {"arap_deform", mesh,         "--sel",      sel,       "--def",     def,
                                   "--energy",    c.energy,     "--iterations", "3",     "--tolerance", "0",
                                   "--threads",   "1",          "--out",      out,       "--stats",   stats,
                                   "--quiet"};
  if(c.wrap)
    args.push_back("--wrap");
  std::vector<char*> argv;
  for(std::string& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);

  int status = 0;
  {
    // The tool explains every rejection on stderr: thousands of lines a second while fuzzing.
    std::ostringstream sink;
    std::streambuf* const err = std::cerr.rdbuf(sink.rdbuf());
    status = arap_deform_main(int(argv.size()) - 1, argv.data());
    std::cerr.rdbuf(err);
    // ARAP_FUZZ_VERBOSE=1 shows what the tool said about each input (for writing regression inputs).
    static const bool verbose = std::getenv("ARAP_FUZZ_VERBOSE") != nullptr;
    if(verbose)
      std::fprintf(stderr, "[%s %s] exit %d %s", c.format.c_str(), c.energy.c_str(), status,
                   status == 0 ? "\n" : sink.str().c_str());
    if(status != 0 && status != 3 && status != 4)
      fail("exit status " + std::to_string(status) + ": " + sink.str(), c);
  }
  if(status != 0)
  {
    if(read_file(out) != previous || read_file(stats) != previous)
      fail("a failed run changed an existing output file", c);
    for(const auto& entry : std::filesystem::directory_iterator(dir))
      if(entry.path().filename().string().find(".tmp.") != std::string::npos)
        fail("a failed run left the temporary file " + entry.path().string(), c);
    return 0;
  }
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  std::ifstream in(out);
  if(!CGAL::IO::read_OFF(in, points, polygons))
    fail("the output is not a readable OFF file", c);
  std::vector<Point> input_points;
  arap_tool::Mesh_repair repair;
  arap_tool::read_mesh(mesh, input_points, repair); // the tool's own reader, which accepted this file a moment ago
  const std::size_t input_vertices = repair.repaired() ? repair.file_vertices : input_points.size();
  if(points.size() != input_vertices)
    fail("the output has " + std::to_string(points.size()) + " vertices, the input " +
           std::to_string(input_vertices),
         c);
  for(const Point& p : points)
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      fail("the output has a non-finite coordinate", c);
  return 0;
}
