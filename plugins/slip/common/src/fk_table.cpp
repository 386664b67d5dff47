#include "slip_common/fk_table.hpp"

#include <algorithm>

#include "slip_common/fast_exp_log.hpp"
#include "slip_common/fk_exact.hpp"

namespace hdisim::slip {

FkTable::FkTable() {
  const double decades = std::log10(kDMax / kDMin);
  n_cells_ = static_cast<int>(std::lround(decades * kCellsPerDecade));
  s_lo_ = std::log(kDMin);
  const double s_hi = std::log(kDMax);
  const double h = (s_hi - s_lo_) / n_cells_;
  inv_h_ = 1 / h;
  d_lo_ = kDMin;
  d_hi_ = kDMax;

  const FkExact exact;
  const int n = n_cells_ + 1;
  std::vector<double> z(static_cast<std::size_t>(n)), m(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    // The end nodes exactly at kDMin and kDMax, so that the continuations meet them.
    long double D = std::exp(static_cast<long double>(s_lo_) + i * static_cast<long double>(h));
    if (i == 0) D = kDMin;
    if (i == n - 1) D = kDMax;
    const FlowRate f = exact.eval(D);
    z[i] = static_cast<double>(std::log(6 * f.qp / D));
    m[i] = static_cast<double>(D * f.dqp_dD / f.qp - 1);  // dz/ds
  }

  // Fritsch-Carlson: a cubic Hermite piece is monotone when its end slopes, in units of
  // the secant, have the secant's sign and lie in the circle of radius 3.
  for (int i = 0; i + 1 < n; ++i) {
    const double delta = (z[i + 1] - z[i]) / h;
    if (delta == 0) continue;
    const double a = m[i] / delta, b = m[i + 1] / delta;
    if (a < 0 || b < 0) {
      if (a < 0) m[i] = 0;
      if (b < 0) m[i + 1] = 0;
      ++fixes_;
    } else if (a * a + b * b > 9) {
      const double tau = 3 / std::sqrt(a * a + b * b);
      m[i] = tau * a * delta;
      m[i + 1] = tau * b * delta;
      ++fixes_;
    }
  }

  cells_.resize(static_cast<std::size_t>(n_cells_));
  for (int i = 0; i < n_cells_; ++i) {
    const double dz = z[i + 1] - z[i], m0 = h * m[i], m1 = h * m[i + 1];
    cells_[i] = {z[i], m0, 3 * dz - 2 * m0 - m1, m0 + m1 - 2 * dz};
  }
}

// An AVX2 clone is picked at load time where the processor has it: the log and exp
// passes run 4 lanes wide instead of SSE2's 2 (1.7x per face, build/bin/slip_bench).
// Element by element and without FMA, so both clones give the same bits.
__attribute__((target_clones("avx2", "default")))
void FkTable::eval_field(std::span<const double> D, std::span<double> qbar, std::span<double> dqbar_dD) const noexcept {
  // In chunks, so that the passes' scratch stays on the stack and in L1 (and the
  // function stays reentrant: the solver calls it from several threads).
  constexpr std::size_t kChunk = 256;
  double s[kChunk], z[kChunk], dz[kChunk];
  const bool want_d = !dqbar_dD.empty();
  for (std::size_t k0 = 0; k0 < D.size(); k0 += kChunk) {
    const std::size_t n = std::min(kChunk, D.size() - k0);
    const double* d = D.data() + k0;
    double* q = qbar.data() + k0;
    for (std::size_t k = 0; k < n; ++k) s[k] = fast_log(d[k]);  // vectorised; garbage outside the table, unused
    std::size_t outside = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const bool in = in_table(d[k]);
      outside += !in;
      interpolate(in ? s[k] : s_lo_, z[k], dz[k]);  // outside: any cell, replaced below
    }
    for (std::size_t k = 0; k < n; ++k) q[k] = fast_exp(z[k]);  // vectorised
    if (want_d) {
      double* dq = dqbar_dD.data() + k0;
      for (std::size_t k = 0; k < n; ++k) dq[k] = q[k] * dz[k] / d[k];
    }
    if (outside > 0)
      for (std::size_t k = 0; k < n; ++k)
        if (!in_table(d[k])) {
          double qq, dd;
          eval(d[k], qq, dd);
          q[k] = qq;
          if (want_d) dqbar_dD[k0 + k] = dd;
        }
  }
}

void FkTable::large_d(double D, double& qbar, double& dqbar_dD) noexcept {
  // FkExact::by_rational divided by D/6 and written in x = 1/D, so that D -> inf is
  // harmless: Qbar = P(x)/R(x) with P(0) = R(0) = a/3.
  constexpr double a = 0.88622692545275801365;  // sqrt(pi)/2
  constexpr double b = 1 + a * a;
  const double x = 1 / D;
  const double P = ((((-24 * x + 72 * a) * x + 6 * b) * x - 6 * a) * x) * x + a / 3;
  const double dP = (((-120 * x + 288 * a) * x + 18 * b) * x - 12 * a) * x;
  const double R = ((4 * x + 4 * a) * x - b) * x + a / 3;
  const double dR = (12 * x + 8 * a) * x - b;
  qbar = P / R;
  dqbar_dD = -x * x * (dP * R - P * dR) / (R * R);
}

void FkTable::small_d(double D, double& qbar, double& dqbar_dD) noexcept {
  const FlowRate f = fk_small_d(D);
  const double qp = static_cast<double>(f.qp), dqp = static_cast<double>(f.dqp_dD);
  qbar = 6 * qp / D;
  dqbar_dD = 6 * (dqp - qp / D) / D;
}

}  // namespace hdisim::slip
