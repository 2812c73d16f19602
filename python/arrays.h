// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_PYTHON_ARRAYS_H
#define ARAP_PYTHON_ARRAYS_H

// NumPy arguments read where they are: any memory order, any real or integer dtype, without a copy.
// Each argument is checked whole (shape, dtype, finiteness, index range) before anything reads it
// for real, so that a bad argument raises ValueError and changes nothing.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace arap_python {

namespace py = pybind11;

// A 1-D or 2-D array argument, read in place through its strides.
class Checked_array
{
public:
  // `object` is a NumPy array (kept as it is) or anything numpy.asarray() takes (lists: converted).
  // `name` is the argument's name in messages.
  Checked_array(py::handle object, std::string name);

  const std::string& name() const { return m_name; }
  std::size_t rows() const { return m_rows; }
  std::size_t cols() const { return m_cols; }

  // Shape (rows, 3) with finite real entries; `rows` == npos: any number of rows (at least one).
  Checked_array& points(std::size_t rows = npos);
  // An integer array of one dimension, each entry in [0, bound).
  Checked_array& indices(std::size_t bound);
  // Shape (rows, cols) with cols >= min_cols (or == exactly when exact), integer entries in [0, bound).
  Checked_array& index_rows(std::size_t bound, std::size_t min_cols, bool exact);
  // Shape (rows, cols) exactly, finite real entries.
  Checked_array& real_matrix(std::size_t rows, std::size_t cols);

  double real(std::size_t i, std::size_t j = 0) const;
  std::size_t index(std::size_t i, std::size_t j = 0) const { return static_cast<std::size_t>(integer(i, j)); }

  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

private:
  // An integer entry; unsigned values above the int64 range read as its maximum (out of any range).
  std::int64_t integer(std::size_t i, std::size_t j) const;
  const char* address(std::size_t i, std::size_t j) const;
  void require_2d(std::size_t rows, std::size_t cols, bool exact_cols);
  void require_real();
  void require_integer();
  [[noreturn]] void fail(const std::string& what) const;

  py::array m_array;
  std::string m_name;
  char m_kind = 0;
  std::size_t m_size = 0;
  std::size_t m_rows = 0, m_cols = 0;
  std::ptrdiff_t m_row_stride = 0, m_col_stride = 0;
};

} // namespace arap_python

#endif // ARAP_PYTHON_ARRAYS_H
