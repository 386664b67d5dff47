#include "slip_common/fk_table.hpp"

#include <algorithm>

#include "slip_common/fk_exact.hpp"

namespace hdisim::slip {

FkTable::FkTable() {
  n_cells_ = int((std::bit_cast<std::uint64_t>(kDMax) >> kShift) - kFirstCell);  // kDMax's cell: one past the last
  const FkExact exact;
  const int n = n_cells_ + 1;
  std::vector<double> q(static_cast<std::size_t>(n)), m(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const FlowRate f = exact.eval(node_D(i));  // node_D is exact in binary
    q[i] = static_cast<double>(6 * f.qp);
    m[i] = static_cast<double>(6 * f.dqp_dD);
  }
  auto width = [](int i) { return node_D(i + 1) - node_D(i); };

  // Fritsch-Carlson: a cubic Hermite piece is monotone when its end slopes, in units of
  // the secant, have the secant's sign and lie in the circle of radius 3. 6 Q_p falls to
  // the Knudsen minimum and rises after it: the cell holding it is left as it is.
  for (int i = 0; i + 1 < n; ++i) {
    if (m[i] < 0 && m[i + 1] > 0) continue;
    const double delta = (q[i + 1] - q[i]) / width(i);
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
    const double w = width(i), dq = q[i + 1] - q[i], m0 = w * m[i], m1 = w * m[i + 1];
    cells_[i] = {q[i], m0, 3 * dq - 2 * m0 - m1, m0 + m1 - 2 * dq};
  }
}

// Element by element, eval's arithmetic: the same bits. (Not vectorised: the cells are
// a gather; without the log and exp that it had, the loop is 3x faster anyway.)
void FkTable::eval_field(std::span<const double> D, std::span<double> qbar, std::span<double> dqbar_dD) const noexcept {
  const std::size_t n = D.size();
  const double* d = D.data();
  double* q = qbar.data();
  double* dq = dqbar_dD.data();
  const bool want_d = !dqbar_dD.empty();
  std::size_t outside = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const bool in = in_table(d[k]);
    outside += !in;
    double dd;
    interpolate(in ? d[k] : kDMin, q[k], dd);  // outside: any cell, replaced below
    if (want_d) dq[k] = dd;
  }
  if (outside == 0) return;
  for (std::size_t k = 0; k < n; ++k)
    if (!in_table(d[k])) {
      double qq, dd;
      eval(d[k], qq, dd);
      q[k] = qq;
      if (want_d) dq[k] = dd;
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
