// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_STUDIO_CLIENT_H
#define ARAP_STUDIO_CLIENT_H

// A headless page (doc/studio.md, The headless client): a WebSocket client of arap_studio that sends
// JSON and receives the replies and frames, keeping the positions as a page would. Blocking, with
// timeouts; Boost.Beast, no CGAL. arap_studio_client and the tests use it.

#include "protocol.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace arap_studio {

struct Client_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

// The parts of the printed address http://HOST:PORT/?token=T.
struct Studio_address
{
  std::string host;
  unsigned short port = 0;
  std::string token;
};
Studio_address parse_address(const std::string& url);

struct Received
{
  bool binary = false;
  std::string data;
  nlohmann::json json;        // text frames
  std::optional<Frame> frame; // binary frames
};

class Studio_client
{
public:
  // Connects to /ws with the token, Host and Origin of `address` (`origin` replaces the Origin).
  // \throws Client_error (refused: the message has the HTTP status).
  explicit Studio_client(const Studio_address& address, const std::optional<std::string>& origin = std::nullopt);
  ~Studio_client();

  void send(const nlohmann::json& message);
  void send_text(const std::string& text);
  // The next message; \throws Client_error after `timeout`.
  Received receive(std::chrono::milliseconds timeout = std::chrono::seconds(30));
  // Messages until one satisfies `done` (returned). \throws Client_error after `timeout`.
  Received wait_for(const std::function<bool(const Received&)>& done,
                    std::chrono::milliseconds timeout = std::chrono::seconds(60));
  Received wait_type(const std::string& type, std::chrono::milliseconds timeout = std::chrono::seconds(60));
  // Until a status that is converged, stopped or failed (returned).
  nlohmann::json wait_settled(std::chrono::milliseconds timeout = std::chrono::seconds(120));
  // get_positions in f64: every vertex, exactly as the server has it.
  std::vector<double> positions(std::chrono::milliseconds timeout = std::chrono::seconds(60));

  // What the page would show: the positions from the frames so far (f32 precision), the mesh
  // message, the triangles, the selection codes.
  const std::vector<double>& view() const { return m_view; }
  const nlohmann::json& mesh() const { return m_mesh; }
  const std::vector<std::uint32_t>& codes() const { return m_codes; }
  // Every status received, with the time it arrived.
  struct Timed_status
  {
    std::chrono::steady_clock::time_point at;
    nlohmann::json status;
  };
  std::vector<Timed_status>& statuses() { return m_statuses; }

private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
  std::vector<double> m_view;
  std::vector<std::uint32_t> m_codes;
  nlohmann::json m_mesh;
  std::vector<Timed_status> m_statuses;
  std::int64_t m_next_id = 1000000;
};

// One HTTP GET (the tests of the access rules): status, headers, body.
struct Http_reply
{
  int status = 0;
  std::map<std::string, std::string> headers;
  std::string body;
};
Http_reply http_get(const std::string& host, unsigned short port, const std::string& target,
                    const std::map<std::string, std::string>& headers);

} // namespace arap_studio

#endif // ARAP_STUDIO_CLIENT_H
