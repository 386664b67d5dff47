// Aggregation multigrid for the five-point Reynolds Jacobian, used as the
// preconditioner of flexible GMRES.
//
// Why this design: the Jacobian mixes convection-dominated rows (rails, cell Peclet
// numbers of 10-100) with diffusion-dominated recesses whose conductance is 1e6
// times larger, separated by steps one cell wide. Piecewise-constant aggregation
// with Galerkin coarse operators (additive correction) sums fine equations, so a
// coarse equation is a mass balance of its aggregate whatever the coefficients.
// Aggregates are geometric (2 x 2 boxes of the tensor grid, then boxes of boxes)
// but split into their strongly coupled parts: a rail node and the recess node next
// to it are coupled strongly from the rail's side and negligibly from the recess
// side, and an aggregate holding both would get the recess's correction on the rail
// (measured: FGMRES needed 50-100 iterations to 1e-8 with plain boxes on a femto
// slider, 17-20 with split boxes, 13 for a Poisson problem). Gauss-Seidel in x order
// follows the flow. Plain
// aggregation needs the K-cycle (Notay & Vassilevski 2008: two Krylov-accelerated
// coarse corrections per level) to converge independently of the grid size.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "linear_solver.hpp"
#include "multigrid_levels.hpp"
#include "parallel.hpp"

namespace hdisim::reynolds {

namespace {

using namespace multigrid_detail;

// a . b over [k0, k1) in four interleaved partial sums: one chain of dependent adds
// runs at one element per add latency (perf: the Gram-Schmidt products were a tenth of
// a time step). Blocks start at fixed indices, so the bits do not depend on the team.
inline double dot_range(const double* a, const double* b, std::size_t k0, std::size_t k1) {
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  std::size_t k = k0;
  for (; k + 4 <= k1; k += 4) {
    s0 += a[k] * b[k];
    s1 += a[k + 1] * b[k + 1];
    s2 += a[k + 2] * b[k + 2];
    s3 += a[k + 3] * b[k + 3];
  }
  for (; k < k1; ++k) s0 += a[k] * b[k];
  return (s0 + s1) + (s2 + s3);
}

// The Krylov vector work, on the team when there is one. Sums are over fixed blocks
// added in order, so they do not depend on the team size.
class Kernels {
 public:
  explicit Kernels(Team* team) : team_(team) {}
  template <class F>
  void each(std::size_t n, const F& fn) const {
    if (team_ && team_->size() > 1)
      team_->for_each(n, fn);
    else if (n > 0)
      fn(std::size_t(0), n);
  }
  // Sum of term(b0, b1) over the blocks [b0, b1) of Team::kBlock indices.
  template <class F>
  double sum(std::size_t n, const F& block_term) const {
    const std::size_t nb = (n + Team::kBlock - 1) / Team::kBlock;
    double* p = partial_.data();
    each(nb, [&](std::size_t q0, std::size_t q1) {
      for (std::size_t q = q0; q < q1; ++q) p[q] = block_term(q * Team::kBlock, std::min(n, (q + 1) * Team::kBlock));
    });
    double s = 0;
    for (std::size_t q = 0; q < nb; ++q) s += p[q];
    return s;
  }
  double dot(const double* a, const double* b, std::size_t n) const {
    return sum(n, [&](std::size_t k0, std::size_t k1) { return dot_range(a, b, k0, k1); });
  }
  void reserve(std::size_t n, std::size_t vectors) {
    const std::size_t nb = (n + Team::kBlock - 1) / Team::kBlock + 1;
    if (partial_.size() < nb * vectors) partial_.assign(nb * vectors, 0.0);
  }
  double* partial() const { return partial_.data(); }
  Team* team() const { return team_; }

