// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_IO_H
#define ARAP_DEFORM_IO_H

// The parts of the arap_deform tool that need no CGAL: all-or-nothing file output, the statistics
// record and its JSON text, and a strict reading of ASCII OFF headers and elements that catches what
// CGAL's lenient OFF reader accepts silently. Kept apart so that a test can compile them in seconds.

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <istream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#if defined(ARAP_TOOL_WITH_NLOHMANN_JSON)
#include <nlohmann/json.hpp>
#endif

namespace arap_tool {

/// A failure to create, write or rename an output file; `what()` names the file and the system error.
class Write_error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

namespace internal {

// Temporary files alive right now, so that SIGINT/SIGTERM can remove them: a fixed table of plain
// character arrays because a signal handler may only call async-signal-safe functions (unlink, raise).
constexpr int max_pending = 4;
constexpr std::size_t max_path = 4096;
inline char pending_paths[max_pending][max_path];
inline volatile sig_atomic_t pending_used[max_pending];

extern "C" inline void remove_pending_and_reraise(int sig)
{
  for(int i = 0; i < max_pending; ++i)
    if(pending_used[i])
      ::unlink(pending_paths[i]);
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

inline void install_cleanup_handlers()
{
  static bool installed = false;
  if(installed)
    return;
  installed = true;
  struct sigaction action;
  std::memset(&action, 0, sizeof(action));
  action.sa_handler = &remove_pending_and_reraise;
  sigemptyset(&action.sa_mask);
  for(int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT})
  {
    struct sigaction old;
    // A signal the caller chose to ignore (nohup) stays ignored.
    if(::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN)
      continue;
    ::sigaction(sig, &action, nullptr);
  }
}

inline std::string system_error(const std::string& what)
{
  return what + ": " + std::strerror(errno);
}

inline std::string directory_of(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  if(slash == std::string::npos)
    return ".";
  if(slash == 0)
    return "/";
  return path.substr(0, slash);
}

// The permissions a file created by open(path, O_CREAT, 0666) would get: mkstemp makes 0600 files,
// and an output only readable by its owner would surprise the user.
inline mode_t default_file_mode()
{
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

} // namespace internal

/// An output file that appears complete or not at all: the bytes go to a temporary file in the same
/// directory (`PATH.tmp.XXXXXX`), which `commit()` renames over `PATH`. Until then an existing file at
/// `PATH` is untouched; a destroyed, uncommitted output (or a SIGINT/SIGTERM) removes the temporary.
class Atomic_output
{
public:
  /// Creates the temporary file. \throws Write_error if the directory does not allow it.
  explicit Atomic_output(std::string path) : m_path(std::move(path))
  {
    internal::install_cleanup_handlers();
    std::string pattern = m_path + ".tmp.XXXXXX";
    if(pattern.size() >= internal::max_path)
      throw Write_error(m_path + ": path too long");
    m_temp.assign(pattern.begin(), pattern.end());
    m_temp.push_back('\0');

    // Signals are blocked between the creation of the temporary and its registration, so that no
    // interruption can leave it behind.
    sigset_t all, previous;
    sigfillset(&all);
    sigprocmask(SIG_BLOCK, &all, &previous);
    m_fd = ::mkstemp(m_temp.data());
    const int mkstemp_errno = errno;
    if(m_fd >= 0)
      register_pending();
    sigprocmask(SIG_SETMASK, &previous, nullptr);
    if(m_fd < 0)
    {
      errno = mkstemp_errno;
      throw Write_error(internal::system_error("cannot create a temporary file in " + internal::directory_of(m_path) +
                                               " for " + m_path));
    }

    struct stat existing;
    const mode_t mode = (::stat(m_path.c_str(), &existing) == 0 && S_ISREG(existing.st_mode))
                          ? (existing.st_mode & 07777)
                          : internal::default_file_mode();
    ::fchmod(m_fd, mode);
  }

  Atomic_output(const Atomic_output&) = delete;
  Atomic_output& operator=(const Atomic_output&) = delete;

