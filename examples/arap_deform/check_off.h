// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_CHECK_OFF_H
#define ARAP_DEFORM_CHECK_OFF_H

// A strict reading of ASCII OFF files, for what CGAL::IO::read_OFF (CGAL 5.5) lets through or fails
// on without a word. It reads a vertex count or index "3.0" or "4.5" as 3 or 4 and ignores what
// follows the declared faces, and accepts the file; it refuses a garbled header, a missing, non-finite
// or overflowing coordinate, a short face, an index out of range or a truncated file, but says
// nothing, so the manual's "file:line: what" message comes from here. One pass finds both, since the
// faces start where the vertex lines end. No CGAL: the unit test compiles it in seconds.

#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <istream>
#include <sstream>
#include <string>
#include <vector>

namespace arap_tool {

/// What a strict reading of an ASCII OFF file found.
struct Off_check
{
  enum Result
  {
    well_formed, ///< header, counts and every element are as CGAL reads them, with nothing left over
    unchecked,   ///< a variant this reading does not know (binary, nOFF of another dimension): trust CGAL
    malformed    ///< `problem` says where and what
  };
  Result result = unchecked;
  std::size_t line = 0; ///< of the problem; 0 when it is about the whole file
  std::string problem;
  std::size_t vertices = 0; ///< declared in the header (well_formed only)
  std::size_t faces = 0;