 private:
  Team* team_;
  mutable std::vector<double> partial_;
};

class MultigridSolver final : public LinearSolver {
 public:
  MultigridSolver(std::size_t n1, std::size_t n2, KrylovSpace& space, const MultigridOptions& o, Team* team)
      : opt_(o), n1_(n1), n2_(n2), space_(space), kern_(team) {
    const std::size_t n = n1 * n2, m = static_cast<std::size_t>(opt_.restart);
    levels_.reserve(40);
    space_.reserve(n, opt_);
    Hm_.assign((m + 1) * m, 0.0);
    cs_.assign(m, 0.0);
    sn_.assign(m, 0.0);
    g_.assign(m + 1, 0.0);
    y_.assign(m, 0.0);
    t_.assign(n, 0.0);
    inv_scale_.assign(n, 0.0);
    h_.assign(m + 1, 0.0);
    row_tmp_.assign(n1, 0.0);
    kern_.reserve(n, m + 2);
  }

  const char* name() const override { return "multigrid"; }

  void setup(const Stencil5& A, std::span<const double> row_scale, bool refresh) override {
    scale_ = row_scale;
    for (std::size_t k = 0; k < row_scale.size(); ++k) inv_scale_[k] = 1.0 / row_scale[k];
    if (levels_.empty()) levels_.emplace_back();
    MgLevel& L0 = levels_[0];
    L0.A5 = &A;
    L0.n = A.size();
    f5_.assign(A);
    // The weights are copied: the caller's vector (the Newton iterate) moves on while
    // this hierarchy is kept.
    if (weights_in_.size() == L0.n) {
      fit(weights_store_, L0.n);
      std::copy(weights_in_.begin(), weights_in_.end(), weights_store_.begin());
      weights_ = weights_store_;
    } else {
      weights_ = {};
    }
    if (refresh || !structured_) {
      // New aggregates: the strength of the couplings is set mostly by the geometry,
      // so one aggregation serves all Newton steps of a solve.
      fit(L0.bx, L0.n);
      fit(L0.by, L0.n);
      for (std::size_t j = 0; j < n2_; ++j)
        for (std::size_t i = 0; i < n1_; ++i) {
          L0.bx[j * n1_ + i] = static_cast<Index>(i);
          L0.by[j * n1_ + i] = static_cast<Index>(j);
        }
      nlev_ = 1;
      while (levels_[nlev_ - 1].n > opt_.coarsest && nlev_ < 30) {
        if (nlev_ == levels_.size()) levels_.emplace_back();
        MgLevel& f = levels_[nlev_ - 1];
        MgLevel& c = levels_[nlev_];
        coarsening_.aggregate(f, c);
        // Coarsening that stalls (everything split) would only add cost.
        if (c.n * 10 > f.n * 9) break;
        coarsening_.galerkin(f, c, weights_);
        set_inv_diag(c);
        for (auto* v : {&c.x, &c.b, &c.v1, &c.w1, &c.v2, &c.r2}) fit(*v, c.n);
        ++nlev_;
      }
      structured_ = true;
    } else {
      for (std::size_t l = 1; l < nlev_; ++l) {
        coarsening_.galerkin(levels_[l - 1], levels_[l], weights_);
        set_inv_diag(levels_[l]);
      }
    }
    factor_dense(levels_[nlev_ - 1]);
  }

  void set_operator(const Stencil5& A, std::span<const double> row_scale) override {
    if (levels_.empty() || levels_[0].n != A.size()) {
      setup(A, row_scale, true);
      return;
    }
    scale_ = row_scale;
    for (std::size_t k = 0; k < row_scale.size(); ++k) inv_scale_[k] = 1.0 / row_scale[k];
    levels_[0].A5 = &A;
  }

  bool keeps_preconditioner() const override { return true; }

  void set_interpolation_weights(std::span<const double> v) override { weights_in_ = v; }

  void set_inv_diag(MgLevel& L) {
    fit(L.inv_diag, L.n);
    for (std::size_t i = 0; i < L.n; ++i) L.inv_diag[i] = 1.0 / diag(L, i);
  }

  int solve(std::span<const double> b, std::span<double> x, double rtol, bool guess, int limit) override {
    return fgmres(b, x, rtol, guess, limit > 0 ? std::min(limit, opt_.max_iterations) : opt_.max_iterations);
  }

  int levels() const { return static_cast<int>(nlev_); }

