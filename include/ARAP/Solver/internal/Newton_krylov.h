// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_NEWTON_KRYLOV_H
#define ARAP_INTERNAL_NEWTON_KRYLOV_H

/// \file Solver/internal/Newton_krylov.h
/// \brief Truncated Newton rounds that never refactor (`Acceleration::newton_krylov`): conjugate
/// gradients on the exact Hessian of the energy with the rotations minimised out, preconditioned by
/// the Laplacian's factorization, the Hessian applied cell by cell without being assembled.

#include <ARAP/Solver/Energy_terms.h>
#include <ARAP/Solver/Solver_options.h>
#include <ARAP/Solver/internal/Cell_layout.h>
#include <ARAP/Solver/internal/Distance_rule.h>
#include <ARAP/Solver/internal/Laplacian_system.h>
#include <ARAP/Solver/internal/Local_step.h>
#include <ARAP/Solver/internal/parallel.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/StdVector>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace ARAP {
namespace internal {

/// What one truncated conjugate-gradient solve did.
struct Cg_result
{
  unsigned iterations = 0;      ///< steps taken (each one preconditioner solve)
  unsigned products = 0;        ///< Hessian-vector products (a step, or the test that stopped it)
  bool converged = false;       ///< the residual fell below the forcing term's fraction
  bool negative_curvature = false; ///< a direction of non-positive curvature stopped it (Steihaug)
  bool interrupted = false;     ///< the `stop` of `truncated_cg()` returned true between two steps
};

/// A `truncated_cg()` that keeps none of its directions.
struct No_record
{
  void operator()(unsigned, const Eigen::VectorXd&, const Eigen::VectorXd&) const {}
};

/// A `truncated_cg()` that runs to its own stopping rules.
struct No_stop
{
  bool operator()() const { return false; }
};

/// Conjugate gradients on H s = -g from s = 0, preconditioned by M (`precondition(v)`: v := M^-1 v,
/// false if that failed), `z0` = M^-1 g given (the caller has it already). Stops when the residual's
/// M^-1-norm is at most `forcing` times g's, after `max_iterations` steps, or, as Steihaug's method
/// does, on a direction p of non-positive curvature p^T H p: the last iterate is then returned, or
/// -z0 (the preconditioned gradient's step) if that was the first direction. Every iterate of
/// conjugate gradients from 0 on directions of positive curvature descends (g^T s < 0), so `s` is a
/// descent direction whatever the stop. `product(p, out)` sets out := H p; `record(j, p, Hp)`
/// receives the j-th direction of positive curvature and its product. `stop()` is asked after each
/// step but the last: true ends the solve there (`Cg_result::interrupted`; `s` is then the iterate,
/// still a descent direction, which the caller may drop). False if the preconditioner failed; `s` is
/// then not to be used.
template <class Product, class Precondition, class Record = No_record, class Stop = No_stop>
bool truncated_cg(const Product& product, const Precondition& precondition, const Eigen::VectorXd& g,
                  const Eigen::VectorXd& z0, double forcing, unsigned max_iterations, Eigen::VectorXd& s,
                  Cg_result& result, Record&& record = Record(), const Stop& stop = Stop())
{
  result = Cg_result();
  const Eigen::Index n = g.size();
  s.setZero(n);
  Eigen::VectorXd r = -g, z = -z0, p = z, hp(n);
  double rz = r.dot(z);
  const double target = forcing * forcing * rz;
  if(!(rz > 0))
  {
    result.converged = true; // g = 0 (or M^-1 not positive: then no step is better than a wrong one)
    return true;
  }
  while(result.iterations < max_iterations)
  {
    product(p, hp);
    ++result.products;
    const double curvature = p.dot(hp);
    if(!(curvature > 0))
    {
      result.negative_curvature = true;
      if(result.iterations == 0)
        s = p;
      return true;
    }
    record(result.iterations, p, hp);
    const double alpha = rz / curvature;
    s.noalias() += alpha * p;
    r.noalias() -= alpha * hp;
    ++result.iterations;
    z = r;
    if(!precondition(z))
      return false;
    const double rz_next = r.dot(z);
    if(rz_next <= target)
    {
      result.converged = true;
      return true;
    }
    p = z + (rz_next / rz) * p;
    rz = rz_next;
    if(result.iterations < max_iterations && stop())
    {
      result.interrupted = true;
      return true;
    }
  }
  return true;
}

/// \brief The preconditioner of the truncated solves: L-BFGS's inverse Hessian on pairs (p, H p) of
/// the previous solve's directions, the Laplacian's inverse as its initial matrix (Morales and
/// Nocedal 2000, "Automatic preconditioning by limited memory quasi-Newton updating").
///
/// The Laplacian leaves out the rotations' curvature, which on thin shapes nearly cancels it along
/// their bending modes: there L^-1 H has eigenvalues near 0 that every solve resolves again, step by
/// step. The directions a solve took span them, and the Hessian changes little from one round to the
/// next, so the next solve starts with them known. `pairs` directions are kept, spread evenly over
/// the solve (the stride doubles when they are full), so that both ends of the spectrum are in.
/// The pairs have positive curvature (conjugate gradients stops before any other), so the matrix is
/// positive definite, as conjugate gradients needs, whatever the Hessian they came from.
class Quasi_newton_preconditioner
{
public:
  explicit Quasi_newton_preconditioner(std::size_t pairs) : m_capacity((std::max)(std::size_t(2), pairs)) {}