  ~Atomic_output() { discard(); }

  const std::string& path() const { return m_path; }
  std::string temporary_path() const { return std::string(m_temp.data()); }

  /// Appends `bytes` to the temporary file. \throws Write_error (disk full, I/O error).
  void write(const std::string& bytes)
  {
    const char* p = bytes.data();
    std::size_t left = bytes.size();
    while(left > 0)
    {
      const ssize_t n = ::write(m_fd, p, left);
      if(n < 0)
      {
        if(errno == EINTR)
          continue;
        throw Write_error(internal::system_error("cannot write " + m_path));
      }
      p += n;
      left -= static_cast<std::size_t>(n);
    }
  }

  /// Flushes the temporary file to disk and closes it; after this only `commit()` remains, which
  /// cannot fail for lack of space. \throws Write_error.
  void finish()
  {
    if(m_fd < 0)
      return;
    if(::fsync(m_fd) != 0 && errno != EINVAL)
      throw Write_error(internal::system_error("cannot flush " + m_path + " to disk"));
    const int fd = m_fd;
    m_fd = -1;
    if(::close(fd) != 0)
      throw Write_error(internal::system_error("cannot close " + m_path));
  }

  /// Renames the temporary file over `path()`. \throws Write_error (the temporary is then removed).
  void commit()
  {
    finish();
    if(::rename(m_temp.data(), m_path.c_str()) != 0)
      throw Write_error(internal::system_error("cannot replace " + m_path));
    unregister_pending();
    m_committed = true;
    // Makes the rename itself durable; some file systems cannot sync a directory, which is harmless.
    const int dir = ::open(internal::directory_of(m_path).c_str(), O_RDONLY | O_DIRECTORY);
    if(dir >= 0)
    {
      ::fsync(dir);
      ::close(dir);
    }
  }

  /// Removes the temporary file, leaving `path()` as it was (no-op after `commit()`).
  void discard() noexcept
  {
    if(m_committed)
      return;
    if(m_fd >= 0)
    {
      ::close(m_fd);
      m_fd = -1;
    }
    if(m_slot >= 0)
    {
      ::unlink(m_temp.data());
      unregister_pending();
    }
  }

private:
  void register_pending()
  {
    for(int i = 0; i < internal::max_pending; ++i)
      if(!internal::pending_used[i])
      {
        std::memcpy(internal::pending_paths[i], m_temp.data(), m_temp.size());
        internal::pending_used[i] = 1;
        m_slot = i;
        return;
      }
    // More outputs at once than the table holds: still removed by discard(), only not on a signal.
    m_slot = internal::max_pending;
  }

  void unregister_pending()
  {
    if(m_slot >= 0 && m_slot < internal::max_pending)
      internal::pending_used[m_slot] = 0;
    m_slot = -1;
  }

  std::string m_path;
  std::vector<char> m_temp;
  int m_fd = -1;
  int m_slot = -1;
  bool m_committed = false;
};

/// One value of the statistics record. Doubles that are not finite are written as `null`.
typedef std::variant<std::nullptr_t, bool, std::int64_t, double, std::string, std::vector<double>> Stat_value;

/// The statistics of a run: keys in the order they are written.
class Stats
{
public:
  void set(const std::string& key, Stat_value value)
  {
    for(auto& entry : m_entries)
      if(entry.first == key)
      {
        entry.second = std::move(value);
        return;
      }
    m_entries.emplace_back(key, std::move(value));
  }
  // One overload per kind of value: without them a bool or a double would convert to an integer
  // (a standard conversion beats the conversion to Stat_value).
  void set(const std::string& key, std::nullptr_t) { set(key, Stat_value(nullptr)); }
  void set(const std::string& key, bool value) { set(key, Stat_value(value)); }
  void set(const std::string& key, double value) { set(key, Stat_value(value)); }
  void set(const std::string& key, const char* value) { set(key, Stat_value(std::string(value))); }
  void set(const std::string& key, const std::string& value) { set(key, Stat_value(value)); }
  void set(const std::string& key, const std::vector<double>& value) { set(key, Stat_value(value)); }
  template <class Integer, typename std::enable_if<
                             std::is_integral<Integer>::value && !std::is_same<Integer, bool>::value, int>::type = 0>
  void set(const std::string& key, Integer value)
  {
    set(key, Stat_value(static_cast<std::int64_t>(value)));
  }

