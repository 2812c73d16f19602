// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// Boost.Beast's asynchronous HTTP and WebSocket, as its examples (advanced_server) structure them:
// a listener, an HTTP session per connection, a WebSocket session per upgraded one. All handlers
// run on the one thread that runs the io_context, as does the Studio; nothing here waits.

#include "server.h"

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <iostream>
#include <set>

namespace arap_studio {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {

constexpr std::size_t max_pages = 4;

const char* const content_security_policy =
  "default-src 'self'; script-src 'self' 'unsafe-inline'; style-src 'self' 'unsafe-inline'; img-src 'self' data: "
  "blob:; connect-src 'self'; object-src 'none'; base-uri 'none'; frame-ancestors 'none'";

template <class Body>
void common_headers(http::response<Body>& res)
{
  res.set(http::field::server, "arap_studio");
  res.set(http::field::cache_control, "no-store");
  res.set("X-Content-Type-Options", "nosniff");
  res.set("Referrer-Policy", "no-referrer");
  res.set("X-Frame-Options", "DENY");
  res.set("Content-Security-Policy", content_security_policy);
}

} // namespace

struct Server::Impl : std::enable_shared_from_this<Server::Impl>
{
  Impl(net::io_context& io, Studio& s, const Static_files& f) : io(io), acceptor(io), studio(s), files(f) {}

  net::io_context& io;
  tcp::acceptor acceptor;
  Studio& studio;
  const Static_files& files;
  Access_rules rules;
  std::size_t pages = 0;

  void accept();
};

namespace {

class Ws_session : public std::enable_shared_from_this<Ws_session>
{
public:
  Ws_session(tcp::socket&& socket, std::shared_ptr<Server::Impl> server)
    : m_ws(std::move(socket)), m_server(std::move(server)), m_page(std::make_shared<Page>())
  {
  }

  void start(http::request<http::string_body> req)
  {
    m_ws.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    m_ws.read_message_max(max_message_bytes);
    m_ws.set_option(websocket::stream_base::decorator(
      [](websocket::response_type& res) { res.set(http::field::server, "arap_studio"); }));
    m_ws.async_accept(req, beast::bind_front_handler(&Ws_session::on_accept, shared_from_this()));
  }

private:
  void on_accept(beast::error_code ec)
  {
    if(ec)
      return close();
    ++m_server->pages;
    m_counted = true;
    std::weak_ptr<Ws_session> self = shared_from_this();
    m_page->wake = [self] {
      if(auto s = self.lock())
        s->write_next();
    };
    m_server->studio.add_page(m_page);
    read();
  }

  void read()
  {
    m_ws.async_read(m_buffer, beast::bind_front_handler(&Ws_session::on_read, shared_from_this()));
  }

  void on_read(beast::error_code ec, std::size_t)
  {
    if(ec)
      return close();
    if(!m_ws.got_text())
    {
      m_buffer.consume(m_buffer.size());
      m_page->queue.push_back(Outgoing{false, encode_error(Protocol_error{
                                                "binary frames are not accepted: send JSON text", "", std::nullopt})});
    }
    else
    {
      const std::string text = beast::buffers_to_string(m_buffer.data());
      m_buffer.consume(m_buffer.size());
      m_server->studio.handle(*m_page, text);
    }
    write_next();
    read();
  }

  void write_next()
  {
    if(m_writing || m_closed)
      return;
    std::optional<Outgoing> o = m_server->studio.next_message(*m_page);
    if(!o)
      return;
    m_writing = true;
    m_out = std::move(*o);
    m_ws.binary(m_out.binary);
    m_ws.async_write(net::buffer(m_out.data), beast::bind_front_handler(&Ws_session::on_write, shared_from_this()));
  }

  void on_write(beast::error_code ec, std::size_t)
  {
    m_writing = false;
    if(ec)
      return close();
    write_next();
  }

  void close()
  {
    if(m_closed)
      return;
    m_closed = true;
    m_page->wake = nullptr;
    m_server->studio.remove_page(m_page.get());
    if(m_counted)
      --m_server->pages;
  }

  websocket::stream<beast::tcp_stream> m_ws;
  std::shared_ptr<Server::Impl> m_server;
  std::shared_ptr<Page> m_page;
  beast::flat_buffer m_buffer;
  Outgoing m_out;
  bool m_writing = false, m_closed = false, m_counted = false;
};

class Http_session : public std::enable_shared_from_this<Http_session>
{
public:
  Http_session(tcp::socket&& socket, std::shared_ptr<Server::Impl> server)
    : m_stream(std::move(socket)), m_server(std::move(server))
  {
  }

  void start() { read(); }

private:
  void read()
  {
    m_parser.emplace();
    m_parser->header_limit(8 * 1024);
    m_parser->body_limit(0);
    m_stream.expires_after(std::chrono::seconds(30));
    http::async_read(m_stream, m_buffer, *m_parser, beast::bind_front_handler(&Http_session::on_read, shared_from_this()));
  }

