#include "ic_contact/elastic_patch.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ic_contact/love.hpp"
#include "pruned_fft.hpp"

namespace hdisim::ic {

namespace {
// FFTW keeps its planners' memory (twiddles, wisdom) until fftw_cleanup(). This
// library is unloaded with dlclose when the registry and its last object are gone,
// which would leave that memory unreachable (LeakSanitizer reports it), so it cleans
// up on unload; none of its plans can be alive then (its objects hold it loaded).
struct FftwCleanupOnUnload {
  ~FftwCleanupOnUnload() {
    std::lock_guard<std::mutex> lock(detail::planner_mutex());
    fftw_cleanup();
    fftwf_cleanup();
  }
} g_fftw_cleanup_on_unload;
}  // namespace

using detail::fft_size;
using detail::PrunedConvolution;

// The deflection on the padded (2 m0) x (2 m1) grid, in double precision and, for the
// solver's first iterations, in single; the preconditioner on the m0 x m1 torus (a
// quarter of the work, in single precision: it need only be close).
struct ElasticPatch::Fft {
  PrunedConvolution<double> deflection;
  PrunedConvolution<float> coarse_deflection;
  PrunedConvolution<float> preconditioner;
  Fft(std::size_t nx, std::size_t ny, std::size_t m0, std::size_t m1, unsigned flags, int threads)
      : deflection(nx, ny, 2 * m0, 2 * m1, flags, threads),
        coarse_deflection(nx, ny, 2 * m0, 2 * m1, flags, threads),
        preconditioner(nx, ny, m0, m1, flags, threads) {}
};

namespace {

// Spectrum of the padded, wrapped kernel (real: the kernel is even), by one full
// 2-D transform planned at once.
std::vector<double> kernel_spectrum(const std::vector<double>& quadrant, std::size_t nx, std::size_t ny,
                                    std::size_t n0, std::size_t n1) {
  const std::size_t nc = n1 / 2 + 1;
  std::vector<double> hat(n0 * nc);
  std::lock_guard<std::mutex> lock(detail::planner_mutex());
  double* in = fftw_alloc_real(n0 * n1);
  fftw_complex* out = fftw_alloc_complex(n0 * nc);
  fftw_plan plan = in && out ? fftw_plan_dft_r2c_2d(int(n0), int(n1), in, out, FFTW_ESTIMATE) : nullptr;
  if (!plan) {
    fftw_free(in);
    fftw_free(out);
    throw std::runtime_error("influence_coefficient: FFTW could not plan the coefficient transform");
  }
  // Wrap-around order: offset d at index d, -d at index n - d; the indices between
  // (offsets no pair of cells has) are zero.
  for (std::size_t r = 0; r < n0; ++r) {
    const std::size_t dj = r < ny ? r : n0 - r;
    for (std::size_t c = 0; c < n1; ++c) {
      const std::size_t di = c < nx ? c : n1 - c;
      in[r * n1 + c] = dj < ny && di < nx ? quadrant[dj * nx + di] : 0.0;
    }
  }
  fftw_execute(plan);
  for (std::size_t k = 0; k < hat.size(); ++k) hat[k] = out[k][0];
  fftw_destroy_plan(plan);
  fftw_free(in);
  fftw_free(out);
  return hat;
}

// Spectrum of the cell coefficients made periodic on the m0 x m1 torus, at its
// frequencies theta (Poisson summation of the Boussinesq kernel 2/(E* |k|) times the
// cell's sinc^2 over the aliases k = theta + 2 pi l / d, |l| <= 3): positive, as the
// elastic energy is. The periodic sum diverges at theta = 0; the mean takes the
// value of the lowest frequency instead (only the preconditioner uses this).
std::vector<double> periodic_spectrum(std::size_t m0, std::size_t m1, double dx, double dy, double e_star) {
  const std::size_t mc = m1 / 2 + 1;
  const int L = 3;
  auto S = [&](double tx, double ty) {
    double sum = 0;
    for (int ly = -L; ly <= L; ++ly) {
      const double ky = ty + 2 * M_PI * ly / dy, sy = ky == 0 ? 1.0 : std::sin(0.5 * ky * dy) / (0.5 * ky * dy);
      for (int lx = -L; lx <= L; ++lx) {
        const double kx = tx + 2 * M_PI * lx / dx, sx = kx == 0 ? 1.0 : std::sin(0.5 * kx * dx) / (0.5 * kx * dx);
        const double k = std::hypot(kx, ky);
        if (k > 0) sum += 2.0 / (e_star * k) * sx * sx * sy * sy;
      }
    }
    return sum;
  };
  std::vector<double> s(m0 * mc);
  for (std::size_t r = 0; r < m0; ++r) {
    const double ty = 2 * M_PI * (r <= m0 / 2 ? double(r) : double(r) - double(m0)) / (double(m0) * dy);
    for (std::size_t c = 0; c < mc; ++c) s[r * mc + c] = S(2 * M_PI * double(c) / (double(m1) * dx), ty);
  }
  s[0] = std::max(S(2 * M_PI / (double(m1) * dx), 0), S(0, 2 * M_PI / (double(m0) * dy)));
  return s;
}

}  // namespace

ElasticPatch::ElasticPatch(std::size_t nx, std::size_t ny, double dx_m, double dy_m, double e_star_Pa,
                           FftPlanning planning, int threads)
    : nx_(nx), ny_(ny), dx_(dx_m), dy_(dy_m), e_star_(e_star_Pa), threads_(std::max(1, threads)) {
  if (nx == 0 || ny == 0 || !(dx_m > 0) || !(dy_m > 0) || !(e_star_Pa > 0))
    throw std::invalid_argument("ElasticPatch: needs cells (" + std::to_string(nx) + " x " + std::to_string(ny) +
                                " given) of positive size and a positive modulus");
  // Padding to at least 2n - 1 makes the periodic convolution the linear one on the patch.
  const std::size_t m0 = fft_size(ny), m1 = fft_size(nx), n0 = 2 * m0, n1 = 2 * m1;
  fft_ = std::make_unique<Fft>(nx, ny, m0, m1, planning == FftPlanning::measure ? FFTW_MEASURE : FFTW_ESTIMATE,
                               std::max(1, threads));
  const double a = 0.5 * dx_, b = 0.5 * dy_;
  quadrant_.resize(nx * ny);
  for (std::size_t dj = 0; dj < ny; ++dj)
    for (std::size_t di = 0; di < nx; ++di)
      quadrant_[dj * nx + di] = love_displacement(double(di) * dx_, double(dj) * dy_, a, b) / e_star_;
  self_compliance_ = quadrant_[0];
  // FFTW's inverse is unnormalised: fold 1/N into the kernel (the padded, truncated
  // kernel's spectrum need not be positive: the linear convolution it gives is exact
  // all the same). The preconditioner inverts the periodic operator on the m0 x m1 torus.
  const double N = double(n0 * n1);
  const std::vector<double> hat = kernel_spectrum(quadrant_, nx, ny, n0, n1);
  kernel_hat_.resize(hat.size());
  for (std::size_t k = 0; k < hat.size(); ++k) kernel_hat_[k] = hat[k] / N;
  kernel_hat_f_.resize(hat.size());
  for (std::size_t k = 0; k < hat.size(); ++k) kernel_hat_f_[k] = float(kernel_hat_[k]);
  const std::vector<double> s = periodic_spectrum(m0, m1, dx_, dy_, e_star_);
  inverse_hat_.resize(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) inverse_hat_[k] = float(1.0 / (s[k] * double(m0 * m1)));
  for (auto* v : {&p_, &u_, &g_, &t_, &r_, &z_}) v->assign(nx * ny, 0.0);
  free_.assign(nx * ny, 0);
  cut_.assign(kSparseCuts, 0);
  cut_value_.assign(kSparseCuts, 0.0);
  windows_.reserve(kWindowCache);
}

ElasticPatch::~ElasticPatch() = default;

void ElasticPatch::deflect(std::span<const double> p, std::span<double> u) {
  if (p.size() != size() || u.size() != size())
    throw std::invalid_argument("ElasticPatch::deflect: fields of " + std::to_string(p.size()) + " and " +
                                std::to_string(u.size()) + " values for " + std::to_string(size()) + " cells");
  fft_->deflection.apply(p.data(), u.data(), kernel_hat_.data());
}

void ElasticPatch::set_pressure(std::span<const double> p) {
  if (p.size() != p_.size())
    throw std::invalid_argument("ElasticPatch::set_pressure: " + std::to_string(p.size()) + " values for " +
                                std::to_string(p_.size()) + " cells");
  for (std::size_t k = 0; k < p.size(); ++k) p_[k] = std::max(0.0, p[k]);
  deflect(p_, u_);
}

void ElasticPatch::add_column(std::size_t k, double c) {
  // u += c K(., k) from the stored coefficients.
  const std::size_t ik = k % nx_, jk = k / nx_;
  for (std::size_t j = 0; j < ny_; ++j) {
    const double* q = quadrant_.data() + (j > jk ? j - jk : jk - j) * nx_;
    double* u = u_.data() + j * nx_;
    for (std::size_t i = 0; i < ik; ++i) u[i] += c * q[ik - i];
    for (std::size_t i = ik; i < nx_; ++i) u[i] += c * q[i - ik];
  }
}

bool ElasticPatch::predict(std::span<const double> gap0, double converged) {
  // The warm start scaled, p -> s p, by the s that minimises the elastic energy
  // 1/2 p.K p + p.g0 along p (its deflection is s u, known: no convolution). After a
  // change of approach d -> d' the deflection in the contact must grow by d' - d,
  // which this supplies to first order; kept only if it also lowers the largest
  // violation of the contact conditions (else the plain warm start), so it can cost
  // at most two O(N) passes, and not if the warm start already meets the tolerance
  // (violation below `converged`). Uses only p and u = K p, which follow from the
  // state. True if it scaled.
  const std::size_t n = size();
  double pg = 0, pu = 0;
  for (std::size_t k = 0; k < n; ++k) {
    pg += p_[k] * gap0[k];
    pu += p_[k] * u_[k];
  }
  if (!(pu > 0)) return false;  // no warm start
  const double s = -pg / pu;
  if (!(s > 0) || s == 1 || !std::isfinite(s)) return false;
  double before = 0, after = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double g1 = gap0[k] + u_[k], gs = gap0[k] + s * u_[k];
    const bool loaded = p_[k] > 0;
    before = std::max(before, cell_violation(loaded, g1));
    after = std::max(after, cell_violation(loaded, gs));
  }
  if (before < converged || !(after < before)) return false;
  for (std::size_t k = 0; k < n; ++k) {
    p_[k] *= s;
    u_[k] *= s;
  }
  return true;
}

