// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_SPD_FACTORIZATION_H
#define ARAP_INTERNAL_SPD_FACTORIZATION_H

#include <ARAP/internal/Large_array.h>
#include <ARAP/internal/parallel.h>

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

/// One row of a three-column right-hand side, padded to four doubles: the triangular solves move it
/// with two SSE (or one AVX) operations instead of three scalar ones.
struct alignas(32) Padded_row3
{
  double v[4];
};

/// \brief Cholesky factorization `P A P^T = L L^T` of the reduced Laplacian, with triangular solves of
/// our own that run on several threads.
///
/// With CHOLMOD, its symbolic analysis (AMD ordering, elimination tree, column counts; METIS's
/// ordering too when AMD's factor takes over 400 flops per entry, about a million surface vertices,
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
/// narrow supernodes of surface meshes cost more than the arithmetic (the plane, 40k unknowns, 1.4M
/// factor entries: its numeric factorization 0.11 s, Eigen's simplicial LLT, the same up-looking
/// algorithm, 0.05 s on one thread).
class Spd_factorization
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

  /// Number of unknowns.
  std::size_t size() const { return m_size; }

  /// Nonzeros of `L`, diagonal included (in the solves' own arrays; 0 when CHOLMOD's factor is kept).
  std::size_t factor_nonzeros() const
  {
    std::size_t nnz = m_inv_diagonal.size();
    for(const Column_view& c : m_columns)
      nnz += c.count;
    return nnz;
  }

  /// `position()[f]`: the row of unknown `f` in the permuted system that `solve_in_place()` solves.
  const std::vector<std::uint32_t>& position() const { return m_position; }

  /// Solves `L L^T x = b` in place: `x` holds `P b` (row `position()[f]` for unknown `f`) on entry and
  /// `P x` on exit. Lane 3 of each row is carried along and never read by the caller.
  void solve_in_place(std::vector<Padded_row3>& x) const
  {
    typedef Eigen::Map<Eigen::Vector4d, Eigen::Aligned32> Row;
    typedef Eigen::Map<const Eigen::Vector4d, Eigen::Aligned32> Const_row;
#if defined(ARAP_HAS_CHOLMOD)
    if(kept_cholmod_factor())
    {
      solve_with_cholmod(x);
      return;
    }
#endif
    Padded_row3* const X = x.data();
    // Each row's sum runs in two chains of alternate entries, and reads last the entry solved just
    // before it (in the elimination tree's postorder, the next row is often the parent or the child):
    // so the sums of consecutive rows overlap instead of each waiting for the previous one's result
    // at its first step (on the plane, 40k unknowns, the backward solve took 2.5 ms reading the
    // parent first, 0.9 ms so; the forward one 1.2 ms, 0.95 ms). The order is fixed by the factor
    // alone, so the result still does not depend on the threads.
    auto forward = [&](std::uint32_t i) {
      // A row lists its columns in increasing order (transpose()) or in topological order
      // (factorize_up_looking()): either way a child of the row, often the row solved just before,
      // comes last.
      const Row_view& r = m_row_views[i];
      Eigen::Vector4d a = Const_row(X[i].v), b = Eigen::Vector4d::Zero();
      std::uint32_t t = 0;
      for(; t + 2 <= r.count; t += 2)
      {
        a.noalias() -= r.values[t] * Const_row(X[r.columns[t]].v);
        b.noalias() -= r.values[t + 1] * Const_row(X[r.columns[t + 1]].v);
      }
      if(t < r.count)
        a.noalias() -= r.values[t] * Const_row(X[r.columns[t]].v);
      Row(X[i].v) = (a + b) * m_inv_diagonal[i];
    };
    auto backward = [&](std::uint32_t j) {
      // A column lists its rows in increasing order, the parent first: read from the end.
      const Column_view& c = m_columns[j];
      Eigen::Vector4d a = Const_row(X[j].v), b = Eigen::Vector4d::Zero();
      std::uint32_t t = c.count;
      for(; t >= 2; t -= 2)
      {
        a.noalias() -= c.values[t - 1] * Const_row(X[c.rows[t - 1]].v);
        b.noalias() -= c.values[t - 2] * Const_row(X[c.rows[t - 2]].v);
      }
      if(t == 1)
        a.noalias() -= c.values[0] * Const_row(X[c.rows[0]].v);
      Row(X[j].v) = (a + b) * m_inv_diagonal[j];
    };
    // Forward: every row reads rows of its own subtree only, so the bins go first and in parallel.
    run_bins([&](const std::vector<std::uint32_t>& rows) {
      for(std::uint32_t i : rows)
        forward(i);
    });
    for(std::uint32_t i : m_top)
      forward(i);
    // Backward: every column reads its ancestors only, so the top goes first.
    for(auto it = m_top.rbegin(); it != m_top.rend(); ++it)
      backward(*it);
    run_bins([&](const std::vector<std::uint32_t>& columns) {
      for(auto it = columns.rbegin(); it != columns.rend(); ++it)
        backward(*it);
    });
  }

  /// Number of subtree groups solved in parallel (1: the solves are sequential).
  std::size_t parallel_bins() const { return m_bins.size(); }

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
    m_size = 0;
    m_position.clear();
    m_inv_diagonal.clear();
    m_columns.clear();
    m_own_rows.clear();
    m_own_values.clear();
    m_row_views.clear();
    m_row_columns.clear();
    m_row_values.clear();
    m_top_row_columns.clear();
    m_top_row_values.clear();
    m_bins.clear();
    m_top.clear();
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

  template <class Body>
  void run_bins(const Body& body) const
  {
    if(m_bins.size() == 1)
      body(m_bins.front());
    else if(!m_bins.empty())
      parallel_tasks(m_bins.size(), m_threads, [&](std::size_t b) { body(m_bins[b]); });
  }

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

  // Runs `sequential`, and the caller's work passed to compute() beside it if that has not run yet.
  template <class Sequential>
  void with_beside(const Sequential& sequential)
  {
    const std::function<void()>* beside = m_beside;
    if(beside == nullptr)
    {
      sequential();
      return;
    }
    m_beside = nullptr;
    parallel_tasks(2, m_threads, [&](std::size_t task) {
      if(task == 0)
        sequential();
      else
        (*beside)();
    });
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
    // fill is high, as it is on every surface mesh, which below a million points costs more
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
      // AMD's fill grows faster than n log n on surfaces (the Loop-subdivided cactus: 47, 63 and 80
      // entries per column at 70k, 281k and 1.1M unknowns, against 38, 45 and 53 with METIS), and at
      // a million points its factor is heavy enough for METIS's time (7.8 s there, sequential, beside
      // the caller's own work) to be won back: a third fewer entries for every solve to read, 2.8x
      // fewer flops to factor. Below that AMD's factor is cheaper to get (see doc/benchmarks.md).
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
      // The same ordering again, without running AMD or METIS again (seconds at a million vertices).
      std::vector<int> ordering(static_cast<const int*>(L->Perm), static_cast<const int*>(L->Perm) + n);
      cholmod_free_factor(&L, &c);
      c.method[0].ordering = CHOLMOD_GIVEN;
      L = cholmod_analyze_p(&a, ordering.data(), nullptr, 0, &c);
    }
    // The factor's values, allocated before CHOLMOD's numeric factorization first writes them, can
    // then come in huge pages (a gigabyte at a million vertices).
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
  // per factor entry for its dense kernels to pay for their calls. Measured on the Loop-subdivided
  // cactus (spokes): 150 flops per entry at 84k vertices and 311 at 337k, where the up-looking one
  // was faster (0.18 s against 0.57 s, 2.0 s against 3.4 s), 605 at 1.35M, where it was not.
  static bool supernodes_pay(double flops, double lnz) { return flops > 400.0 * lnz; }

  // Up-looking Cholesky of P A P^T (P from `perm`, `col_count` the columns' lengths, diagonal included,
  // both from CHOLMOD's analysis). Row k of L solves a triangular system on the rows of its pattern,
  // which lie in k's subtree of the elimination tree, and its entries are appended to their columns:
  // rows of disjoint subtrees read and write disjoint columns, so plan()'s bins are factored in
  // parallel and the top after them. Every column still receives its rows in increasing order, and
  // every row is computed by the same operations in the same order whatever the bins: the factor does
  // not depend on the number of threads. The rows are the forward solve's: each is written where it is
  // computed, so that no transposition follows.
  bool factorize_up_looking(const Matrix& U, const int* perm, const int* col_count, std::vector<std::uint32_t>& parent)
  {
    const std::size_t n = size();
    const std::uint32_t none = std::uint32_t(-1);
    std::vector<std::uint32_t> inverse(n);
    for(std::size_t k = 0; k < n; ++k)
      inverse[std::size_t(perm[k])] = std::uint32_t(k);
    // C, the upper triangle of P A P^T: column max(a, b) holds row min(a, b).
    const int* up = U.outerIndexPtr();
    const int* ui = U.innerIndexPtr();
    const double* ux = U.valuePtr();
    std::vector<std::size_t> cp(n + 1, 0);
    for(std::size_t j = 0; j < n; ++j)
      for(int t = up[j]; t < up[j + 1]; ++t)
        if(std::size_t(ui[t]) <= j)
          ++cp[std::max(inverse[std::size_t(ui[t])], inverse[j]) + 1];
    std::partial_sum(cp.begin(), cp.end(), cp.begin());
    std::vector<std::uint32_t> ci(cp[n]);
    std::vector<double> cx(cp[n]);
    {
      std::vector<std::size_t> fill(cp.begin(), cp.end() - 1);
      for(std::size_t j = 0; j < n; ++j)
        for(int t = up[j]; t < up[j + 1]; ++t)
          if(std::size_t(ui[t]) <= j)
          {
            const std::uint32_t a = inverse[std::size_t(ui[t])], b = inverse[j];
            const std::size_t slot = fill[std::max(a, b)]++;
            ci[slot] = std::min(a, b);
            cx[slot] = ux[t];
          }
    }
    // The elimination tree of C, with path compression through `ancestor`.
    parent.assign(n, none);
    std::vector<std::uint32_t> ancestor(n, none);
    for(std::size_t k = 0; k < n; ++k)
      for(std::size_t t = cp[k]; t < cp[k + 1]; ++t)
        for(std::uint32_t i = ci[t]; i != none && i < k;)
        {
          const std::uint32_t next = ancestor[i];
          ancestor[i] = std::uint32_t(k);
          if(next == none)
            parent[i] = std::uint32_t(k);
          i = next;
        }

    std::vector<std::size_t> offsets(n + 1, 0);
    for(std::size_t j = 0; j < n; ++j)
      offsets[j + 1] = offsets[j] + std::size_t(std::max(col_count[j] - 1, 0));
    m_own_rows.resize(offsets[n]);
    m_own_values.resize(offsets[n]);
    std::vector<std::size_t> end(offsets.begin(), offsets.end() - 1); // where column j's next entry goes
    std::vector<double> diagonal(n, 0.0), x(n, 0.0);
    std::vector<std::uint32_t> mark(n, none);
    m_row_views.resize(n);
    // Row k: x holds column k of C scattered, then row k of L; `stack` gets k's pattern in topological
    // order (every row before its ancestors), as in Davis' cs_chol. Its nonzeros go to `columns` and
    // `values` from `written` on, in that order.
    auto row = [&](std::uint32_t k, std::vector<std::uint32_t>& stack, std::uint32_t* columns, double* values,
                   std::size_t& written) {
      std::size_t top = n;
      mark[k] = k;
      for(std::size_t t = cp[k]; t < cp[k + 1]; ++t)
      {
        std::uint32_t i = ci[t];
        x[i] = cx[t];
        std::size_t length = 0;
        for(; mark[i] != k; i = parent[i])
        {
          stack[length++] = i;
          mark[i] = k;
        }
        while(length > 0)
          stack[--top] = stack[--length];
      }
      double d = x[k];
      x[k] = 0;
      const std::size_t first = written;
      for(; top < n; ++top)
      {
        const std::uint32_t i = stack[top];
        const double lki = x[i] / diagonal[i];
        x[i] = 0;
        for(std::size_t t = offsets[i]; t < end[i]; ++t)
          x[std::size_t(m_own_rows[t])] -= m_own_values[t] * lki;
        d -= lki * lki;
        if(end[i] == offsets[i + 1])
          return false; // more entries than the analysis counted: do not write past the column
        m_own_rows[end[i]] = int(k);
        m_own_values[end[i]++] = lki;
        if(lki != 0.0)
        {
          columns[written] = i;
          values[written++] = lki;
        }
      }
      m_row_views[k] = Row_view{values + first, columns + first, std::uint32_t(written - first)};
      if(!(d > 0) || !std::isfinite(d))
        return false; // not (numerically) positive definite
      diagonal[k] = std::sqrt(d);
      return true;
    };
    // The factorization's work per column is about its length squared.
    std::vector<std::size_t> work(n);
    for(std::size_t j = 0; j < n; ++j)
      work[j] = std::size_t(col_count[j]) * std::size_t(col_count[j]);
    plan(parent, work);
    // A row's entries lie in columns of its own subtree, so a bin's rows hold at most as many entries
    // as its columns (fewer by those of the top's rows): each bin writes its rows into a region of
    // that size (the unused end is never touched, so never paged in), and the top, whose size is then
    // known, into arrays of its own.
    std::vector<std::size_t> region(m_bins.size() + 1, 0);
    for(std::size_t b = 0; b < m_bins.size(); ++b)
    {
      region[b + 1] = region[b];
      for(std::uint32_t j : m_bins[b])
        region[b + 1] += offsets[j + 1] - offsets[j];
    }
    m_row_columns.resize(region.back());
    m_row_values.resize(region.back());
    std::vector<std::size_t> written(region.begin(), region.end() - 1);
    std::atomic<bool> ok{true};
    auto rows = [&](const std::vector<std::uint32_t>& list, std::uint32_t* columns, double* values, std::size_t& at) {
      std::vector<std::uint32_t> stack(n);
      for(std::uint32_t k : list)
        if(!ok.load(std::memory_order_relaxed) || !row(k, stack, columns, values, at))
        {
          ok = false;
          return;
        }
    };
    if(m_bins.size() == 1)
      with_beside([&] { rows(m_bins.front(), m_row_columns.data(), m_row_values.data(), written.front()); });
    else
      parallel_tasks(m_bins.size(), m_threads, [&](std::size_t b) {
        rows(m_bins[b], m_row_columns.data(), m_row_values.data(), written[b]);
      });
    if(ok && !m_top.empty())
    {
      std::size_t in_bins = 0;
      for(std::size_t b = 0; b < m_bins.size(); ++b)
        in_bins += written[b] - region[b];
      std::size_t at = 0;
      m_top_row_columns.resize(offsets[n] - in_bins);
      m_top_row_values.resize(offsets[n] - in_bins);
      with_beside([&] { rows(m_top, m_top_row_columns.data(), m_top_row_values.data(), at); });
    }
    m_bins.clear();
    m_top.clear();
    if(!ok)
      return false;

    m_inv_diagonal.resize(n);
    m_columns.resize(n);
    m_position = std::move(inverse);
    for(std::size_t j = 0; j < n; ++j)
    {
      m_inv_diagonal[j] = 1.0 / diagonal[j];
      m_columns[j] = Column_view{m_own_values.data() + offsets[j], m_own_rows.data() + offsets[j],
                                 std::uint32_t(end[j] - offsets[j])};
    }
    return true;
  }
