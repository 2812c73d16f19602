// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// libFuzzer target: the .sel reader (ARAP::IO::read_selection). The first byte is the vertex count
// the selection must match (0: any count); the rest is the file. A Format_error is an accepted
// answer; anything else that escapes, or a result that breaks the reader's promise, is a bug.

#include <ARAP/IO/Botsch08.h>

#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size == 0)
    return 0;
  const std::size_t expected = data[0];
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  try
  {
    const std::vector<ARAP::IO::Selection_status> status = ARAP::IO::read_selection(in, expected, "fuzz.sel");
    if(expected != 0 && status.size() != expected)
    {
      std::fprintf(stderr, "read_selection returned %zu statuses for %zu vertices\n", status.size(), expected);
      std::abort();
    }
    for(ARAP::IO::Selection_status s : status)
      if(static_cast<int>(s) > 2)
      {
        std::fprintf(stderr, "read_selection returned the status %d\n", static_cast<int>(s));
        std::abort();
      }
  }
  catch(const ARAP::IO::Format_error& e)
  {
    if(std::string(e.what()).rfind("fuzz.sel", 0) != 0)
    {
      std::fprintf(stderr, "the message does not name the file: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}