  /// Marks the reading malformed at `at` (0: the whole file) for `what`, and returns it.
  Off_check malformed_at(std::size_t at, const std::string& what)
  {
    result = malformed;
    line = at;
    problem = what;
    return *this;
  }
};

namespace internal {

inline bool parse_finite_double(const std::string& token, double& v)
{
  errno = 0;
  char* end = nullptr;
  v = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size() && !token.empty() && errno != ERANGE && std::isfinite(v);
}

inline bool parse_count(const std::string& token, std::size_t& v)
{
  if(token.empty() || token.size() > 18 || token.find_first_not_of("0123456789") != std::string::npos)
    return false;
  v = static_cast<std::size_t>(std::stoull(token));
  return true;
}

} // namespace internal

/// Reads an OFF file the way CGAL's reader does (one element per line, `#` starts a comment) but
/// reports what that reader lets through or fails on without a word: a coordinate that is not a finite
/// number, a fractional or negative vertex index, a face with fewer indices than it announces,
/// elements missing or left over after the counts of the header.
inline Off_check check_ascii_off(std::istream& in)
{
  Off_check check;
  auto malformed = [&check](std::size_t line, const std::string& what) { return check.malformed_at(line, what); };

  std::string line;
  std::size_t number = 0;
  std::vector<std::string> tokens;
  auto next_line = [&]() {
    while(std::getline(in, line))
    {
      ++number;
      const std::size_t hash = line.find('#');
      if(hash != std::string::npos)
        line.erase(hash);
      tokens.clear();
      std::istringstream words(line);
      std::string w;
      while(words >> w)
        tokens.push_back(w);
      if(!tokens.empty())
        return true;
    }
    return false;
  };

  if(!next_line())
    return check.malformed_at(0, "the file is empty");
  const std::string keyword = tokens[0];
  const std::size_t off = keyword.rfind("OFF");
  if(off == std::string::npos || off + 3 != keyword.size())
    return malformed(number, "'" + keyword.substr(0, 32) + "' is not an OFF header (OFF, COFF, NOFF, STOFF, 4OFF...)");
  std::string prefix = keyword.substr(0, off);
  auto take = [&prefix](const std::string& flag) {
    if(prefix.compare(0, flag.size(), flag) != 0)
      return false;
    prefix.erase(0, flag.size());
    return true;
  };
  take("ST");
  take("C");
  take("N");
  const bool homogeneous = take("4");
  const bool dimension_given = take("n");
  if(!prefix.empty())
    return malformed(number, "'" + keyword.substr(0, 32) + "' is not an OFF header (OFF, COFF, NOFF, STOFF, 4OFF...)");

  // The counts (and nOFF's dimension) follow the keyword, on its line or on the next ones.
  std::vector<std::string> header(tokens.begin() + 1, tokens.end());
  std::size_t header_line = number;
  auto header_token = [&](std::string& t) {
    while(header.empty())
    {
      if(!next_line())
        return false;
      header_line = number;
      header.assign(tokens.begin(), tokens.end());
    }
    t = header.front();
    header.erase(header.begin());
    return true;
  };
  std::string t;
  if(dimension_given)
  {
    if(!header_token(t))
      return malformed(number, "the file ends before the dimension of the nOFF header");
    if(t != "3")
      return check;
  }
  if(!header.empty() && header.front() == "BINARY")
    return check;
  std::size_t counts[3];
  for(std::size_t k = 0; k < 3; ++k)
  {
    if(!header_token(t))
      return malformed(number, "the file ends before the three counts of the header (vertices, faces, edges)");
    if(t == "BINARY")
      return check;
    if(!internal::parse_count(t, counts[k]))
      return malformed(header_line, "header count '" + t.substr(0, 32) + "' is not a non-negative integer");
  }
  // CGAL reads each element from a fresh line: anything after the counts on their line would be
  // taken differently by different readers.
  if(!header.empty())
    return malformed(header_line, "unexpected '" + header.front().substr(0, 32) + "' after the counts of the header");
  check.vertices = counts[0];
  check.faces = counts[1];

  const std::size_t coordinates = homogeneous ? 4 : 3;
  for(std::size_t v = 0; v < check.vertices; ++v)
  {
    if(!next_line())
      return malformed(number, "the file ends after " + std::to_string(v) + " of the " +
                                 std::to_string(check.vertices) + " vertices its header declares");
    if(tokens.size() < coordinates)
      return malformed(number, "vertex " + std::to_string(v) + " has " + std::to_string(tokens.size()) +
                                 " coordinates instead of " + std::to_string(coordinates));
    for(std::size_t k = 0; k < coordinates; ++k)
    {
      double x;
      if(!internal::parse_finite_double(tokens[k], x))
        return malformed(number, "coordinate '" + tokens[k].substr(0, 32) + "' of vertex " + std::to_string(v) +
                                   " is not a finite number");
    }
  }
  for(std::size_t f = 0; f < check.faces; ++f)
  {
    if(!next_line())
      return malformed(number, "the file ends after " + std::to_string(f) + " of the " + std::to_string(check.faces) +
                                 " faces its header declares");
    std::size_t size = 0;
    if(!internal::parse_count(tokens[0], size))
      return malformed(number, "face " + std::to_string(f) + ": vertex count '" + tokens[0].substr(0, 32) +
                                 "' is not a non-negative integer");
    if(tokens.size() < size + 1)
      return malformed(number, "face " + std::to_string(f) + " announces " + std::to_string(size) +
                                 " vertices but lists " + std::to_string(tokens.size() - 1));
    for(std::size_t k = 1; k <= size; ++k)
    {
      std::size_t index = 0;
      if(!internal::parse_count(tokens[k], index))
        return malformed(number, "face " + std::to_string(f) + ": vertex index '" + tokens[k].substr(0, 32) +
                                   "' is not a non-negative integer");
      if(index >= check.vertices)
        return malformed(number, "face " + std::to_string(f) + ": vertex index " + std::to_string(index) +
                                   " is out of range (the file has " + std::to_string(check.vertices) + " vertices)");
    }
  }
  if(next_line())
    return malformed(number, "unexpected data after the " + std::to_string(check.vertices) +
                               (check.vertices == 1 ? " vertex and " : " vertices and ") + std::to_string(check.faces) +
                               (check.faces == 1 ? " face" : " faces") +
                               " the header declares; correct the counts on the header's line or remove the extra data");
  if(in.bad())
    return check.malformed_at(0, "read error");
  check.result = Off_check::well_formed;
  return check;
}

} // namespace arap_tool

#endif // ARAP_DEFORM_CHECK_OFF_H
