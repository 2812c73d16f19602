// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// arap.read_selection and arap.read_transform: the Botsch08 readers of ARAP/IO/Botsch08.h.

#include "bindings.h"

#include <ARAP/IO/Botsch08.h>

#include <pybind11/numpy.h>

#include <cstdint>
#include <string>

namespace arap_python {

namespace py = pybind11;

void bind_readers(py::module_& m)
{
  py::register_exception<ARAP::IO::Format_error>(m, "FormatError", PyExc_ValueError);
  m.def(
    "read_selection",
    [](const std::string& path, std::size_t expected_vertices) {
      const std::vector<ARAP::IO::Selection_status> s = ARAP::IO::read_selection(path, expected_vertices);
      py::array_t<std::int8_t> out(py::ssize_t(s.size()));
      for(std::size_t i = 0; i < s.size(); ++i)
        out.mutable_data()[i] = static_cast<std::int8_t>(s[i]);
      return out;
    },
    py::arg("path"), py::arg("expected_vertices") = 0,
    "The statuses of a Botsch08 .sel file, one per vertex (int8): 0 fixed, 1 region of interest, 2 handle. "
    "roi = numpy.flatnonzero(s > 0), controls = numpy.flatnonzero(s == 2). Raises arap.FormatError (a "
    "ValueError) on a malformed file or a count other than expected_vertices (when not 0).");
  m.def(
    "read_transform",
    [](const std::string& path) {
      const Eigen::Matrix4d t = ARAP::IO::read_transform(path);
      py::array_t<double> out({py::ssize_t(4), py::ssize_t(4)});
      for(int i = 0; i < 4; ++i)
        for(int j = 0; j < 4; ++j)
          out.mutable_at(i, j) = t(i, j);
      return out;
    },
    py::arg("path"),
    "The 4x4 affine handle transform of a Botsch08 .def file (float64). Raises arap.FormatError (a ValueError) "
    "on a malformed file.");
}

} // namespace arap_python