SolveReport ElasticPatch::solve(std::span<const double> gap0, const SolveOptions& opt) {
  if (gap0.size() != size())
    throw std::invalid_argument("ElasticPatch::solve: " + std::to_string(gap0.size()) + " gaps for " +
                                std::to_string(size()) + " cells");
  double interference = 0;
  for (double g : gap0) interference = std::max(interference, -g);
  if (interference == 0) {
    // Pressure only opens the gap: with no overlap the answer is no contact.
    std::fill(p_.begin(), p_.end(), 0.0);
    std::fill(u_.begin(), u_.end(), 0.0);
    return {};
  }
  SolveReport windowed;
  if (opt.window && !is_window_ && solve_in_window(gap0, opt, interference, windowed)) return windowed;
  // The whole patch, from where the window left off (if it was tried).
  SolveOptions rest = opt;
  rest.max_iterations = std::max(0, opt.max_iterations - windowed.iterations);
  SolveReport rep = iterate(gap0, rest, interference);
  rep.iterations += windowed.iterations;
  return rep;
}

namespace {
// The extent of a sub-patch covering n cells: the next of 4, 5, 6, 7 times a power of
// two (few sizes, so few sub-patches and plans; each is a fast FFT size), or the
// whole axis when that is not smaller.
std::size_t window_extent(std::size_t n, std::size_t whole) {
  for (std::size_t scale = 1;; scale *= 2)
    for (std::size_t c : {4, 5, 6, 7})
      if (c * scale >= n) return std::min(c * scale, whole);
}
}  // namespace