  const std::vector<std::pair<std::string, Stat_value>>& entries() const { return m_entries; }

private:
  std::vector<std::pair<std::string, Stat_value>> m_entries;
};

namespace internal {

// Copies `s` as a JSON string body; bytes that are not valid UTF-8 (a path may hold any bytes)
// become U+FFFD, so that the document stays valid JSON.
inline void append_json_string(std::string& out, const std::string& s)
{
  out += '"';
  const unsigned char* p = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  for(std::size_t i = 0; i < n;)
  {
    const unsigned char c = p[i];
    if(c < 0x80)
    {
      switch(c)
      {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\b': out += "\\b"; break;
        case '\f': out += "\\f"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        default:
          if(c < 0x20)
          {
            char buf[8];
            std::snprintf(buf, sizeof(buf), "\\u%04x", unsigned(c));
            out += buf;
          }
          else
            out += char(c);
      }
      ++i;
      continue;
    }
    // Well-formed sequences per the Unicode standard (table 3-7): the range of the second byte depends
    // on the first, which excludes overlong forms, surrogates and values past U+10FFFF.
    struct Lead
    {
      std::size_t length;
      unsigned char low, high;
    };
    Lead lead{0, 0x80, 0xBF};
    if(c >= 0xC2 && c <= 0xDF)
      lead = {2, 0x80, 0xBF};
    else if(c == 0xE0)
      lead = {3, 0xA0, 0xBF};
    else if(c == 0xED)
      lead = {3, 0x80, 0x9F};
    else if(c >= 0xE1 && c <= 0xEF)
      lead = {3, 0x80, 0xBF};
    else if(c == 0xF0)
      lead = {4, 0x90, 0xBF};
    else if(c == 0xF4)
      lead = {4, 0x80, 0x8F};
    else if(c >= 0xF1 && c <= 0xF3)
      lead = {4, 0x80, 0xBF};
    std::size_t good = lead.length == 0 ? 0 : 1;
    while(good != 0 && good < lead.length && i + good < n && p[i + good] >= (good == 1 ? lead.low : 0x80) &&
          p[i + good] <= (good == 1 ? lead.high : 0xBF))
      ++good;
    if(lead.length != 0 && good == lead.length)
      out.append(s, i, lead.length);
    else
      out += "\xEF\xBF\xBD"; // one replacement per maximal ill-formed prefix, as nlohmann::json does
    i += good == 0 ? 1 : good;
  }
  out += '"';
}

inline void append_json_number(std::string& out, double v)
{
  if(!std::isfinite(v))
  {
    out += "null";
    return;
  }
  // 17 significant digits: the value reads back as the same double.
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  out += buf;
}

} // namespace internal

/// The record as a JSON object, one key per line, written without any JSON library.
inline std::string json_text_by_hand(const Stats& stats)
{
  std::string out = "{";
  bool first = true;
  for(const auto& [key, value] : stats.entries())
  {
    out += first ? "\n  " : ",\n  ";
    first = false;
    internal::append_json_string(out, key);
    out += ": ";
    std::visit(
      [&out](const auto& v) {
        typedef std::decay_t<decltype(v)> T;
        if constexpr(std::is_same<T, std::nullptr_t>::value)
          out += "null";
        else if constexpr(std::is_same<T, bool>::value)
          out += v ? "true" : "false";
        else if constexpr(std::is_same<T, std::int64_t>::value)
          out += std::to_string(v);
        else if constexpr(std::is_same<T, double>::value)
          internal::append_json_number(out, v);
        else if constexpr(std::is_same<T, std::string>::value)
          internal::append_json_string(out, v);
        else
        {
          out += '[';
          for(std::size_t i = 0; i < v.size(); ++i)
          {
            if(i != 0)
              out += ", ";
            internal::append_json_number(out, v[i]);
          }
          out += ']';
        }
      },
      value);
  }
  out += first ? "}\n" : "\n}\n";
  return out;
}

#if defined(ARAP_TOOL_WITH_NLOHMANN_JSON)
/// The record as a JSON object, through nlohmann::json (keys in the record's order).
inline std::string json_text_nlohmann(const Stats& stats)
{
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for(const auto& [key, value] : stats.entries())
  {
    std::visit(
      [&j, &k = key](const auto& v) {
        typedef std::decay_t<decltype(v)> T;
        if constexpr(std::is_same<T, double>::value)
        {
          // nlohmann would write NaN and infinities as null too; saying so keeps both writers equal.
          if(std::isfinite(v))
            j[k] = v;
          else
            j[k] = nullptr;
        }
        else if constexpr(std::is_same<T, std::vector<double>>::value)
        {
          nlohmann::ordered_json a = nlohmann::ordered_json::array();
          for(double x : v)
            a.push_back(std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr));
          j[k] = std::move(a);
        }
        else
          j[k] = v;
      },
      value);
  }
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}
#endif

/// The record as JSON text, with nlohmann::json when the build has it.
inline std::string json_text(const Stats& stats)
{
#if defined(ARAP_TOOL_WITH_NLOHMANN_JSON)
  return json_text_nlohmann(stats);
#else
  return json_text_by_hand(stats);
#endif
}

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
  auto malformed = [&check](std::size_t line, const std::string& what) {
    check.result = Off_check::malformed;
    check.line = line;
    check.problem = what;
    return check;
  };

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
  {
    check.result = Off_check::malformed;
    check.problem = "the file is empty";
    return check;
  }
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
                               (check.faces == 1 ? " face" : " faces") + " the header declares");
  if(in.bad())
  {
    check.result = Off_check::malformed;
    check.problem = "read error";
    return check;
  }
  check.result = Off_check::well_formed;
  return check;
}

