// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_STUDIO_ACCESS_H
#define ARAP_STUDIO_ACCESS_H

// Who may talk to the server (doc/studio.md, Transport and security): the token, the Host and Origin
// headers, as plain functions on header values, so that the unit tests check them without a socket.

#include <optional>
#include <string>
#include <vector>

namespace arap_studio {

struct Access_rules
{
  std::string token;
  std::vector<std::string> hosts; // the Host values allowed: "127.0.0.1:PORT", "localhost:PORT", ...
};

// The rules for a server on `port`, listening on `listen_host` (127.0.0.1 unless --host).
Access_rules access_rules(const std::string& token, const std::string& listen_host, unsigned short port);

// 32 lowercase hex digits from std::random_device.
std::string random_token();

// The path of a request target, before '?', as it is (no decoding).
std::string target_path(const std::string& target);
// The value of query parameter `name` of a target, as it is.
std::optional<std::string> query_parameter(const std::string& target, const std::string& name);
// The value of cookie `name` in a Cookie header.
std::optional<std::string> cookie_value(const std::string& cookie_header, const std::string& name);

// Equal strings, in a time that does not depend on where they differ.
bool same_secret(const std::string& a, const std::string& b);

bool host_allowed(const Access_rules& rules, const std::string& host);
// `origin` empty: the header is absent.
bool origin_allowed(const Access_rules& rules, const std::string& origin, bool required);
// The token from the query or the cookie.
bool token_allowed(const Access_rules& rules, const std::string& target, const std::string& cookie_header);

} // namespace arap_studio

#endif // ARAP_STUDIO_ACCESS_H
