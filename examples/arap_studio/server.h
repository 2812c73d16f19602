// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_STUDIO_SERVER_H
#define ARAP_STUDIO_SERVER_H

// The HTTP and WebSocket server (Boost.Beast) on one I/O thread: the page's files from the static
// table, one WebSocket per page whose text frames go to the Studio and whose writes drain the page's
// queue. Every request passes the checks of access.h first.

#include "access.h"
#include "static_files.h"
#include "studio.h"

#include <memory>
#include <string>

namespace boost {
namespace asio {
class io_context;
}
} // namespace boost

namespace arap_studio {

class Server
{
public:
  // Listens on `host`:`port` (0: a free one). \throws Studio_error if it cannot.
  Server(boost::asio::io_context& io, Studio& studio, const Static_files& files, const std::string& host,
         unsigned short port, const std::string& token);
  ~Server();
  unsigned short port() const;
  const Access_rules& rules() const;

  struct Impl; // the listener's state, shared with the sessions it accepts (server.cpp)

private:
  std::shared_ptr<Impl> m_impl;
};

} // namespace arap_studio

#endif // ARAP_STUDIO_SERVER_H
