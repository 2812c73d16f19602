// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "access.h"

#include <random>

namespace arap_studio {

Access_rules access_rules(const std::string& token, const std::string& listen_host, unsigned short port)
{
  Access_rules r;
  r.token = token;
  const std::string p = ":" + std::to_string(port);
  r.hosts = {"127.0.0.1" + p, "localhost" + p, "[::1]" + p};
  if(listen_host != "127.0.0.1" && listen_host != "localhost" && !listen_host.empty())
    r.hosts.push_back((listen_host.find(':') != std::string::npos ? "[" + listen_host + "]" : listen_host) + p);
  return r;
}

std::string random_token()
{
  std::random_device device;
  static const char digits[] = "0123456789abcdef";
  std::string token;
  for(int k = 0; k < 4; ++k)
  {
    const unsigned bits = device();
    for(int b = 0; b < 8; ++b)
      token.push_back(digits[(bits >> (4 * b)) & 15]);
  }
  return token;
}

std::string target_path(const std::string& target)
{
  return target.substr(0, target.find('?'));
}

std::optional<std::string> query_parameter(const std::string& target, const std::string& name)
{
  const std::size_t q = target.find('?');
  if(q == std::string::npos)
    return std::nullopt;
  std::size_t at = q + 1;
  while(at <= target.size())
  {
    std::size_t end = target.find('&', at);
    if(end == std::string::npos)
      end = target.size();
    const std::string pair = target.substr(at, end - at);
    const std::size_t eq = pair.find('=');
    if(eq != std::string::npos && pair.compare(0, eq, name) == 0 && eq == name.size())
      return pair.substr(eq + 1);
    at = end + 1;
  }
  return std::nullopt;
}

std::optional<std::string> cookie_value(const std::string& header, const std::string& name)
{
  std::size_t at = 0;
  while(at < header.size())
  {
    std::size_t end = header.find(';', at);
    if(end == std::string::npos)
      end = header.size();
    std::string pair = header.substr(at, end - at);
    const std::size_t first = pair.find_first_not_of(' ');
    pair = first == std::string::npos ? std::string() : pair.substr(first);
    const std::size_t eq = pair.find('=');
    if(eq == name.size() && pair.compare(0, eq, name) == 0)
      return pair.substr(eq + 1);
    at = end + 1;
  }
  return std::nullopt;
}

bool same_secret(const std::string& a, const std::string& b)
{
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for(std::size_t i = 0; i < a.size(); ++i)
    diff |= static_cast<unsigned char>(a[i] ^ (i < b.size() ? b[i] : 0));
  return diff == 0;
}

bool host_allowed(const Access_rules& rules, const std::string& host)
{
  for(const std::string& h : rules.hosts)
    if(host == h)
      return true;
  return false;
}

bool origin_allowed(const Access_rules& rules, const std::string& origin, bool required)
{
  if(origin.empty())
    return !required;
  for(const std::string& h : rules.hosts)
    if(origin == "http://" + h)
      return true;
  return false;
}

bool token_allowed(const Access_rules& rules, const std::string& target, const std::string& cookie_header)
{
  if(const std::optional<std::string> t = query_parameter(target, "token"))
    return same_secret(*t, rules.token);
  if(const std::optional<std::string> t = cookie_value(cookie_header, "arap_token"))
    return same_secret(*t, rules.token);
  return false;
}

} // namespace arap_studio