struct ElasticPatch::Window {
  std::unique_ptr<ElasticPatch> patch;
  std::vector<double> gap;  // the rigid gap on its cells
};

ElasticPatch::Placed ElasticPatch::window_around(const Box& box) {
  // A margin of 1/16 of the extent (at least 2 cells) for the contact to grow into.
  const std::size_t bx = box.i1 - box.i0, by = box.j1 - box.j0;
  const std::size_t wx = window_extent(bx + 2 * std::max<std::size_t>(2, bx / 16), nx_);
  const std::size_t wy = window_extent(by + 2 * std::max<std::size_t>(2, by / 16), ny_);
  if (double(wx) * double(wy) > kWindowShare * double(size())) return {nullptr, 0, 0};
  // The size follows from the box alone (not from which sub-patches exist), so that a
  // solve repeats bit for bit from the same pressure whatever was solved before.
  auto it = std::find_if(windows_.begin(), windows_.end(),
                         [&](const auto& w) { return w->patch->nx_ == wx && w->patch->ny_ == wy; });
  if (it == windows_.end()) {
    if (windows_.size() == kWindowCache) windows_.pop_back();
    // Planned at once: a sub-patch is made during a solve, where FFTW's `measure` would
    // stall it (250 ms for a 12 x 112 one; 20 % slower transforms instead).
    auto w = std::make_unique<Window>();
    w->patch = std::make_unique<ElasticPatch>(wx, wy, dx_, dy_, e_star_, FftPlanning::estimate, threads_);
    w->patch->is_window_ = true;
    w->gap.assign(wx * wy, 0.0);
    windows_.push_back(std::move(w));
    it = windows_.end() - 1;
  }
  std::rotate(windows_.begin(), it, it + 1);
  // Centred on the box, inside the patch.
  auto start = [](std::size_t lo, std::size_t hi, std::size_t extent, std::size_t whole) {
    const long s = long(lo + hi) / 2 - long(extent) / 2;
    return std::size_t(std::clamp(s, 0L, long(whole - extent)));
  };
  return {windows_.front().get(), start(box.i0, box.i1, wx, nx_), start(box.j0, box.j1, wy, ny_)};
}

