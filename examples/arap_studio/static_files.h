// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_STUDIO_STATIC_FILES_H
#define ARAP_STUDIO_STATIC_FILES_H

// The page's files (doc/studio.md, Static files): read once at start into a table keyed by the exact
// request path, so that serving a request is a lookup, with no path arithmetic on what it asks.

#include <cstddef>
#include <map>
#include <string>

namespace arap_studio {

struct Static_file
{
  std::string content_type;
  std::string body;
};

class Static_files
{
public:
  // Reads the files of `web_dir`. \throws Studio_error if there is no index.html.
  explicit Static_files(const std::string& web_dir);
  const Static_file* find(const std::string& path) const;
  std::size_t size() const { return m_files.size(); }
  std::size_t bytes() const { return m_bytes; }

private:
  std::map<std::string, Static_file> m_files;
  std::size_t m_bytes = 0;
};

} // namespace arap_studio

#endif // ARAP_STUDIO_STATIC_FILES_H
