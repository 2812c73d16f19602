// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// What the page draws beyond the shape, through the protocol on the real server: the rigidity
// overlay (one error per vertex with each update while it is on, 0 outside the region, none while
// it is off) and the faces of a polygon mesh (its face sizes, from which the wireframe draws the
// faces' own edges and not the fans' diagonals).

#include "studio_process.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <utility>

using namespace arap_studio;
using nlohmann::json;

namespace {

const std::string work = ARAP_STUDIO_TEST_WORK;

// A side x side grid of unit squares in the plane z = 0, each split into two triangles (`quads`
// false) or kept as a quad. \return the faces, as written.
std::vector<std::vector<std::uint32_t>> write_grid(const std::string& path, int side, bool quads)
{
  std::vector<std::vector<std::uint32_t>> faces;
  for(int j = 0; j + 1 < side; ++j)
    for(int i = 0; i + 1 < side; ++i)
    {
      const std::uint32_t v = std::uint32_t(j * side + i), s = std::uint32_t(side);
      if(quads)
        faces.push_back({v, v + 1, v + s + 1, v + s});
      else
      {
        faces.push_back({v, v + 1, v + s + 1});
        faces.push_back({v, v + s + 1, v + s});
      }
    }
  std::ofstream off(path);
  off << "OFF\n" << side * side << ' ' << faces.size() << " 0\n";
  for(int j = 0; j < side; ++j)
    for(int i = 0; i < side; ++i)
      off << i << ' ' << j << " 0\n";
  for(const std::vector<std::uint32_t>& f : faces)
  {
    off << f.size();
    for(std::uint32_t v : f)
      off << ' ' << v;
    off << '\n';
  }
  return faces;
}

std::pair<std::uint32_t, std::uint32_t> edge(std::uint32_t a, std::uint32_t b)
{
  return {std::min(a, b), std::max(a, b)};
}

// The next rigidity frame, skipping everything else.
Frame next_rigidity(Studio_client& client)
{
  return *client.wait_for([](const Received& r) { return r.binary && r.frame->kind == frame_rigidity; }).frame;
}

// Every message, to `see`, until the deformation of the drag released at height `z` of group 0
// (its state names the edit) is settled. \return that status.
json wait_after_release(Studio_client& client, double z, const std::function<void(const Received&)>& see)
{
  std::optional<std::uint64_t> edit;
  return client.wait_for([&](const Received& r) {
    see(r);
    if(r.binary)
      return false;
    if(r.json["type"] == "state" && !r.json["groups"].empty() && r.json["groups"][0]["matrix"][14] == z)
      edit = r.json["edit"].get<std::uint64_t>();
    return edit && r.json["type"] == "status" && r.json["edit"].get<std::uint64_t>() >= *edit &&
           r.json["rounds"] != 0 && (r.json["phase"] == "converged" || r.json["phase"] == "stopped");
  }).json;
}

} // namespace

TEST(Studio_display, the_rigidity_overlay_sends_one_error_per_vertex_zero_outside_the_region)
{
  const int side = 9;
  std::filesystem::create_directories(work);
  const std::string mesh = work + "/overlay_grid.off";
  const std::vector<std::vector<std::uint32_t>> triangles = write_grid(mesh, side, false);
  const std::size_t n = std::size_t(side * side);
  arap_studio_test::Studio_process server(work + "/overlay", {mesh});
  Studio_client client(server.address);
  client.send(json{{"type", "hello"}});
  client.wait_type("state");

  // The ROI: the columns 1 to 4; the controls, column 4 (lifted below). The region of solution is
  // the ROI and the vertices next to it (columns 0 and 5); columns 6 to 8 are outside it.
  std::vector<std::uint32_t> roi, controls;
  for(int j = 0; j < side; ++j)
    for(int i = 1; i <= 4; ++i)
    {
      roi.push_back(std::uint32_t(j * side + i));
      if(i == 4)
        controls.push_back(std::uint32_t(j * side + i));
    }
  std::vector<char> in_region(n, 0);
  for(const std::vector<std::uint32_t>& t : triangles)
    for(std::uint32_t v : t)
      if(std::find(roi.begin(), roi.end(), v) != roi.end())
        for(std::uint32_t u : t)
          in_region[u] = 1;
  ASSERT_EQ(std::count(in_region.begin(), in_region.end(), 1), 6 * side);
  client.send(json{{"type", "select"}, {"mode", "roi"}, {"vertices", roi}});
  client.send(json{{"type", "select"}, {"mode", "control"}, {"vertices", controls}, {"group", 0}});
  client.wait_settled();

  // Turned on, the errors of the shape as it is come at once: at rest, all 0.
  client.send(json{{"type", "overlay"}, {"rigidity", true}});
  const Frame at_rest = next_rigidity(client);
  ASSERT_EQ(at_rest.n, n);
  ASSERT_EQ(at_rest.reals.size(), n);
  // (the selection's update ran rounds at rest: round-off, no strain)
  EXPECT_LE(*std::max_element(at_rest.reals.begin(), at_rest.reals.end()), 1e-20);

  // A drag: column 4 up by 3 (the grid's side is 8). The state after the release names its edit;
  // the first settled status of that edit or a later one ends the wait. Each update's frame comes
  // before its status: the settled status's update is the last frame's.
  for(int k = 1; k <= 5; ++k)
  {
    std::vector<double> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0.6 * k, 1};
    client.send(json{{"type", "transform"}, {"group", 0}, {"matrix", m}, {"end", k == 5}});
  }
  std::optional<Frame> last;
  std::size_t frames = 0;
  const json settled = wait_after_release(client, 3.0, [&](const Received& r) {
    if(r.binary && r.frame->kind == frame_rigidity)
    {
      last = *r.frame;
      ++frames;
    }
  });
  ASSERT_TRUE(last);
  EXPECT_GE(frames, 1u);
  EXPECT_EQ(settled["update"], last->update);
  ASSERT_EQ(last->n, n);
  ASSERT_EQ(last->reals.size(), n);
  double largest = 0;
  for(std::size_t v = 0; v < n; ++v)
  {
    const double e = last->reals[v];
    EXPECT_TRUE(std::isfinite(e)) << "vertex " << v;
    EXPECT_GE(e, 0.0) << "vertex " << v;
    if(!in_region[v])
    {
      EXPECT_EQ(e, 0.0) << "vertex " << v << " is outside the region";
    }
    largest = std::max(largest, e);
  }
  // Bending the strip stretches and compresses its cells: a bent shape is not rigid.
  EXPECT_GT(largest, 1e-4);

  // Turned off, the next drag sends positions and no errors.
  client.send(json{{"type", "overlay"}, {"rigidity", false}});
  client.send(json{{"type", "transform"}, {"group", 0}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1}},
                   {"end", true}});
  bool rigidity_after_off = false;
  wait_after_release(client, 1.0, [&](const Received& r) {
    rigidity_after_off = rigidity_after_off || (r.binary && r.frame->kind == frame_rigidity);
  });
  EXPECT_FALSE(rigidity_after_off);

  // A bad overlay message is refused with its reason, and the server goes on.
  client.send_text(R"({"type":"overlay","rigidity":"on","id":77})");
  const json error = client.wait_type("error").json;
  EXPECT_EQ(error["id"], 77);
  EXPECT_EQ(error["request"], "overlay");
  EXPECT_EQ(error["message"], "'rigidity' must be true or false, not string");
  EXPECT_TRUE(server.alive());
}

