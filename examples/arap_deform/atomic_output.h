// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_ATOMIC_OUTPUT_H
#define ARAP_DEFORM_ATOMIC_OUTPUT_H

// All-or-nothing output files for arap_deform, and the registry of temporary files that a signal
// handler removes. No CGAL: test/tool/test_arap_deform_io.cpp compiles it in seconds.

#include <cerrno>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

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

} // namespace arap_tool

#endif // ARAP_DEFORM_ATOMIC_OUTPUT_H