 private:
  // Gauss-Seidel sweep. `from_zero`: x is 0 on entry, so the not-yet-visited
  // neighbours contribute nothing and x need not be cleared first.
  void smooth(const MgLevel& L, const double* b, double* x, bool forward, bool from_zero) const {
    if (L.A5) {  // the finest level only ever starts from zero here
      forward_from_zero5(f5_, b, x);
      return;
    }
    const Csr& A = L.A;
    const double* id = L.inv_diag.data();
    const std::size_t n = L.n;
    if (from_zero) {
      // Only couplings to already-visited (lower-numbered) nodes count.
      for (std::size_t i = 0; i < n; ++i) {
        double s = b[i];
        for (Index q = A.ptr[i]; q < A.mid[i]; ++q) s -= A.val[q] * x[A.col[q]];
        x[i] = s * id[i];
      }
      return;
    }
    auto node = [&](std::size_t i) {
      double s = b[i];
      for (Index q = A.ptr[i]; q < A.ptr[i + 1]; ++q) s -= A.val[q] * x[A.col[q]];
      x[i] = s * id[i];
    };
    if (forward)
      for (std::size_t i = 0; i < n; ++i) node(i);
    else
      for (std::size_t i = n; i-- > 0;) node(i);
  }

  static void forward_from_zero5(const Smoother5& A, const double* b, double* x) {
    const std::size_t n1 = A.n1, n2 = A.n2;
    const float *W = A.W.data(), *S = A.S.data(), *id = A.id.data();
    for (std::size_t j = 0; j < n2; ++j) {
      const std::size_t r = j * n1;
      if (j > 0)
        for (std::size_t i = 0; i < n1; ++i) x[r + i] = b[r + i] - S[r + i] * x[r + i - n1];
      else
        for (std::size_t i = 0; i < n1; ++i) x[r + i] = b[r + i];
      x[r] *= id[r];
      for (std::size_t i = 1; i < n1; ++i) x[r + i] = (x[r + i] - W[r + i] * x[r + i - 1]) * id[r + i];
    }
  }

  void factor_dense(const MgLevel& L) {
    const std::size_t n = L.n;
    nc_ = n;
    // A coarsest level left large by stalled coarsening is not factorised (its dense
    // LU would cost n^2 memory): a few sweeps serve there, FGMRES absorbs the rest.
    dense_ok_ = n <= kMaxDense;
    if (!dense_ok_) return;
    fit(dense_, n * n);
    fit(piv_, n);
    std::fill(dense_.begin(), dense_.end(), 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      dense_[k * n + k] = diag(L, k);
      row(L, k, [&](std::size_t j, double a) { dense_[k * n + j] += a; });
    }
    // LU with partial pivoting, row-major.
    for (std::size_t c = 0; c < n; ++c) {
      std::size_t p = c;
      for (std::size_t r = c + 1; r < n; ++r)
        if (std::fabs(dense_[r * n + c]) > std::fabs(dense_[p * n + c])) p = r;
      piv_[c] = p;
      if (p != c)
        for (std::size_t q = 0; q < n; ++q) std::swap(dense_[c * n + q], dense_[p * n + q]);
      const double d = dense_[c * n + c];
      if (d == 0.0) continue;  // singular coarse block: the solve leaves it at zero
      for (std::size_t r = c + 1; r < n; ++r) {
        const double l = dense_[r * n + c] / d;
        if (l == 0.0) continue;
        dense_[r * n + c] = l;
        for (std::size_t q = c + 1; q < n; ++q) dense_[r * n + q] -= l * dense_[c * n + q];
      }
    }
  }

  void solve_dense(const double* b, double* x) const {
    const std::size_t n = nc_;
    if (!dense_ok_) {
      const MgLevel& L = levels_[nlev_ - 1];
      smooth(L, b, x, true, true);
      if (L.A5) return;  // no coarsening at all: one sweep is the preconditioner
      for (int k = 0; k < 3; ++k) {
        smooth(L, b, x, false, false);
        smooth(L, b, x, true, false);
      }
      return;
    }
    std::copy(b, b + n, x);
    for (std::size_t c = 0; c < n; ++c) {
      if (piv_[c] != c) std::swap(x[c], x[piv_[c]]);
      for (std::size_t r = c + 1; r < n; ++r) x[r] -= dense_[r * n + c] * x[c];
    }
    for (std::size_t c = n; c-- > 0;) {
      double s = x[c];
      for (std::size_t q = c + 1; q < n; ++q) s -= dense_[c * n + q] * x[q];
      const double d = dense_[c * n + c];
      x[c] = d != 0.0 ? s / d : 0.0;
    }
  }

