// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_DISTANCE_RULE_H
#define ARAP_INTERNAL_DISTANCE_RULE_H

/// \file Solver/internal/Distance_rule.h
/// \brief The distance stopping rule (`Solver_options::converge_to`): the estimated distance of the
/// current positions to the minimum, as a fraction of the bounding-box diagonal, from the lengths of
/// the rounds' steps.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace ARAP {
namespace internal {

/// The largest point displacement between two vectors of free positions (`gather_free()`'s layout:
/// three coordinates per point): a max-norm over points, so that neither the vertex count nor the
/// mesh's scale (once divided by the diagonal) changes it.
inline double largest_point_move(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b)
{
  double m = 0;
  for(Eigen::Index i = 0; i + 2 < a.size(); i += 3)
    m = (std::max)(m, (a.segment<3>(i) - b.segment<3>(i)).squaredNorm());
  return std::sqrt(m);
}

/// The largest point length of a vector of free displacements (`gather_free()`'s layout).
inline double largest_point_length(const Eigen::Ref<const Eigen::VectorXd>& d)
{
  double m = 0;
  for(Eigen::Index i = 0; i + 2 < d.size(); i += 3)
    m = (std::max)(m, d.segment<3>(i).squaredNorm());
  return std::sqrt(m);
}

/// The bounding-box diagonal of `points`, the length the rule's distances are fractions of; 1 if the
/// points are all equal (or none), so that a fraction stays defined.
template <class Positions>
double bounding_box_diagonal(const Positions& points)
{
  if(points.empty())
    return 1.0;
  Eigen::Vector3d lo = points.front(), hi = points.front();
  for(const auto& p : points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double d = (hi - lo).norm();
  return d > 0 && std::isfinite(d) ? d : 1.0;
}

/// The estimate after each round. A round moves the free points by `move` (largest point
/// displacement over the diagonal). If the rounds contract at the rate rho, the points still have to
/// move move * rho / (1 - rho): that is the estimated distance. rho is the largest ratio of
/// successive moves over the last `window` rounds (the larger of the last two alone between two
/// whole Newton steps, whose convergence is quadratic, so that they bound the next ones; a Newton
/// step after another kind of round may still be far from that regime), capped at `max_rate` so
/// that a round whose step grew does not make the estimate infinite. Before two rounds there is no
/// rate, and the estimate is infinite; until the window is full (and between Newton steps, until two
/// ratios are known) the rate counts as `max_rate`: the first rounds' ratios say little about the
/// rate that follows (the first round takes the points from rest to near the handles, and its next
/// round may move a thousandth of that on a surface that then converges slowly).
///
/// A rate read from a few accelerated rounds can be far too small: an extrapolated step that stalls
/// moves little whatever the distance. The plain round's residual bounds that from below: a
/// contraction G's fixed point x* is at least |G(x) - x| / (1 + rho) >= |G(x) - x| / 2 away from x,
/// so the new positions, `move` from x, are at least half the residual minus the move away from it.
/// The estimate is never below that bound when the round knows its residual.
class Distance_estimate
{
public:
  /// The number of ratios the rate of a first-order round is the largest of.
  static constexpr std::size_t window = 5;
  /// The largest rate: a rate of 1 or more (a step that grew) counts as this.
  static constexpr double max_rate = 0.999;

  explicit Distance_estimate(double diagonal) : m_diagonal(diagonal) {}

  /// The length that a distance of 1 is.
  double diagonal() const { return m_diagonal; }

  /// A round moved the free points by at most `move` (a length); `quadratic` if it was a whole
  /// Newton step; `start_residual` is the largest point length of x - G(x) at the round's start,
  /// `end_residual` at its result (negative or NaN: not known). A contraction's fixed point is at
  /// least half the residual away from the result too, so the estimate is never below that.
  void add_round(double move, bool quadratic, double start_residual = -1.0, double end_residual = -1.0)
  {
    const bool newton_pair = quadratic && m_last_quadratic;
    m_last_quadratic = quadratic;
    const double m = move / m_diagonal;
    if(m_rounds > 0)
    {
      const double ratio = m_last > 0 ? m / m_last : 0.0;
      m_ratios.push_back(std::isfinite(ratio) ? ratio : max_rate);
      if(m_ratios.size() > window)
        m_ratios.erase(m_ratios.begin());
    }
    m_last = m;
    ++m_rounds;
    if(m_ratios.empty())
    {
      m_estimate = m == 0 ? 0.0 : std::numeric_limits<double>::infinity();
      return;
    }
    // Between Newton steps, the larger of the last two ratios: steps that alternate long and short
    // are not yet quadratic convergence, though every other ratio is small.
    const bool rate_known = m_ratios.size() >= (newton_pair ? 2 : window);
    const double rate = !rate_known ? max_rate
                        : newton_pair ? (std::max)(m_ratios.back(), m_ratios[m_ratios.size() - 2])
                                      : *std::max_element(m_ratios.begin(), m_ratios.end());
    const double rho = (std::min)(rate, max_rate);
    m_estimate = m * rho / (1.0 - rho);
    if(start_residual > 0)
      m_estimate = (std::max)(m_estimate, 0.5 * start_residual / m_diagonal - m);
    if(end_residual > 0)
      m_estimate = (std::max)(m_estimate, 0.5 * end_residual / m_diagonal);
  }

  /// The estimated distance to the minimum over the diagonal, after the last round.
  double estimate() const { return m_estimate; }
  /// A bound on the distance known otherwise (over the diagonal) raises the estimate to it.
  void raise_to(double distance) { m_estimate = (std::max)(m_estimate, distance); }
  /// The last round's move over the diagonal.
  double last_move() const { return m_last; }

private:
  double m_diagonal;
  double m_last = 0;
  double m_estimate = std::numeric_limits<double>::infinity();
  std::size_t m_rounds = 0;
  bool m_last_quadratic = false;
  std::vector<double> m_ratios;
};

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_DISTANCE_RULE_H
