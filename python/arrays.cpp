// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "arrays.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

namespace arap_python {

namespace {

std::string shape_of(const py::array& a)
{
  std::ostringstream s;
  s << "(";
  for(py::ssize_t k = 0; k < a.ndim(); ++k)
    s << (k ? ", " : "") << a.shape(k);
  s << (a.ndim() == 1 ? ",)" : ")");
  return s.str();
}

template <class T>
T load(const char* p)
{
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

} // namespace

Checked_array::Checked_array(py::handle object, std::string name) : m_name(std::move(name))
{
  if(object.is_none())
    throw py::value_error(m_name + " is None; give a NumPy array");
  try
  {
    m_array = py::array::ensure(object);
  }
  catch(const py::error_already_set&)
  {
    m_array = py::array();
  }
  if(!m_array)
  {
    PyErr_Clear();
    throw py::value_error(m_name + " is not an array (a " + std::string(py::str(py::type::handle_of(object).attr("__name__"))) +
                          "); give a NumPy array");
  }
  const py::dtype dt = m_array.dtype();
  m_kind = dt.kind();
  m_size = static_cast<std::size_t>(dt.itemsize());
  if(!dt.attr("isnative").cast<bool>())
    fail("has a non-native byte order; convert it with .astype(its dtype.newbyteorder('='))");
  if(m_array.ndim() >= 1)
  {
    m_rows = static_cast<std::size_t>(m_array.shape(0));
    m_row_stride = m_array.strides(0);
  }
  if(m_array.ndim() == 2)
  {
    m_cols = static_cast<std::size_t>(m_array.shape(1));
    m_col_stride = m_array.strides(1);
  }
  else
    m_cols = 1;
}

void Checked_array::fail(const std::string& what) const
{
  throw py::value_error(m_name + " " + what);
}

void Checked_array::require_2d(std::size_t rows, std::size_t cols, bool exact_cols)
{
  const bool shape_ok = m_array.ndim() == 2 && (rows == npos ? m_rows > 0 : m_rows == rows) &&
                        (exact_cols ? m_cols == cols : m_cols >= cols);
  if(!shape_ok)
  {
    std::string wanted = "(" + (rows == npos ? std::string("n") : std::to_string(rows)) + ", " +
                         (exact_cols ? std::to_string(cols) : "k >= " + std::to_string(cols)) + ")";
    fail("has shape " + shape_of(m_array) + "; it must have shape " + wanted);
  }
}

void Checked_array::require_real()
{
  const bool ok = (m_kind == 'f' && (m_size == 4 || m_size == 8)) || (m_kind == 'i' || m_kind == 'u');
  if(!ok)
    fail("has dtype " + std::string(py::str(m_array.dtype())) + "; it must hold real numbers (float64 preferred)");
}

void Checked_array::require_integer()
{
  const bool ok = (m_kind == 'i' || m_kind == 'u') && (m_size == 1 || m_size == 2 || m_size == 4 || m_size == 8);
  if(!ok && !(m_kind == 'f' && m_rows * m_cols == 0))
    fail("has dtype " + std::string(py::str(m_array.dtype())) + "; it must hold integers (int32 or int64)");
}

Checked_array& Checked_array::points(std::size_t rows)
{
  require_2d(rows, 3, true);
  require_real();
  for(std::size_t i = 0; i < m_rows; ++i)
    for(std::size_t j = 0; j < 3; ++j)
      if(!std::isfinite(real(i, j)))
      {
        std::ostringstream m;
        m << "row " << i << " has a non-finite coordinate (" << real(i, 0) << ", " << real(i, 1) << ", " << real(i, 2)
          << ")";
        fail(m.str());
      }
  return *this;
}

Checked_array& Checked_array::real_matrix(std::size_t rows, std::size_t cols)
{
  if(cols == 1 && m_array.ndim() == 1)
  {
    if(m_rows != rows)
      fail("has shape " + shape_of(m_array) + "; it must have shape (" + std::to_string(rows) + ",)");
  }
  else
    require_2d(rows, cols, true);
  require_real();
  for(std::size_t i = 0; i < m_rows; ++i)
    for(std::size_t j = 0; j < m_cols; ++j)
      if(!std::isfinite(real(i, j)))
        fail("has a non-finite entry at " + std::to_string(i) + (cols > 1 ? ", " + std::to_string(j) : std::string()));
  return *this;
}

Checked_array& Checked_array::indices(std::size_t bound)
{
  if(m_array.ndim() != 1)
    fail("has shape " + shape_of(m_array) + "; it must be one-dimensional (a list of vertex indices)");
  require_integer();
  for(std::size_t i = 0; i < m_rows; ++i)
  {
    const std::int64_t v = integer(i, 0);
    if(v < 0 || static_cast<std::uint64_t>(v) >= bound)
      fail("has index " + std::to_string(v) + " at position " + std::to_string(i) + "; indices must be in [0, " +
           std::to_string(bound) + ")");
  }
  return *this;
}

Checked_array& Checked_array::index_rows(std::size_t bound, std::size_t min_cols, bool exact)
{
  require_2d(npos, min_cols, exact);
  require_integer();
  for(std::size_t i = 0; i < m_rows; ++i)
    for(std::size_t j = 0; j < m_cols; ++j)
    {
      const std::int64_t v = integer(i, j);
      if(v < 0 || static_cast<std::uint64_t>(v) >= bound)
        fail("row " + std::to_string(i) + " has index " + std::to_string(v) + "; indices must be in [0, " +
             std::to_string(bound) + ")");
    }
  return *this;
}

const char* Checked_array::address(std::size_t i, std::size_t j) const
{
  return static_cast<const char*>(m_array.data()) + std::ptrdiff_t(i) * m_row_stride + std::ptrdiff_t(j) * m_col_stride;
}

double Checked_array::real(std::size_t i, std::size_t j) const
{
  const char* p = address(i, j);
  if(m_kind == 'f')
    return m_size == 8 ? load<double>(p) : double(load<float>(p));
  return double(integer(i, j));
}

std::int64_t Checked_array::integer(std::size_t i, std::size_t j) const
{
  const char* p = address(i, j);
  if(m_kind == 'i')
    switch(m_size)
    {
      case 1: return load<std::int8_t>(p);
      case 2: return load<std::int16_t>(p);
      case 4: return load<std::int32_t>(p);
      default: return load<std::int64_t>(p);
    }
  switch(m_size)
  {
    case 1: return load<std::uint8_t>(p);
    case 2: return load<std::uint16_t>(p);
    case 4: return load<std::uint32_t>(p);
    default:
    {
      const std::uint64_t v = load<std::uint64_t>(p);
      return v > std::uint64_t((std::numeric_limits<std::int64_t>::max)()) ? (std::numeric_limits<std::int64_t>::max)()
                                                                          : std::int64_t(v);
    }
  }
}

} // namespace arap_python