  // x = M_l^-1 b, from x = 0: smooth, correct on the aggregates, smooth.
  void cycle(std::size_t l, const double* b, double* x) {
    if (l + 1 == nlev_) {
      solve_dense(b, x);
      return;
    }
    MgLevel& L = levels_[l];
    MgLevel& Cn = levels_[l + 1];
    const std::size_t n = L.n;
    smooth(L, b, x, true, true);
    // After a forward sweep from zero each row is exact but for the neighbours
    // visited later, so the residual is minus their couplings: restrict it directly.
    std::fill(Cn.b.begin(), Cn.b.end(), 0.0);
    if (L.A5) {
      const Smoother5& A = f5_;
      const std::size_t n1 = A.n1, n2 = A.n2;
      for (std::size_t j = 0; j < n2; ++j) {
        const std::size_t r = j * n1;
        for (std::size_t i = 0; i < n1; ++i) {
          const std::size_t k = r + i;
          double v = 0;
          if (i + 1 < n1) v += A.E[k] * x[k + 1];
          if (j + 1 < n2) v += A.N[k] * x[k + n1];
          Cn.b[L.agg[k]] -= v;
        }
      }
    } else {
      const Csr& A = L.A;
      for (std::size_t i = 0; i < n; ++i) {
        double v = 0;
        for (Index q = A.mid[i]; q < A.ptr[i + 1]; ++q) v += A.val[q] * x[A.col[q]];
        Cn.b[L.agg[i]] -= v;
      }
    }
    if (l + 2 == nlev_)
      solve_dense(Cn.b.data(), Cn.x.data());
    else
      kcycle(l + 1);
    if (L.A5) {
      backward_with_correction5(f5_, L.agg.data(), Cn.x.data(), b, x);
    } else {
      for (std::size_t i = 0; i < n; ++i) x[i] += Cn.x[L.agg[i]];
      smooth(L, b, x, false, false);
    }
  }

  // x += P xc followed by a backward sweep, in one pass: row j - 1 gets its coarse
  // correction just before row j, the first that reads it, is swept.
  void backward_with_correction5(const Smoother5& A, const Index* agg, const double* xc, const double* b,
                                 double* x) const {
    const std::size_t n1 = A.n1, n2 = A.n2;
    const float *W = A.W.data(), *E = A.E.data(), *S = A.S.data(), *N = A.N.data(), *id = A.id.data();
    auto correct = [&](std::size_t j) {
      const std::size_t r = j * n1;
      if (weights_.empty())
        for (std::size_t i = 0; i < n1; ++i) x[r + i] += xc[agg[r + i]];
      else
        for (std::size_t i = 0; i < n1; ++i) x[r + i] += weights_[r + i] * xc[agg[r + i]];
    };
    correct(n2 - 1);
    double* t = row_tmp_.data();
    for (std::size_t j = n2; j-- > 0;) {
      if (j > 0) correct(j - 1);
      const std::size_t r = j * n1;
      const double* xs = j > 0 ? x + r - n1 : nullptr;
      const double* xn = j + 1 < n2 ? x + r + n1 : nullptr;
      for (std::size_t i = 0; i < n1; ++i) {
        double v = b[r + i];
        if (xs) v -= S[r + i] * xs[i];
        if (xn) v -= N[r + i] * xn[i];
        t[i] = v;
      }
      if (n1 == 1) {
        x[r] = t[0] * id[r];
        continue;
      }
      std::size_t k = r + n1 - 1;
      x[k] = (t[n1 - 1] - W[k] * x[k - 1]) * id[k];
      for (std::size_t i = n1 - 1; i-- > 1;) {
        k = r + i;
        x[k] = (t[i] - W[k] * x[k - 1] - E[k] * x[k + 1]) * id[k];
      }
      x[r] = (t[0] - E[r] * x[r + 1]) * id[r];
    }
  }

