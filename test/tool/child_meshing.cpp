// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The tool's child-process meshing (examples/arap_deform/child_meshing.h): what the child makes comes
// back bit for bit, the exception it meets comes back as it was, a crash is exit 4, and a short or
// damaged message is refused, never read as a mesh.

#include "child_meshing.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

using namespace arap_tool;

namespace {

// A wrap-path result with awkward doubles (negative zero, a subnormal, the largest finite) and every
// field set, so that a field forgotten by the format shows.
Meshing_result sample()
{
  Meshing_result m;
  m.through_wrap = true;
  m.volume.add_vertex(Point(0.1, -0.0, 1e-310));
  m.volume.add_vertex(Point(std::numeric_limits<double>::max(), 2, 3));
  m.volume.add_vertex(Point(1.0 / 3, 4, 5));
  m.volume.add_vertex(Point(6, 7, -8.5));
  m.volume.add_vertex(Point(9, 10, 11));
  m.volume.add_cell(0, 1, 2, 3);
  m.volume.add_cell(1, 2, 3, 4);
  m.meshing.mesher = "cgal";
  m.meshing.switches = "pYq2Q";
  m.meshing.surface_vertices = 0;
  m.meshing.vertices = 5;
  m.meshing.cells = 2;
  m.meshing.seconds = 0.125;
  m.vertex_of = {4, std::size_t(-1), 0};
  m.wrap.alpha = 0.7;
  m.wrap.offset = 0.7 / 30;
  m.wrap.wrap_vertices = 3;
  m.wrap.wrap_faces = 2;
  m.wrap.wrap_seconds = 1.5;
  m.wrap.meshing = m.meshing;
  ARAP::Wrap_embedding e;
  e.input_vertex = 1;
  e.tet = {0, 1, 2, 3};
  e.weights = {0.1, 0.2, 0.3, 0.4};
  m.wrap.embedded.push_back(e);
  m.wrap.flat_cells = 1;
  m.wrap.isolated = {2};
  m.peak_memory_mb = 42.5;
  return m;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same(const Meshing_result& a, const Meshing_result& b)
{
  ASSERT_EQ(a.volume.number_of_vertices(), b.volume.number_of_vertices());
  for(std::size_t i = 0; i < a.volume.number_of_vertices(); ++i)
    for(int k = 0; k < 3; ++k)
      EXPECT_TRUE(same_bits(a.volume.point(i)[k], b.volume.point(i)[k])) << "vertex " << i << " coordinate " << k;
  EXPECT_EQ(a.volume.cells(), b.volume.cells());
  EXPECT_EQ(a.meshing.mesher, b.meshing.mesher);
  EXPECT_EQ(a.meshing.switches, b.meshing.switches);
  EXPECT_EQ(a.meshing.vertices, b.meshing.vertices);
  EXPECT_EQ(a.meshing.cells, b.meshing.cells);
  EXPECT_TRUE(same_bits(a.meshing.seconds, b.meshing.seconds));
  EXPECT_EQ(a.vertex_of, b.vertex_of);
  EXPECT_TRUE(same_bits(a.wrap.alpha, b.wrap.alpha));
  EXPECT_TRUE(same_bits(a.wrap.offset, b.wrap.offset));
  EXPECT_EQ(a.wrap.wrap_vertices, b.wrap.wrap_vertices);
  EXPECT_EQ(a.wrap.wrap_faces, b.wrap.wrap_faces);
  EXPECT_TRUE(same_bits(a.wrap.wrap_seconds, b.wrap.wrap_seconds));
  EXPECT_EQ(a.wrap.meshing.switches, b.wrap.meshing.switches);
  ASSERT_EQ(a.wrap.embedded.size(), b.wrap.embedded.size());
  EXPECT_EQ(a.wrap.embedded[0].input_vertex, b.wrap.embedded[0].input_vertex);
  EXPECT_EQ(a.wrap.embedded[0].tet, b.wrap.embedded[0].tet);
  EXPECT_EQ(a.wrap.embedded[0].weights, b.wrap.embedded[0].weights);
  EXPECT_EQ(a.wrap.flat_cells, b.wrap.flat_cells);
  EXPECT_EQ(a.wrap.isolated, b.wrap.isolated);
  EXPECT_TRUE(same_bits(a.peak_memory_mb, b.peak_memory_mb));
}

const char* const context = "m.off: ";

} // namespace

TEST(Child_meshing, the_result_comes_back_bitwise)
{
  const Meshing_result made = sample();
  // The child's own peak memory replaces the sample's: compare the rest.
  Meshing_result back = mesh_in_child(context, "the test meshing", "", true, true, [&](Meshing_result& m) {
    m = sample();
  });
  EXPECT_GT(back.peak_memory_mb, 0);
  back.peak_memory_mb = made.peak_memory_mb;
  expect_same(made, back);
  expect_same(made, decode_meshing_result(encode_meshing_result(made), true));
}

TEST(Child_meshing, the_exception_comes_back_as_it_was)
{
  typedef ARAP::Tetrahedralization_error Error;
  try
  {
    mesh_in_child(context, "TetGen", "", true, false,
                  [](Meshing_result&) { throw Error(Error::tetgen_failed, "tetrahedralize: TetGen gave up", 3); });
    ADD_FAILURE() << "no exception";
  }
  catch(const Error& e)
  {
    EXPECT_EQ(e.reason(), Error::tetgen_failed);
    EXPECT_EQ(e.tetgen_code(), 3);
    EXPECT_STREQ(e.what(), "tetrahedralize: TetGen gave up");
  }
  EXPECT_THROW(mesh_in_child(context, "the wrap", "", true, true,
                             [](Meshing_result&) { throw std::invalid_argument("bad alpha"); }),
               std::invalid_argument);
}

TEST(Child_meshing, a_crash_is_exit_4)
{
  try
  {
    mesh_in_child(context, "TetGen", "try a surface energy", true, false, [](Meshing_result&) { std::raise(SIGKILL); });
    ADD_FAILURE() << "no error";
  }
  catch(const Tool_error& e)
  {
    EXPECT_EQ(e.code, exit_deform);
    EXPECT_NE(e.message.find("m.off: TetGen crashed on this surface (signal 9"), std::string::npos) << e.message;
    EXPECT_NE(e.message.find("nothing was written; try a surface energy"), std::string::npos) << e.message;
  }
}

TEST(Child_meshing, a_short_or_damaged_message_is_refused)
{
  const std::string whole = encode_meshing_result(sample());
  for(std::size_t n = 0; n < whole.size(); ++n)
    EXPECT_THROW(decode_meshing_result(whole.substr(0, n), true), Malformed_result) << n << " of " << whole.size();
  EXPECT_THROW(decode_meshing_result(whole + '\0', true), Malformed_result);
  EXPECT_THROW(decode_meshing_result(whole, false), Malformed_result) << "the other path";
  std::string other_version = whole;
  other_version[8] = char(other_version[8] + 1);
  EXPECT_THROW(decode_meshing_result(other_version, true), Malformed_result);
  // A short message whose header announces its own length: the counts inside are checked too.
  std::string inner = whole.substr(0, whole.size() - 8);
  const std::uint64_t length = inner.size() - 20;
  std::memcpy(&inner[12], &length, sizeof length);
  try
  {
    decode_meshing_result(inner, true);
    ADD_FAILURE() << "read a message cut inside";
  }
  catch(const Malformed_result& m)
  {
    EXPECT_NE(m.why.find("it ends inside the peak memory"), std::string::npos) << m.why;
  }
}
