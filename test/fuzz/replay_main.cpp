// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// Runs a libFuzzer target over files without libFuzzer, so that the corpora and the regression
// inputs are replayed by CTest with any compiler (and under the sanitizer build). Arguments: files or
// directories (each file in a directory, in name order). Exits non-zero if an argument is missing
// or holds no input; a bug in the target aborts, which CTest reports as a failure.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv)
{
  namespace fs = std::filesystem;
  std::size_t inputs = 0;
  for(int a = 1; a < argc; ++a)
  {
    std::vector<fs::path> files;
    std::error_code ec;
    if(fs::is_directory(argv[a], ec))
    {
      for(const fs::directory_entry& e : fs::directory_iterator(argv[a]))
        if(e.is_regular_file())
          files.push_back(e.path());
      std::sort(files.begin(), files.end());
    }
    else if(fs::is_regular_file(argv[a], ec))
      files.push_back(argv[a]);
    else
    {
      std::fprintf(stderr, "%s: no such file or directory\n", argv[a]);
      return 2;
    }
    for(const fs::path& f : files)
    {
      std::ifstream in(f, std::ios::binary);
      const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      ++inputs;
    }
  }
  std::printf("%zu inputs replayed\n", inputs);
  return inputs == 0 ? 2 : 0;
}
