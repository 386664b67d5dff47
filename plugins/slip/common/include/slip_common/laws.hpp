// Closed-form slip laws (docs/physics/slip.md) and the field loop the plugins share. Each law
// is an inline function of one D giving Qbar and dQbar/dD, so that the loop over the
// ~1e5 control-volume faces of a Newton iteration inlines it.
#pragma once

#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>

#include "hdisim/law_slip.hpp"

namespace hdisim::slip {

// Kn = (sqrt(pi)/2)/D: the local Knudsen number in the Reynolds equation's D.
inline constexpr double kHalfSqrtPi = 0.88622692545275801365;

// Qbar = 1 + c1 Kn + c2 Kn^2. First order (Burgdorfer, ASME J. Basic Eng. 81:94, 1959):
// c1 = 6. Second order (Hsia & Domoto, ASME J. Lubr. Technol. 105:120, 1983): 6, 6.
// Wu & Bogy's new first and second order (ASME J. Tribol. 125:558, 2003): 4; 4, 3.
//
// D <= 0 (a closed or negative gap) gives the D -> 0+ limit, Qbar = +inf, as the FK
// table does, rather than the polynomial's meaningless value at negative K; NaN stays
// NaN. The clamp to 0 compiles to a max and keeps the loop as fast as the bare formula;
// the linear law has no c2 term because 0 * inf would be NaN at D = 0.
struct LinearLaw {
  double c1;
  void operator()(double D_in, double& qbar, double& dqbar_dD) const noexcept {
    const double D = D_in <= 0 ? 0.0 : D_in;  // also maps -0 to +0
    const double kn = kHalfSqrtPi / D;
    qbar = 1 + c1 * kn;
    dqbar_dD = -c1 * kn / D;
  }
};
struct QuadraticLaw {
  double c1, c2;  // c2 != 0
  void operator()(double D_in, double& qbar, double& dqbar_dD) const noexcept {
    const double D = D_in <= 0 ? 0.0 : D_in;  // also maps -0 to +0
    const double kn = kHalfSqrtPi / D;
    qbar = 1 + kn * (c1 + c2 * kn);
    dqbar_dD = -kn * (c1 + 2 * c2 * kn) / D;
  }
};
inline constexpr LinearLaw kFirstOrder{6};
inline constexpr QuadraticLaw kSecondOrder{6, 6};
inline constexpr LinearLaw kWuBogyFirst{4};
inline constexpr QuadraticLaw kWuBogySecond{4, 3};

// The 1990 three-range fits of the Fukui-Kaneko Poiseuille flow rate (Fukui & Kaneko,
// J. Tribol. 112:78-83, 1990; coefficients as in docs/physics/slip.md), Q_p and dQ_p/dD, for
// D >= 0.01 where they were fitted. Q_p jumps by 0.26% at D = 0.15 and 0.14% at D = 5.
inline void fk_fit1990(double D, double& qp, double& dqp_dD) noexcept {
  struct Range {
    double c1, c0, cm1, cm2;  // Q_p = c1 D + c0 + cm1/D + cm2/D^2
  };
  static constexpr Range kHigh{1.0 / 6, 1.0162, 1.0653, -2.1354};       // D >= 5
  static constexpr Range kMid{0.13852, 1.25087, 0.15653, -0.00969};     // 0.15 <= D < 5
  static constexpr Range kLow{-2.22919, 2.10673, 0.01653, -0.0000694};  // D < 0.15
  const Range& r = D >= 5 ? kHigh : D >= 0.15 ? kMid : kLow;
  const double inv = 1 / D;
  qp = r.c1 * D + r.c0 + inv * (r.cm1 + r.cm2 * inv);
  dqp_dD = r.c1 - inv * inv * (r.cm1 + 2 * r.cm2 * inv);
}

// check_spans() and apply_law(), the field loop over one of these laws: hdisim/law_slip.hpp.

}  // namespace hdisim::slip
