// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// A session driven through the protocol (the headless client on the real server) against the
// library: the converged positions equal ARAP::Surface_deformation_3's for the same selection and
// targets, and the saved .sel, .def and command line give them again through arap_deform. The one
// CGAL-heavy translation unit of the studio's tests.

#include "studio_process.h"

#include <ARAP/IO/Botsch08.h>
#include <ARAP/Surface_deformation_3.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>

using namespace arap_studio;
using nlohmann::json;

namespace {

typedef CGAL::Simple_cartesian<double>::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;

const std::string data = ARAP_DATA_DIR;
constexpr double converge_to = 1e-10;
constexpr unsigned iterations = 20000;

double largest_difference(const std::vector<double>& a, const std::vector<double>& b)
{
  EXPECT_EQ(a.size(), b.size());
  double d = 0;
  for(std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

std::vector<double> read_off_points(const std::string& path)
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> faces;
  EXPECT_TRUE(CGAL::IO::read_polygon_soup(path, points, faces)) << path;
  std::vector<double> xyz;
  for(const Point& p : points)
    xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
  return xyz;
}

} // namespace

TEST(Studio_session, a_drag_converges_to_the_librarys_deformation_and_arap_deform_reproduces_it)
{
  const std::vector<ARAP::IO::Selection_status> sel = ARAP::IO::read_selection(data + "/botsch08/cactus.sel");
  const Eigen::Matrix4d def = ARAP::IO::read_transform(data + "/botsch08/cactus.def");
  std::vector<std::uint32_t> roi, controls;
  for(std::size_t v = 0; v < sel.size(); ++v)
  {
    if(sel[v] != ARAP::IO::Selection_status::fixed)
      roi.push_back(std::uint32_t(v));
    if(sel[v] == ARAP::IO::Selection_status::control)
      controls.push_back(std::uint32_t(v));
  }
  const std::string out = std::string(ARAP_STUDIO_TEST_WORK) + "/session";
  arap_studio_test::Studio_process server(out);
  Studio_client client(server.address);
  client.send(json{{"type", "hello"}});
  client.wait_type("state");
  const double diagonal = client.mesh()["diagonal"];
  // A tight distance rule: both runs then end within 1e-10 of the diagonal of the same minimum.
  client.send(json{{"type", "settings"}, {"converge_to", converge_to}, {"iterations", iterations}});
  client.send(json{{"type", "select"}, {"mode", "roi"}, {"vertices", roi}, {"stroke", 1}});
  client.send(json{{"type", "select"}, {"mode", "control"}, {"vertices", controls}, {"group", 0}, {"stroke", 2}});
  // A drag of ten moves from the identity to the .def's matrix (column-major), released on the last.
  std::uint64_t edit = 0;
  for(int k = 1; k <= 10; ++k)
  {
    std::vector<double> m(16);
    for(int col = 0; col < 4; ++col)
      for(int row = 0; row < 4; ++row)
        m[std::size_t(4 * col + row)] = k == 10 ? def(row, col) : (row == col) + k / 10.0 * (def(row, col) - (row == col));
    client.send(json{{"type", "transform"}, {"group", 0}, {"matrix", m}, {"end", k == 10}});
  }
  // The state after the release carries its edit; the first converged status that took it ends the wait.
  client.wait_for([&](const Received& r) {
    if(r.binary || r.json["type"] != "state" || r.json["groups"].empty())
      return false;
    edit = r.json["edit"];
    return r.json["groups"][0]["matrix"][12] == def(0, 3);
  });
  const json settled = client.wait_for([&](const Received& r) {
    return !r.binary && r.json["type"] == "status" && r.json["edit"].get<std::uint64_t>() >= edit &&
           r.json["phase"] != "deforming" && r.json["phase"] != "preprocessing";
  }).json;
  ASSERT_EQ(settled["phase"], "converged") << settled.dump();
  const std::vector<double> studio = client.positions();

  // The library, on its own, from rest.
  Mesh mesh;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(data + "/botsch08/cactus.off", mesh));
  ARAP::Surface_deformation_3<Mesh> reference(mesh);
  reference.set_acceleration(ARAP::Acceleration::automatic);
  reference.set_converge_to(converge_to);
  reference.set_unconstrained_parts(ARAP::Unconstrained_parts::keep);
  for(std::uint32_t v : roi)
    reference.insert_roi_vertex(Mesh::Vertex_index(v));
  for(std::uint32_t v : controls)
    reference.insert_control_vertex(Mesh::Vertex_index(v));
  ASSERT_TRUE(reference.preprocess());
  for(std::uint32_t v : controls)
  {
    const Point& p = mesh.point(Mesh::Vertex_index(v));
    const Eigen::Vector4d t = def * Eigen::Vector4d(p.x(), p.y(), p.z(), 1);
    reference.set_target_position(Mesh::Vertex_index(v), Point(t.x(), t.y(), t.z()));
  }
  ASSERT_TRUE(reference.deform(iterations, 1e-6));
  ASSERT_TRUE(reference.last_run().converged);
  std::vector<double> library;
  for(Mesh::Vertex_index v : vertices(mesh))
    library.insert(library.end(), {mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()});
  // The drag moved the shape: the comparison is not of two rest shapes.
  double moved = 0;
  const std::vector<double> rest = read_off_points(data + "/botsch08/cactus.off");
  moved = largest_difference(studio, rest);
  EXPECT_GT(moved, 0.05 * diagonal);
  EXPECT_LE(largest_difference(studio, library), 1e-9 * diagonal);

  // The saved session, through arap_deform.
  client.send(json{{"type", "save"}, {"what", "session"}, {"id", 9}});
  const json file = client.wait_type("file").json;
  ASSERT_TRUE(file["command"].is_string()) << file.dump();
  std::string command = file["command"];
  ASSERT_EQ(command.compare(0, 12, "arap_deform "), 0);
  EXPECT_NE(command.find("--converge-to 1e-10"), std::string::npos) << command;
  command = "cd '" + file["folder"].get<std::string>() + "' && '" + ARAP_DEFORM_EXE + "' --quiet" + command.substr(11);
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const std::vector<double> tool = read_off_points(file["folder"].get<std::string>() + "/cactus_studio_deformed.off");
  EXPECT_LE(largest_difference(studio, tool), 1e-9 * diagonal);
  EXPECT_TRUE(server.alive());
}