  /// v := M^-1 v with `laplacian_inverse(v)` as the initial matrix; false if that failed.
  template <class Inverse>
  bool apply(Eigen::VectorXd& v, const Inverse& laplacian_inverse) const
  {
    const std::size_t k = m_active_s.size();
    m_alpha.resize(k);
    for(std::size_t i = k; i-- > 0;)
    {
      m_alpha[i] = m_active_rho[i] * m_active_s[i].dot(v);
      v.noalias() -= m_alpha[i] * m_active_y[i];
    }
    if(!laplacian_inverse(v))
      return false;
    for(std::size_t i = 0; i < k; ++i)
    {
      const double beta = m_active_rho[i] * m_active_y[i].dot(v);
      v.noalias() += (m_alpha[i] - beta) * m_active_s[i];
    }
    return true;
  }

  /// Keeps the j-th direction p of the current solve and H p, evenly spread (`truncated_cg()`'s record).
  void operator()(unsigned j, const Eigen::VectorXd& p, const Eigen::VectorXd& hp)
  {
    if(j % m_stride != 0)
      return;
    const double sy = p.dot(hp);
    if(!(sy > 0))
      return;
    if(m_s.size() == m_capacity)
    {
      // Full: every other pair goes, and the stride doubles.
      std::size_t kept = 0;
      for(std::size_t i = 0; i < m_s.size(); i += 2, ++kept)
      {
        m_s[kept].swap(m_s[i]);
        m_y[kept].swap(m_y[i]);
        m_rho[kept] = m_rho[i];
      }
      m_s.resize(kept);
      m_y.resize(kept);
      m_rho.resize(kept);
      m_stride *= 2;
      if(j % m_stride != 0)
        return;
    }
    m_s.push_back(p);
    m_y.push_back(hp);
    m_rho.push_back(1.0 / sy);
  }

  /// The pairs of the solve just done become the preconditioner of the next (a solve that kept none
  /// leaves the last ones).
  void next_solve()
  {
    if(!m_s.empty())
    {
      m_active_s.swap(m_s);
      m_active_y.swap(m_y);
      m_active_rho.swap(m_rho);
    }
    m_s.clear();
    m_y.clear();
    m_rho.clear();
    m_stride = 1;
  }