/// What a reading of a PLY header found (`Off_check::Result`): `unchecked` for a well-formed header,
/// whose elements CGAL's reader then reads; `malformed` with the line and the problem otherwise.
typedef Off_check Ply_check;

/// Reads the header of a PLY file (up to `end_header`) and reports what CGAL's PLY reader would
/// misbehave on: a missing `ply` magic or `format` line, a `property` before any `element` (CGAL then
/// reads past an empty vector), an unknown property type, an element count that is not a whole
/// number or that the rest of the file is too short to hold (CGAL would first reserve that much
/// memory), and a missing vertex element with x, y, z or face element with a vertex-index list.
inline Ply_check check_ply_header(std::istream& in)
{
  Ply_check check;
  auto malformed = [&check](std::size_t line, const std::string& what) {
    check.result = Ply_check::malformed;
    check.line = line;
    check.problem = what;
    return check;
  };
  auto scalar_size = [](const std::string& type) -> std::size_t {
    static const char* const one[] = {"char", "uchar", "int8", "uint8"};
    static const char* const two[] = {"short", "ushort", "int16", "uint16"};
    static const char* const four[] = {"int", "uint", "float", "int32", "uint32", "float32"};
    static const char* const eight[] = {"double", "float64"};
    for(const char* t : one)
      if(type == t)
        return 1;
    for(const char* t : two)
      if(type == t)
        return 2;
    for(const char* t : four)
      if(type == t)
        return 4;
    for(const char* t : eight)
      if(type == t)
        return 8;
    return 0;
  };
  struct Element
  {
    std::string name;
    std::size_t count = 0;
    std::size_t min_bytes = 0; // of one element in a binary file
    std::vector<std::string> properties;
    std::vector<std::string> types; // of the properties; a list's is its value type
    bool has_index_list = false;
  };
  std::vector<Element> elements;
  std::string line, format;
  std::size_t number = 0;
  bool ended = false;
  while(std::getline(in, line))
  {
    ++number;
    if(!line.empty() && line.back() == '\r')
      line.pop_back();
    std::istringstream words(line);
    std::vector<std::string> w;
    for(std::string t; words >> t;)
      w.push_back(t);
    if(number == 1)
    {
      if(w.size() != 1 || w[0] != "ply")
        return malformed(number, "a PLY file starts with a line 'ply'");
      continue;
    }
    if(w.empty() || w[0] == "comment" || w[0] == "obj_info")
      continue;
    if(w[0] == "end_header")
    {
      ended = true;
      break;
    }
    if(w[0] == "format")
    {
      if(!format.empty() || w.size() != 3 || w[2] != "1.0" ||
         (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        return malformed(number, "expected one 'format ascii|binary_little_endian|binary_big_endian 1.0' line");
      format = w[1];
    }
    else if(w[0] == "element")
    {
      Element e;
      if(w.size() != 3 || !internal::parse_count(w[2], e.count))
        return malformed(number, "expected 'element NAME COUNT' with a whole number COUNT");
      e.name = w[1];
      elements.push_back(e);
    }
    else if(w[0] == "property")
    {
      if(elements.empty())
        return malformed(number, "a property before any element");
      Element& e = elements.back();
      if(w.size() == 5 && w[1] == "list")
      {
        if(!scalar_size(w[2]) || !scalar_size(w[3]) || w[2] == "float" || w[2] == "double" || w[2] == "float32" ||
           w[2] == "float64")
          return malformed(number, "expected 'property list COUNT_TYPE VALUE_TYPE NAME' with an integer COUNT_TYPE");
        e.min_bytes += scalar_size(w[2]);
        e.properties.push_back(w[4]);
        e.types.push_back(w[3]);
        if(w[4] == "vertex_indices" || w[4] == "vertex_index")
        {
          // CGAL reads 32-bit indices only; a list of another type would be skipped without a word.
          if(w[3] != "int" && w[3] != "uint" && w[3] != "int32" && w[3] != "uint32")
            return malformed(number, "the face indices are '" + w[3] + "'; use int or uint (32-bit) indices");
          e.has_index_list = true;
        }
      }
      else if(w.size() == 3 && scalar_size(w[1]))
      {
        e.min_bytes += scalar_size(w[1]);
        e.properties.push_back(w[2]);
        e.types.push_back(w[1]);
      }
      else
        return malformed(number, "expected 'property TYPE NAME' or 'property list COUNT_TYPE VALUE_TYPE NAME' "
                                 "with a PLY type (char, uchar, short, ushort, int, uint, float, double, ...)");
    }
    else
      return malformed(number, "unknown header line '" + line.substr(0, 40) + "'");
  }
  if(in.bad())
    return malformed(0, "read error");
  if(!ended)
    return malformed(number, "the header has no 'end_header' line");
  if(format.empty())
    return malformed(number, "the header has no 'format' line");

  const std::streampos body = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streamoff remaining = body < 0 ? 0 : std::streamoff(in.tellg() - body);
  bool has_vertices = false;
  long double needed = 0; // bytes the elements need at the least
  for(const Element& e : elements)
  {
    // Binary: each element at least its fixed part; ASCII: each element at least one character and
    // one separator per property.
    const std::size_t per = format == "ascii" ? 2 * std::max<std::size_t>(e.properties.size(), 1) : e.min_bytes;
    needed += static_cast<long double>(e.count) * static_cast<long double>(per);
    if(e.name == "vertex")
    {
      for(const char* axis : {"x", "y", "z"})
      {
        const auto at = std::find(e.properties.begin(), e.properties.end(), axis);
        if(at == e.properties.end())
          return malformed(0, "the vertex element has no x, y and z properties");
        // CGAL's reader dereferences a null pointer for coordinates of another type.
        const std::string& type = e.types[std::size_t(at - e.properties.begin())];
        if(type != "float" && type != "double" && type != "float32" && type != "float64")
          return malformed(0, std::string("the vertex coordinate ") + axis + " is '" + type +
                                "'; CGAL reads float or double coordinates only");
      }
      has_vertices = true;
    }
    if(e.name == "face" && !e.has_index_list)
      return malformed(0, "the face element has no 'vertex_indices' list property");
  }
  if(!has_vertices)
    return malformed(0, "the header declares no vertex element");
  // One separator short is fine in ASCII (the last number may end the file).
  if(needed > static_cast<long double>(remaining) + 1)
    return malformed(0, "the header declares more elements than the file holds (the file is truncated, or a count "
                        "is wrong)");
  check.result = Ply_check::unchecked;
  return check;
}

/// What a strict reading of an OBJ file found (`Off_check::Result`; `unchecked` is not used).
typedef Off_check Obj_check;

/// Reads the `v` and `f` lines of an OBJ file, reporting what CGAL's OBJ reader silently truncates or
/// misreads: coordinates that are not finite numbers, vertex indices that are not integers, are 0 or
/// out of range, and negative (relative) indices before the last vertex, which CGAL resolves against
/// the total vertex count instead of the vertices read so far. Other lines are left to CGAL.
inline Obj_check check_obj(std::istream& in)
{
  Obj_check check;
  auto malformed = [&check](std::size_t line, const std::string& what) {
    check.result = Obj_check::malformed;
    check.line = line;
    check.problem = what;
    return check;
  };
  std::string line;
  std::size_t number = 0, vertices = 0, faces = 0;
  std::size_t relative_line = 0, vertices_at_relative = 0;
  while(std::getline(in, line))
  {
    ++number;
    std::istringstream words(line);
    std::string keyword;
    if(!(words >> keyword))
      continue;
    if(keyword == "v")
    {
      std::vector<std::string> tokens;
      for(std::string w; words >> w && w[0] != '#';)
        tokens.push_back(w);
      if(tokens.size() < 3)
        return malformed(number, "vertex " + std::to_string(vertices) + " has " + std::to_string(tokens.size()) +
                                   " coordinates instead of 3");
      for(std::size_t k = 0; k < 3; ++k)
      {
        double x;
        if(!internal::parse_finite_double(tokens[k], x))
          return malformed(number, "coordinate '" + tokens[k].substr(0, 32) + "' of vertex " +
                                     std::to_string(vertices) + " is not a finite number");
      }
      ++vertices;
    }
    else if(keyword == "f")
    {
      for(std::string w; words >> w && w[0] != '#';)
      {
        const std::string index_text = w.substr(0, w.find('/'));
        const bool negative = !index_text.empty() && index_text[0] == '-';
        std::size_t index = 0;
        if(!internal::parse_count(negative ? index_text.substr(1) : index_text, index))
          return malformed(number, "face " + std::to_string(faces) + ": vertex reference '" + w.substr(0, 32) +
                                     "' does not start with an integer index");
        if(index == 0)
          return malformed(number, "face " + std::to_string(faces) + ": vertex index 0 is invalid (OBJ counts from 1)");
        if(index > vertices)
          return malformed(number, "face " + std::to_string(faces) + ": vertex index " + (negative ? "-" : "") +
                                     std::to_string(index) + " refers to a vertex not defined before it (" +
                                     std::to_string(vertices) + " so far)");
        if(negative && relative_line == 0)
        {
          relative_line = number;
          vertices_at_relative = vertices;
        }
      }
      ++faces;
    }
  }
  if(in.bad())
  {
    check.result = Obj_check::malformed;
    check.problem = "read error";
    return check;
  }
  if(vertices == 0)
    return malformed(0, "the file has no vertex ('v' line)");
  if(faces == 0)
    return malformed(0, "the file has no face ('f' line)");
  if(relative_line != 0 && vertices_at_relative != vertices)
    return malformed(relative_line, "relative (negative) vertex indices followed by more vertices are not supported; "
                                    "use absolute indices");
  check.result = Obj_check::well_formed;
  check.vertices = vertices;
  check.faces = faces;
  return check;
}

} // namespace arap_tool

#endif // ARAP_DEFORM_IO_H