#endif

  // The parent of a column in the elimination tree: its first row below the diagonal.
  std::vector<std::uint32_t> parents_of_columns() const
  {
    std::vector<std::uint32_t> parent(size(), std::uint32_t(-1));
    for(std::size_t j = 0; j < size(); ++j)
      for(std::uint32_t t = 0; t < m_columns[j].count; ++t)
        parent[j] = std::min(parent[j], std::uint32_t(m_columns[j].rows[t]));
    return parent;
  }

  // The rows of L from its columns, without their zeros (the explicit zeros of CHOLMOD's relaxed
  // supernodes, or entries that cancelled exactly).
  void transpose()
  {
    const std::size_t n = size();
    std::vector<std::size_t> offsets(n + 1, 0);
    for(const Column_view& c : m_columns)
      for(std::uint32_t t = 0; t < c.count; ++t)
        if(c.values[t] != 0.0)
          ++offsets[std::size_t(c.rows[t]) + 1];
    for(std::size_t k = 0; k < n; ++k)
      offsets[k + 1] += offsets[k];
    m_row_columns.resize(offsets[n]);
    m_row_values.resize(offsets[n]);
    std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
    for(std::size_t j = 0; j < n; ++j)
      for(std::uint32_t t = 0; t < m_columns[j].count; ++t)
        if(const double v = m_columns[j].values[t]; v != 0.0)
        {
          const std::size_t r = fill[std::size_t(m_columns[j].rows[t])]++;
          m_row_columns[r] = std::uint32_t(j);
          m_row_values[r] = v;
        }
    m_row_views.resize(n);
    for(std::size_t k = 0; k < n; ++k)
      m_row_views[k] = Row_view{m_row_values.data() + offsets[k], m_row_columns.data() + offsets[k],
                                std::uint32_t(offsets[k + 1] - offsets[k])};
  }

  // Splits the elimination tree (`parent`, none for a root) into a top part, run sequentially, and
  // subtrees grouped into bins of about equal `work` (per column), one per thread. The top grows from
  // the roots, always by the heaviest subtree, for as long as that lowers the estimated time (top work
  // + heaviest bin).
  void plan(const std::vector<std::uint32_t>& parent, const std::vector<std::size_t>& work)
  {
    const std::size_t n = size();
    const std::size_t threads = m_threads == 0 ? default_thread_count() : m_threads;
    m_bins.clear();
    m_top.clear();
    // Below this much work (factor entries for a solve) it takes microseconds: not worth a thread.
    const std::size_t min_parallel_work = 20000;
    const std::size_t total_work = std::accumulate(work.begin(), work.end(), std::size_t(0));
    if(threads <= 1 || total_work < min_parallel_work)
    {
      m_bins.emplace_back(n);
      for(std::size_t k = 0; k < n; ++k)
        m_bins.front()[k] = std::uint32_t(k);
      return;
    }
    // Children come before parents.
    const std::uint32_t none = std::uint32_t(-1);
    std::vector<std::size_t> subtree(work);
    for(std::size_t j = 0; j < n; ++j)
      if(parent[j] != none)
        subtree[parent[j]] += subtree[j];
    std::vector<std::size_t> child_offsets(n + 1, 0);
    for(std::size_t j = 0; j < n; ++j)
      if(parent[j] != none)
        ++child_offsets[parent[j] + 1];
    for(std::size_t k = 0; k < n; ++k)
      child_offsets[k + 1] += child_offsets[k];
    std::vector<std::uint32_t> children(child_offsets[n]);
    {
      std::vector<std::size_t> fill(child_offsets.begin(), child_offsets.end() - 1);
      for(std::size_t j = 0; j < n; ++j)
        if(parent[j] != none)
          children[fill[parent[j]]++] = std::uint32_t(j);
    }

    auto heavier = [&](std::uint32_t a, std::uint32_t b) { return subtree[a] < subtree[b]; };
    std::vector<std::uint32_t> frontier; // a max-heap on subtree work
    for(std::size_t j = 0; j < n; ++j)
      if(parent[j] == none)
        frontier.push_back(std::uint32_t(j));
    std::make_heap(frontier.begin(), frontier.end(), heavier);

    // Longest-processing-time assignment of the frontier to the bins; returns the heaviest bin.
    std::vector<std::uint32_t> sorted;
    std::vector<std::size_t> load(threads);
    std::vector<std::size_t> bin_of_root;
    auto assign = [&](bool keep) {
      sorted = frontier;
      std::sort(sorted.begin(), sorted.end(), [&](std::uint32_t a, std::uint32_t b) { return heavier(b, a); });
      std::fill(load.begin(), load.end(), 0);
      if(keep)
        bin_of_root.resize(sorted.size());
      for(std::size_t k = 0; k < sorted.size(); ++k)
      {
        const std::size_t b = std::size_t(std::min_element(load.begin(), load.end()) - load.begin());
        load[b] += subtree[sorted[k]];
        if(keep)
          bin_of_root[k] = b;
      }
      return *std::max_element(load.begin(), load.end());
    };

    std::vector<std::uint32_t> top;
    std::size_t top_work = 0, best_time = assign(false), best_top = 0;
    const std::size_t max_expansions = 512, patience = 64;
    for(std::size_t e = 0; e < max_expansions && !frontier.empty(); ++e)
    {
      std::pop_heap(frontier.begin(), frontier.end(), heavier);
      std::uint32_t r = frontier.back();
      frontier.pop_back();
      // A chain (the dense last columns of a minimum-degree ordering) is sequential anyway: one step.
      while(child_offsets[r + 1] - child_offsets[r] == 1)
      {
        top.push_back(r);
        top_work += subtree[r] - subtree[children[child_offsets[r]]];
        r = children[child_offsets[r]];
      }
      top.push_back(r);
      top_work += subtree[r] - subtree_children_work(r, subtree, child_offsets, children);
      for(std::size_t t = child_offsets[r]; t < child_offsets[r + 1]; ++t)
      {
        frontier.push_back(children[t]);
        std::push_heap(frontier.begin(), frontier.end(), heavier);
      }
      const std::size_t time = top_work + assign(false);
      if(time < best_time)
      {
        best_time = time;
        best_top = top.size();
      }
      else if(top.size() - best_top > patience)
        break;
    }
    // Rebuild the frontier of the best top found.
    top.resize(best_top);
    std::vector<char> in_top(n, 0);
    for(std::uint32_t r : top)
      in_top[r] = 1;
    frontier.clear();
    for(std::size_t j = 0; j < n; ++j)
      if(!in_top[j] && (parent[j] == none || in_top[parent[j]]))
        frontier.push_back(std::uint32_t(j));
    assign(true);
    if(best_time * 10 > total_work * 9)
    {
      // Not worth it (a tree that is mostly one chain): one sequential bin.
      m_bins.emplace_back(n);
      for(std::size_t k = 0; k < n; ++k)
        m_bins.front()[k] = std::uint32_t(k);
      return;
    }
    // Label every column with its bin (top: threads), then list each bin's columns in order.
    std::vector<std::uint32_t> label(n, std::uint32_t(threads));
    std::vector<std::uint32_t> stack;
    for(std::size_t k = 0; k < sorted.size(); ++k)
    {
      stack.push_back(sorted[k]);
      while(!stack.empty())
      {
        const std::uint32_t j = stack.back();
        stack.pop_back();
        label[j] = std::uint32_t(bin_of_root[k]);
        for(std::size_t t = child_offsets[j]; t < child_offsets[j + 1]; ++t)
          stack.push_back(children[t]);
      }
    }
    m_bins.assign(threads, {});
    for(std::size_t j = 0; j < n; ++j)
      (label[j] == threads ? m_top : m_bins[label[j]]).push_back(std::uint32_t(j));
    m_bins.erase(std::remove_if(m_bins.begin(), m_bins.end(), [](const auto& b) { return b.empty(); }), m_bins.end());
  }

  static std::size_t subtree_children_work(std::uint32_t r, const std::vector<std::size_t>& subtree,
                                           const std::vector<std::size_t>& child_offsets,
                                           const std::vector<std::uint32_t>& children)
  {
    std::size_t w = 0;
    for(std::size_t t = child_offsets[r]; t < child_offsets[r + 1]; ++t)
      w += subtree[children[t]];
    return w;
  }

  unsigned m_threads = 0;
  Sparse_method m_sparse_method = Sparse_method::by_flops;
  Sparse_ordering m_sparse_ordering = Sparse_ordering::by_flops;
  const std::function<void()>* m_beside = nullptr; // compute()'s `beside` until it has run
  std::size_t m_size = 0;
  const char* m_method = default_name();
