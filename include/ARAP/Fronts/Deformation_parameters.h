// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORMATION_PARAMETERS_H
#define ARAP_DEFORMATION_PARAMETERS_H

/// \file Fronts/Deformation_parameters.h
/// \brief The parameters of a deformation: its rounds and tolerance, SR-ARAP's alpha, the solver's
/// options, what to do with unconstrained parts, and how a run reports its rounds.

#include <ARAP/Solver/Solver_options.h>
#include <ARAP/Energies/Energy_list.h>
#include <ARAP/parameters.h>

#include <CGAL/Named_function_parameters.h>

#include <utility>

namespace ARAP {

/// \ingroup PkgARAPRef
/// \brief The parameters `Surface_deformation_3` and `Volume_deformation_3` share, with their
/// getters and setters, read from the named parameters of their constructors.
///
/// It is a base of `Deformation_front`, so that the fronts expose its setters as their own; its
/// constructor is protected, and it is not used on its own. A setter whose change needs a new
/// factorization marks it, and the next `preprocess()` or `deform()` refactors.
///
/// \tparam Solver the front's `Local_global_solver`.
/// \tparam EnergyTag the front's energy (`Energy_list.h`): its `smooth_rotations` decides whether
/// alpha changes the factorization.
template <class Solver, class EnergyTag>
class Deformation_parameters
{
public:
  /// \name Parameters
  /// None of them needs a new factorization, except `set_sre_arap_alpha()` for the energies with
  /// smooth rotations.
  /// @{

  /// \brief The maximum number of rounds of `deform()` without arguments.
  /// \return the number of rounds (default 5, as CGAL).
  unsigned int iterations() const { return m_iterations; }
  /// \brief The tolerance of `deform()` without arguments: the relative energy change below which it stops.
  /// \return the tolerance (default 1e-4, as CGAL).
  double tolerance() const { return m_tolerance; }
  /// \brief Sets `iterations()`.
  /// \param iterations the maximum number of rounds.
  void set_iterations(unsigned int iterations) { m_iterations = iterations; }
  /// \brief Sets `tolerance()`.
  /// \param tolerance the relative energy change below which `deform()` stops; 0 or less runs every round.
  void set_tolerance(double tolerance) { m_tolerance = tolerance; }

  /// \brief Sets the weight alpha of the rotation smoothness term of SR-ARAP and tet SR-ARAP (CGAL's setter).
  ///
  /// With an energy whose tag has `smooth_rotations` (`SR_ARAP_tag`, `Tet_SR_ARAP_tag`), a new value
  /// refactors the system at the next `preprocess()` or `deform()`; the other energies ignore it.
  /// \param a alpha, 0.02 by default (`ARAP::parameters::sr_alpha`).
  void set_sre_arap_alpha(double a)
  {
    if(a == m_alpha)
      return;
    m_alpha = a;
    if(EnergyTag::smooth_rotations)
      m_need_factorization = true;
  }
  /// \brief The weight alpha of the rotation smoothness term of SR-ARAP and tet SR-ARAP.
  /// \return alpha (default 0.02), whatever the energy.
  double sre_arap_alpha() const { return m_alpha; }

  /// \brief Sets the number of threads of the local step and of the right-hand side
  /// (`Solver_options::threads`).
  /// \param threads 0 (default) for every core, 1 for the calling thread only; the result does not
  /// depend on it.
  void set_threads(unsigned threads) { m_solver.options().threads = threads; }
  /// \brief Sets how the local step of energies with smooth rotations reads the neighbours' rotations
  /// (`Solver_options::smooth_update`).
  /// \param u `Smooth_rotation_update::jacobi` (default: order-independent, parallel) or
  /// `Smooth_rotation_update::gauss_seidel` (CGAL's sequential update in cell order). Ignored by the
  /// other energies.
  void set_smooth_rotation_update(Smooth_rotation_update u) { m_solver.options().smooth_update = u; }
  /// \brief Sets how `deform()` iterates (`Solver_options::acceleration`; see
  /// @ref acceleration "the acceleration page").
  /// \param a `Acceleration::none` (default) is CGAL's plain iteration; `Acceleration::anderson`
  /// reaches the converged shape in far fewer rounds (no longer equal to CGAL round by round).
  /// `Acceleration::lbfgs`, `Acceleration::newton` (L-BFGS, then Newton rounds near the minimum) and
  /// `Acceleration::newton_krylov` (truncated Newton by conjugate gradients) reach it too on energies
  /// without smooth rotations, and run `anderson` on those with them.
  void set_acceleration(Acceleration a) { m_solver.options().acceleration = a; }
  /// \brief Sets what the next `preprocess()` does with negative term weights
  /// (`Solver_options::negative_weights`, `ARAP::parameters::negative_weights`).
  /// \param w `Negative_weights::keep` (default, CGAL's weights) or `Negative_weights::clamp` (each
  /// negative term weight becomes 0). A new value refactors the system at the next `preprocess()` or
  /// `deform()`.
  void set_negative_weights(Negative_weights w)
  {
    if(w == m_solver.options().negative_weights)
      return;
    m_solver.options().negative_weights = w;
    m_need_factorization = true;
  }
  /// \brief Sets what the next `preprocess()` does with a part of free vertices that no fixed vertex,
  /// control vertex or soft constraint holds (`ARAP::parameters::unconstrained_parts`).
  /// \param u `Unconstrained_parts::fail` (default, CGAL's behaviour: preprocessing fails with
  /// `Deformation_status::unconstrained_region`) or `Unconstrained_parts::keep` (the part's vertices
  /// stay where they are; `kept_parts()` and `kept_part_vertices()` count them). A new value
  /// refactors the system at the next `preprocess()` or `deform()`.
  void set_unconstrained_parts(Unconstrained_parts u)
  {
    if(u == m_unconstrained_parts)
      return;
    m_unconstrained_parts = u;
    m_need_factorization = true;
  }
  /// \brief What `preprocess()` does with the parts that nothing holds.
  /// \return `Unconstrained_parts::fail` unless set otherwise.
  Unconstrained_parts unconstrained_parts() const { return m_unconstrained_parts; }

