// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// A session driven through the protocol (the headless client on the real server) against the
// library: the converged positions equal ARAP::Surface_deformation_3's for the same selection and
// targets, and the saved .sel, .def (or .targets, for groups moved differently) and command line
// give them again through arap_deform; a tet-* energy on an open surface goes through its alpha
// wrap as arap_deform's does. The one CGAL-heavy translation unit of the studio's tests.

#include "studio_process.h"

#include <ARAP/IO/Botsch08.h>
#include <ARAP/Surface_deformation_3.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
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

// The cactus's ROI (every vertex of status 1 or 2) and its controls (status 2).
void cactus_selection(std::vector<std::uint32_t>& roi, std::vector<std::uint32_t>& controls)
{
  const std::vector<ARAP::IO::Selection_status> sel = ARAP::IO::read_selection(data + "/botsch08/cactus.sel");
  for(std::size_t v = 0; v < sel.size(); ++v)
  {
    if(sel[v] != ARAP::IO::Selection_status::fixed)
      roi.push_back(std::uint32_t(v));
    if(sel[v] == ARAP::IO::Selection_status::control)
      controls.push_back(std::uint32_t(v));
  }
}

// The first update of the deformation of edit `edit` or later that is done (converged, stopped).
json wait_settled(Studio_client& client, std::uint64_t edit)
{
  return client.wait_for([&](const Received& r) {
    return !r.binary && r.json["type"] == "status" && r.json["edit"].get<std::uint64_t>() >= edit &&
           r.json["rounds"].get<unsigned>() > 0 && r.json["phase"] != "deforming" &&
           r.json["phase"] != "preprocessing" && r.json["phase"] != "meshing";
  }).json;
}

// Runs the command of a saved session (`file`, the reply to save) in its folder: the positions of
// the mesh it writes.
std::vector<double> run_saved_command(const json& file)
{
  EXPECT_TRUE(file["command"].is_string()) << file.dump();
  if(!file["command"].is_string())
    return {};
  std::string command = file["command"];
  EXPECT_EQ(command.compare(0, 12, "arap_deform "), 0);
  const std::string out = command.substr(command.rfind(' ') + 1);
  command = "cd '" + file["folder"].get<std::string>() + "' && '" + ARAP_DEFORM_EXE + "' --quiet" + command.substr(11);
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return read_off_points(file["folder"].get<std::string>() + "/" + out);
}

} // namespace

TEST(Studio_session, a_drag_converges_to_the_librarys_deformation_and_arap_deform_reproduces_it)
{
  const Eigen::Matrix4d def = ARAP::IO::read_transform(data + "/botsch08/cactus.def");
  std::vector<std::uint32_t> roi, controls;
  cactus_selection(roi, controls);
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
  const json settled = wait_settled(client, edit);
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
  EXPECT_NE(file["command"].dump().find("--converge-to 1e-10"), std::string::npos) << file["command"];
  const std::vector<double> tool = run_saved_command(file);
  EXPECT_LE(largest_difference(studio, tool), 1e-9 * diagonal);
  EXPECT_TRUE(server.alive());
}

// Two groups moved differently, which no one .def says: the saved session's command reads the
// target of every control (--targets) and reproduces the studio's shape.
TEST(Studio_session, two_groups_moved_differently_are_reproduced_through_targets)
{
  std::vector<std::uint32_t> roi, controls;
  cactus_selection(roi, controls);
  const std::vector<std::uint32_t> first(controls.begin(), controls.begin() + std::ptrdiff_t(controls.size() / 2));
  const std::vector<std::uint32_t> second(controls.begin() + std::ptrdiff_t(controls.size() / 2), controls.end());
  const std::string out = std::string(ARAP_STUDIO_TEST_WORK) + "/two_groups";
  arap_studio_test::Studio_process server(out);
  Studio_client client(server.address);
  client.send(json{{"type", "hello"}});
  client.wait_type("state");
  const double diagonal = client.mesh()["diagonal"];
  client.send(json{{"type", "settings"}, {"converge_to", converge_to}, {"iterations", iterations}});
  client.send(json{{"type", "select"}, {"mode", "roi"}, {"vertices", roi}});
  client.send(json{{"type", "select"}, {"mode", "control"}, {"vertices", first}, {"group", 0}});
  client.send(json{{"type", "select"}, {"mode", "control"}, {"vertices", second}, {"group", 1}});
  auto translation = [&](double x, double y) {
    std::vector<double> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x * diagonal, y * diagonal, 0, 1};
    return m;
  };
  client.send(json{{"type", "transform"}, {"group", 0}, {"matrix", translation(0.08, 0)}, {"end", true}});
  client.send(json{{"type", "transform"}, {"group", 1}, {"matrix", translation(0, -0.08)}, {"end", true}});
  std::uint64_t edit = 0;
  client.wait_for([&](const Received& r) {
    if(r.binary || r.json["type"] != "state" || r.json["groups"].size() != 2)
      return false;
    edit = r.json["edit"];
    return r.json["groups"][1]["matrix"][13] != 0.0;
  });
  const json settled = wait_settled(client, edit);
  ASSERT_EQ(settled["phase"], "converged") << settled.dump();
  const std::vector<double> studio = client.positions();
  EXPECT_GT(largest_difference(studio, read_off_points(data + "/botsch08/cactus.off")), 0.05 * diagonal);

  client.send(json{{"type", "save"}, {"what", "session"}, {"id", 3}});
  const json file = client.wait_type("file").json;
  const std::string command = file["command"].is_string() ? file["command"].get<std::string>() : "";
  EXPECT_NE(command.find("--targets cactus_studio.targets"), std::string::npos) << file.dump();
  EXPECT_EQ(command.find("--def"), std::string::npos) << command;
  const std::vector<double> tool = run_saved_command(file);
  EXPECT_LE(largest_difference(studio, tool), 1e-9 * diagonal);
  EXPECT_TRUE(server.alive());
}