  /// The pairs in use.
  std::size_t size() const { return m_active_s.size(); }

private:
  std::size_t m_capacity;
  std::vector<Eigen::VectorXd> m_s, m_y, m_active_s, m_active_y;
  std::vector<double> m_rho, m_active_rho;
  mutable std::vector<double> m_alpha;
  unsigned m_stride = 1;
};

/// \brief The Hessian of the energy with the rotations minimised out, applied without assembling
/// it: (1/2) H d = L d - sum_c dR_c a_c, dR_c the derivative of cell c's closest rotation along the
/// change d of its covariance (the half gradient is L x - b(R(x)), and b is linear in R).
///
/// With Y = R S symmetric (R maximises trace(R S)), dR = [w]x R where (trace(Y) I - Y) w is the axial
/// vector of (R dS)^T - R dS: differentiating the symmetry of R S gives [w]x Y + Y [w]x = (R dS)^T - R
/// dS, and for symmetric Y the left side is [(trace(Y) I - Y) w]x. The eigenvalues of trace(Y) I - Y
/// are the sums s_i + s_j of pairs of Y's eigenvalues (the signed singular values of S), the
/// denominators of `Newton_direction`'s closed form; where a sum is not positive (the rotation is
/// not differentiable there) its direction is left out, as there. `prepare()` keeps, per cell, the
/// inverse K_c of that matrix (six numbers) at the current positions; `product()` is then one pass
/// over the cells and one over the free points, both parallel, in the local step's lists.
template <class Run>
class Hessian_product
{
public:
  typedef Eigen::Vector3d Vector3;
  typedef Eigen::Matrix3d Matrix3;
  typedef std::vector<Vector3> Positions;
  typedef std::vector<Matrix3, Eigen::aligned_allocator<Matrix3>> Rotations;

  Hessian_product(const Run& run, const Free_rows& rows) : m_run(run), m_rows(rows) {}

  /// Keeps K_c per cell at the positions `q`, with `R` the rotations of their local step (read, not
  /// copied: they must outlive the products).
  void prepare(const Positions& q, const Rotations& R)
  {
    const Energy_terms& terms = m_run.terms();
    const Cell_layout& layout = m_run.layout();
    const std::size_t nc = terms.num_cells();
    m_R = &R;
    m_inverse.resize(nc);
    m_derivative.resize(nc);
    m_direction.assign(terms.num_points, Vector3::Zero());
    parallel_chunks(nc, m_run.threads(), [&](std::size_t begin, std::size_t end) {
      for(std::size_t c = begin; c < end; ++c)
      {
        const Matrix3 S = fitting_covariance(terms, layout, c, c, q, nullptr);
        const Matrix3 Y = R[c] * S;
        const Matrix3 sym = 0.5 * (Y + Y.transpose());
        m_inverse[c] = pair_sum_inverse(Matrix3::Identity() * sym.trace() - sym, sym);
      }
    });
  }

