// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// libFuzzer target: the .def reader (ARAP::IO::read_transform). A Format_error is an accepted
// answer; a returned matrix must be what the reader promises: finite, affine, invertible.

#include <ARAP/IO/Botsch08.h>

#include <Eigen/LU>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try
  {
    const Eigen::Matrix4d m = ARAP::IO::read_transform(in, "fuzz.def");
    if(!m.allFinite() || m(3, 0) != 0 || m(3, 1) != 0 || m(3, 2) != 0 || m(3, 3) != 1)
    {
      std::fprintf(stderr, "read_transform returned a non-affine or non-finite matrix\n");
      std::abort();
    }
    const double det = m.topLeftCorner<3, 3>().determinant();
    if(!(det != 0) || !std::isfinite(det))
    {
      std::fprintf(stderr, "read_transform returned a singular matrix (det %g)\n", det);
      std::abort();
    }
  }
  catch(const ARAP::IO::Format_error& e)
  {
    if(std::string(e.what()).rfind("fuzz.def", 0) != 0)
    {
      std::fprintf(stderr, "the message does not name the file: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}