// A tet-* energy on an open surface goes through the solid of its alpha wrap, as arap_deform deforms
// it: the converged shapes agree. An 11 x 11 grid, its left column fixed, its right column lifted.
TEST(Studio_session, an_open_surface_deforms_through_its_wrap_as_arap_deform_does)
{
  const std::string work = std::string(ARAP_STUDIO_TEST_WORK) + "/wrap";
  std::filesystem::remove_all(work);
  std::filesystem::create_directories(work);
  const int side = 11;
  {
    std::ofstream off(work + "/grid.off"), sel(work + "/grid.sel"), def(work + "/grid.def");
    off << "OFF\n" << side * side << ' ' << 2 * (side - 1) * (side - 1) << " 0\n";
    for(int j = 0; j < side; ++j)
      for(int i = 0; i < side; ++i)
      {
        off << i * 0.1 << ' ' << j * 0.1 << " 0\n";
        sel << (i == 0 ? 0 : i == side - 1 ? 2 : 1) << '\n';
      }
    for(int j = 0; j + 1 < side; ++j)
      for(int i = 0; i + 1 < side; ++i)
      {
        const int v = j * side + i;
        off << "3 " << v << ' ' << v + 1 << ' ' << v + side + 1 << "\n3 " << v << ' ' << v + side + 1 << ' ' << v + side
            << '\n';
      }
    def << "1 0 0 0\n0 1 0 0\n0 0 1 0.3\n0 0 0 1\n";
  }
  const std::string energy = "tet-spokes-and-rims";
  arap_studio_test::Studio_process server(
    work + "/out", {work + "/grid.off", "--sel", work + "/grid.sel", "--def", work + "/grid.def", "--energy", energy});
  Studio_client client(server.address);
  client.send(json{{"type", "hello"}});
  client.wait_type("state");
  const double diagonal = client.mesh()["diagonal"];
  // The state that acknowledges the switch carries the edit the deformation of the new settings
  // reports (the runs before it, of the default surface energy and of the default bound, are not it).
  client.send(json{{"type", "settings"}, {"converge_to", converge_to}, {"iterations", iterations}});
  std::uint64_t edit = 0;
  client.wait_for([&](const Received& r) {
    if(r.binary || r.json["type"] != "state")
      return false;
    edit = r.json["edit"];
    return r.json["settings"]["converge_to"] == converge_to && r.json["settings"]["energy"] == energy;
  });
  const json settled = wait_settled(client, edit);
  ASSERT_EQ(settled["phase"], "converged") << settled.dump();
  const std::vector<double> studio = client.positions();

  const std::string command = "cd '" + work + "' && '" + ARAP_DEFORM_EXE + "' --quiet grid.off --energy " + energy +
                              " --converge-to 1e-10 --iterations 20000 --out tool.off";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const std::vector<double> tool = read_off_points(work + "/tool.off");
  // The handles went up by 0.3 (the shape moved), and both runs found the same minimum.
  EXPECT_GT(largest_difference(studio, read_off_points(work + "/grid.off")), 0.25);
  EXPECT_LE(largest_difference(studio, tool), 1e-9 * diagonal);
  EXPECT_TRUE(server.alive());
}