TEST(Studio_display, a_quad_mesh_sends_its_face_sizes_whose_loops_are_the_quads_without_diagonals)
{
  const int side = 4;
  std::filesystem::create_directories(work);
  const std::string mesh = work + "/quads.off";
  const std::vector<std::vector<std::uint32_t>> quads = write_grid(mesh, side, true);
  arap_studio_test::Studio_process server(work + "/quads", {mesh});
  Studio_client client(server.address);
  client.send(json{{"type", "hello"}});
  const Frame triangles = *client.wait_for([](const Received& r) {
    return r.binary && r.frame->kind == frame_triangles;
  }).frame;
  // The face sizes frame follows the triangles frame at once.
  const Received next = client.receive();
  ASSERT_TRUE(next.binary);
  ASSERT_EQ(next.frame->kind, frame_face_sizes);
  const Frame& sizes = *next.frame;
  EXPECT_TRUE(client.mesh()["polygon_faces"].get<bool>());
  EXPECT_EQ(client.mesh()["faces"], quads.size());
  ASSERT_EQ(sizes.n, quads.size());
  ASSERT_EQ(triangles.n, 2 * quads.size());

  // The page's rule: a face of k corners is the next k - 2 triangles, the fan (c0, c_i, c_i+1); its
  // loop is c0, c1, ..., c_k-1.
  std::set<std::pair<std::uint32_t, std::uint32_t>> loops, diagonals;
  std::size_t t = 0;
  for(std::uint32_t k : sizes.integers)
  {
    ASSERT_GE(k, 3u);
    std::vector<std::uint32_t> loop{triangles.integers[3 * t], triangles.integers[3 * t + 1]};
    for(std::uint32_t i = 0; i + 2 < k; ++i, ++t)
    {
      loop.push_back(triangles.integers[3 * t + 2]);
      if(i + 3 < k)
        diagonals.insert(edge(triangles.integers[3 * t], triangles.integers[3 * t + 2]));
    }
    for(std::size_t i = 0; i < loop.size(); ++i)
      loops.insert(edge(loop[i], loop[(i + 1) % loop.size()]));
  }
  EXPECT_EQ(t, triangles.n);
  std::set<std::pair<std::uint32_t, std::uint32_t>> expected;
  for(const std::vector<std::uint32_t>& q : quads)
    for(std::size_t i = 0; i < 4; ++i)
      expected.insert(edge(q[i], q[(i + 1) % 4]));
  EXPECT_EQ(loops, expected);
  EXPECT_EQ(expected.size(), std::size_t(2 * side * (side - 1)));
  // Each quad's fan has one diagonal, which the loops leave out.
  EXPECT_EQ(diagonals.size(), quads.size());
  for(const auto& d : diagonals)
    EXPECT_EQ(loops.count(d), 0u) << d.first << "-" << d.second;

  // A triangle mesh sends no face sizes: the triangles are the faces.
  const std::string grid = work + "/triangles.off";
  write_grid(grid, side, false);
  arap_studio_test::Studio_process triangle_server(work + "/triangles", {grid});
  Studio_client triangle_client(triangle_server.address);
  triangle_client.send(json{{"type", "hello"}});
  bool sizes_sent = false;
  triangle_client.wait_for([&](const Received& r) {
    sizes_sent = sizes_sent || (r.binary && r.frame->kind == frame_face_sizes);
    return !r.binary && r.json["type"] == "state";
  });
  EXPECT_FALSE(sizes_sent);
  EXPECT_EQ(triangle_client.mesh()["faces"], 0);
}