  /// \brief Sets how many previous rounds Anderson acceleration combines (`Solver_options::anderson_depth`).
  /// \param m the depth, 5 by default; 0 acts as 1. Without `Acceleration::anderson` it has no effect.
  void set_anderson_depth(unsigned m) { m_solver.options().anderson_depth = m; }
  /// \brief Sets how many previous steps L-BFGS keeps (`Solver_options::lbfgs_depth`).
  /// \param m the depth, 5 by default; 0 acts as 1. Without `Acceleration::lbfgs` it has no effect.
  void set_lbfgs_depth(unsigned m) { m_solver.options().lbfgs_depth = m; }
  /// \brief Sets the distance rule of `deform()` (`Solver_options::converge_to`; see
  /// @ref acceleration "the acceleration page").
  /// \param d 0 (default) keeps CGAL's relative-energy rule with `deform()`'s tolerance; d > 0 stops
  /// only when the estimated distance to the minimum is at most d times the bounding-box diagonal of
  /// the region's rest positions (`ARAP::recommended_converge_to` is 1e-4).
  void set_converge_to(double d) { m_solver.options().converge_to = d; }

  /// \brief Whether `deform()` records the energy after every round in `last_run().energy_trace`.
  /// \param on true to record (it costs about a local step per round); false (default) not to.
  void set_record_energy(bool on) { m_record_energy = on; }
  /// \brief A function `deform()` calls after every round, e.g. to show progress or to log the energy.
  /// \param progress called with the round number (from 1) and the energy after the round; a callback
  /// makes `deform()` evaluate the energy at every round (about a local step each). An empty function
  /// (the default) is not called.
  void set_progress(typename Solver::Progress progress) { m_progress = std::move(progress); }
  /// \brief A function `deform()` calls between rounds, from the second on, to ask whether to stop
  /// there (`Solver_options::interrupt`): an editor runs one long `deform()` after the input stops
  /// and cuts it short when new input arrives, so that the acceleration keeps its history.
  /// \param interrupt returns true to stop; `last_run().stop` is then `Stop_reason::interrupted` and
  /// the shape is that of the rounds done. An empty function (the default) is not called.
  /// \param inside_rounds whether it is also asked between the conjugate-gradient steps of truncated
  /// Newton rounds, which then end the run without the round cut
  /// (`Solver_options::interrupt_inside_rounds`); false by default.
  void set_interrupt(std::function<bool()> interrupt, bool inside_rounds = false)
  {
    m_solver.options().interrupt = std::move(interrupt);
    m_solver.options().interrupt_inside_rounds = inside_rounds;
  }
  /// @}


  /// \cond SKIP_IN_MANUAL
protected:
  template <class NamedParameters>
  explicit Deformation_parameters(const NamedParameters& np)
    : m_alpha(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::sr_alpha), default_sr_alpha))
  {
    Solver_options& options = m_solver.options();
    options.threads = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::threads), 0u);
    options.smooth_update = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::smooth_rotation_update), Smooth_rotation_update::jacobi);
    options.acceleration = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::acceleration), cgal_deform_policy.acceleration);
    options.negative_weights = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::negative_weights), Negative_weights::keep);
    options.converge_to =
      CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::converge_to), 0.0);
    m_unconstrained_parts = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::unconstrained_parts), Unconstrained_parts::fail);
  }
  ~Deformation_parameters() = default;

  double m_alpha;
  Solver m_solver;
  unsigned int m_iterations = cgal_deform_policy.iterations;
  double m_tolerance = cgal_deform_policy.tolerance;
  // Set by a change that the current factorization does not reflect; the front refactors.
  bool m_need_factorization = true;
  bool m_record_energy = false;
  typename Solver::Progress m_progress;
  Unconstrained_parts m_unconstrained_parts = Unconstrained_parts::fail;
  /// \endcond
};

} // namespace ARAP

#endif // ARAP_DEFORMATION_PARAMETERS_H
