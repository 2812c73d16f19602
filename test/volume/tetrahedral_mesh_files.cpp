// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// ARAP/IO/Tetrahedral_mesh_file.h: each format round-trips a TetGen mesh bitwise, a mesh read from a
// file deforms exactly as the same Tetrahedral_mesh_3 built in memory, and bad files are refused with
// the problem named.
#include "volume/volume_support.h"

#include <ARAP/IO/Tetrahedral_mesh_file.h>
#include <ARAP/Volume_deformation_3.h>
#include <ARAP/Energies/Volume_energy_tags.h>

#include <gtest/gtest.h>

#include <sstream>
#include <string>

using namespace arap_tet_test;

namespace {

void expect_equal_meshes(const Tet_mesh& a, const Tet_mesh& b)
{
  ASSERT_EQ(a.number_of_vertices(), b.number_of_vertices());
  ASSERT_EQ(a.number_of_cells(), b.number_of_cells());
  for(std::size_t i = 0; i < a.number_of_vertices(); ++i)
    EXPECT_EQ(a.point(i), b.point(i)) << "vertex " << i;
  for(std::size_t t = 0; t < a.number_of_cells(); ++t)
    EXPECT_EQ(a.cells()[t], b.cells()[t]) << "tetrahedron " << t;
}

std::string medit(const Tet_mesh& m)
{
  std::ostringstream out;
  ARAP::IO::write_MEDIT(out, m);
  return out.str();
}

Tet_mesh from_medit(const std::string& text)
{
  std::istringstream in(text);
  return ARAP::IO::read_MEDIT<Point>(in, "t.mesh");
}

void expect_refused(const std::string& text, const std::string& message)
{
  try
  {
    from_medit(text);
    ADD_FAILURE() << "accepted a file that should give: " << message;
  }
  catch(const ARAP::IO::Format_error& e)
  {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

// Two tetrahedra sharing a face, oriented alike.
const char* const two_tets = "MeshVersionFormatted 1\nDimension 3\nVertices\n5\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
                             "1 1 1 0\nTetrahedra\n2\n1 2 3 4 0\n2 3 4 5 %\nEnd\n";

std::string two_tets_with(const std::string& second)
{
  std::string s = two_tets;
  const std::size_t at = s.find("2 3 4 5 %");
  return s.replace(at, 9, second);
}

} // namespace

TEST(Tetrahedral_mesh_files, round_trips)
{
  const Tet_mesh mesh = quality_cube(0.01);
  expect_equal_meshes(from_medit(medit(mesh)), mesh);

  std::ostringstream node, ele;
  ARAP::IO::write_TetGen(node, ele, mesh);
  std::istringstream node_in(node.str()), ele_in(ele.str());
  expect_equal_meshes(ARAP::IO::read_TetGen<Point>(node_in, ele_in, "t.node", "t.ele"), mesh);

  std::ostringstream vtk;
  ARAP::IO::write_VTK(vtk, mesh);
  std::istringstream vtk_in(vtk.str());
  expect_equal_meshes(ARAP::IO::read_VTK<Point>(vtk_in, "t.vtk"), mesh);

  std::ostringstream vtu;
  ARAP::IO::write_VTU(vtu, mesh);
  std::istringstream vtu_in(vtu.str());
  expect_equal_meshes(ARAP::IO::read_VTU<Point>(vtu_in, "t.vtu"), mesh);
}

namespace {

// Two tetrahedra as a VTK XML unstructured grid, `%` where a test puts something else.
std::string vtu_with(const std::string& piece_attributes, const std::string& points, const std::string& connectivity,
                     const std::string& offsets, const std::string& types, const std::string& encoding = "ascii")
{
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n<UnstructuredGrid>\n"
         "<Piece " + piece_attributes + ">\n<PointData><DataArray Name=\"s\" format=\"ascii\">1 2</DataArray></PointData>\n"
         "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"" + encoding + "\">" + points +
         "</DataArray></Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">" +
         connectivity + "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">" + offsets +
         "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">" + types +
         "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

const char* const vtu_points = "0 0 0 1 0 0 0 1 0 0 0 1 1 1 1";
const char* const vtu_counts = "NumberOfPoints=\"5\" NumberOfCells=\"2\"";

void expect_vtu_refused(const std::string& text, const std::string& message)
{
  std::istringstream in(text);
  try
  {
    ARAP::IO::read_VTU<Point>(in, "t.vtu");
    ADD_FAILURE() << "accepted a file that should give: " << message;
  }
  catch(const ARAP::IO::Format_error& e)
  {
    EXPECT_EQ(std::string(e.what()).rfind("t.vtu", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

} // namespace

TEST(Tetrahedral_mesh_files, vtu_reads_what_paraview_writes_and_refuses_the_rest)
{
  std::istringstream good(vtu_with(vtu_counts, vtu_points, "0 1 2 3 1 2 3 4", "4 8", "10 10"));
  const Tet_mesh m = ARAP::IO::read_VTU<Point>(good, "t.vtu");
  ASSERT_EQ(m.number_of_vertices(), 5u);
  ASSERT_EQ(m.number_of_cells(), 2u);
  EXPECT_EQ(m.cells()[1], (Tet_mesh::Cell{1, 2, 3, 4}));
  EXPECT_EQ(m.point(4), Point(1, 1, 1));

  expect_vtu_refused(vtu_with(vtu_counts, vtu_points, "0 1 2 3 1 2 4 3", "4 8", "10 10"), "tetrahedron 1 is inverted");
  expect_vtu_refused(vtu_with(vtu_counts, vtu_points, "0 1 2 3 1 2 3 5", "4 8", "10 10"),
                     "tetrahedron 1 has vertex index 5, out of range 0..4");
  expect_vtu_refused(vtu_with(vtu_counts, vtu_points, "0 1 2 3 1 2 3 3", "4 8", "10 10"), "repeats vertex");
  expect_vtu_refused(vtu_with(vtu_counts, "0 0 0 1 0 0 0 1 0 1 1 0 1 1 1", "0 1 2 3 1 2 3 4", "4 8", "10 10"),
                     "tetrahedron 0 is degenerate");
  expect_vtu_refused(vtu_with(vtu_counts, "0 0 0 1 0 0 0 1 0 0 0 1", "0 1 2 3 1 2 3 4", "4 8", "10 10"),
                     "holds 12 numbers for 5 points");
  expect_vtu_refused(vtu_with(vtu_counts, vtu_points, "0 1 2 3 1 2 3", "4 8", "10 10"), "beyond the 7 connectivity");
  expect_vtu_refused(vtu_with(vtu_counts, vtu_points, "0 1 2 3 1 2 3 4", "4", "10"), "1 offsets and 1 types for 2 cells");
  expect_vtu_refused(vtu_with(vtu_counts, "0 0 0 1 0 0 0 1 0 0 0 1 1 1 nan", "0 1 2 3 1 2 3 4", "4 8", "10 10"),
                     "not finite");
  expect_vtu_refused(vtu_with(vtu_counts, vtu_points, "0 1 2 3 1 2 3 4", "4 8", "10 5"), "only tetrahedra (VTK_TETRA, 10)");
  expect_vtu_refused(vtu_with(vtu_counts, "AAAA", "0 1 2 3 1 2 3 4", "4 8", "10 10", "binary"),
                     "format=\"binary\" (base64 binary encoding), which is not read");
  expect_vtu_refused(vtu_with(vtu_counts, "", "0 1 2 3 1 2 3 4", "4 8", "10 10", "appended"), "appended raw or base64");
  expect_vtu_refused(vtu_with("NumberOfPoints=\"-5\" NumberOfCells=\"2\"", vtu_points, "0", "4", "10"), "negative");
  const std::string whole = vtu_with(vtu_counts, vtu_points, "0 1 2 3 1 2 3 4", "4 8", "10 10");
  expect_vtu_refused(whole.substr(0, whole.find("</Points>")), "not well-formed XML");
  expect_vtu_refused("<VTKFile type=\"PolyData\"></VTKFile>", "only UnstructuredGrid");
  expect_vtu_refused("<VTKFile type=\"UnstructuredGrid\" compressor=\"vtkZLibDataCompressor\"></VTKFile>",
                     "compressed data (vtkZLibDataCompressor) is not read");
  expect_vtu_refused("<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece/><Piece/></UnstructuredGrid></VTKFile>",
                     "2 Piece elements");
}

TEST(Tetrahedral_mesh_files, skips_other_sections_and_reads_tetgen_from_one)
{
  const Tet_mesh m = from_medit(
    "MeshVersionFormatted 2\nDimension\n3\nVertices\n4\n0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n"
    "Triangles\n1\n1 2 3 7\nCorners\n1\n1\nTetrahedra\n1\n1 2 3 4 2\nEnd\n");
  EXPECT_EQ(m.number_of_vertices(), 4u);
  EXPECT_EQ(m.cells()[0], (Tet_mesh::Cell{0, 1, 2, 3}));
  std::istringstream node("# a comment\n4 3 1 1\n1 0 0 0 5 1\n2 1 0 0 5 1\n3 0 1 0 5 1\n4 0 0 1 5 0\n");
  std::istringstream ele("1 10 1\n1 1 2 3 4 5 6 7 8 9 10 3\n");
  const Tet_mesh t = ARAP::IO::read_TetGen<Point>(node, ele, "t.node", "t.ele");
  EXPECT_EQ(t.cells()[0], (Tet_mesh::Cell{0, 1, 2, 3}));
}

TEST(Tetrahedral_mesh_files, file_deforms_as_the_mesh_in_memory)
{
  Tet_mesh memory = quality_cube(0.01);
  Tet_mesh file = from_medit(medit(memory));
  auto deform = [](Tet_mesh& m) {
    ARAP::Volume_deformation_3<Tet_mesh, ARAP::Tet_elements_tag> d(m);
    for(std::size_t v = 0; v < m.number_of_vertices(); ++v)
    {
      if(m.point(v).x() > 0.2)
        d.insert_roi_vertex(v);
      if(m.point(v).x() > 0.9)
        d.insert_control_vertex(v);
    }
    ASSERT_TRUE(d.preprocess()) << d.last_report().message;
    for(std::size_t v = 0; v < m.number_of_vertices(); ++v)
      if(d.is_control_vertex(v))
        d.set_target_position(v, Point(m.point(v).x(), m.point(v).y(), m.point(v).z() + 0.3));
    ASSERT_TRUE(d.deform(10, 0)) << d.last_report().message;
  };
  deform(memory);
  deform(file);
  expect_equal_meshes(file, memory);
}

TEST(Tetrahedral_mesh_files, bad_files)
{
  EXPECT_NO_THROW(from_medit(two_tets_with("2 3 4 5 0")));
  expect_refused(two_tets_with("2 3 5 4 0"), "tetrahedron 1 is inverted");
  expect_refused(two_tets_with("2 3 4 6 0"), "tetrahedron 1 has vertex index 6, out of range 1..5");
  expect_refused(two_tets_with("0 3 4 5 0"), "out of range");
  expect_refused(two_tets_with("2 3 4 4 0"), "repeats vertex");
  expect_refused("MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n1 1 0 0\n"
                 "Tetrahedra\n1\n1 2 3 4 0\nEnd\n",
                 "tetrahedron 0 is degenerate");
  const std::string whole = two_tets_with("2 3 4 5 0");
  expect_refused(whole.substr(0, whole.find("2 3 4 5")), "truncated");
  expect_refused(whole.substr(0, whole.find("Vertices") + 12), "truncated");
  expect_refused("MeshVersionFormatted 1\nDimension 3\nVertices\n1\n0 0 nan 0\nEnd\n", "not finite");
  expect_refused("MeshVersionFormatted 1\nDimension 3\nVertices\n1000000000000\n0 0 0 0\nEnd\n", "more than the file holds");
  expect_refused("MeshVersionFormatted 1\nDimension 3\nVertices\n1\n0 0 0 0\nEnd\n", "no Tetrahedra");
  expect_refused("MeshVersionFormatted 1\nDimension 3\nFrobnicate 1\nEnd\n", "unknown MEDIT keyword 'Frobnicate'");
  expect_refused("OFF\n", "not a MEDIT .mesh file");

  std::istringstream node("4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n"), ele("1 4 0\n0 0 1 2 4\n");
  EXPECT_THROW(ARAP::IO::read_TetGen<Point>(node, ele, "t.node", "t.ele"), ARAP::IO::Format_error);
  std::istringstream vtk("# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n"
                         "0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n5\n");
  try
  {
    ARAP::IO::read_VTK<Point>(vtk, "t.vtk");
    ADD_FAILURE() << "read a triangle as a tetrahedron";
  }
  catch(const ARAP::IO::Format_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("only tetrahedra (VTK_TETRA, 10)"), std::string::npos) << e.what();
  }
}