  /// out := (1/2) H d, `d` and `out` over the free positions (`gather_free()`'s layout).
  void operator()(const Eigen::VectorXd& d, Eigen::VectorXd& out) const
  {
    const Energy_terms& terms = m_run.terms();
    const Cell_layout& layout = m_run.layout();
    const Laplacian_system& system = m_run.system();
    const std::vector<std::uint32_t>& free_points = system.free_points();
    const std::size_t nf = free_points.size(), nc = terms.num_cells();
    const unsigned threads = m_run.threads();
    // The direction per point, 0 at the constrained ones (set by prepare() and never written).
    parallel_chunks(nf, threads, [&](std::size_t begin, std::size_t end) {
      for(std::size_t f = begin; f < end; ++f)
        m_direction[free_points[f]] = d.segment<3>(Eigen::Index(3 * f));
    });
    const Rotations& R = *m_R;
    parallel_chunks(nc, threads, [&](std::size_t begin, std::size_t end) {
      for(std::size_t c = begin; c < end; ++c)
      {
        const Matrix3 dS = fitting_covariance(terms, layout, c, c, m_direction, nullptr);
        const Matrix3 G = R[c] * dS;
        const Vector3 axial(G(1, 2) - G(2, 1), G(2, 0) - G(0, 2), G(0, 1) - G(1, 0));
        const Vector3 w = m_inverse[c] * axial;
        Matrix3 cross;
        cross << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
        m_derivative[c].noalias() = cross * R[c];
      }
    });
    out.resize(d.size());
    parallel_chunks(nf, threads, [&](std::size_t begin, std::size_t end) {
      for(std::size_t f = begin; f < end; ++f)
      {
        Vector3 acc = m_rows.diagonal[f] * m_direction[free_points[f]] - layout.rotated_rest(f, m_derivative);
        for(std::size_t k = m_rows.offsets[f]; k < m_rows.offsets[f + 1]; ++k)
          acc.noalias() -= m_rows.weight[k] * m_direction[m_rows.point[k]];
        out.segment<3>(Eigen::Index(3 * f)) = acc;
      }
    });
  }

private:
  // K = M^-1 for M = trace(Y) I - Y (symmetric), through its eigen-decomposition, leaving out the
  // directions whose eigenvalue, a sum s_i + s_j, is not above 1e-12 of Y's scale.
  static Matrix3 pair_sum_inverse(const Matrix3& M, const Matrix3& Y)
  {
    const double scale = Y.cwiseAbs().maxCoeff();
    // A positive definite M, the rule, inverts through its Cholesky factor.
    const double tiny = 1e-9 * scale;
    const double l00 = M(0, 0);
    if(l00 > tiny)
    {
      const double m11 = M(1, 1) - M(1, 0) * M(1, 0) / l00;
      if(m11 > tiny)
      {
        const double m12 = M(2, 1) - M(2, 0) * M(1, 0) / l00;
        const double m22 = M(2, 2) - M(2, 0) * M(2, 0) / l00 - m12 * m12 / m11;
        if(m22 > tiny)
          return M.llt().solve(Matrix3::Identity());
      }
    }
    Eigen::SelfAdjointEigenSolver<Matrix3> eigen(M);
    Matrix3 K = Matrix3::Zero();
    for(int i = 0; i < 3; ++i)
    {
      const double l = eigen.eigenvalues()[i];
      if(l > 1e-12 * scale)
        K.noalias() += (1.0 / l) * eigen.eigenvectors().col(i) * eigen.eigenvectors().col(i).transpose();
    }
    return K;
  }

  const Run& m_run;
  const Free_rows& m_rows;
  const Rotations* m_R = nullptr;
  std::vector<Matrix3, Eigen::aligned_allocator<Matrix3>> m_inverse;
  // The products' buffers: per cell dR_c, per point the direction (0 at the constrained points).
  mutable Rotations m_derivative;
  mutable Positions m_direction;
};

/// The forcing terms of the truncated solves: eta_k = sqrt(|g_k| / |g|_max) within [`floor`,
/// `ceiling`], |g| the gradient's norm (in the preconditioner's metric, that of the plain round's
/// step) and |g|_max the largest seen in the run. Early rounds, far from the minimum, solve loosely
/// (a few conjugate-gradient steps); as the gradient falls the solves tighten (Dembo, Eisenstat and
/// Steihaug 1982), down to `floor`, so that the error shrinks by about a tenth per round near the
/// minimum. Without the floor the thin models took about twice the conjugate-gradient steps, and
/// tighter solves saved no rounds, as the energy is far from its quadratic model over a step.
/// Against the gradient's previous norm (Eisenstat and Walker's choices) the term jumps to its
/// ceiling after every round whose gradient grew, which far from the minimum, where the energy is
/// not convex, is every other round: on the bar it alternated single steps and long solves. The
/// steps each choice took are in doc/benchmarks.md ("Truncated Newton's choices").
struct Forcing_sequence
{
  static constexpr double ceiling = 0.5, floor = 0.1;
  double largest = 0;

