// The Fukui-Kaneko flow factor Qbar(D) = 6 Q_p(D)/D from a table of the exact solution
// built once (fk_exact.hpp), for the Reynolds solver's hot path: the cell and the
// place in it come from the bits of D (no log, no exp), then one cubic.
//
// Cells: 128 per binary octave, uniform in D within each octave, 2^-27 <= D < 2^10:
// D = 2^e (1 + (k + t)/128) with k the cell within the octave and t in [0, 1) across it.
// For a positive normal double the exponent and the top 7 mantissa bits are the cell,
// the other 45 bits are t. A cell spans at most 1/128 of its D, so Qbar is nearly linear
// across it, and a cubic Hermite piece on the exact node values and derivatives
// dQbar/dD is within 3e-9 (relative) of the exact solution: the error is fourth order,
// (w/D)^4 |D^4 Qbar^(4)/Qbar| / 384, and |D^4 Qbar^(4)/Qbar| ~ 24 where Qbar ~ 1/D.
// Qbar is strictly decreasing in D, and each piece is checked against the
// Fritsch-Carlson monotonicity condition (Fritsch & Carlson, SIAM J. Numer. Anal.
// 17:238, 1980; the exact data need no fix). The interpolant is C1 (neighbouring pieces
// share the node's value and derivative), and dQbar/dD is its exact derivative.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace hdisim::slip {

class FkTable {
 public:
  // Table range and density. Below kDMin the two-term small-D expansion continues it
  // (D = 7.5e-9 is a spacing of 7e-16 m at ambient pressure); above kDMax the closed
  // form with its exponentially small terms (~1e-79 there) dropped.
  static constexpr int kCellBits = 7;
  static constexpr int kCellsPerOctave = 1 << kCellBits;
  static constexpr double kDMin = 0x1p-27;
  static constexpr double kDMax = 0x1p10;

  FkTable();

  // Qbar = 6 Q_p/D and dQbar/dD at D. D <= 0 (contact) gives Qbar = +inf, the limit of
  // the Fukui-Kaneko flow factor; NaN stays NaN.
  void eval(double D, double& qbar, double& dqbar_dD) const noexcept {
    if (in_table(D)) [[likely]] {
      interpolate(D, qbar, dqbar_dD);
    } else if (D >= kDMax) {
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

  // eval over a field (dqbar_dD may be empty), to the same bits (the solver's hot path:
  // one call per row of faces in each residual evaluation).
  void eval_field(std::span<const double> D, std::span<double> qbar, std::span<double> dqbar_dD) const noexcept;

  // Q_p = D Qbar/6 from the same interpolant.
  double qp(double D) const noexcept {
    double q, dq;
    eval(D, q, dq);
    return D * q / 6;
  }

  int cells() const { return n_cells_; }
  // D at node i, the left end of cell i (node cells() is kDMax).
  static double node_D(int i) noexcept {
    return std::ldexp(1.0 + double(i % kCellsPerOctave) / kCellsPerOctave, kOctaveLo + i / kCellsPerOctave);
  }
  // Node derivatives the Fritsch-Carlson test had to reduce (0 for the exact data).
  int monotonicity_fixes() const { return fixes_; }

  // Qbar beyond the table, as used by eval (exposed for tests).
  static void large_d(double D, double& qbar, double& dqbar_dD) noexcept;
  static void small_d(double D, double& qbar, double& dqbar_dD) noexcept;

 private:
  static constexpr int kOctaveLo = -27;  // kDMin = 2^kOctaveLo
  static constexpr int kShift = 52 - kCellBits;
  static constexpr std::uint64_t kMantissa = (std::uint64_t(1) << 52) - 1;
  static constexpr std::uint64_t kExponent = std::uint64_t(0x7ff) << 52;
  static constexpr std::uint64_t kOne = std::uint64_t(1023) << 52;
  static constexpr std::uint64_t kFirstCell = std::bit_cast<std::uint64_t>(kDMin) >> kShift;

  struct Cell {
    double a0, a1, a2, a3;  // 6 Q_p = a0 + t (a1 + t (a2 + t a3)), t in [0, 1) across the cell
  };
  std::vector<Cell> cells_;

  static bool in_table(double D) noexcept { return D >= kDMin && D < kDMax; }

  // Qbar = g/D and dQbar/dD = (g' - Qbar)/D from g = 6 Q_p inside the table. The bits above kShift (biased exponent E, top
  // mantissa bits) less kDMin's are the cell; t is the bits below, put into a mantissa.
  // The cell is 2^(E - 1023)/128 wide, and 2^(1023 - E) has the biased exponent 2046 - E.
  void interpolate(double D, double& qbar, double& dqbar_dD) const noexcept {
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(D);
    const Cell& c = cells_[std::size_t((bits >> kShift) - kFirstCell)];
    const double t = std::bit_cast<double>(((bits << kCellBits) & kMantissa) | kOne) - 1.0;
    const double inv_w = kCellsPerOctave * std::bit_cast<double>((std::uint64_t(2046) << 52) - (bits & kExponent));
    const double g = c.a0 + t * (c.a1 + t * (c.a2 + t * c.a3));
    const double dg = (c.a1 + t * (2 * c.a2 + 3 * t * c.a3)) * inv_w;
    const double r = 1 / D;
    qbar = g * r;
    dqbar_dD = (dg - qbar) * r;
  }

  int n_cells_ = 0;
  int fixes_ = 0;
};

}  // namespace hdisim::slip