#if defined(ARAP_HAS_CHOLMOD)
  // Kept for factors with dense supernodes (tetrahedral meshes), whose solves CHOLMOD's BLAS kernels
  // do well; copying them into the arrays below would double the largest allocation of the run.
  mutable cholmod_common m_common;
  cholmod_factor* m_factor = nullptr;
#endif
  std::vector<std::uint32_t> m_position;
  std::vector<double> m_inv_diagonal;
  // Column j of L below the diagonal: `count` values and their rows, in CHOLMOD's supernodes (explicit
  // zeros of relaxed supernodes included) or in m_own_* (Eigen's factor).
  struct Column_view
  {
    const double* values;
    const int* rows;
    std::uint32_t count;
  };
  std::vector<Column_view> m_columns;
  Large_array<int> m_own_rows;
  Large_array<double> m_own_values;
  // Row i of L left of the diagonal, without zeros: in m_row_* (transpose(), or the bins of the
  // up-looking factorization) or m_top_row_* (the top of the up-looking factorization).
  struct Row_view
  {
    const double* values;
    const std::uint32_t* columns;
    std::uint32_t count;
  };
  std::vector<Row_view> m_row_views;
  Large_array<std::uint32_t> m_row_columns;
  Large_array<double> m_row_values;
  Large_array<std::uint32_t> m_top_row_columns;
  Large_array<double> m_top_row_values;
  std::vector<std::vector<std::uint32_t>> m_bins; // columns of each bin, increasing
  std::vector<std::uint32_t> m_top;               // the rest, increasing
};

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_SPD_FACTORIZATION_H
