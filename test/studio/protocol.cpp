// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The protocol of doc/studio.md without a server: decoding and its refusals, the binary frames both
// ways, base64, the session's groups and undo, the access rules.

#include "access.h"
#include "protocol.h"
#include "session.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace arap_studio;

namespace {

std::string refusal(const std::string& text, std::size_t n = 10)
{
  try
  {
    decode_request(text, n);
  }
  catch(const Protocol_error& e)
  {
    return e.message;
  }
  return "accepted";
}

} // namespace

TEST(Studio_protocol, decodes_every_field_it_documents)
{
  const Request s = decode_request(R"({"type":"select","mode":"control","vertices":[0,3,9],"group":1,"stroke":7,"id":5})", 10);
  EXPECT_EQ(s.type, Request_type::select);
  EXPECT_EQ(s.mode, "control");
  EXPECT_EQ(s.vertices, (std::vector<std::uint32_t>{0, 3, 9}));
  EXPECT_EQ(*s.group, 1);
  EXPECT_EQ(*s.stroke, 7);
  EXPECT_EQ(*s.id, 5);
  const Request t = decode_request(
    R"({"type":"transform","group":0,"matrix":[1,0,0,0,0,1,0,0,0,0,1,0,0.5,-2,3,1],"end":true})", 10);
  EXPECT_EQ(t.matrix[12], 0.5);
  EXPECT_EQ(t.matrix[13], -2);
  EXPECT_TRUE(t.end);
  EXPECT_EQ(transform_point(t.matrix, {1, 1, 1}), (Vec3{1.5, -1, 4}));
  const Request g = decode_request(R"({"type":"settings","energy":"sr-arap","alpha":0.5,"iterations":20})", 10);
  EXPECT_EQ(*g.settings.energy, "sr-arap");
  EXPECT_EQ(*g.settings.alpha, 0.5);
  EXPECT_EQ(*g.settings.iterations, 20u);
  EXPECT_FALSE(g.settings.weights);
  const Request m = decode_request(R"({"type":"load_mesh","name":"a.off","data":"T0ZGCg=="})", 10);
  EXPECT_EQ(m.data, "OFF\n");
}

TEST(Studio_protocol, refuses_what_it_must_with_a_message)
{
  EXPECT_EQ(refusal("{"), "the message is not valid JSON");
  EXPECT_EQ(refusal("[1]"), "the message must be a JSON object, not array");
  EXPECT_EQ(refusal(R"({"id":1})"), "missing field 'type'");
  EXPECT_EQ(refusal(R"({"type":"explode"})"), "unknown message type \"explode\"");
  EXPECT_EQ(refusal(R"({"type":5})"), "'type' must be a string, not number");
  EXPECT_EQ(refusal(R"({"type":"select","mode":"roi","vertices":[1.5]})"), "'vertices[]' must be an integer");
  EXPECT_EQ(refusal(R"({"type":"select","mode":"roi","vertices":[-1]})"),
            "'vertices[]' is -1; it must be an integer in [0, 4294967295]");
  EXPECT_EQ(refusal(R"({"type":"select","mode":"roi","vertices":"all"})"),
            "'vertices' must be an array of vertex ids, not string");
  EXPECT_EQ(refusal(R"({"type":"select","mode":"paint","vertices":[]})"),
            "'mode' is \"paint\"; it must be one of roi, control, erase");
  EXPECT_EQ(refusal(R"({"type":"select","mode":"roi","vertices":[1,2,3]})", 2),
            "'vertices' has 3 ids; the mesh has 2 vertices");
  EXPECT_EQ(refusal(R"({"type":"transform","group":0,"matrix":[1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,2]})"),
            "'matrix' is not affine: its last row must be (0, 0, 0, 1)");
  EXPECT_EQ(refusal(R"({"type":"transform","group":0,"matrix":[1,0,0]})"),
            "'matrix' must be an array of 16 numbers (column-major, as three.js Matrix4.elements)");
  // JSON has no NaN; a number too large for a double is what a page can send for infinity.
  EXPECT_NE(refusal(R"({"type":"transform","group":0,"matrix":[1e999,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1]})"), "accepted");
  EXPECT_EQ(refusal(R"({"type":"settings","alpha":-1})"), "'alpha' is -1.0; it must be in [0.0, 1000000.0]");
  EXPECT_EQ(refusal(R"({"type":"settings","iterations":0})"), "'iterations' is 0; it must be an integer in [1, 1000000]");
  EXPECT_EQ(refusal(R"({"type":"load_mesh","name":"a.off","data":"T0ZG*g=="})"), "'data' is not base64");
  EXPECT_EQ(refusal(R"({"type":"hello","id":-3})"), "'id' is -3; it must be an integer in [0, 9007199254740991]");
  EXPECT_EQ(refusal(std::string(100, '[') + std::string(100, ']')), "the message nests deeper than 8 levels");
  try
  {
    decode_request(R"({"type":"delete_group","id":12})", 10);
    FAIL();
  }
  catch(const Protocol_error& e)
  {
    EXPECT_EQ(e.request, "delete_group");
    EXPECT_EQ(*e.id, 12);
    EXPECT_EQ(encode_error(e), R"({"id":12,"message":"missing field 'group'","request":"delete_group","type":"error"})");
  }
}

