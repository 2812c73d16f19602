// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// libFuzzer target: the tetrahedral mesh readers (ARAP/IO/Tetrahedral_mesh_file.h). The first line
// names the format (medit, tetgen, vtk or vtu; anything else: medit); for tetgen the .node and the .ele
// are split at a line "%%ele". A Format_error naming the file is an accepted answer; a returned mesh
// must be what the readers promise (indices in range, four distinct vertices per tetrahedron), and
// writing it in the same format and reading it back must give it again, bitwise.

#include <ARAP/IO/Tetrahedral_mesh_file.h>

#include <CGAL/Simple_cartesian.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

namespace {

typedef CGAL::Simple_cartesian<double>::Point_3 Point;
typedef ARAP::Tetrahedral_mesh_3<Point> Mesh;

void fail(const char* what)
{
  std::fprintf(stderr, "%s\n", what);
  std::abort();
}

Mesh read(const std::string& format, const std::string& text, const std::string& ele)
{
  std::istringstream in(text), in_ele(ele);
  if(format == "tetgen")
    return ARAP::IO::read_TetGen<Point>(in, in_ele, "fuzz.node", "fuzz.ele");
  if(format == "vtk")
    return ARAP::IO::read_VTK<Point>(in, "fuzz.vtk");
  if(format == "vtu")
    return ARAP::IO::read_VTU<Point>(in, "fuzz.vtu");
  return ARAP::IO::read_MEDIT<Point>(in, "fuzz.mesh");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::string text(reinterpret_cast<const char*>(data), size);
  const std::size_t eol = text.find('\n');
  const std::string format = text.substr(0, eol);
  text.erase(0, eol == std::string::npos ? text.size() : eol + 1);
  std::string ele;
  if(format == "tetgen")
  {
    const std::size_t at = text.find("\n%%ele\n");
    if(at != std::string::npos)
    {
      ele = text.substr(at + 7);
      text.erase(at + 1);
    }
  }
  Mesh mesh;
  try
  {
    mesh = read(format, text, ele);
  }
  catch(const ARAP::IO::Format_error& e)
  {
    if(std::string(e.what()).rfind("fuzz.", 0) != 0)
      fail("the message does not name the file");
    return 0;
  }
  if(mesh.number_of_cells() == 0)
    fail("a mesh without tetrahedra was accepted");
  for(const auto& c : mesh.cells())
    for(int i = 0; i < 4; ++i)
    {
      if(c[std::size_t(i)] >= mesh.number_of_vertices())
        fail("a vertex index is out of range");
      for(int j = i + 1; j < 4; ++j)
        if(c[std::size_t(i)] == c[std::size_t(j)])
          fail("a tetrahedron repeats a vertex");
    }
  std::ostringstream out, out_ele;
  if(format == "tetgen")
    ARAP::IO::write_TetGen(out, out_ele, mesh);
  else if(format == "vtk")
    ARAP::IO::write_VTK(out, mesh);
  else if(format == "vtu")
    ARAP::IO::write_VTU(out, mesh);
  else
    ARAP::IO::write_MEDIT(out, mesh);
  Mesh again;
  try
  {
    again = read(format, out.str(), out_ele.str());
  }
  catch(const ARAP::IO::Format_error& e)
  {
    std::fprintf(stderr, "%s\n", e.what());
    fail("a written mesh could not be read back");
  }
  if(again.points() != mesh.points() || again.cells() != mesh.cells())
    fail("the mesh changed in a write and read round trip");
  return 0;
}