bool ElasticPatch::solve_in_window(std::span<const double> gap0, const SolveOptions& opt, double interference,
                                   SolveReport& rep) {
  // Outside the cells that carry load or overlap, the pressure stays zero: the problem
  // restricted to a sub-patch around them is the same problem (p = 0 outside gives no
  // deflection from outside). It is solved there, from the warm start, to the same
  // absolute tolerance; then the deflection of its answer on the whole patch checks
  // the conditions everywhere. Violations outside (the contact grew out of it) enlarge
  // the window; anything else (no convergence, rounding) is left to the whole patch.
  const double tol = opt.tolerance * interference;  // m
  Box box{nx_, 0, ny_, 0};
  auto include = [&box](std::size_t i, std::size_t j) {
    box.i0 = std::min(box.i0, i);
    box.i1 = std::max(box.i1, i + 1);
    box.j0 = std::min(box.j0, j);
    box.j1 = std::max(box.j1, j + 1);
  };
  for (std::size_t j = 0; j < ny_; ++j)
    for (std::size_t i = 0; i < nx_; ++i) {
      const std::size_t k = j * nx_ + i;
      if (p_[k] > 0 || gap0[k] + u_[k] < 0) include(i, j);
    }
  for (int attempt = 0; attempt < kWindowAttempts && box.i0 < box.i1; ++attempt) {
    const Placed at = window_around(box);
    if (!at.window) return false;
    ElasticPatch& sub = *at.window->patch;
    std::vector<double>& sub_gap = at.window->gap;
    const std::size_t wx = sub.nx_, wy = sub.ny_;
    double sub_interference = 0;
    for (std::size_t j = 0; j < wy; ++j)
      for (std::size_t i = 0; i < wx; ++i) {
        const std::size_t k = (at.j0 + j) * nx_ + at.i0 + i, s = j * wx + i;
        sub.p_[s] = p_[k];
        sub.u_[s] = u_[k];  // = K p on the sub-patch: p is zero outside it
        sub_gap[s] = gap0[k];
        sub_interference = std::max(sub_interference, -gap0[k]);
      }
    SolveOptions sub_opt = opt;
    sub_opt.tolerance = sub_interference > 0 ? tol / sub_interference : opt.tolerance;
    sub_opt.max_iterations = std::max(0, opt.max_iterations - rep.iterations);
    const SolveReport sr = sub.solve(sub_gap, sub_opt);
    rep.iterations += sr.iterations;
    rep.window_cells = sub.size();
    std::fill(p_.begin(), p_.end(), 0.0);
    for (std::size_t j = 0; j < wy; ++j)
      std::copy_n(sub.p_.data() + j * wx, wx, p_.data() + (at.j0 + j) * nx_ + at.i0);
    deflect(p_, u_);
    double worst = 0;
    bool outside = false;
    for (std::size_t j = 0; j < ny_; ++j)
      for (std::size_t i = 0; i < nx_; ++i) {
        const std::size_t k = j * nx_ + i;
        const double v = cell_violation(p_[k] > 0, gap0[k] + u_[k]);
        worst = std::max(worst, v);
        if (v >= tol && (i < at.i0 || i >= at.i0 + wx || j < at.j0 || j >= at.j0 + wy)) {
          include(i, j);
          outside = true;
        }
      }
    rep.residual = worst / interference;
    if (!sr.converged) {
      if (rep.iterations < opt.max_iterations) return false;  // could not descend: the whole patch goes on
      rep.converged = false;  // at the iteration cap: reported as such
      return true;
    }
    if (rep.residual < opt.tolerance) return true;
    if (!outside) return false;
  }
  return false;
}

