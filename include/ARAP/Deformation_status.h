// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORMATION_STATUS_H
#define ARAP_DEFORMATION_STATUS_H

/// \file Deformation_status.h
/// \brief Why a preprocess or a deformation failed, and the exception the one-off functions throw.

#include <stdexcept>
#include <cstddef>
#include <string>

namespace ARAP {

/// \brief What went wrong, in the order the checks run: the status of a `Deformation_report`, and of
/// the `Deformation_error` the one-off functions throw.
enum class Deformation_status
{
  success = 0,          ///< nothing went wrong
  empty_roi,            ///< the region of interest has no vertex
  non_triangle_face,    ///< a face touching the region of solution is not a triangle
  non_finite_input,     ///< a position or a target is NaN or infinite
  degenerate_element,   ///< a triangle (or tetrahedron) of the region has zero area (volume)
  unconstrained_region, ///< a connected free region has no fixed or control vertex: the system is singular
  factorization_failed, ///< the sparse factorization failed although the region is constrained
  non_finite_result,    ///< the iteration produced a non-finite position; nothing was written
  inconsistent_copies   ///< a vertex and its copy (`ARAP::parameters::vertex_copy_map`) have different statuses
};

/// \brief A short stable name for a status, as the command-line tool prints it.
///
/// Use it for logs and messages when a `Deformation_report` has no message of its own; the names do
/// not change between versions.
/// \param s the status.
/// \return a static string, e.g. `"empty ROI"` for `Deformation_status::empty_roi`, or `"unknown"`
/// for a value outside the enumeration.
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
    case Deformation_status::inconsistent_copies: return "inconsistent copies";
  }
  return "unknown";
}

/// \brief A status with the sentence that explains it to a user (which vertex, which face, what to do).
///
/// Returned by `Local_global_solver::factor()` and kept by the fronts, whose `last_report()` says why
/// the last `preprocess()` or `deform()` failed. A default-constructed report is a success.
struct Deformation_report
{
  /// What went wrong; `Deformation_status::success` if nothing did.
  Deformation_status status = Deformation_status::success;
  /// The explanation for a user, naming the vertex or the element and what to do; empty on success.
  std::string message;
  /// \brief The point (solver) or vertex (front) the failure is about, when there is one;
  /// `std::size_t(-1)` otherwise.
  std::size_t index = static_cast<std::size_t>(-1);

  /// \brief Whether the report is a success, so that a report can be tested like a `bool`:
  /// `if(Deformation_report r = solver.factor(...); !r) ...`.
  /// \return `status == Deformation_status::success`.
  explicit operator bool() const { return status == Deformation_status::success; }

  /// \brief The success report.
  /// \return a report with status `Deformation_status::success`, an empty message and no index.
  static Deformation_report ok() { return Deformation_report(); }
  /// \brief A failure report, as the solver and the builders make them.
  /// \param s what went wrong; not `Deformation_status::success`.
  /// \param m the sentence for the user.
  /// \param index the point or vertex the failure is about, `std::size_t(-1)` (default) if none.
  /// \return the report with these three members.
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

/// \brief The explanation of `Deformation_status::unconstrained_region` for vertex (or point) `v`.
///
/// The fronts use it to replace the solver's message, which names a dense point index, by one that
/// names the user's vertex.
/// \param v the index of a vertex (or point) of the unconstrained free region, as the user knows it.
/// \param what the word for `v` in the sentence (default `"vertex"`).
/// \return the sentence: the free region containing `v` has no fixed or control vertex, and how to
/// fix that (add a control vertex to it or shrink the region of interest).
inline std::string unconstrained_message(std::size_t v, const char* what = "vertex")
{
  return std::string("the free region containing ") + what + " " + std::to_string(v) +
         " has no fixed or control vertex (or is linked to one by zero-weight edges only), so its position is "
         "undetermined; add a control vertex to it or shrink the region of interest";
}

/// \brief Thrown by the one-off functions (`deform_surface()`, `deform_surface_through_volume()`) when
/// preprocessing or deformation fails; the mesh is left as it was.
///
/// `what()` is the report's message (or `to_string()` of its status when the message is empty), and
/// `status()` the status, to tell the failures apart without parsing the message.
class Deformation_error : public std::runtime_error
{
public:
  /// \brief The exception for a failed report.
  /// \param r the report of the failure; its message becomes `what()`.
  explicit Deformation_error(const Deformation_report& r)
    : std::runtime_error(r.message.empty() ? std::string(to_string(r.status)) : r.message), m_status(r.status)
  {}
  /// \brief What went wrong.
  /// \return the status of the report the exception was made from.
  Deformation_status status() const { return m_status; }

private:
  Deformation_status m_status;
};

} // namespace ARAP

#endif // ARAP_DEFORMATION_STATUS_H