  // Level l's x ~ A_l^-1 b_l by two steps of a minimal-residual (GCR) iteration
  // preconditioned by the cycle of level l; the second only when the first leaves
  // more than a quarter of the residual, and only where level l is at most 1/2.5 of
  // level l - 1: along steps the aggregates split and coarsening slows down, and two
  // visits per level there would make the cycle's cost grow with the depth. (The
  // bound was 1/3 once: the first coarsening of the femto grids is 2.96-2.98, so
  // level 1 never got its second step, and on the micro-trailing-pad slider at 513^2
  // FGMRES then stalled above 1e-3 in 200 iterations: 37 to 1e-8 with it.)
  void kcycle(std::size_t l) {
    MgLevel& L = levels_[l];
    const Csr& A = L.A;  // coarse levels are compressed rows
    const std::size_t n = L.n;
    double *b = L.b.data(), *x = L.x.data(), *v1 = L.v1.data(), *w1 = L.w1.data();
    cycle(l, b, v1);
    // w1 = A v1 with the dot products it is needed for, in one pass.
    double rho1 = 0, c1 = 0, nb2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double t = A.diag[i] * v1[i];
      for (Index q = A.ptr[i]; q < A.ptr[i + 1]; ++q) t += A.val[q] * v1[A.col[q]];
      w1[i] = t;
      rho1 += t * t;
      c1 += t * b[i];
      nb2 += b[i] * b[i];
    }
    if (!(rho1 > 0)) {
      std::fill(L.x.begin(), L.x.end(), 0.0);
      return;
    }
    const double a1 = c1 / rho1;
    // |b - a1 w1|^2 = |b|^2 - c1^2 / rho1 (GCR: the new residual is orthogonal to w1).
    const double r2sq = nb2 - a1 * c1;
    if (2.5 * n > levels_[l - 1].n || r2sq <= 0.0625 * nb2) {
      for (std::size_t k = 0; k < n; ++k) x[k] = a1 * v1[k];
      return;
    }
    double *r2 = L.r2.data(), *v2 = L.v2.data();
    for (std::size_t k = 0; k < n; ++k) r2[k] = b[k] - a1 * w1[k];
    cycle(l, r2, v2);
    // w2 = A v2 is only needed through w2.w1, w2.w2 and w2.r2.
    double d21 = 0, d22 = 0, d2r = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double t = A.diag[i] * v2[i];
      for (Index q = A.ptr[i]; q < A.ptr[i + 1]; ++q) t += A.val[q] * v2[A.col[q]];
      d21 += t * w1[i];
      d22 += t * t;
      d2r += t * r2[i];
    }
    // Orthogonalise w2 against w1 (beta), then minimise: with w1.r2 = 0,
    // a2 = w2.r2 / |w2 - beta w1|^2.
    const double beta = d21 / rho1;
    const double rho2 = d22 - beta * d21;
    const double a2 = rho2 > 1e-12 * d22 ? d2r / rho2 : 0.0;
    const double c = a1 - a2 * beta;
    for (std::size_t k = 0; k < n; ++k) x[k] = c * v1[k] + a2 * v2[k];
  }

  // w -= V h with h = V^T w over the first `cnt` basis vectors (classical
  // Gram-Schmidt: two passes over the basis), block by block; returns |w|^2 after.
  double orthogonalise(double* w, std::size_t cnt, std::size_t n, double* h) const {
    const double* V = space_.V.data();
    const std::size_t nb = (n + Team::kBlock - 1) / Team::kBlock;
    double* part = kern_.partial();  // nb x cnt
    kern_.each(nb, [&](std::size_t q0, std::size_t q1) {
      for (std::size_t q = q0; q < q1; ++q) {
        const std::size_t k0 = q * Team::kBlock, k1 = std::min(n, k0 + Team::kBlock);
        for (std::size_t i = 0; i < cnt; ++i) {
          const double* v = V + i * n;
          part[q * cnt + i] = dot_range(w, v, k0, k1);
        }
      }
    });
    for (std::size_t i = 0; i < cnt; ++i) {
      double s = 0;
      for (std::size_t q = 0; q < nb; ++q) s += part[q * cnt + i];
      h[i] = s;
    }
    return kern_.sum(n, [&](std::size_t k0, std::size_t k1) {
      for (std::size_t i = 0; i < cnt; ++i) {
        const double* v = V + i * n;
        const double hi = h[i];
        for (std::size_t k = k0; k < k1; ++k) w[k] -= hi * v[k];
      }
      return dot_range(w, w, k0, k1);
    });
  }