SolveReport ElasticPatch::iterate(std::span<const double> gap0, const SolveOptions& opt, double interference) {
  const std::size_t n = size();
  // Projected, preconditioned conjugate gradient: Polonsky & Keer's scheme with the
  // preconditioner folded in. The free set is where the pressure may move: p > 0, or
  // p = 0 where the surfaces overlap and the preconditioned gradient would raise it.
  // The conjugacy restarts whenever the free set changes. free_ holds 0 or 1 so the
  // masked sums vectorise.
  SolveReport rep;
  double zg_old = 0;
  // u = K p from a full convolution, not accumulated updates. The scaled warm start's
  // s (K p) differs from K (s p) by rounding: the answer is confirmed on the latter, so
  // that a run restored from state() (which recomputes u = K p) repeats bit for bit.
  bool exact = !predict(gap0, opt.tolerance * interference);
  // The updates of u are convolved in single precision: their rounding is a small
  // fraction (kSingle) of each update, which shrinks with the residual. `rough` bounds
  // what they have added up to; when the violation comes within kRefresh of it, u is
  // recomputed in double (and the answer is always confirmed in double).
  bool precise = false;  // double precision only, for the rest of this solve
  double rough = 0;      // bound on u's error from single-precision convolutions (m)
  std::fill(free_.begin(), free_.end(), 0.0);
  for (int it = 0;; ++it) {
    double violation = 0;
    std::size_t changes = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double g = gap0[k] + u_[k];
      g_[k] = g;
      const bool loaded = p_[k] > 0;
      violation = std::max(violation, cell_violation(loaded, g));
      const double f = loaded || g < 0 ? 1.0 : 0.0;
      changes += f != free_[k];
      free_[k] = f;
      r_[k] = f * g;
    }
    rep.iterations = it;
    rep.residual = violation / interference;
    if (rough > 0 && violation < kRefresh * rough) {
      deflect(p_, u_);
      exact = true;
      rough = 0;
      --it;
      continue;
    }
    if (rep.residual < opt.tolerance) {
      if (exact) return rep;
      // Confirm on the exact deflection (the updates drift by rounding only).
      deflect(p_, u_);
      exact = true;
      rough = 0;
      --it;
      continue;
    }
    if (it >= opt.max_iterations) {
      rep.converged = false;
      return rep;
    }
    fft_->preconditioner.apply(r_.data(), z_.data(), inverse_hat_.data());
    double zg = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (free_[k] != 0 && p_[k] == 0 && z_[k] >= 0) {  // would only be cut back to zero
        free_[k] = 0;
        ++changes;
      }
      zg += free_[k] * z_[k] * g_[k];
    }
    const double beta = changes > 0 || zg_old == 0 ? 0.0 : zg / zg_old;
    zg_old = zg;
    for (std::size_t k = 0; k < n; ++k) t_[k] = free_[k] * (z_[k] + beta * t_[k]);
    if (precise)
      deflect(t_, r_);
    else
      fft_->coarse_deflection.apply(t_.data(), r_.data(), kernel_hat_f_.data());
    double num = 0, den = 0;
    for (std::size_t k = 0; k < n; ++k) {
      num += g_[k] * t_[k];
      den += r_[k] * t_[k];
    }
    if (!(den > 0) || !(num > 0)) {
      // No descent along this direction (rounding level): restart from the
      // preconditioned gradient on the exact deflection, or give up if that was it.
      if (beta == 0 && exact && precise) {
        rep.converged = false;
        return rep;
      }
      zg_old = 0;
      if (!exact) deflect(p_, u_);
      exact = true;
      rough = 0;
      precise = true;
      continue;
    }
    const double tau = num / den;
    // Step along -t, projection onto p >= 0, and the deflection by linearity:
    // u - tau K t plus the projected cells' corrections column by column when they are
    // few (near convergence, usually none), else one full convolution (in single
    // precision: of the cut values, z).
    std::size_t ncut = 0;
    double largest = 0;  // of |K t|
    for (std::size_t k = 0; k < n; ++k) {
      const double step = p_[k] - tau * t_[k];
      u_[k] -= tau * r_[k];
      largest = std::max(largest, std::fabs(r_[k]));
      z_[k] = std::max(0.0, -step);
      if (step < 0) {
        if (ncut < kSparseCuts) {
          cut_[ncut] = std::uint32_t(k);
          cut_value_[ncut] = -step;
        }
        ++ncut;
        p_[k] = 0;
      } else {
        p_[k] = step;
      }
    }
    exact = false;
    if (!precise) rough += kSingle * tau * largest;
    if (ncut > kSparseCuts && precise) {
      deflect(p_, u_);
      exact = true;
    } else if (ncut > kSparseCuts) {
      fft_->coarse_deflection.apply(z_.data(), r_.data(), kernel_hat_f_.data());
      double cut_largest = 0;
      for (std::size_t k = 0; k < n; ++k) {
        u_[k] += r_[k];
        cut_largest = std::max(cut_largest, std::fabs(r_[k]));
      }
      rough += kSingle * cut_largest;
    } else {
      for (std::size_t c = 0; c < ncut; ++c) add_column(cut_[c], cut_value_[c]);
    }
  }
}

double ElasticPatch::force_N() const {
  double s = 0;
  for (double p : p_) s += p;
  return s * dx_ * dy_;
}

double ElasticPatch::contact_area_m2() const {
  std::size_t c = 0;
  for (double p : p_) c += p > 0;
  return double(c) * dx_ * dy_;
}

double ElasticPatch::max_pressure_Pa() const {
  double m = 0;
  for (double p : p_) m = std::max(m, p);
  return m;
}

}  // namespace hdisim::ic
