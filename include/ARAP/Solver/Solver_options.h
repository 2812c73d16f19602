// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_SOLVER_OPTIONS_H
#define ARAP_SOLVER_OPTIONS_H

/// \file Solver/Solver_options.h
/// \brief The options and the report of `Local_global_solver`, without the solver: what the named
/// parameters (`parameters.h`) and the fronts' signatures need.

#include <ARAP/Deformation_status.h>

#include <functional>
#include <vector>

namespace ARAP {

/// \brief How the smoothness term of smooth-rotation energies reads the neighbours' rotations in a
/// local step.
enum class Smooth_rotation_update
{
  jacobi,      ///< neighbours' rotations of the previous iteration: order-independent, parallel
  gauss_seidel ///< in place, in cell order: CGAL's SRE_ARAP (cells that do not read each other go together)
};

/// \brief How `Local_global_solver::run()` iterates.
enum class Acceleration
{
  none,     ///< plain local-global rounds: CGAL's iteration, equal to it
  anderson, ///< Anderson acceleration of the local-global map with an energy safeguard (Peng et al. 2018)
  /// L-BFGS on the energy with the rotations minimised out, the Laplacian as its initial Hessian and a
  /// backtracking line search (Liu, Bouaziz and Kavan 2017, "Quasi-Newton Methods for Real-time
  /// Simulation of Hyperelastic Materials"). Energies with a smoothness term run `anderson` instead:
  /// their rotations have no closed-form minimiser, so the energy's gradient is not at hand.
  lbfgs,
  /// `lbfgs` rounds that turn into Newton rounds on that energy once its exact Hessian (the Laplacian
  /// minus the rotations' curvature, from each cell's singular values) is positive definite, with a
  /// backtracking line search. A Newton round factors a matrix of 3x3 blocks over the free points
  /// (nine times the entries of the Laplacian and more fill, so many times a plain round's
  /// factorization in time and memory), so it pays where the other rounds crawl, as on flat surfaces
  /// bent out of their plane.
  /// Energies with a smoothness term run `anderson` instead.
  newton,
  /// Truncated Newton rounds that never refactor: each solves Newton's system on that energy's exact
  /// Hessian by conjugate gradients preconditioned with the Laplacian's factorization (the one every
  /// round uses), the Hessian applied cell by cell without being assembled, to a tolerance that
  /// tightens as the gradient falls (Eisenstat and Walker), stopping on a direction of negative
  /// curvature (Steihaug), with the energy's backtracking line search. A round costs a few plain
  /// rounds and no memory beyond a few vectors. Energies with a smoothness term run `anderson`
  /// instead.
  newton_krylov,
  /// The method that reaches the minimum soonest for the energy: `newton_krylov` for energies
  /// without a smoothness term, `anderson` for those with one. Meant with the distance rule
  /// (`Solver_options::converge_to`).
  automatic
};

/// \brief Why `Local_global_solver::run()` stopped (`Run_report::stop`).
enum class Stop_reason
{
  budget,      ///< it ran every round it was given (no rule held, or none was asked)
  energy_rule, ///< CGAL's rule: the relative energy change fell below the tolerance
  distance_rule, ///< the estimated distance to the minimum fell below `Solver_options::converge_to`
  failed,      ///< a round failed (`Run_report::status` says why)
  interrupted  ///< `Solver_options::interrupt` returned true between two rounds
};

/// \brief A short stable name for a stop reason, as the command-line tool prints it in its stats:
/// `"budget"`, `"energy_rule"`, `"distance_rule"`, `"failed"`, `"interrupted"`.
/// \param r the reason.
/// \return a static string.
inline const char* to_string(Stop_reason r)
{
  switch(r)
  {
    case Stop_reason::budget: return "budget";
    case Stop_reason::energy_rule: return "energy_rule";
    case Stop_reason::distance_rule: return "distance_rule";
    case Stop_reason::failed: return "failed";
    case Stop_reason::interrupted: return "interrupted";
  }
  return "unknown";
}

/// \brief What `preprocess()` does with a connected part of free vertices that reaches no fixed
/// vertex, no control vertex and no soft constraint (a separate component of a multi-part model,
/// say), whose position the energy leaves undetermined.
enum class Unconstrained_parts
{
  fail, ///< preprocessing fails with `Deformation_status::unconstrained_region` (CGAL's behaviour, the default)
  keep  ///< the part's vertices are held where they are, as if fixed; `kept_parts()` counts them
};

/// \brief What `Local_global_solver::factor()` does with energy terms of negative weight.
///
/// Cotangent weights are negative at obtuse angles (spokes-and-rims on obtuse triangles; every volume
/// energy at obtuse dihedral angles); the Laplacian usually stays positive definite, but a cell whose
/// terms are not all non-negative has an energy that is not bounded below, so the iteration can fold
/// it.
enum class Negative_weights
{
  keep, ///< use the weights as the builder made them (CGAL's behaviour, and the default)
  clamp ///< replace each negative term weight by 0 before factoring (robust, no longer CGAL-equal)
};

/// \brief The term weights `Local_global_solver::factor()` saw; `Local_global_solver::weights()`.
struct Weight_summary
{
  std::size_t terms = 0;    ///< weighted-edge terms (an edge counts once per cell that has it)
  std::size_t negative = 0; ///< terms whose weight the builder made negative
  std::size_t clamped = 0;  ///< of those, set to 0 (`Negative_weights::clamp`)
  double most_negative = 0; ///< the smallest weight, 0 if none is negative
};

/// \brief Options of `Local_global_solver`, with their defaults.
struct Solver_options
{
  /// Plain rounds (CGAL's iteration) or accelerated ones.
  Acceleration acceleration = Acceleration::none;
  /// Number of previous rounds Anderson acceleration combines.
  unsigned anderson_depth = 5;
  /// Number of previous steps L-BFGS keeps (`Acceleration::lbfgs`).
  unsigned lbfgs_depth = 5;
  /// Threads of the local step, the right-hand side and the triangular solves: 0 uses every core, 1
  /// the calling thread.
  /// The result does not depend on it.
  unsigned threads = 0;
  /// Update order of the smooth-rotation term (ignored by energies without one).
  Smooth_rotation_update smooth_update = Smooth_rotation_update::jacobi;
  /// What `factor()` does with negative term weights; read by `factor()` only.
  Negative_weights negative_weights = Negative_weights::keep;
  /// \brief The distance rule (@ref acceleration "the acceleration page"): 0 (default) stops on CGAL's
  /// relative-energy rule with `run()`'s tolerance; D > 0 stops, whatever the acceleration, only
  /// when the estimated distance of the positions to the minimum is at most D times the bounding-box
  /// diagonal of the rest positions (`run()`'s tolerance is then not read).
  ///
  /// `recommended_converge_to` (1e-4) is the documented default for accelerated runs, and the
  /// command-line tool's.
  double converge_to = 0;
  /// \brief If not empty, called between rounds, from the second round on; when it returns true the
  /// run stops there, with the positions and rotations of the rounds done (`Stop_reason::interrupted`,
  /// not converged).
  ///
  /// An interactive editor runs one long run after the input stops, so that the acceleration keeps
  /// its history, and cuts it short when new input arrives; a run of many calls of a few rounds each
  /// starts the history again at every call. It is not called after the first round, which an
  /// accelerated run takes plain to start from. It must be cheap (an atomic flag, a clock); the
  /// result does not depend on it otherwise.
  std::function<bool()> interrupt;
  /// \brief Whether `interrupt` is also asked inside a round, between the conjugate-gradient steps
  /// of a truncated Newton round (`Acceleration::newton_krylov`, and `automatic` when it runs it),
  /// whose solve may take hundreds of steps, each about a plain round's cost.
  ///
  /// Off (the default), a round always runs to its end. On, an interrupt inside a round ends the run
  /// without that round (the positions and rotations of the rounds before it, so that a run may then
  /// end after its first round; `Stop_reason::interrupted`), or, in the solve that certifies a stop
  /// of the distance rule, after the round just taken, not converged. An editor turns it on so that
  /// new input never waits for a long solve.
  bool interrupt_inside_rounds = false;
};

/// \brief The distance rule's recommended bound, for accelerated runs (`Solver_options::converge_to`):
/// 1e-4 of the bounding-box diagonal, well below what the eye sees and what a drag needs.
constexpr double recommended_converge_to = 1e-4;

/// \brief A run policy: how many rounds at most, which stopping rule, which acceleration.
struct Run_policy
{
  unsigned iterations;       ///< the most rounds a run may take
  double tolerance;          ///< CGAL's relative-energy rule, read when `converge_to` is 0
  double converge_to;        ///< the distance rule's bound (`Solver_options::converge_to`); 0: off
  Acceleration acceleration; ///< the rounds' acceleration
};

/// \brief "CGAL's `deform()`": 5 plain rounds at most, stopped by the relative-energy rule at 1e-4, as
/// `CGAL::Surface_mesh_deformation`. The defaults of the fronts' `deform()`, of `deform_surface()` and
/// of `deform_surface_through_volume()` and its siblings, so that ported code runs as it did.
constexpr Run_policy cgal_deform_policy{5, 1e-4, 0, Acceleration::none};

/// \brief "To the answer": the distance rule at `recommended_converge_to` with the automatic
/// acceleration, at most 1000 rounds; the tolerance 1e-6 is the relative-energy rule's when a run
/// asks for it instead. The defaults of the `arap_deform` tool and of the Python module.
constexpr Run_policy to_the_answer_policy{1000, 1e-6, recommended_converge_to, Acceleration::automatic};

/// \brief The stopping rule of a run of `policy` from what a user gave (the tool's `--tolerance` and
/// `--converge-to`, Python's `tolerance` and `converge_to`): neither, the policy's; a tolerance alone,
/// CGAL's relative-energy rule at it (the distance rule off); a `converge_to`, the distance rule at it
/// (0: the relative-energy rule at the tolerance).
/// \param tolerance the relative-energy tolerance given, or null.
/// \param converge_to the distance rule's bound given, or null.
/// \param policy the run policy whose defaults fill in what was not given.
/// \return `policy` with `tolerance` and `converge_to` set.
inline Run_policy stopping_rule(const double* tolerance, const double* converge_to,
                                Run_policy policy = to_the_answer_policy)
{
  if(tolerance)
  {
    policy.tolerance = *tolerance;
    policy.converge_to = 0;
  }
  if(converge_to)
    policy.converge_to = *converge_to;
  return policy;
}

/// \brief The finest distance-rule bound (over the diagonal) that `Acceleration::automatic` reaches
/// with `Acceleration::newton_krylov`; below it, it runs `Acceleration::newton`. Truncated Newton's
/// steps are accepted by the energy's line search, and along the nearly free bending modes of thin
/// shapes the energy changes by less than its rounding over steps shorter than about 1e-8 of the
/// diagonal, so its rounds stop moving before a finer bound holds; exact Newton's rounds converge
/// quadratically there (@ref acceleration "the acceleration page").
constexpr double newton_krylov_finest_bound = 1e-7;

/// \brief The method a run of `asked` uses (`Local_global_solver::acceleration_run()`): energies with
/// smooth rotations run `Acceleration::anderson` for `lbfgs`, `newton`, `newton_krylov` and
/// `automatic` (their rotations have no closed-form minimiser); `automatic` is `newton_krylov` for
/// the others, or `newton` when the distance rule's bound is below `newton_krylov_finest_bound`.
/// \param asked the acceleration of the options.
/// \param smooth_rotations whether the energy has a smoothness term.
/// \param converge_to the distance rule's bound (0: the rule is off).
/// \return `Acceleration::none`, `anderson`, `lbfgs`, `newton` or `newton_krylov`.
constexpr Acceleration acceleration_run(Acceleration asked, bool smooth_rotations, double converge_to)
{
  if(asked == Acceleration::none || asked == Acceleration::anderson)
    return asked;
  if(smooth_rotations)
    return Acceleration::anderson;
  if(asked != Acceleration::automatic)
    return asked;
  return converge_to > 0 && converge_to < newton_krylov_finest_bound ? Acceleration::newton
                                                                      : Acceleration::newton_krylov;
}

/// \brief What `Local_global_solver::run()` did.
struct Run_report
{
  unsigned iterations = 0;          ///< local-global rounds run
  /// the stopping rule asked for held: CGAL's relative-energy rule, or the distance rule with
  /// `Solver_options::converge_to` (`stop` says which)
  bool converged = false;
  Stop_reason stop = Stop_reason::budget; ///< why the run stopped
  /// \brief The estimated distance of the result to the minimum over the bounding-box diagonal of
  /// the rest positions (@ref acceleration): the last round's largest point move m times
  /// rho / (1 - rho), rho the rounds' observed contraction rate; infinite after a single round.
  double estimated_distance = 0;
  /// \brief The fixed-point residual over the diagonal: the largest point length of x - G(x), G the
  /// plain local-global round (x - G(x) = L^-1 times the gradient of the energy with the rotations at
  /// their closest). Plain and Anderson rounds give it at the positions the last round started from,
  /// L-BFGS and Newton rounds at the result.
  double gradient_norm = 0;
  unsigned fallbacks = 0;           ///< accelerated rounds whose step was rejected for the plain one
  unsigned newton_rounds = 0;       ///< rounds that took a Newton step (`Acceleration::newton`)
  /// rounds that took a truncated Newton step (`Acceleration::newton_krylov`)
  unsigned newton_krylov_rounds = 0;
  unsigned cg_iterations = 0;    ///< conjugate-gradient steps of those rounds, one preconditioner solve each
  unsigned hessian_products = 0; ///< Hessian-vector products of those rounds (a step, or the test that ended it)
  std::vector<double> energy_trace; ///< full energy after each round (when requested)
  /// \brief The handle part of `energy_trace` (soft constraints), round by round; the rigidity part
  /// (cell terms and smoothness) is the difference. All zero without soft constraints.
  std::vector<double> handle_trace;
  std::vector<double> distance_trace; ///< `estimated_distance` after each round (when requested)
  std::vector<double> gradient_trace; ///< `gradient_norm` after each round (when requested)
  Deformation_report status;        ///< failure reason; on failure the state passed in is unchanged
};

} // namespace ARAP

#endif // ARAP_SOLVER_OPTIONS_H