TEST(Studio_protocol, overlay_takes_a_boolean_rigidity_and_nothing_else)
{
  EXPECT_TRUE(decode_request(R"({"type":"overlay","rigidity":true})", 10).rigidity);
  const Request off = decode_request(R"({"type":"overlay","rigidity":false,"id":4})", 10);
  EXPECT_EQ(off.type, Request_type::overlay);
  EXPECT_FALSE(off.rigidity);
  EXPECT_EQ(*off.id, 4);
  EXPECT_EQ(refusal(R"({"type":"overlay"})"), "missing field 'rigidity' (true or false)");
  EXPECT_EQ(refusal(R"({"type":"overlay","rigidity":1})"), "'rigidity' must be true or false, not number");
  EXPECT_EQ(refusal(R"({"type":"overlay","rigidity":"true"})"), "'rigidity' must be true or false, not string");
  EXPECT_EQ(refusal(R"({"type":"overlay","rigidity":null})"), "'rigidity' must be true or false, not null");
  EXPECT_EQ(refusal(R"({"type":"overlay","rigidity":[true]})"), "'rigidity' must be true or false, not array");
  try
  {
    decode_request(R"({"type":"overlay","rigidity":0,"id":9})", 10);
    FAIL();
  }
  catch(const Protocol_error& e)
  {
    EXPECT_EQ(e.request, "overlay");
    EXPECT_EQ(*e.id, 9);
  }
}

TEST(Studio_protocol, base64_round_trips_and_is_strict)
{
  for(const std::string& s : {std::string(), std::string("a"), std::string("ab"), std::string("abc"), std::string("\0\xff\x80", 3)})
    EXPECT_EQ(*decode_base64(encode_base64(s)), s);
  EXPECT_FALSE(decode_base64("abc"));
  EXPECT_FALSE(decode_base64("ab=c"));
  EXPECT_FALSE(decode_base64("a==="));
  EXPECT_FALSE(decode_base64("YW Jj"));
}

TEST(Studio_protocol, frames_round_trip_with_the_documented_layout)
{
  const std::vector<double> xyz{0, 1, 2, 3, 4, 5, 6, 7, 8.25, 9, 10, 11};
  const std::vector<arap_studio::Run> runs = runs_where(4, [](std::size_t v) { return v != 1; });
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].first, 0u);
  EXPECT_EQ(runs[1].count, 2u);
  const std::string f64 = encode_positions(frame_positions_f64, 7, xyz, runs);
  EXPECT_EQ(f64.size(), 16u + 8 + 24 + 8 + 48);
  EXPECT_EQ(f64[0], 2); // kind, little-endian
  EXPECT_EQ(f64[4], 7); // update
  EXPECT_EQ(f64[8], 4); // n
  EXPECT_EQ(f64[12], 2); // runs
  const Frame d = decode_frame(f64);
  EXPECT_EQ(d.reals, (std::vector<double>{0, 1, 2, 6, 7, 8.25, 9, 10, 11}));
  const Frame f = decode_frame(encode_positions(frame_positions_f32, 1, xyz, {arap_studio::Run{1, 1}}));
  EXPECT_EQ(f.reals, (std::vector<double>{3, 4, 5}));
  const Frame c = decode_frame(encode_selection({0, 1, 2, 3}, {arap_studio::Run{2, 2}}));
  EXPECT_EQ(c.integers, (std::vector<std::uint32_t>{2, 3}));
  const Frame t = decode_frame(encode_triangles({0, 1, 2, 2, 1, 3}));
  EXPECT_EQ(t.n, 2u);
  EXPECT_EQ(t.integers.size(), 6u);
  // Rigidity errors: kind 6, one f32 per vertex in one run; face sizes: kind 7, one u32 per face.
  const std::string r = encode_rigidity(12, {0.0, 0.25, 1e-9});
  EXPECT_EQ(r.size(), 16u + 8 + 3 * 4);
  EXPECT_EQ(r[0], 6);
  EXPECT_EQ(r[4], 12);
  const Frame rd = decode_frame(r);
  EXPECT_EQ(rd.n, 3u);
  ASSERT_EQ(rd.reals.size(), 3u);
  EXPECT_EQ(rd.reals[1], 0.25);
  EXPECT_EQ(rd.reals[2], double(float(1e-9)));
  const Frame s = decode_frame(encode_face_sizes({4, 3, 5}));
  EXPECT_EQ(s.kind, 7u);
  EXPECT_EQ(s.n, 3u);
  EXPECT_EQ(s.integers, (std::vector<std::uint32_t>{4, 3, 5}));
  EXPECT_THROW(decode_frame(r.substr(0, r.size() - 2)), Protocol_error);
  EXPECT_THROW(decode_frame(f64.substr(0, f64.size() - 1)), Protocol_error);
  EXPECT_THROW(decode_frame(f64 + "x"), Protocol_error);
}