  // r = b - D A x (x, r of length n).
  void residual(std::span<const double> b, const double* x, double* r) const {
    const Stencil5& A = *levels_[0].A5;
    const double* sc = scale_.data();
    kern_.each(A.n2, [&](std::size_t j0, std::size_t j1) {
      A.apply_rows(x, r, nullptr, j0, j1);
      for (std::size_t k = j0 * A.n1; k < j1 * A.n1; ++k) r[k] = b[k] - sc[k] * r[k];
    });
  }

  // Right-preconditioned flexible GMRES(m) from x = 0 on D A (D the row scales), with
  // preconditioner M^-1 D^-1 (M the cycle on A). The preconditioner (a K-cycle)
  // changes from one application to the next, hence the stored Z.
  int fgmres(std::span<const double> b, std::span<double> x, double rtol, bool guess, int max_iterations) {
    double* V_ = space_.V.data();
    double* Z_ = space_.Z.data();
    const MgLevel& L0 = levels_[0];
    const std::size_t n = L0.n, m = static_cast<std::size_t>(opt_.restart);
    if (!guess) std::fill(x.begin(), x.end(), 0.0);
    const double nb = std::sqrt(kern_.dot(b.data(), b.data(), n));
    if (nb == 0.0) {
      std::fill(x.begin(), x.end(), 0.0);
      return 0;
    }
    const double target = rtol * nb;
    int total = 0;
    double* r = V_;
    double beta = nb;
    if (guess) {
      residual(b, x.data(), r);
      beta = std::sqrt(kern_.dot(r, r, n));
      if (beta <= target) return 0;
      if (beta >= nb) guess = false;  // worse than no guess
    }
    if (!guess) {
      std::fill(x.begin(), x.end(), 0.0);
      std::copy(b.begin(), b.end(), r);
      beta = nb;
    }
    while (total < max_iterations) {
      kern_.each(n, [&](std::size_t k0, std::size_t k1) {
        for (std::size_t k = k0; k < k1; ++k) V_[k] = r[k] / beta;
      });
      std::fill(g_.begin(), g_.end(), 0.0);
      g_[0] = beta;
      std::size_t j = 0;
      double res = beta;
      for (; j < m && total < max_iterations; ++j) {
        ++total;
        double* vj = &V_[j * n];
        double* zj = &Z_[j * n];
        double* w = &V_[(j + 1) * n];
        {
          const double* is = inv_scale_.data();
          double* t = t_.data();
          kern_.each(n, [&](std::size_t k0, std::size_t k1) {
            for (std::size_t k = k0; k < k1; ++k) t[k] = vj[k] * is[k];
          });
        }
        cycle(0, t_.data(), zj);
        // w = D A z and |w|^2 in one pass.
        const double wn0 = std::sqrt(apply_scaled_norm(zj, w));
        // Classical Gram-Schmidt in cache-sized blocks (two passes over the basis
        // instead of 2(j+1)), repeated once when it cancelled badly (Daniel et al.
        // 1976 criterion); the Krylov basis is the largest memory stream here.
        for (std::size_t i = 0; i <= j; ++i) Hm_[i * m + j] = 0;
        double hn = 0;
        for (int pass = 0; pass < 2; ++pass) {
          hn = std::sqrt(orthogonalise(w, j + 1, n, h_.data()));
          for (std::size_t i = 0; i <= j; ++i) Hm_[i * m + j] += h_[i];
          if (hn > 0.7 * wn0) break;
        }
        Hm_[(j + 1) * m + j] = hn;
        if (hn > 0) {
          const double inv = 1.0 / hn;
          kern_.each(n, [&](std::size_t k0, std::size_t k1) {
            for (std::size_t k = k0; k < k1; ++k) w[k] *= inv;
          });
        }
        for (std::size_t i = 0; i < j; ++i) {
          const double a = Hm_[i * m + j], c = Hm_[(i + 1) * m + j];
          Hm_[i * m + j] = cs_[i] * a + sn_[i] * c;
          Hm_[(i + 1) * m + j] = -sn_[i] * a + cs_[i] * c;
        }
        const double a = Hm_[j * m + j], c = Hm_[(j + 1) * m + j];
        const double d = std::hypot(a, c);
        cs_[j] = d > 0 ? a / d : 1.0;
        sn_[j] = d > 0 ? c / d : 0.0;
        Hm_[j * m + j] = d;
        Hm_[(j + 1) * m + j] = 0;
        g_[j + 1] = -sn_[j] * g_[j];
        g_[j] = cs_[j] * g_[j];
        res = std::fabs(g_[j + 1]);
        if (!std::isfinite(res)) return -1;
        if (res <= target || hn == 0) {
          ++j;
          break;
        }
      }
      // x += Z y, y from the triangular system.
      for (std::size_t i = j; i-- > 0;) {
        double s = g_[i];
        for (std::size_t q = i + 1; q < j; ++q) s -= Hm_[i * m + q] * y_[q];
        y_[i] = Hm_[i * m + i] != 0 ? s / Hm_[i * m + i] : 0.0;
      }
      kern_.each(n, [&](std::size_t k0, std::size_t k1) {
        for (std::size_t i = 0; i < j; ++i) {
          const double* zi = &Z_[i * n];
          const double yi = y_[i];
          for (std::size_t k = k0; k < k1; ++k) x[k] += yi * zi[k];
        }
      });
      if (res <= target) return total;
      // Restart from the true residual.
      residual(b, x.data(), r);
      beta = std::sqrt(kern_.dot(r, r, n));
      if (beta <= target) return total;
    }
    return -1;
  }

