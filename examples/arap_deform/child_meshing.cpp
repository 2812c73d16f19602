// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The child process of the volume paths and the format of what it sends back (child_meshing.h).
//
// The format, in the machine's byte order (parent and child are one executable): the magic
// "ARAPMESH", a 32-bit version, the 64-bit length of the rest, then a kind byte: 0 a result, 1 an
// ARAP::Tetrahedralization_error (reason, code, message), 2 std::invalid_argument, 3
// std::bad_alloc, 4 any other exception (each with its message). A result is the tetrahedral mesh
// (point count, coordinates as the doubles' bytes, cell count, four indices each), the mesher's report,
// for the wrap path the vertex mapping and the wrap's report, then the child's peak memory. Sizes
// are 64-bit, strings a length and their bytes; every count is checked against the bytes left
// before anything is allocated, so a short or damaged message is an error, never a guess.

#include "child_meshing.h"

#include <sys/resource.h>

namespace arap_tool {

double peak_memory_mb()
{
  struct rusage usage;
  return ::getrusage(RUSAGE_SELF, &usage) == 0 ? double(usage.ru_maxrss) / 1024 : 0.0;
}

} // namespace arap_tool

#if defined(ARAP_TETGEN_ENABLED)
#include "tool.h"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>
#include <stdexcept>

#include <fcntl.h>
#include <string.h> // strsignal (POSIX)
#include <sys/wait.h>
#include <unistd.h>

namespace arap_tool {
namespace {

bool meshing_in_process = false;

const char magic[8] = {'A', 'R', 'A', 'P', 'M', 'E', 'S', 'H'};
const std::uint32_t format_version = 2;
const std::size_t header_size = sizeof magic + sizeof(std::uint32_t) + sizeof(std::uint64_t);

enum Kind : unsigned char
{
  kind_result = 0,
  kind_tetrahedralization_error = 1,
  kind_invalid_argument = 2,
  kind_bad_alloc = 3,
  kind_other_error = 4
};

class Writer
{
public:
  template <class T>
  void raw(const T& v)
  {
    const char* p = reinterpret_cast<const char*>(&v);
    bytes.append(p, sizeof v);
  }
  void u64(std::size_t v) { raw(std::uint64_t(v)); }
  void f64(double v) { raw(v); }
  void str(const std::string& s)
  {
    u64(s.size());
    bytes += s;
  }
  std::string bytes;
};

class Reader
{
public:
  Reader(const std::string& bytes, std::size_t at) : m_bytes(bytes), m_at(at) {}
  template <class T>
  T raw(const char* what)
  {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, m_bytes.data() + m_at, sizeof v);
    m_at += sizeof v;
    return v;
  }
  std::size_t u64(const char* what) { return static_cast<std::size_t>(raw<std::uint64_t>(what)); }
  double f64(const char* what) { return raw<double>(what); }
  std::string str(const char* what)
  {
    const std::size_t n = count(1, what);
    std::string s = m_bytes.substr(m_at, n);
    m_at += n;
    return s;
  }
  // A count of items of `item_size` bytes each that the rest of the message can hold.
  std::size_t count(std::size_t item_size, const char* what)
  {
    const std::size_t n = u64(what);
    if(n > (m_bytes.size() - m_at) / item_size)
      throw Malformed_result{std::string("it ends inside ") + what};
    return n;
  }
  void finish() const
  {
    if(m_at != m_bytes.size())
      throw Malformed_result{std::to_string(m_bytes.size() - m_at) + " bytes follow the result"};
  }

private:
  void need(std::size_t n, const char* what) const
  {
    if(m_bytes.size() - m_at < n)
      throw Malformed_result{std::string("it ends inside ") + what};
  }
  const std::string& m_bytes;
  std::size_t m_at;
};

void write_report(Writer& w, const ARAP::Tetrahedralization_report& r)
{
  w.str(r.mesher);
  w.str(r.switches);
  w.u64(r.surface_vertices);
  w.u64(r.vertices);
  w.u64(r.cells);
  w.f64(r.seconds);
}

ARAP::Tetrahedralization_report read_report(Reader& r)
{
  ARAP::Tetrahedralization_report t;
  t.mesher = r.str("the mesher's name");
  t.switches = r.str("the mesher's switches or criteria");
  t.surface_vertices = r.u64("the mesher's report");
  t.vertices = r.u64("the mesher's report");
  t.cells = r.u64("the mesher's report");
  t.seconds = r.f64("the mesher's report");
  return t;
}

void write_indices(Writer& w, const std::vector<std::size_t>& v)
{
  w.u64(v.size());
  for(std::size_t i : v)
    w.u64(i);
}

std::vector<std::size_t> read_indices(Reader& r, const char* what)
{
  std::vector<std::size_t> v(r.count(sizeof(std::uint64_t), what));
  for(std::size_t& i : v)
    i = r.u64(what);
  return v;
}

std::string result_payload(const Meshing_result& m)
{
  Writer w;
  w.raw(static_cast<unsigned char>(kind_result));
  w.raw(static_cast<unsigned char>(m.through_wrap));
  w.u64(m.volume.number_of_vertices());
  for(const auto& p : m.volume.points())
  {
    w.f64(p.x());
    w.f64(p.y());
    w.f64(p.z());
  }
  w.u64(m.volume.number_of_cells());
  for(const auto& cell : m.volume.cells())
    for(std::size_t v : cell)
      w.u64(v);
  write_report(w, m.meshing);
  if(m.through_wrap)
  {
    write_indices(w, m.vertex_of);
    const ARAP::Wrap_report& r = m.wrap;
    w.f64(r.alpha);
    w.f64(r.offset);
    w.u64(r.wrap_vertices);
    w.u64(r.wrap_faces);
    w.f64(r.wrap_seconds);
    write_report(w, r.meshing);
    w.u64(r.embedded.size());
    for(const ARAP::Wrap_embedding& e : r.embedded)
    {
      w.u64(e.input_vertex);
      for(std::size_t v : e.tet)
        w.u64(v);
      for(double x : e.weights)
        w.f64(x);
    }
    w.u64(r.flat_cells);
    write_indices(w, r.isolated);
  }
  w.f64(m.peak_memory_mb);
  return w.bytes;
}

} // namespace

