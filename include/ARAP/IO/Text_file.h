// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_IO_TEXT_FILE_H
#define ARAP_IO_TEXT_FILE_H

/// \file IO/Text_file.h
/// \brief What the package's text readers share: their error type, and (internal) opening a file,
/// the loop over its lines and tokens with comments skipped, and number parsing with the line named.

#include <cstddef>
#include <fstream>
#include <istream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace ARAP {
namespace IO {

/// \brief A malformed input file of the package (`.sel`, `.def`, weights, point handles, tetrahedral
/// meshes), or one that cannot be opened or read; `what()` names the
/// file, the line (when there is one) and the problem.
class Format_error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

namespace internal {

// The file at `path`, open for reading; \throws Format_error naming it and `what` it is otherwise.
inline std::ifstream open_input(const std::string& path, const std::string& what)
{
  std::ifstream in(path);
  if(!in)
    throw Format_error(path + ": cannot open the " + what);
  return in;
}

inline std::string where(const std::string& name, std::size_t line)
{
  return name + ":" + std::to_string(line) + ": ";
}

// Calls `f(tokens, line_number)` for every line that is neither blank nor a comment (first non-blank
// character '#'), `tokens` its whitespace-separated tokens.
template <class F>
void for_each_line(std::istream& in, const std::string& name, const F& f)
{
  std::string line;
  std::size_t number = 0;
  std::vector<std::string> tokens;
  while(std::getline(in, line))
  {
    ++number;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if(first == std::string::npos || line[first] == '#')
      continue;
    std::istringstream stream(line);
    tokens.clear();
    for(std::string token; stream >> token;)
      tokens.push_back(token);
    f(tokens, number);
  }
  if(in.bad())
    throw Format_error(name + ": read error");
}

// Calls `f(token, line_number)` for every whitespace-separated token outside comment lines.
template <class F>
void for_each_token(std::istream& in, const std::string& name, const F& f)
{
  for_each_line(in, name, [&](const std::vector<std::string>& tokens, std::size_t number) {
    for(const std::string& token : tokens)
      f(token, number);
  });
}

// The number `token` is (as std::stod reads it, the whole token); \throws Format_error if it is none.
inline double parse_number(const std::string& token, const std::string& name, std::size_t line)
{
  std::size_t used = 0;
  double v = 0;
  try
  {
    v = std::stod(token, &used);
  }
  catch(const std::exception&)
  {
    used = 0;
  }
  if(used != token.size())
    throw Format_error(where(name, line) + "'" + token.substr(0, 32) + "' is not a number");
  return v;
}

} // namespace internal

} // namespace IO
} // namespace ARAP

#endif // ARAP_IO_TEXT_FILE_H
