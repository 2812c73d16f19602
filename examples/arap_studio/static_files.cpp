// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "static_files.h"

#include "studio_mesh.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace arap_studio {

namespace {

namespace fs = std::filesystem;

constexpr std::size_t max_files = 4000;
constexpr std::size_t max_bytes = 128u << 20;

const char* content_type_of(const std::string& ext)
{
  static const std::pair<const char*, const char*> types[] = {
    {".html", "text/html; charset=utf-8"}, {".js", "text/javascript; charset=utf-8"},
    {".mjs", "text/javascript; charset=utf-8"}, {".css", "text/css; charset=utf-8"},
    {".json", "application/json"}, {".png", "image/png"}, {".jpg", "image/jpeg"}, {".svg", "image/svg+xml"},
    {".ico", "image/x-icon"}, {".wasm", "application/wasm"}, {".map", "application/json"},
    {".txt", "text/plain; charset=utf-8"}};
  for(const auto& [e, t] : types)
    if(ext == e)
      return t;
  return nullptr;
}

bool plain_segment(const std::string& s)
{
  if(s.empty() || !(std::isalnum(static_cast<unsigned char>(s[0])) || s[0] == '_'))
    return false;
  for(char c : s)
    if(!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'))
      return false;
  return true;
}

} // namespace

Static_files::Static_files(const std::string& web_dir)
{
  std::error_code ec;
  const fs::path root = fs::canonical(web_dir, ec);
  if(ec || !fs::is_regular_file(root / "index.html"))
    throw Studio_error("the page's folder " + web_dir + " has no index.html (--web-dir names the folder of the page)");
  // Folders whose files are served, and the URL prefix of each.
  const std::pair<fs::path, std::string> trees[] = {
    {root, "/static/"},
    {root / "node_modules" / "three" / "build", "/static/three/build/"},
    {root / "node_modules" / "three" / "examples" / "jsm", "/static/three/examples/jsm/"}};
  for(const auto& [tree, prefix] : trees)
  {
    if(!fs::is_directory(tree, ec))
      continue;
    const bool page_tree = tree == root;
    // Symbolic links are not followed: a link cannot bring a file from elsewhere into the table.
    for(auto it = fs::recursive_directory_iterator(tree, fs::directory_options::none, ec);
        !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
    {
      const fs::path rel = fs::relative(it->path(), tree, ec);
      bool plain = true;
      for(const fs::path& segment : rel)
        plain = plain && plain_segment(segment.string());
      if(it->is_directory(ec))
      {
        if(!plain || (page_tree && (rel == "node_modules" || rel == "test")))
          it.disable_recursion_pending();
        continue;
      }
      if(!plain || !it->is_regular_file(ec) || it->is_symlink(ec))
        continue;
      const char* type = content_type_of(it->path().extension().string());
      if(!type)
        continue;
      if(m_files.size() >= max_files)
        throw Studio_error("the page's folder " + web_dir + " has more than " + std::to_string(max_files) + " files");
      std::ifstream in(it->path(), std::ios::binary);
      std::ostringstream body;
      body << in.rdbuf();
      Static_file f{type, body.str()};
      m_bytes += f.body.size();
      if(m_bytes > max_bytes)
        throw Studio_error("the page's folder " + web_dir + " holds more than 128 MiB");
      m_files[prefix + rel.generic_string()] = std::move(f);
    }
  }
  m_files["/"] = m_files.at("/static/index.html");
  m_files["/index.html"] = m_files.at("/static/index.html");
}

const Static_file* Static_files::find(const std::string& path) const
{
  const auto it = m_files.find(path);
  return it == m_files.end() ? nullptr : &it->second;
}

} // namespace arap_studio
