// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The server's refusals on the real executable: the token, Host and Origin, paths outside the static
// table, bad messages and a bad upload, which leave the session as it was.

#include "studio_process.h"

using namespace arap_studio;
using nlohmann::json;

namespace {

std::string work(const std::string& name)
{
  return std::string(ARAP_STUDIO_TEST_WORK) + "/" + name;
}

} // namespace

TEST(Studio_access, http_needs_the_token_the_host_and_a_path_of_the_table)
{
  arap_studio_test::Studio_process server(work("access"));
  const Studio_address& a = server.address;
  const std::string t = "token=" + a.token;
  auto get = [&](const std::string& target, std::map<std::string, std::string> headers = {}) {
    return http_get(a.host, a.port, target, headers);
  };
  const Http_reply page = get("/?" + t);
  EXPECT_EQ(page.status, 200);
  EXPECT_NE(page.body.find("arap_studio test page"), std::string::npos);
  EXPECT_EQ(page.headers.at("Set-Cookie"), "arap_token=" + a.token + "; Path=/; HttpOnly; SameSite=Strict");
  EXPECT_NE(page.headers.at("Content-Security-Policy").find("default-src 'self'"), std::string::npos);
  EXPECT_EQ(get("/static/app.js", {{"Cookie", "arap_token=" + a.token}}).status, 200);
  EXPECT_EQ(get("/").status, 403);
  EXPECT_EQ(get("/?token=" + std::string(32, '0')).status, 403);
  EXPECT_EQ(get("/static/app.js").status, 403);
  // DNS rebinding: a foreign name for this address.
  EXPECT_EQ(get("/?" + t, {{"Host", "attacker.example:" + std::to_string(a.port)}}).status, 403);
  EXPECT_EQ(get("/?" + t, {{"Origin", "http://attacker.example"}}).status, 403);
  for(const std::string path : {"/static/../access.cpp", "/static/%2e%2e/access.cpp", "/..%2f..%2fetc%2fpasswd",
                                "/static//etc/passwd", "/static/web/../index.html", "/etc/passwd", "/static/"})
    EXPECT_EQ(get(path + "?" + t).status, 404) << path;
  EXPECT_EQ(get("/static/index.html?" + t).status, 200);
  // The WebSocket: token and Origin.
  Studio_address no_token = a;
  no_token.token = "x";
  EXPECT_THROW(Studio_client{no_token}, Client_error);
  EXPECT_THROW(Studio_client(a, std::string("http://attacker.example")), Client_error);
  EXPECT_THROW(Studio_client(a, std::string("")), Client_error);
  Studio_client fine(a);
  fine.send(json{{"type", "hello"}});
  EXPECT_EQ(fine.wait_type("mesh").json["vertices"], 5261);
  EXPECT_TRUE(server.alive());
}

TEST(Studio_access, bad_messages_and_a_bad_upload_leave_the_session_as_it_was)
{
  arap_studio_test::Studio_process server(work("upload"));
  Studio_client c(server.address);
  c.send(json{{"type", "select"}, {"mode", "roi"}, {"vertices", {1}}});
  EXPECT_EQ(c.wait_type("error").json["message"], "send hello first");
  c.send(json{{"type", "hello"}});
  c.wait_type("state");
  std::vector<std::uint32_t> roi;
  for(std::uint32_t v = 0; v < 400; ++v)
    roi.push_back(v);
  c.send(json{{"type", "select"}, {"mode", "roi"}, {"vertices", roi}});
  c.send(json{{"type", "select"}, {"mode", "control"}, {"vertices", {10, 11}}, {"group", 0}});
  c.send(json{{"type", "transform"}, {"group", 0}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0.02, 1}}, {"end", true}});
  c.wait_settled();
  const std::vector<double> before = c.positions();
  const std::vector<std::string> bad = {
    "not json", "{\"type\":\"select\",\"mode\":\"roi\",\"vertices\":[99999]}",
    "{\"type\":\"select\",\"mode\":\"control\",\"vertices\":[1],\"group\":7}",
    "{\"type\":\"transform\",\"group\":0,\"matrix\":[1e308,0,0,0,0,1,0,0,0,0,1,0,1e308,0,0,1]}",
    "{\"type\":\"delete_group\",\"group\":3}", "{\"type\":\"redo\"}", "{\"type\":\"settings\",\"energy\":\"none\"}",
    "{\"type\":\"load_selection\",\"sel\":\"0 1 2\"}", "{\"type\":\"load_transform\",\"def\":\"1 2 3\"}",
    "{\"type\":\"save\",\"what\":\"mesh\",\"format\":\"vtk\"}"};
  for(const std::string& text : bad)
  {
    c.send_text(text);
    const json e = c.wait_type("error").json;
    EXPECT_FALSE(e["message"].get<std::string>().empty()) << text;
  }
  // An upload that is no mesh, then one of a format the tool does not read.
  c.send(json{{"type", "load_mesh"}, {"name", "broken.off"}, {"data", encode_base64("OFF\n3 1 0\n0 0 0\n1 0 0\n")}, {"id", 4}});
  const json e = c.wait_type("error").json;
  EXPECT_EQ(e["id"], 4);
  EXPECT_NE(e["message"].get<std::string>().find("broken.off"), std::string::npos) << e.dump();
  c.send(json{{"type", "load_mesh"}, {"name", "x.exe"}, {"data", encode_base64("MZ")}});
  EXPECT_NE(c.wait_type("error").json["message"].get<std::string>().find("unsupported format"), std::string::npos);
  EXPECT_EQ(c.positions(), before);
  c.send(json{{"type", "undo"}});
  const json state = c.wait_type("state").json;
  // The undo takes the handle move back, the selection stands.
  EXPECT_EQ(state["roi"], 400);
  EXPECT_EQ(state["controls"], 2);
  EXPECT_EQ(state["groups"][0]["matrix"][14], 0.0);
  // A good upload replaces the session.
  c.send(json{{"type", "load_mesh"}, {"name", "tet.off"},
              {"data", encode_base64("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")}});
  EXPECT_EQ(c.wait_type("mesh").json["vertices"], 4);
  EXPECT_TRUE(server.alive());
  EXPECT_TRUE(std::filesystem::is_empty(work("upload"))); // nothing saved, no upload left there
}
