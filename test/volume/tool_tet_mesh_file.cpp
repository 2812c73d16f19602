// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// arap_deform on a tetrahedral mesh file (data/tet/cactus.mesh) gives what the library gives on the
// same mesh as a Tetrahedral_mesh_3, with the tool's defaults: equal to round-off, handles on their
// targets, fixed vertices in place. Built when the tool is (ARAP_DEFORM_TOOL is its path).
#include "volume/volume_support.h"

#include <ARAP/IO/Botsch08.h>
#include <ARAP/IO/Tetrahedral_mesh_file.h>
#include <ARAP/Volume_deformation_3.h>
#include <ARAP/Energies/Volume_energy_tags.h>

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#if defined(ARAP_DEFORM_TOOL)

using namespace arap_tet_test;

namespace {

const std::string tet_data = std::string(ARAP_DATA_DIR) + "/tet/cactus";

// The library's run with the tool's defaults (doc/arap_deform.md): automatic acceleration, the
// distance rule at 1e-4 of the diagonal, at most 1000 iterations, parts without constraint kept.
template <class EnergyTag>
Tet_mesh deform_in_library(const std::vector<ARAP::IO::Selection_status>& status, const Eigen::Matrix4d& transform)
{
  Tet_mesh mesh = ARAP::IO::read_tetrahedral_mesh<Point>(tet_data + ".mesh");
  const Tet_mesh rest = mesh;
  ARAP::Volume_deformation_3<Tet_mesh, EnergyTag> d(mesh);
  d.set_acceleration(ARAP::Acceleration::automatic);
  d.set_converge_to(ARAP::recommended_converge_to);
  d.set_unconstrained_parts(ARAP::Unconstrained_parts::keep);
  for(std::size_t v = 0; v < status.size(); ++v)
    if(status[v] != ARAP::IO::Selection_status::fixed)
      d.insert_roi_vertex(v);
  for(std::size_t v = 0; v < status.size(); ++v)
    if(status[v] == ARAP::IO::Selection_status::control)
      d.insert_control_vertex(v);
  EXPECT_TRUE(d.preprocess()) << d.last_report().message;
  for(std::size_t v = 0; v < status.size(); ++v)
    if(status[v] == ARAP::IO::Selection_status::control)
    {
      const Point& p = rest.point(v);
      const Eigen::Vector3d t = transform.topLeftCorner<3, 3>() * Eigen::Vector3d(p.x(), p.y(), p.z()) +
                                Eigen::Vector3d(transform.topRightCorner<3, 1>());
      d.set_target_position(v, Point(t.x(), t.y(), t.z()));
    }
  EXPECT_TRUE(d.deform(1000, 1e-6)) << d.last_report().message;
  return mesh;
}

// The vertices of a MEDIT file as write_MEDIT lays it out, read without the checks of read_MEDIT:
// the deformed cactus has a few inverted tetrahedra, which a read of a mesh to deform refuses.
std::vector<Point> medit_vertices(const std::string& path)
{
  std::ifstream in(path);
  std::string word;
  while(in >> word && word != "Vertices")
  {
  }
  std::size_t n = 0;
  in >> n;
  std::vector<Point> points;
  for(std::size_t i = 0; i < n; ++i)
  {
    double x = 0, y = 0, z = 0, reference = 0;
    in >> x >> y >> z >> reference;
    points.emplace_back(x, y, z);
  }
  EXPECT_TRUE(bool(in)) << path;
  return points;
}

template <class EnergyTag>
void expect_tool_equals_library()
{
  const std::string energy = EnergyTag::name();
  const std::string out = testing::TempDir() + "arap_tool_tet_mesh_file_" + energy + ".mesh";
  const std::string command = std::string("\"") + ARAP_DEFORM_TOOL + "\" \"" + tet_data + ".mesh\" --energy " + energy +
                              " --out \"" + out + "\" --quiet";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const Tet_mesh tool(medit_vertices(out), ARAP::IO::read_tetrahedral_mesh<Point>(tet_data + ".mesh").cells());
  const Tet_mesh rest = ARAP::IO::read_tetrahedral_mesh<Point>(tet_data + ".mesh");
  const std::vector<ARAP::IO::Selection_status> status = ARAP::IO::read_selection(tet_data + ".sel", rest.number_of_vertices());
  const Eigen::Matrix4d transform = ARAP::IO::read_transform(tet_data + ".def");
  const Tet_mesh library = deform_in_library<EnergyTag>(status, transform);

  ASSERT_EQ(tool.number_of_vertices(), rest.number_of_vertices());
  ASSERT_EQ(tool.cells(), rest.cells());
  CGAL::Bbox_3 box;
  for(const Point& p : rest.points())
    box += p.bbox();
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  double moved = 0;
  for(std::size_t v = 0; v < rest.number_of_vertices(); ++v)
  {
    const Point& p = tool.point(v);
    ASSERT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z())) << "vertex " << v;
    EXPECT_LE(std::sqrt(CGAL::squared_distance(p, library.point(v))), 1e-12 * diagonal) << energy << ", vertex " << v;
    if(status[v] == ARAP::IO::Selection_status::fixed)
    {
      EXPECT_EQ(p, rest.point(v)) << "fixed vertex " << v;
    }
    if(status[v] == ARAP::IO::Selection_status::control)
    {
      const Point& r = rest.point(v);
      const Eigen::Vector3d t = transform.topLeftCorner<3, 3>() * Eigen::Vector3d(r.x(), r.y(), r.z()) +
                                Eigen::Vector3d(transform.topRightCorner<3, 1>());
      EXPECT_LE(std::sqrt(CGAL::squared_distance(p, Point(t.x(), t.y(), t.z()))), 1e-12 * diagonal) << "handle " << v;
    }
    moved = (std::max)(moved, std::sqrt(CGAL::squared_distance(p, rest.point(v))));
  }
  EXPECT_GT(moved, 0.1 * diagonal) << "the handles move the cactus's arm";
}

} // namespace

TEST(Tetrahedral_mesh_files, tool_deforms_a_mesh_file_as_the_library_does)
{
  expect_tool_equals_library<ARAP::Tet_elements_tag>();
  expect_tool_equals_library<ARAP::Tet_SR_ARAP_tag>();
}

#endif
