// The Fukui-Kaneko flow factor Qbar(D) = 6 Q_p(D)/D from a table of the exact solution
// built once (fk_exact.hpp), for the Reynolds solver's hot path: one log, one table
// cell found by direct index, one cubic, one exp per evaluation (eval_field: vectorised, fast_exp_log.hpp).
//
// Interpolated quantity: z = ln Qbar against s = ln D on a uniform grid, by cubic
// Hermite pieces with the exact node derivatives dz/ds. z is smooth and nearly linear
// at both ends (z ~ ln(a - b s) - s for small D, z ~ 6.04 e^-s for large D), so the cubic
// is accurate with few nodes. Qbar is strictly decreasing in D, so z is monotone, and the
// Fritsch-Carlson condition (Fritsch & Carlson, SIAM J. Numer. Anal. 17:238, 1980) is
// enforced on each piece. Since ln Q_p = z + s - ln 6 differs from z by a linear
// function, the same pieces are the Hermite interpolant of ln Q_p too, so Q_p keeps its
// single minimum (D = 1.0734) and no wiggle (the tests sample it densely).
// The interpolant is C1; dQbar/dD is its exact derivative.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

namespace hdisim::slip {

class FkTable {
 public:
  // Table range and density. Below kDMin the two-term small-D expansion continues it
  // (D = 1e-8 is a spacing of 1e-15 m at ambient pressure); above kDMax the closed
  // form with its exponentially small terms (~1e-79 there) dropped.
  static constexpr double kDMin = 1e-8;
  static constexpr double kDMax = 1e3;
  static constexpr int kCellsPerDecade = 48;

  FkTable();

  // Qbar = 6 Q_p/D and dQbar/dD at D. D <= 0 (contact) gives Qbar = +inf, the limit of
  // the Fukui-Kaneko flow factor; NaN stays NaN.
  void eval(double D, double& qbar, double& dqbar_dD) const noexcept {
    if (in_table(D)) [[likely]] {
      double z, dz_ds;
      interpolate(std::log(D), z, dz_ds);
      qbar = std::exp(z);
      dqbar_dD = qbar * dz_ds / D;
    } else if (D >= d_hi_) {
      large_d(D, qbar, dqbar_dD);
    } else if (D > 0) {
      small_d(D, qbar, dqbar_dD);
    } else if (D <= 0) {
      qbar = std::numeric_limits<double>::infinity();
      dqbar_dD = -std::numeric_limits<double>::infinity();
    } else {
      qbar = dqbar_dD = D;
    }
  }

  // eval over a field (dqbar_dD may be empty): the same values as eval to a few ulp,
  // with the log and exp passes vectorised (the solver's hot path: one call per
  // residual evaluation).
  void eval_field(std::span<const double> D, std::span<double> qbar, std::span<double> dqbar_dD) const noexcept;

  // Q_p = D Qbar/6 from the same interpolant.
  double qp(double D) const noexcept {
    double q, dq;
    eval(D, q, dq);
    return D * q / 6;
  }

  int cells() const { return n_cells_; }
  double node_D(int i) const { return std::exp(s_lo_ + i / inv_h_); }
  // Node derivatives the Fritsch-Carlson test had to reduce (0 for the exact data).
  int monotonicity_fixes() const { return fixes_; }

  // Qbar beyond the table, as used by eval (exposed for tests).
  static void large_d(double D, double& qbar, double& dqbar_dD) noexcept;
  static void small_d(double D, double& qbar, double& dqbar_dD) noexcept;

 private:
  struct Cell {
    double a0, a1, a2, a3;  // z = a0 + t (a1 + t (a2 + t a3)), t in [0, 1] across the cell
  };
  std::vector<Cell> cells_;
  bool in_table(double D) const noexcept { return D >= d_lo_ && D < d_hi_; }
  // z = ln Qbar and dz/ds at s = ln D inside the table: the cell's cubic.
  void interpolate(double s, double& z, double& dz_ds) const noexcept {
    const double x = (s - s_lo_) * inv_h_;
    const int i = std::clamp(static_cast<int>(x), 0, n_cells_ - 1);
    const double t = x - i;
    const Cell& c = cells_[static_cast<std::size_t>(i)];
    z = c.a0 + t * (c.a1 + t * (c.a2 + t * c.a3));
    dz_ds = (c.a1 + t * (2 * c.a2 + 3 * t * c.a3)) * inv_h_;
  }

  double s_lo_ = 0, inv_h_ = 0, d_lo_ = 0, d_hi_ = 0;
  int n_cells_ = 0;
  int fixes_ = 0;
};

}  // namespace hdisim::slip
