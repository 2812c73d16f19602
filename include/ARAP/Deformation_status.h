// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORMATION_STATUS_H
#define ARAP_DEFORMATION_STATUS_H

/// \file Deformation_status.h
/// Why a preprocess or a deformation failed, and the exception the one-off functions throw.

#include <stdexcept>
#include <cstddef>
#include <string>

namespace ARAP {

/// What went wrong, in the order the checks run.
enum class Deformation_status
{
  success = 0,
  empty_roi,            ///< the region of interest has no vertex
  non_triangle_face,    ///< a face touching the region of solution is not a triangle
  non_finite_input,     ///< a position or a target is NaN or infinite
  degenerate_element,   ///< a triangle (or tetrahedron) of the region has zero area (volume)
  unconstrained_region, ///< a connected free region has no fixed or control vertex: the system is singular
  factorization_failed, ///< the sparse factorization failed although the region is constrained
  non_finite_result     ///< the iteration produced a non-finite position; nothing was written
};

/// A short stable name for a status, as the command-line tool prints it.
inline const char* to_string(Deformation_status s)
{
  switch(s)
  {
    case Deformation_status::success: return "success";
    case Deformation_status::empty_roi: return "empty ROI";
    case Deformation_status::non_triangle_face: return "non-triangle face";
    case Deformation_status::non_finite_input: return "non-finite coordinate";
    case Deformation_status::degenerate_element: return "degenerate element";
    case Deformation_status::unconstrained_region: return "unconstrained free region";
    case Deformation_status::factorization_failed: return "factorization failed";
    case Deformation_status::non_finite_result: return "non-finite result";
  }
  return "unknown";
}

/// A status with the sentence that explains it to a user (which vertex, which face, what to do).
struct Deformation_report
{
  Deformation_status status = Deformation_status::success;
  std::string message;
  /// The point (solver) or vertex (front) the failure is about, when there is one.
  std::size_t index = static_cast<std::size_t>(-1);

  explicit operator bool() const { return status == Deformation_status::success; }

  static Deformation_report ok() { return Deformation_report(); }
  static Deformation_report failure(Deformation_status s, std::string m,
                                    std::size_t index = static_cast<std::size_t>(-1))
  {
    Deformation_report r;
    r.status = s;
    r.message = std::move(m);
    r.index = index;
    return r;
  }
};

/// The explanation of `Deformation_status::unconstrained_region` for vertex (or point) `v`.
inline std::string unconstrained_message(std::size_t v, const char* what = "vertex")
{
  return std::string("the free region containing ") + what + " " + std::to_string(v) +
         " has no fixed or control vertex (or is linked to one by zero-weight edges only), so its position is "
         "undetermined; add a control vertex to it or shrink the region of interest";
}

/// Thrown by the one-off functions when preprocessing or deformation fails; the mesh is left as it was.
class Deformation_error : public std::runtime_error
{
public:
  explicit Deformation_error(const Deformation_report& r)
    : std::runtime_error(r.message.empty() ? std::string(to_string(r.status)) : r.message), m_status(r.status)
  {}
  Deformation_status status() const { return m_status; }

private:
  Deformation_status m_status;
};

} // namespace ARAP

#endif // ARAP_DEFORMATION_STATUS_H
