// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "client.h"

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

namespace arap_studio {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using nlohmann::json;

Studio_address parse_address(const std::string& url)
{
  const std::string prefix = "http://";
  if(url.compare(0, prefix.size(), prefix) != 0)
    throw Client_error("the address " + url + " does not start with http://");
  const std::size_t slash = url.find('/', prefix.size());
  const std::string authority = url.substr(prefix.size(), slash - prefix.size());
  const std::size_t colon = authority.rfind(':');
  if(colon == std::string::npos)
    throw Client_error("the address " + url + " has no port");
  Studio_address a;
  a.host = authority.substr(0, colon);
  a.port = static_cast<unsigned short>(std::stoul(authority.substr(colon + 1)));
  const std::size_t t = url.find("token=");
  if(t == std::string::npos)
    throw Client_error("the address " + url + " has no token");
  a.token = url.substr(t + 6, url.find('&', t) - (t + 6));
  return a;
}

struct Studio_client::Impl
{
  net::io_context io;
  websocket::stream<beast::tcp_stream> ws{io};
  beast::flat_buffer buffer;
  bool reading = false, done = false;
  beast::error_code result;
};

Studio_client::Studio_client(const Studio_address& a, const std::optional<std::string>& origin)
  : m_impl(std::make_unique<Impl>())
{
  const std::string authority = a.host + ":" + std::to_string(a.port);
  try
  {
    tcp::resolver resolver(m_impl->io);
    const std::string host = a.host == "[::1]" ? "::1" : a.host;
    beast::get_lowest_layer(m_impl->ws).connect(resolver.resolve(host, std::to_string(a.port)));
    // A drag's moves are small messages every few milliseconds: none may wait for the last one's
    // acknowledgement (Nagle), as a page's do not.
    beast::get_lowest_layer(m_impl->ws).socket().set_option(net::ip::tcp::no_delay(true));
    m_impl->ws.set_option(websocket::stream_base::decorator([&](websocket::request_type& req) {
      req.set(http::field::origin, origin.value_or("http://" + authority));
    }));
    m_impl->ws.read_message_max(max_message_bytes);
    websocket::response_type res;
    m_impl->ws.handshake(res, authority, "/ws?token=" + a.token);
  }
  catch(const beast::system_error& e)
  {
    throw Client_error("cannot open the WebSocket of " + authority + ": " + e.code().message());
  }
}

Studio_client::~Studio_client()
{
  beast::error_code ec;
  m_impl->ws.next_layer().socket().close(ec);
}

void Studio_client::send_text(const std::string& text)
{
  m_impl->ws.text(true);
  m_impl->ws.write(net::buffer(text));
}

void Studio_client::send(const json& message)
{
  send_text(message.dump());
}

Received Studio_client::receive(std::chrono::milliseconds timeout)
{
  // A read that outlives its timeout stays pending: the next receive() waits on for it, so that a
  // timeout loses no message and keeps the connection.
  Impl& m = *m_impl;
  if(!m.reading)
  {
    m.reading = true;
    m.done = false;
    m.ws.async_read(m.buffer, [&m](beast::error_code ec, std::size_t) {
      m.result = ec;
      m.done = true;
    });
  }
  const auto end = std::chrono::steady_clock::now() + timeout;
  while(!m.done && std::chrono::steady_clock::now() < end)
  {
    m.io.restart();
    m.io.run_until(end);
  }
  if(!m.done)
    throw Client_error("no message from the studio within " + std::to_string(timeout.count()) + " ms");
  m.reading = false;
  const beast::error_code result = m.result;
  if(result)
    throw Client_error("the studio's WebSocket failed: " + result.message());
  Received r;
  r.binary = m_impl->ws.got_binary();
  r.data = beast::buffers_to_string(m_impl->buffer.data());
  m_impl->buffer.consume(m_impl->buffer.size());
  if(r.binary)
  {
    r.frame = decode_frame(r.data);
    const Frame& f = *r.frame;
    if(f.kind == frame_positions_f32 || f.kind == frame_positions_f64)
    {
      m_view.resize(3 * std::size_t(f.n), 0);
      std::size_t at = 0;
      for(const Run& run : f.runs)
        for(std::size_t k = 0; k < 3 * std::size_t(run.count); ++k)
          m_view[3 * std::size_t(run.first) + k] = f.reals[at++];
    }
    else if(f.kind == frame_selection)
    {
      m_codes.resize(f.n, 0);
      std::size_t at = 0;
      for(const Run& run : f.runs)
        for(std::size_t k = 0; k < run.count; ++k)
          m_codes[run.first + k] = f.integers[at++];
    }
  }
  else
  {
    r.json = json::parse(r.data);
    const std::string type = r.json.value("type", "");
    if(type == "mesh")
      m_mesh = r.json;
    else if(type == "status")
      m_statuses.push_back({std::chrono::steady_clock::now(), r.json});
  }
  return r;
}

Received Studio_client::wait_for(const std::function<bool(const Received&)>& done, std::chrono::milliseconds timeout)
{
  const auto end = std::chrono::steady_clock::now() + timeout;
  while(true)
  {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
    if(left.count() <= 0)
      throw Client_error("the studio did not answer as expected within " + std::to_string(timeout.count()) + " ms");
    Received r = receive(left);
    if(done(r))
      return r;
  }
}

Received Studio_client::wait_type(const std::string& type, std::chrono::milliseconds timeout)
{
  return wait_for([&](const Received& r) { return !r.binary && r.json.value("type", "") == type; }, timeout);
}

json Studio_client::wait_settled(std::chrono::milliseconds timeout)
{
  return wait_for(
           [](const Received& r) {
             if(r.binary || r.json.value("type", "") != "status")
               return false;
             const std::string phase = r.json.value("phase", "");
             return phase == "converged" || phase == "failed" || (phase == "stopped" && r.json.value("total_rounds", 0) > 0);
           },
           timeout)
    .json;
}

std::vector<double> Studio_client::positions(std::chrono::milliseconds timeout)
{
  const std::int64_t id = m_next_id++;
  send(json{{"type", "get_positions"}, {"precision", "f64"}, {"id", id}});
  wait_for([&](const Received& r) { return !r.binary && r.json.value("type", "") == "positions" && r.json["id"] == id; },
           timeout);
  const Received frame = receive(timeout);
  if(!frame.binary || !frame.frame || frame.frame->kind != frame_positions_f64 || frame.frame->runs.size() != 1)
    throw Client_error("the positions message was not followed by its f64 frame");
  return frame.frame->reals;
}

Http_reply http_get(const std::string& host, unsigned short port, const std::string& target,
                    const std::map<std::string, std::string>& headers)
{
  net::io_context io;
  beast::tcp_stream stream(io);
  tcp::resolver resolver(io);
  stream.connect(resolver.resolve(host == "[::1]" ? "::1" : host, std::to_string(port)));
  http::request<http::empty_body> req(http::verb::get, target, 11);
  bool host_given = false;
  for(const auto& [name, value] : headers)
  {
    req.set(name, value);
    host_given = host_given || beast::iequals(name, "host");
  }
  if(!host_given)
    req.set(http::field::host, host + ":" + std::to_string(port));
  http::write(stream, req);
  beast::flat_buffer buffer;
  http::response<http::string_body> res;
  http::read(stream, buffer, res);
  Http_reply reply;
  reply.status = int(res.result_int());
  for(const auto& field : res)
    reply.headers[std::string(field.name_string())] = std::string(field.value());
  reply.body = res.body();
  beast::error_code ec;
  stream.socket().shutdown(tcp::socket::shutdown_both, ec);
  return reply;
}

} // namespace arap_studio
