// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_SPD_FACTORIZATION_H
#define ARAP_INTERNAL_SPD_FACTORIZATION_H

#include <ARAP/Solver/internal/Cholesky_factor.h>
#include <ARAP/Solver/internal/Up_looking_cholesky.h>
#include <ARAP/Solver/internal/parallel.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#if defined(ARAP_HAS_CHOLMOD)
#include <cholmod.h>
#endif

#include <algorithm>
#include <atomic>
#include <cmath>
#include <new>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <numeric>
#include <vector>

namespace ARAP {
namespace internal {

/// \brief Cholesky factorization `P A P^T = L L^T` of the reduced Laplacian, with triangular solves of
/// our own that run on several threads.
///
/// With CHOLMOD, its symbolic analysis (AMD ordering, elimination tree, column counts; METIS's
/// ordering too when AMD's factor takes over 400 flops per entry, as on the largest surface meshes,
/// the one of lower fill kept) and then, for the sparse factors of surface meshes, an up-looking
/// factorization of our own that runs the subtrees of a few "bins" of the elimination tree in
/// parallel; above 400 flops per factor entry CHOLMOD's supernodal factorization, whose columns
/// our solves then read where they are; dense factors (tetrahedral meshes) keep CHOLMOD's supernodal
/// factorization and solves, with nested dissection tried. Without CHOLMOD, Eigen's
/// simplicial LLT with AMD ordering. The sparse factor is kept as two plain arrays: its columns (for
/// the backward solve) and its rows (for the forward solve), without the diagonal, so that both solves
/// only gather, never scatter. Rows in disjoint subtrees of the elimination tree do not read each
/// other, so the solves run the bins in parallel too, and the remaining top of the tree (the last
/// separators) after, or before, them.
///
/// CHOLMOD's supernodal factorization and solve go through BLAS calls per supernode, which for the
/// narrow supernodes of surface meshes cost more than the arithmetic: there a simplicial up-looking
/// factorization, whose work per entry is a few flops without a call, is faster even on one thread.
class Spd_factorization : public Up_looking_cholesky
{
public:
  typedef Eigen::SparseMatrix<double> Matrix;

  /// How a sparse factor (at most 100 entries per column) is computed with CHOLMOD: by the flop count
  /// of its analysis, or always one way (for tests: the choice depends on sizes tests do not reach).
  enum class Sparse_method
  {
    by_flops,
    up_looking,
    supernodal
  };

  /// How the unknowns of a sparse factor are ordered: by AMD, then also by METIS's nested dissection
  /// when AMD's factor takes over 400 flops per entry (the lower fill is kept), or always by one.
  enum class Sparse_ordering
  {
    by_flops,
    amd,
    metis
  };

  /// Factors `A`, given by its upper triangle, and plans solves on `threads` threads (0: all the
  /// machine has). False if `A` is not (numerically) positive definite.
  ///
  /// `method` and `ordering` apply to sparse factors with CHOLMOD (without it Eigen's simplicial LLT
  /// with AMD factors every matrix).
  ///
  /// `beside`, if not empty, is the caller's own work that does not touch this object: it runs exactly
  /// once before `compute()` returns, whatever the outcome, on a second thread beside the part of the
  /// factorization that runs on one (the top of the elimination tree, or all of it), or after the
  /// factorization if there is no such part.
  bool compute(const Matrix& A, unsigned threads, Sparse_method method = Sparse_method::by_flops,
               Sparse_ordering ordering = Sparse_ordering::by_flops,
               const std::function<void()>& beside = std::function<void()>())
  {
    m_beside = beside ? &beside : nullptr;
    const bool ok = compute_factor(A, threads, method, ordering);
    if(m_beside)
      (*m_beside)();
    m_beside = nullptr;
    return ok;
  }

  Spd_factorization() = default;
  Spd_factorization(const Spd_factorization&) = delete;
  Spd_factorization& operator=(const Spd_factorization&) = delete;
  ~Spd_factorization() { clear(); }

  /// Solves `L L^T x = b` in place: `x` holds `P b` (row `position()[f]` for unknown `f`) on entry and
  /// `P x` on exit. Lane 3 of each row is carried along and never read by the caller.
  void solve_in_place(std::vector<Padded_row3>& x) const
  {
#if defined(ARAP_HAS_CHOLMOD)
    if(kept_cholmod_factor())
    {
      solve_with_cholmod(x);
      return;
    }
#endif
    solve_own(x);
  }