Meshing_result decode_meshing_result(const std::string& bytes, bool through_wrap)
{
  if(bytes.size() < header_size)
    throw Malformed_result{"it is " + std::to_string(bytes.size()) + " bytes long, shorter than its header"};
  if(std::memcmp(bytes.data(), magic, sizeof magic) != 0)
    throw Malformed_result{"it does not start with the format's magic"};
  Reader header(bytes, sizeof magic);
  const std::uint32_t version = header.raw<std::uint32_t>("the header");
  if(version != format_version)
    throw Malformed_result{"it is of version " + std::to_string(version) + ", not " + std::to_string(format_version)};
  const std::size_t length = header.u64("the header");
  if(length != bytes.size() - header_size)
    throw Malformed_result{"its header announces " + std::to_string(length) + " bytes and " +
                    std::to_string(bytes.size() - header_size) + " came"};
  Reader r(bytes, header_size);
  const unsigned char kind = r.raw<unsigned char>("the kind");
  switch(kind)
  {
  case kind_result:
    break;
  case kind_tetrahedralization_error: {
    typedef ARAP::Tetrahedralization_error Error;
    const auto reason = r.raw<std::uint32_t>("the error");
    const auto code = r.raw<std::int32_t>("the error");
    std::string message = r.str("the error's message");
    r.finish();
    if(reason > std::uint32_t(Error::out_of_range))
      throw Malformed_result{"it names the unknown reason " + std::to_string(reason)};
    throw Error(static_cast<Error::Reason>(reason), message, code);
  }
  case kind_invalid_argument: {
    std::string message = r.str("the error's message");
    r.finish();
    throw std::invalid_argument(message);
  }
  case kind_bad_alloc:
    r.finish();
    throw std::bad_alloc();
  case kind_other_error: {
    std::string message = r.str("the error's message");
    r.finish();
    throw std::runtime_error(message);
  }
  default:
    throw Malformed_result{"it is of the unknown kind " + std::to_string(kind)};
  }

  Meshing_result m;
  m.through_wrap = r.raw<unsigned char>("the path") != 0;
  if(m.through_wrap != through_wrap)
    throw Malformed_result{"it is of the other volume path"};
  const std::size_t points = r.count(3 * sizeof(double), "the points");
  std::vector<Tet_mesh::Point_3> p;
  p.reserve(points);
  for(std::size_t i = 0; i < points; ++i)
  {
    const double x = r.f64("the points"), y = r.f64("the points"), z = r.f64("the points");
    p.emplace_back(x, y, z);
  }
  std::vector<Tet_mesh::Cell> cells(r.count(4 * sizeof(std::uint64_t), "the tetrahedra"));
  for(Tet_mesh::Cell& cell : cells)
    for(std::size_t& v : cell)
      if((v = r.u64("the tetrahedra")) >= points)
        throw Malformed_result{"a tetrahedron has the vertex " + std::to_string(v) + " of " + std::to_string(points)};
  m.volume = Tet_mesh(std::move(p), std::move(cells));
  m.meshing = read_report(r);
  if(m.through_wrap)
  {
    m.vertex_of = read_indices(r, "the vertex mapping");
    ARAP::Wrap_report& w = m.wrap;
    w.alpha = r.f64("the wrap's report");
    w.offset = r.f64("the wrap's report");
    w.wrap_vertices = r.u64("the wrap's report");
    w.wrap_faces = r.u64("the wrap's report");
    w.wrap_seconds = r.f64("the wrap's report");
    w.meshing = read_report(r);
    w.embedded.resize(r.count(9 * sizeof(std::uint64_t), "the embedded vertices"));
    for(ARAP::Wrap_embedding& e : w.embedded)
    {
      e.input_vertex = r.u64("the embedded vertices");
      for(std::size_t& v : e.tet)
        v = r.u64("the embedded vertices");
      for(double& x : e.weights)
        x = r.f64("the embedded vertices");
    }
    w.flat_cells = r.u64("the wrap's report");
    w.isolated = read_indices(r, "the isolated vertices");
  }
  m.peak_memory_mb = r.f64("the peak memory");
  r.finish();
  return m;
}