  void on_read(beast::error_code ec, std::size_t)
  {
    if(ec == http::error::end_of_stream)
    {
      m_stream.socket().shutdown(tcp::socket::shutdown_send, ec);
      return;
    }
    if(ec == http::error::header_limit)
      return send_error(http::status::request_header_fields_too_large, "the request's headers are too large", false);
    if(ec == http::error::body_limit)
      return send_error(http::status::payload_too_large, "no request takes a body", false);
    if(ec)
      return;
    http::request<http::string_body> req = m_parser->release();
    const std::string target(req.target());
    const std::string path = target_path(target);
    const Access_rules& rules = m_server->rules;
    const std::string host(req[http::field::host]);
    const std::string origin(req[http::field::origin]);
    const std::string cookie(req[http::field::cookie]);
    const bool upgrade = websocket::is_upgrade(req);
    m_keep_alive = req.keep_alive();
    if(!host_allowed(rules, host))
      return send_error(http::status::forbidden, "forbidden: unexpected Host header", req.version());
    if(!origin_allowed(rules, origin, upgrade))
      return send_error(http::status::forbidden, "forbidden: foreign Origin", req.version());
    if(!token_allowed(rules, target, cookie))
      return send_error(http::status::forbidden, "forbidden: the access token is missing or wrong", req.version());
    if(req.method() != http::verb::get && req.method() != http::verb::head)
      return send_error(http::status::method_not_allowed, "only GET and HEAD", req.version());
    if(path == "/ws")
    {
      if(!upgrade)
        return send_error(http::status::bad_request, "/ws takes a WebSocket upgrade", req.version());
      if(m_server->pages >= max_pages)
        return send_error(http::status::service_unavailable, "at most 4 pages at once", req.version());
      std::make_shared<Ws_session>(m_stream.release_socket(), m_server)->start(std::move(req));
      return;
    }
    const Static_file* file = m_server->files.find(path);
    if(!file)
      return send_error(http::status::not_found, "not found", req.version());
    auto res = std::make_shared<http::response<http::string_body>>(http::status::ok, req.version());
    common_headers(*res);
    res->set(http::field::content_type, file->content_type);
    if(path == "/" || path == "/index.html")
      res->set(http::field::set_cookie, "arap_token=" + rules.token + "; Path=/; HttpOnly; SameSite=Strict");
    if(req.method() == http::verb::get)
      res->body() = file->body;
    res->content_length(file->body.size());
    res->keep_alive(m_keep_alive);
    send(res);
  }

  void send_error(http::status status, const std::string& text, unsigned version)
  {
    auto res = std::make_shared<http::response<http::string_body>>(status, version ? version : 11);
    common_headers(*res);
    res->set(http::field::content_type, "text/plain; charset=utf-8");
    res->body() = text + "\n";
    res->prepare_payload();
    // A refused request ends the connection: nothing after it is read.
    m_keep_alive = false;
    res->keep_alive(false);
    send(res);
  }

  void send(std::shared_ptr<http::response<http::string_body>> res)
  {
    http::async_write(m_stream, *res, [self = shared_from_this(), res](beast::error_code ec, std::size_t) {
      if(ec)
        return;
      if(!self->m_keep_alive)
      {
        self->m_stream.socket().shutdown(tcp::socket::shutdown_send, ec);
        return;
      }
      self->read();
    });
  }

  beast::tcp_stream m_stream;
  beast::flat_buffer m_buffer;
  std::shared_ptr<Server::Impl> m_server;
  std::optional<http::request_parser<http::string_body>> m_parser;
  bool m_keep_alive = false;
};

} // namespace

void Server::Impl::accept()
{
  acceptor.async_accept(net::make_strand(io), [self = shared_from_this()](beast::error_code ec, tcp::socket socket) {
    if(!ec)
    {
      // No Nagle delay: a status of 200 bytes after a positions frame would wait for the frame's
      // acknowledgement, which the peer may delay by tens of milliseconds.
      beast::error_code ignored;
      socket.set_option(tcp::no_delay(true), ignored);
      std::make_shared<Http_session>(std::move(socket), self)->start();
    }
    if(self->acceptor.is_open())
      self->accept();
  });
}

Server::Server(net::io_context& io, Studio& studio, const Static_files& files, const std::string& host,
               unsigned short port, const std::string& token)
  : m_impl(std::make_shared<Impl>(io, studio, files))
{
  beast::error_code ec;
  const net::ip::address address = net::ip::make_address(host == "localhost" ? "127.0.0.1" : host, ec);
  if(ec)
    throw Studio_error("--host " + host + " is not an IP address: " + ec.message());
  const tcp::endpoint endpoint(address, port);
  auto fail = [&](const char* what) {
    return Studio_error(std::string("cannot ") + what + " " + host + ":" + std::to_string(port) + ": " + ec.message());
  };
  m_impl->acceptor.open(endpoint.protocol(), ec);
  if(ec)
    throw fail("open a socket on");
  m_impl->acceptor.set_option(net::socket_base::reuse_address(true), ec);
  m_impl->acceptor.bind(endpoint, ec);
  if(ec)
    throw fail("listen on");
  m_impl->acceptor.listen(net::socket_base::max_listen_connections, ec);
  if(ec)
    throw fail("listen on");
  m_impl->rules = access_rules(token, host, m_impl->acceptor.local_endpoint().port());
  m_impl->accept();
}

Server::~Server()
{
  beast::error_code ec;
  m_impl->acceptor.close(ec);
}

unsigned short Server::port() const { return m_impl->acceptor.local_endpoint().port(); }
const Access_rules& Server::rules() const { return m_impl->rules; }

} // namespace arap_studio