  /// The factorization the last `compute()` used.
  const char* name() const { return m_method; }

  /// The factorization of sparse factors (surface meshes) in this build.
  static const char* default_name()
  {
#if defined(ARAP_HAS_CHOLMOD)
    return "cholmod-amd-up-looking";
#else
    return "eigen-simplicial-llt";
#endif
  }

private:
  bool kept_cholmod_factor() const
  {
#if defined(ARAP_HAS_CHOLMOD)
    return m_factor != nullptr && m_columns.empty();
#else
    return false;
#endif
  }

  void clear()
  {
#if defined(ARAP_HAS_CHOLMOD)
    if(m_factor)
    {
      cholmod_free_factor(&m_factor, &m_common);
      cholmod_finish(&m_common);
      m_factor = nullptr;
    }
#endif
    clear_arrays();
    m_method = default_name();
  }

#if defined(ARAP_HAS_CHOLMOD)
  void solve_with_cholmod(std::vector<Padded_row3>& x) const
  {
    const std::size_t n = m_size;
    cholmod_dense* b = cholmod_allocate_dense(n, 3, n, CHOLMOD_REAL, &m_common);
    if(!b)
      throw std::bad_alloc();
    double* bx = static_cast<double*>(b->x);
    for(std::size_t k = 0; k < n; ++k)
      for(std::size_t c = 0; c < 3; ++c)
        bx[c * n + k] = x[k].v[c];
    cholmod_dense* r = cholmod_solve(CHOLMOD_A, m_factor, b, &m_common);
    cholmod_free_dense(&b, &m_common);
    if(!r)
      throw std::bad_alloc();
    const double* rx = static_cast<const double*>(r->x);
    for(std::size_t k = 0; k < n; ++k)
      for(std::size_t c = 0; c < 3; ++c)
        x[k].v[c] = rx[c * n + k];
    cholmod_free_dense(&r, &m_common);
  }
#endif

  // compute() but for `beside`.
  bool compute_factor(const Matrix& A, unsigned threads, Sparse_method method, Sparse_ordering ordering)
  {
    clear();
    m_threads = threads;
    m_sparse_method = method;
    m_sparse_ordering = ordering;
    Matrix copy;
    if(!A.isCompressed())
    {
      copy = A;
      copy.makeCompressed();
    }
    const Matrix& U = A.isCompressed() ? A : copy;
    const std::size_t n = std::size_t(U.rows());
    m_size = n;
    if(n == 0)
      return true;
    std::vector<std::uint32_t> parent;
    if(!factorize(U, parent))
    {
      clear();
      return false;
    }
    if(!kept_cholmod_factor())
    {
      if(m_row_views.empty())
        transpose();
      if(parent.empty())
        parent = parents_of_columns();
      // A solve's work per column is its length.
      std::vector<std::size_t> work(n);
      for(std::size_t j = 0; j < n; ++j)
        work[j] = 1 + m_columns[j].count;
      plan(parent, work);
    }
    return true;
  }