namespace {

std::string framed(const std::string& payload)
{
  Writer w;
  w.bytes.append(magic, sizeof magic);
  w.raw(format_version);
  w.u64(payload.size());
  return w.bytes + payload;
}

std::string encode_error(Kind kind, const char* message, const ARAP::Tetrahedralization_error* e = nullptr)
{
  Writer w;
  w.raw(static_cast<unsigned char>(kind));
  if(e)
  {
    w.raw(static_cast<std::uint32_t>(e->reason()));
    w.raw(static_cast<std::int32_t>(e->tetgen_code()));
  }
  if(kind != kind_bad_alloc)
    w.str(message);
  return w.bytes;
}

bool write_all(int fd, const std::string& bytes)
{
  std::size_t done = 0;
  while(done < bytes.size())
  {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if(n < 0 && errno == EINTR)
      continue;
    if(n <= 0)
      return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// The child: meshes, sends the result or the exception, and leaves with _exit (no exit handler or
// destructor of the parent's state runs twice). Exit status 0 once everything was written.
[[noreturn]] void run_child(int fd, bool quiet, bool through_wrap, const std::function<void(Meshing_result&)>& meshing)
{
  const int out = quiet ? ::open("/dev/null", O_WRONLY) : ::dup(STDERR_FILENO);
  if(out >= 0)
    ::dup2(out, STDOUT_FILENO);
  std::string payload;
  try
  {
    Meshing_result m;
    m.through_wrap = through_wrap;
    meshing(m);
    m.peak_memory_mb = peak_memory_mb();
    payload = result_payload(m);
  }
  catch(const ARAP::Tetrahedralization_error& e)
  {
    payload = encode_error(kind_tetrahedralization_error, e.what(), &e);
  }
  catch(const std::invalid_argument& e)
  {
    payload = encode_error(kind_invalid_argument, e.what());
  }
  catch(const std::bad_alloc&)
  {
    payload = encode_error(kind_bad_alloc, "");
  }
  catch(const std::exception& e)
  {
    payload = encode_error(kind_other_error, e.what());
  }
  std::fflush(stdout);
  ::_exit(write_all(fd, framed(payload)) ? 0 : 2);
}

} // namespace

std::string encode_meshing_result(const Meshing_result& m) { return framed(result_payload(m)); }

void set_meshing_in_process(bool in_process) { meshing_in_process = in_process; }

Meshing_result mesh_in_child(const std::string& context, const std::string& what, const std::string& hint, bool quiet,
                             bool through_wrap, const std::function<void(Meshing_result&)>& meshing)
{
  if(meshing_in_process)
  {
    Meshing_result m;
    m.through_wrap = through_wrap;
    meshing(m);
    return m;
  }
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  int fds[2];
  if(::pipe2(fds, O_CLOEXEC) != 0)
    throw Tool_error{exit_internal, context + "cannot open a pipe for " + what + ": " + std::strerror(errno)};
  const pid_t child = ::fork();
  if(child < 0)
  {
    const int error = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw Tool_error{exit_internal, context + "cannot start a process for " + what + ": " + std::strerror(error)};
  }
  if(child == 0)
  {
    ::close(fds[0]);
    run_child(fds[1], quiet, through_wrap, meshing);
  }
  ::close(fds[1]);
  // Read to the end before waiting: a result larger than the pipe's buffer blocks the child until read.
  std::string bytes;
  int read_error = 0;
  char buffer[1 << 16];
  for(;;)
  {
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if(n < 0 && errno == EINTR)
      continue;
    if(n < 0)
      read_error = errno;
    if(n <= 0)
      break;
    bytes.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while(::waitpid(child, &status, 0) < 0)
    if(errno != EINTR)
      throw Tool_error{exit_internal, context + "lost the process running " + what + ": " + std::strerror(errno)};
  if(!(WIFEXITED(status) && WEXITSTATUS(status) == 0))
  {
    const std::string how = WIFSIGNALED(status)
                              ? "signal " + std::to_string(WTERMSIG(status)) + ", " + ::strsignal(WTERMSIG(status))
                              : "exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    throw Tool_error{exit_deform, context + what + " crashed on this surface (" + how +
                                    "); nothing was written; " + hint};
  }
  if(read_error != 0)
    throw Tool_error{exit_deform, context + "cannot read the result of " + what + " from its process: " +
                                    std::strerror(read_error) + "; nothing was written"};
  try
  {
    return decode_meshing_result(bytes, through_wrap);
  }
  catch(const Malformed_result& m)
  {
    throw Tool_error{exit_deform, context + "the process running " + what +
                                    " sent back an incomplete or malformed result (" + m.why +
                                    "); nothing was written"};
  }
}

} // namespace arap_tool

#endif // ARAP_TETGEN_ENABLED
