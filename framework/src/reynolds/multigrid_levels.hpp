// The levels of the aggregation multigrid (multigrid.cpp) and their construction:
// compressed rows, the single-precision smoother copy of the finest operator, and the
// coarsening (strength-split box aggregates, Galerkin coarse operators).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "big_vector.hpp"
#include "stencil.hpp"

namespace hdisim::reynolds::multigrid_detail {

using Index = std::int32_t;

// Compressed rows, each with the couplings to lower-numbered nodes first (up to
// mid[i]): a forward sweep from zero reads only those, and the residual it leaves
// only the others.
struct Csr {
  BigVector<Index> ptr, mid, col;
  BigVector<double> val, diag;
  std::size_t size() const { return diag.size(); }
  void apply(const double* x, double* y) const {
    const std::size_t n = size();
    for (std::size_t i = 0; i < n; ++i) {
      double s = diag[i] * x[i];
      for (Index q = ptr[i]; q < ptr[i + 1]; ++q) s += val[q] * x[col[q]];
      y[i] = s;
    }
  }
};

// The finest operator's couplings in single precision for the smoother and the
// restriction: those passes stream the matrix from memory on large grids, and the
// preconditioner does not need 16 digits (FGMRES applies the exact operator).
struct Smoother5 {
  std::size_t n1 = 0, n2 = 0;
  BigVector<float> W, E, S, N, id;
  void assign(const Stencil5& A) {
    n1 = A.n1;
    n2 = A.n2;
    const std::size_t n = A.size();
    for (auto* v : {&W, &E, &S, &N, &id}) fit(*v, n);
    for (std::size_t k = 0; k < n; ++k) {
      W[k] = static_cast<float>(A.W[k]);
      E[k] = static_cast<float>(A.E[k]);
      S[k] = static_cast<float>(A.S[k]);
      N[k] = static_cast<float>(A.N[k]);
      id[k] = static_cast<float>(1.0 / A.C[k]);
    }
  }
};

struct MgLevel {
  // Level 0 reads the caller's five-point operator; coarser levels own a Csr.
  const Stencil5* A5 = nullptr;
  Csr A;
  BigVector<Index> bx, by;  // box coordinates of each node (its group at the next level)
  BigVector<Index> agg;     // aggregate (node of the next level) of each node
  // Right-hand side, solution and K-cycle vectors (coarse levels only).
  BigVector<double> x, b, v1, w1, v2, r2;
  BigVector<double> inv_diag;  // the smoother divides on its critical path otherwise
  std::size_t n = 0;

  void apply(const double* x_, double* y) const {
    if (A5)
      A5->apply({x_, n}, {y, n});
    else
      A.apply(x_, y);
  }
};

// Entries of row i of level f: calls fn(j, a_ij) for each off-diagonal.
template <class Fn>
void row(const MgLevel& f, std::size_t i, Fn&& fn) {
  if (f.A5) {
    const Stencil5& A = *f.A5;
    const std::size_t a = i % A.n1, b = i / A.n1;
    if (a > 0) fn(i - 1, A.W[i]);
    if (a + 1 < A.n1) fn(i + 1, A.E[i]);
    if (b > 0) fn(i - A.n1, A.S[i]);
    if (b + 1 < A.n2) fn(i + A.n1, A.N[i]);
  } else {
    for (Index q = f.A.ptr[i]; q < f.A.ptr[i + 1]; ++q) fn(static_cast<std::size_t>(f.A.col[q]), f.A.val[q]);
  }
}
inline double diag(const MgLevel& f, std::size_t i) { return f.A5 ? f.A5->C[i] : f.A.diag[i]; }
inline double entry(const MgLevel& f, std::size_t i, std::size_t j) {
  double v = 0;
  row(f, i, [&](std::size_t k, double a) {
    if (k == j) v += a;
  });
  return v;
}

// The aggregates of a level and the coarse operator on them, with the work arrays kept
// from one setup to the next.
class Coarsening {
 public:
  // Groups of nodes sharing a box of boxes (f.bx, f.by halved), split into connected
  // parts under strong couplings: f.agg, and c's size and boxes.
  void aggregate(MgLevel& f, MgLevel& c);
  // c.A from piecewise-constant interpolation (weighted by `weights` on the finest
  // level when given) and summing restriction.
  void galerkin(const MgLevel& f, MgLevel& c, std::span<const double> weights);

 private:
  double strength(const MgLevel& f, std::size_t i, std::size_t j, double aij, double di) const;
  BigVector<double> smax_;
  BigVector<Index> parent_, order_, count_, mptr_, members_, fillpos_, marker_;
};

}  // namespace hdisim::reynolds::multigrid_detail