  // w = D A z over rows of the finest operator, and |w|^2.
  double apply_scaled_norm(const double* z, double* w) const {
    const Stencil5& A = *levels_[0].A5;
    const double* sc = scale_.data();
    const std::size_t n = A.size();
    // Rows in whole blocks of kBlock unknowns would split grid rows; apply by grid rows
    // first, then sum by blocks.
    kern_.each(A.n2, [&](std::size_t j0, std::size_t j1) { A.apply_rows(z, w, sc, j0, j1); });
    return kern_.sum(n, [&](std::size_t k0, std::size_t k1) {
      return dot_range(w, w, k0, k1);
    });
  }

  MultigridOptions opt_;
  std::size_t n1_, n2_;
  std::vector<MgLevel> levels_;
  std::size_t nlev_ = 0;
  std::size_t nc_ = 0;
  static constexpr std::size_t kMaxDense = 1500;
  bool dense_ok_ = true;
  std::vector<double> dense_;
  std::vector<std::size_t> piv_;
  KrylovSpace& space_;
  Kernels kern_;
  std::vector<double> Hm_, cs_, sn_, g_, y_, h_;
  BigVector<double> t_, inv_scale_;
  std::span<const double> scale_;
  Coarsening coarsening_;
  mutable std::vector<double> row_tmp_;
  Smoother5 f5_;
  std::span<const double> weights_in_;  // set_interpolation_weights(), read at setup()
  BigVector<double> weights_store_;
  std::span<const double> weights_;     // level-0 interpolation weights in use (empty: 1)
  bool structured_ = false;  // aggregates exist for this operator's structure
};

}  // namespace

void KrylovSpace::reserve(std::size_t n, const MultigridOptions& o) {
  const std::size_t m = static_cast<std::size_t>(o.restart);
  if (V.size() < (m + 1) * n) V.assign((m + 1) * n, 0.0);
  if (Z.size() < m * n) Z.assign(m * n, 0.0);
}

std::unique_ptr<LinearSolver> make_multigrid_solver(std::size_t n1, std::size_t n2, KrylovSpace& space,
                                                    const MultigridOptions& options, Team* team) {
  return std::make_unique<MultigridSolver>(n1, n2, space, options, team);
}

}  // namespace hdisim::reynolds