TEST(Studio_session, groups_bake_undo_and_rest_transforms)
{
  // Four vertices on the x axis.
  Session s;
  s.start({0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0}, {});
  EXPECT_TRUE(s.select("roi", {0, 1, 2, 3}, 0, std::nullopt));
  EXPECT_TRUE(s.select("control", {3}, 0, 1));
  EXPECT_EQ(s.groups(), 1u);
  std::array<double, 16> m = identity_matrix();
  m[13] = 2; // up by 2
  s.transform(0, m, false, 3, {1.5, 0, 0});
  s.transform(0, m, true, 3, {1.5, 0, 0}); // the same drag: one undo step
  EXPECT_EQ(s.undo_steps(), 3u);
  EXPECT_EQ(s.targets(), (std::vector<Vec3>{{3, 2, 0}}));
  const auto rest_to_target = s.rest_transform(0, 1e-12);
  ASSERT_TRUE(rest_to_target);
  EXPECT_NEAR(transform_point(*rest_to_target, {3, 0, 0})[1], 2, 1e-12);
  // A new member bakes the group: nothing moves, the matrix is the identity, and vertex 2 starts where
  // the deformation has it.
  s.set_current({0, 0, 0, 1, 0.5, 0, 2, 1, 0, 3, 2, 0});
  EXPECT_TRUE(s.select("control", {2}, 0, 2));
  EXPECT_EQ(s.matrix(0), identity_matrix());
  EXPECT_EQ(s.targets(), (std::vector<Vec3>{{2, 1, 0}, {3, 2, 0}}));
  // (2, 1) and (3, 2) from rest (2, 0) and (3, 0): a shear maps them, and the fit finds one.
  EXPECT_TRUE(s.rest_transform(0, 1e-12));
  EXPECT_TRUE(s.undo());
  EXPECT_EQ(s.targets(), (std::vector<Vec3>{{3, 2, 0}}));
  EXPECT_TRUE(s.redo());
  EXPECT_EQ(s.targets().size(), 2u);
  EXPECT_THROW(s.select("roi", {4}, 0, std::nullopt), Protocol_error);
  EXPECT_THROW(s.select("control", {1}, 3, std::nullopt), Protocol_error);
  std::array<double, 16> far = identity_matrix();
  far[12] = 1e6;
  EXPECT_THROW(s.transform(0, far, true, 3, {1.5, 0, 0}), Protocol_error);
  EXPECT_TRUE(s.delete_group(0));
  EXPECT_EQ(s.control_count(), 0u);
  EXPECT_EQ(s.roi_count(), 4u);
}

TEST(Studio_access, token_host_and_origin_rules)
{
  const Access_rules r = access_rules("0123456789abcdef0123456789abcdef", "127.0.0.1", 8137);
  EXPECT_EQ(random_token().size(), 32u);
  EXPECT_NE(random_token(), random_token());
  EXPECT_TRUE(host_allowed(r, "127.0.0.1:8137"));
  EXPECT_TRUE(host_allowed(r, "localhost:8137"));
  EXPECT_FALSE(host_allowed(r, "evil.example:8137"));
  EXPECT_FALSE(host_allowed(r, "127.0.0.1:8138"));
  EXPECT_FALSE(host_allowed(r, ""));
  EXPECT_TRUE(origin_allowed(r, "http://localhost:8137", true));
  EXPECT_FALSE(origin_allowed(r, "", true));
  EXPECT_TRUE(origin_allowed(r, "", false));
  EXPECT_FALSE(origin_allowed(r, "http://evil.example", false));
  EXPECT_FALSE(origin_allowed(r, "https://localhost:8137", true));
  EXPECT_TRUE(token_allowed(r, "/?token=0123456789abcdef0123456789abcdef", ""));
  EXPECT_FALSE(token_allowed(r, "/?token=0123456789abcdef0123456789abcdee", ""));
  EXPECT_FALSE(token_allowed(r, "/?xtoken=0123456789abcdef0123456789abcdef", ""));
  EXPECT_TRUE(token_allowed(r, "/static/app.js", "a=b; arap_token=0123456789abcdef0123456789abcdef"));
  EXPECT_FALSE(token_allowed(r, "/static/app.js", "arap_token=0123"));
  EXPECT_EQ(target_path("/static/a.js?token=x"), "/static/a.js");
}
