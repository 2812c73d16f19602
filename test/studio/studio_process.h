// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_TEST_STUDIO_PROCESS_H
#define ARAP_TEST_STUDIO_PROCESS_H

// The real arap_studio in a child process, on a free port, with the tests' stand-in page: its first
// line on standard output is the address the tests connect to.

#include "client.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace arap_studio_test {

class Studio_process
{
public:
  explicit Studio_process(const std::string& out_dir, const std::vector<std::string>& extra = {})
  {
    std::filesystem::remove_all(out_dir);
    int out[2];
    if(::pipe(out) != 0)
      throw std::runtime_error("pipe");
    std::vector<std::string> args{ARAP_STUDIO_EXE, "--port", "0", "--quiet", "--web-dir", ARAP_STUDIO_TEST_WEB,
                                  "--out-dir", out_dir};
    args.insert(args.end(), extra.begin(), extra.end());
    m_pid = ::fork();
    if(m_pid == 0)
    {
      ::dup2(out[1], 1);
      ::close(out[0]);
      ::close(out[1]);
      std::vector<char*> argv;
      for(std::string& a : args)
        argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(out[1]);
    std::string line;
    char c;
    while(::read(out[0], &c, 1) == 1 && c != '\n')
      line.push_back(c);
    ::close(out[0]);
    url = line;
    address = arap_studio::parse_address(url);
  }
  ~Studio_process()
  {
    ::kill(m_pid, SIGTERM);
    int status = 0;
    ::waitpid(m_pid, &status, 0);
  }
  Studio_process(const Studio_process&) = delete;
  Studio_process& operator=(const Studio_process&) = delete;

  // Whether the server is still running (nothing a test sent ended it).
  bool alive() const { return ::waitpid(m_pid, nullptr, WNOHANG) == 0; }

  std::string url;
  arap_studio::Studio_address address;

private:
  pid_t m_pid = -1;
};

} // namespace arap_studio_test

#endif // ARAP_TEST_STUDIO_PROCESS_H