  // Fills the columns of L (without the diagonal), the inverted diagonal and the permutation; the
  // up-looking factorization also fills the rows and `parent`, the elimination tree.
  bool factorize(const Matrix& U, std::vector<std::uint32_t>& parent)
  {
    const std::size_t n = std::size_t(U.rows());
#if defined(ARAP_HAS_CHOLMOD)
    cholmod_common& c = m_common;
    cholmod_start(&c);
    c.print = 0; // a matrix that is not positive definite is an answer here, not a message on stderr
    c.supernodal = CHOLMOD_SUPERNODAL;
    // AMD first, METIS only for heavy factors (below): CHOLMOD's default also tries METIS when AMD's
    // fill is high, as it is on every surface mesh, which on all but the largest meshes costs more
    // preprocessing than it saves (see doc/benchmarks.md).
    c.nmethods = 1;
    c.method[0].ordering = CHOLMOD_AMD;
    c.postorder = 1;
    cholmod_sparse a{};
    a.nrow = a.ncol = n;
    a.nzmax = std::size_t(U.nonZeros());
    a.p = const_cast<int*>(U.outerIndexPtr());
    a.i = const_cast<int*>(U.innerIndexPtr());
    a.x = const_cast<double*>(U.valuePtr());
    a.stype = 1; // upper triangle stored
    a.itype = CHOLMOD_INT;
    a.xtype = CHOLMOD_REAL;
    a.dtype = CHOLMOD_DOUBLE;
    a.sorted = 1;
    a.packed = 1;
    // The symbolic analysis alone: the ordering, the column counts and the flop count.
    c.supernodal = CHOLMOD_SIMPLICIAL;
    cholmod_factor* L = cholmod_analyze(&a, &c);
    if(L == nullptr)
    {
      cholmod_finish(&c);
      return false;
    }
    bool dense = is_dense_factor(c.lnz, n);
    bool nested_dissection = false;
    if(!dense && (m_sparse_ordering == Sparse_ordering::metis ||
                  (m_sparse_ordering == Sparse_ordering::by_flops && supernodes_pay(c.fl, c.lnz))))
    {
      // AMD's fill grows faster than n log n on surfaces, nested dissection's more slowly, and once
      // AMD's factor is this heavy METIS's time (sequential, beside the caller's own work) is won
      // back: fewer entries for every solve to read, far fewer flops to factor. Below that AMD's
      // factor is cheaper to get (see doc/benchmarks.md).
      const double amd_lnz = c.lnz, amd_fl = c.fl;
      cholmod_factor* by_metis = nullptr;
      with_beside([&] {
        c.method[0].ordering = CHOLMOD_METIS;
        by_metis = cholmod_analyze(&a, &c);
      });
      if(by_metis != nullptr && c.status == CHOLMOD_OK &&
         (m_sparse_ordering == Sparse_ordering::metis || c.lnz < amd_lnz))
      {
        cholmod_free_factor(&L, &c);
        L = by_metis;
        nested_dissection = true;
      }
      else
      {
        // METIS missing from this CHOLMOD (or, when chosen by flops, no better): AMD's analysis stays.
        if(by_metis != nullptr)
          cholmod_free_factor(&by_metis, &c);
        c.status = CHOLMOD_OK;
        c.lnz = amd_lnz;
        c.fl = amd_fl;
      }
      dense = is_dense_factor(c.lnz, n);
    }
    const bool up_looking = m_sparse_method == Sparse_method::by_flops ? !supernodes_pay(c.fl, c.lnz)
                                                                       : m_sparse_method == Sparse_method::up_looking;
    if(!dense && up_looking)
    {
      const bool ok =
        factorize_up_looking(U, static_cast<const int*>(L->Perm), static_cast<const int*>(L->ColCount), parent);
      cholmod_free_factor(&L, &c);
      cholmod_finish(&c);
      m_method = nested_dissection ? "cholmod-metis-up-looking" : "cholmod-amd-up-looking";
      return ok;
    }
    c.supernodal = CHOLMOD_SUPERNODAL;
    if(dense)
    {
      // A dense factor (a tetrahedral mesh): there nested dissection gives far less fill than AMD,
      // enough to pay for trying it, as CHOLMOD's default does.
      cholmod_free_factor(&L, &c);
      c.nmethods = 0;
      L = cholmod_analyze(&a, &c);
    }
    else
    {
      // The same ordering again, without running AMD or METIS again (slow on large meshes).
      std::vector<int> ordering(static_cast<const int*>(L->Perm), static_cast<const int*>(L->Perm) + n);
      cholmod_free_factor(&L, &c);
      c.method[0].ordering = CHOLMOD_GIVEN;
      L = cholmod_analyze_p(&a, ordering.data(), nullptr, 0, &c);
    }
    // The factor's values, allocated before CHOLMOD's numeric factorization first writes them, can
    // then come in huge pages (the factor is the run's largest allocation).
    if(L != nullptr && cholmod_change_factor(CHOLMOD_REAL, true, true, true, true, L, &c) && L->x != nullptr)
      advise_huge_pages(L->x, L->xsize * sizeof(double));
    bool factored = false;
    with_beside([&] { factored = L != nullptr && cholmod_factorize(&a, L, &c); });
    bool ok = factored && c.status == CHOLMOD_OK && L->minor == n && L->is_super && L->xtype == CHOLMOD_REAL;
    m_method = "cholmod-supernodal";
    // Dense factors (tetrahedral meshes: hundreds of entries per column, in wide supernodes) stay
    // CHOLMOD's; on narrower supernodes the solves below are faster.
    if(ok && is_dense_factor(c.lnz, n))
    {
      m_factor = L;
      m_position.resize(n);
      for(std::size_t k = 0; k < n; ++k)
        m_position[k] = std::uint32_t(k);
      return true;
    }
    if(ok)
    {
      // Supernode k: columns super[k] .. super[k+1]-1, rows s[pi[k] .. pi[k+1]) (its own columns
      // first), values a dense column-major block at x + px[k]. Relaxed supernodes carry explicit zeros:
      // the columns keep them, the rows drop them.
      const int* super = static_cast<const int*>(L->super);
      const int* pi = static_cast<const int*>(L->pi);
      const int* px = static_cast<const int*>(L->px);
      const int* rows = static_cast<const int*>(L->s);
      const double* x = static_cast<const double*>(L->x);
      const int* Perm = static_cast<const int*>(L->Perm);
      // The backward solve reads the columns where they are; transpose() copies the rows out.
      m_position.assign(n, 0);
      m_inv_diagonal.assign(n, 0.0);
      m_columns.resize(n);
      for(std::size_t k = 0; k < L->nsuper; ++k)
      {
        const int nrows = pi[k + 1] - pi[k];
        for(int col = super[k]; col < super[k + 1]; ++col)
        {
          const int c0 = col - super[k];
          const double* v = x + px[k] + std::size_t(c0) * std::size_t(nrows);
          m_inv_diagonal[std::size_t(col)] = 1.0 / v[c0];
          m_columns[std::size_t(col)] = Column_view{v + c0 + 1, rows + pi[k] + c0 + 1, std::uint32_t(nrows - c0 - 1)};
        }
      }
      for(std::size_t k = 0; k < n; ++k)
        m_position[std::size_t(Perm[k])] = std::uint32_t(k);
      m_factor = L;
      return true;
    }
    if(L)
      cholmod_free_factor(&L, &c);
    cholmod_finish(&c);
    return false;
#else
    (void)parent;
    Eigen::SimplicialLLT<Matrix, Eigen::Upper, Eigen::AMDOrdering<int>> llt;
    with_beside([&] { llt.compute(U); });
    if(llt.info() != Eigen::Success)
      return false;
    const Matrix& L = llt.matrixL().nestedExpression();
    m_position.assign(n, 0);
    m_inv_diagonal.assign(n, 0.0);
    std::vector<std::size_t> offsets(n + 1, 0);
    m_own_rows.reserve(std::size_t(L.nonZeros()));
    m_own_values.reserve(std::size_t(L.nonZeros()));
    for(std::size_t j = 0; j < n; ++j)
    {
      for(Matrix::InnerIterator it(L, Eigen::Index(j)); it; ++it)
        if(std::size_t(it.row()) == j)
          m_inv_diagonal[j] = 1.0 / it.value();
        else
        {
          m_own_rows.push_back(int(it.row()));
          m_own_values.push_back(it.value());
        }
      offsets[j + 1] = m_own_rows.size();
    }
    m_columns.resize(n);
    for(std::size_t j = 0; j < n; ++j)
      m_columns[j] = Column_view{m_own_values.data() + offsets[j], m_own_rows.data() + offsets[j],
                                 std::uint32_t(offsets[j + 1] - offsets[j])};
    // Eigen's P maps an unknown to its row, as position() does.
    for(std::size_t u = 0; u < n; ++u)
      m_position[u] = std::uint32_t(llt.permutationP().indices()[Eigen::Index(u)]);
    return true;
#endif
  }

#if defined(ARAP_HAS_CHOLMOD)
  // Over 100 factor entries per column: a tetrahedral mesh's factor, with wide supernodes.
  static bool is_dense_factor(double lnz, std::size_t n) { return lnz > 100.0 * double(n); }

  // Whether CHOLMOD's supernodal factorization beats the up-looking one: when there are enough flops
  // per factor entry for its dense kernels to pay for their calls; below, the up-looking one, which
  // makes no call per supernode, is faster (see doc/benchmarks.md).
  static bool supernodes_pay(double flops, double lnz) { return flops > 400.0 * lnz; }
#endif

  Sparse_method m_sparse_method = Sparse_method::by_flops;
  Sparse_ordering m_sparse_ordering = Sparse_ordering::by_flops;
  const char* m_method = default_name();
#if defined(ARAP_HAS_CHOLMOD)
  // Kept for factors with dense supernodes (tetrahedral meshes), whose solves CHOLMOD's BLAS kernels
  // do well; copying them into the arrays of Cholesky_factor would double the largest allocation of the run.
  mutable cholmod_common m_common;
  cholmod_factor* m_factor = nullptr;
#endif
};

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_SPD_FACTORIZATION_H