  /// The forcing term of a round whose gradient has the norm `norm`.
  double next(double norm)
  {
    largest = (std::max)(largest, norm);
    if(!(largest > 0))
      return ceiling;
    return (std::min)(ceiling, (std::max)(floor, std::sqrt(norm / largest)));
  }
};

/// Pairs of the quasi-Newton preconditioner (`Quasi_newton_preconditioner`): the fewest steps on the
/// plane among 2, 4, 8 and 16, and near the fewest on the bar (doc/benchmarks.md, "Truncated
/// Newton's choices").
constexpr std::size_t preconditioner_pairs = 8;

/// The most conjugate-gradient steps of one round.
constexpr unsigned max_cg_steps = 200;

/// The forcing term and the most steps of the solve that certifies a stop of the distance rule
/// (`newton_krylov_rounds()`): tight enough that the step is the distance to the minimum to a few
/// per cent.
constexpr double certifying_forcing = 1e-3;
constexpr unsigned certifying_cg_steps = 4 * max_cg_steps;

/// The relative change of the energy that its rounding can make: a sum over the cells, each term
/// exact to about 1e-16 of the energy, over up to millions of cells.
constexpr double rounding_of_the_energy = 1e-12;

/// The rounds of `Local_global_solver::run_newton_krylov()` (see there). `run` is the solver's run
/// driver, as for `anderson_rounds()`; `max_cg` bounds the conjugate-gradient steps of a round.
template <class Run>
Run_report newton_krylov_rounds(Run& run, unsigned iterations, double tolerance, unsigned max_cg = max_cg_steps)
{
  auto& scratch = run.scratch();
  auto& work_q = scratch.q;
  auto& work_R = scratch.R;
  Run_report& report = run.report();
  // A plain first round: the rotations then belong to the positions.
  double energy = 0;
  if(!run.start(energy))
    return run.fail(1);

  const Free_rows& rows = run.laplacian_rows();
  Hessian_product<Run> hessian(run, rows);
  auto laplacian_inverse = [&](Eigen::VectorXd& v) { return run.apply_laplacian_inverse(v); };
  Quasi_newton_preconditioner quasi_newton(preconditioner_pairs);
  auto precondition = [&](Eigen::VectorXd& v) { return quasi_newton.apply(v, laplacian_inverse); };
  Eigen::VectorXd x = run.system().gather_free(work_q), g = run.half_gradient(rows, work_q, work_R);
  Eigen::VectorXd z0, s, x_next, g_next;
  auto& candidate_q = scratch.candidate_q;
  auto& candidate_R = scratch.candidate_R;
  candidate_q = work_q;
  candidate_R = work_R;
  Forcing_sequence forcing;
  double energy_next = energy;
  // L^-1 g is the plain round's step x - G(x), the fixed-point residual: each round computes it at
  // its result, for the distance rule and for the next round.
  Eigen::VectorXd plain = g, plain_next;
  if(!laplacian_inverse(plain))
    return run.fail(2);
  // The truncated solve from the current point, with the forcing term `term`. With
  // `Solver_options::interrupt_inside_rounds` the interrupt is asked between its steps too: a solve
  // may take hundreds (each a preconditioner solve, about a plain round), and an editor's new input
  // must not wait for them. A cut solve's round is not taken.
  const bool inside = run.options().interrupt_inside_rounds;
  auto cut = [&] { return inside && run.interrupted(); };
  Cg_result cg;
  auto solve = [&](double term, unsigned steps) {
    z0 = quasi_newton.size() > 0 ? g : plain;
    if(quasi_newton.size() > 0 && !precondition(z0))
      return false;
    hessian.prepare(work_q, work_R);
    if(!truncated_cg(hessian, precondition, g, z0, term, steps, s, cg, quasi_newton, cut))
      return false;
    report.cg_iterations += cg.iterations;
    report.hessian_products += cg.products;
    if(cg.interrupted)
      return true; // its directions are not the next solve's: the round is dropped
    quasi_newton.next_solve();
    return true;
  };
  const double converge_to = run.options().converge_to;
  bool have_step = false;   // the certifying solve's step, refused as a stop, is the next round's
  double unmoved_bound = 0; // that step's length over the diagonal, until a round moves the point
  double eta = Forcing_sequence::ceiling;
  for(unsigned ite = 1; ite < iterations; ++ite)
  {
    if(!have_step)
    {
      eta = forcing.next(std::sqrt((std::max)(0.0, g.dot(plain))));
      if(!solve(eta, max_cg))
        return run.fail(ite + 1);
      if(cg.interrupted)
        break; // the run ends with the rounds before this one
    }
    have_step = false;
    // The energy's Armijo line search: the step halved until the energy falls by 1e-4 of the slope.
    double step = 1.0;
    const bool accepted = run.line_search(x, s, 2.0 * g.dot(s), energy, energy_next, step);
    if(accepted)
      ++report.newton_krylov_rounds;
    else
    {
      // The plain round always lowers the energy (both steps are exact minimisations).
      ++report.fallbacks;
      candidate_q = work_q;
      if(!run.global_step(candidate_q, work_R))
        return run.fail(ite + 1);
      candidate_R = work_R;
      run.local_step(candidate_q, candidate_R, &energy_next);
      // At the minimum the line search fails because the energy cannot fall, and the plain round
      // may then raise it in its last bits: the round keeps the point (a null move, which the
      // distance rule reads as converged), so that the accepted energies never rise. A larger rise
      // is no rounding (an indefinite Laplacian): that round is kept, as before.
      if(energy_next > energy && energy_next <= energy * (1 + rounding_of_the_energy))
      {
        candidate_q = work_q;
        candidate_R = work_R;
        energy_next = energy;
      }
    }
    run.system().gather_free(candidate_q, x_next);
    g_next = run.half_gradient(rows, candidate_q, candidate_R);
    plain_next = g_next;
    if(!laplacian_inverse(plain_next))
      return run.fail(ite + 1);
    // A whole step of a solve that met the floor of the forcing terms shrinks the error by about that
    // much: the distance rule's rate may then read the last two moves (`Distance_estimate`). Looser
    // solves, far from the minimum, stopped the bar 5.7e-2 from it when they counted too.
    const bool newton_step = accepted && step == 1.0 && cg.converged && eta <= Forcing_sequence::floor;
    const double move = largest_point_move(x_next, x);
    if(move > 0)
      unmoved_bound = 0;
    run.note_move_to(move, newton_step, largest_point_length(plain_next));
    x.swap(x_next);
    g.swap(g_next);
    plain.swap(plain_next);
    run.accept_candidate(ite + 1, energy_next);
    const double energy_last = energy;
    energy = energy_next;
    // The moves the distance rule reads miss the error that loose solves leave in the nearly free
    // bending modes of thin shapes (the moves' ratios fall while that error stays; doc/acceleration.md
    // has the case that showed it). Near the minimum the exact Newton step is the error, so before
    // the rule may stop the run a tight solve from the result measures it: the estimate is raised to
    // that step's largest point move (to infinity on negative curvature, which no minimum has), and
    // a step too long to stop on is the next round's. While the point does not move (rounds at the
    // rounding's floor) the last such measure stands, without a new solve.
    if(converge_to > 0 && run.estimated_distance() <= converge_to)
    {
      if(unmoved_bound > 0)
        run.raise_estimate(unmoved_bound);
      else
      {
        eta = certifying_forcing;
        if(!solve(eta, certifying_cg_steps))
          return run.fail(ite + 1);
        if(cg.interrupted)
          break; // this round is taken; its stop is not certified, so the run is not converged
        const double step_length = cg.negative_curvature ? std::numeric_limits<double>::infinity()
                                                         : largest_point_length(s) / run.diagonal();
        run.raise_estimate(step_length);
        if(step_length > converge_to)
        {
          unmoved_bound = step_length;
          have_step = true;
        }
      }
    }
    if(run.stops(ite + 1, iterations, tolerance, energy_last, energy))
      break;
  }
  return run.finish();
}

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_NEWTON_KRYLOV_H
