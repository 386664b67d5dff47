// The interpolated Fukui-Kaneko table (slip_common/fk_table.hpp): accuracy against the
// exact solution and the references, shape (monotone, Knudsen minimum), smoothness
// (C1 inside and where it hands over to its continuations), and construction cost.
#include "slip_common/fk_table.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "fk_reference.hpp"
#include "slip_common/fk_exact.hpp"

namespace {

using hdisim::slip::FkExact;
using hdisim::slip::FkTable;
using hdisim_test::kFkReference;
using hdisim_test::kPhysicsTable;

const FkTable& table() {
  static const FkTable t;
  return t;
}

struct Eval {
  double q, dq;
};
Eval at(double D) {
  Eval e;
  table().eval(D, e.q, e.dq);
  return e;
}
std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// Q_p and dQ_p/dD from Qbar = 6 Q_p/D.
double qp_of(double D) { return D * at(D).q / 6; }
double dqp_of(double D) {
  const Eval e = at(D);
  return (e.q + D * e.dq) / 6;
}

// Against the direct evaluation inside every cell (quarter points, where a cubic
// Hermite piece is least accurate): measured 1.5e-11 on Qbar, 5.1e-9 on dQbar/dD
// (largest near D = 1e3, where the derivative itself is ~6e-6).
TEST(FkTable, MatchesExactInsideEveryCell) {
  const FkExact exact;
  double worst = 0, worst_d = 0;
  for (int i = 0; i < table().cells(); ++i)
    for (double f : {0.25, 0.5, 0.75}) {
      const double D = std::exp((1 - f) * std::log(table().node_D(i)) + f * std::log(table().node_D(i + 1)));
      const auto x = exact.eval(D);
      const double q = static_cast<double>(6 * x.qp / D),
                   dq = static_cast<double>(6 * (x.dqp_dD - x.qp / D) / D);
      const Eval e = at(D);
      worst = std::max(worst, std::fabs(e.q / q - 1));
      worst_d = std::max(worst_d, std::fabs(e.dq / dq - 1));
    }
  RecordProperty("max_rel_error_qbar", sci(worst));
  std::printf("%s %s\n", "max_rel_error_qbar", sci(worst).c_str());
  RecordProperty("max_rel_error_dqbar", sci(worst_d));
  std::printf("%s %s\n", "max_rel_error_dqbar", sci(worst_d).c_str());
  EXPECT_LT(worst, 1e-10);
  EXPECT_LT(worst_d, 3e-8);
}

// The 14 printed references: their rounding (half a unit of the 5th decimal) bounds
// the comparison; the table's own error adds < 1e-10 relative.
TEST(FkTable, MatchesPhysicsTable) {
  double worst = 0;
  for (const auto& r : kPhysicsTable) {
    EXPECT_NEAR(qp_of(r.D), r.qp, 5e-6 + 1e-10 * r.qp) << "D = " << r.D;
    worst = std::max(worst, std::fabs(qp_of(r.D) / r.qp - 1));
  }
  RecordProperty("max_rel_error_vs_physics_table", sci(worst));
  std::printf("%s %s\n", "max_rel_error_vs_physics_table", sci(worst).c_str());
}

// The 20-digit references, across and beyond the table (2^-27 = 7.5e-9 is its first
// node, 2^10 its last).
TEST(FkTable, MatchesHighPrecisionValues) {
  double worst = 0, worst_d = 0;
  for (const auto& r : kFkReference) {
    // dQ_p/dD relative to itself: it vanishes at the Knudsen minimum (D = 1.0734), and
    // the references include D = 1.13 (measured 2.7e-7 there).
    EXPECT_NEAR(qp_of(r.D) / r.qp, 1.0, 1e-10) << "D = " << r.D;
    EXPECT_NEAR(dqp_of(r.D) / r.dqp_dD, 1.0, 1e-6) << "D = " << r.D;
    worst = std::max(worst, std::fabs(qp_of(r.D) / r.qp - 1));
    worst_d = std::max(worst_d, std::fabs(dqp_of(r.D) / r.dqp_dD - 1));
  }
  RecordProperty("max_rel_error_qp", sci(worst));
  std::printf("%s %s\n", "max_rel_error_qp", sci(worst).c_str());
  RecordProperty("max_rel_error_dqp", sci(worst_d));
  std::printf("%s %s\n", "max_rel_error_dqp", sci(worst_d).c_str());
  // Beyond both ends: the two-term expansion (error O(D^2 ln^3 D)) and the rational form.
  EXPECT_NEAR(qp_of(1e-10), static_cast<double>(hdisim::slip::fk_small_d(1e-10L).qp), 1e-15);
  EXPECT_NEAR(qp_of(5e3) / static_cast<double>(FkExact::by_rational(5e3L).qp), 1.0, 1e-15);
}

TEST(FkTable, ExactDataNeedNoMonotonicityFix) { EXPECT_EQ(table().monotonicity_fixes(), 0); }

// Qbar decreases strictly at every sampled D (1e-10 .. 1e6, 40 samples per cell);
// Q_p decreases up to its minimum and increases after it, with no wiggle in between.
TEST(FkTable, MonotoneWithOneKnudsenMinimum) {
  double prev_q = std::numeric_limits<double>::infinity(), prev_qp = prev_q;
  int qp_turns = 0;
  bool qp_rising = false;
  const double s0 = std::log(1e-10), s1 = std::log(1e6);
  const int n = 40 * table().cells() * 2;
  for (int k = 0; k <= n; ++k) {
    const double D = std::exp(s0 + (s1 - s0) * k / n);
    const Eval e = at(D);
    ASSERT_LT(e.q, prev_q) << "D = " << D;
    ASSERT_LT(e.dq, 0.0) << "D = " << D;
    const double qp = D * e.q / 6;
    const bool rising = qp > prev_qp;
    if (k > 1 && rising != qp_rising) ++qp_turns;
    qp_rising = rising;
    prev_q = e.q;
    prev_qp = qp;
  }
  EXPECT_EQ(qp_turns, 1);
}

// The minimum of Q_p (the Knudsen minimum), by bisection on dQ_p/dD of the table and of
// the exact solution: D = 1.0734, i.e. Kn = 0.826, 1/Kn = 1.211. It is often put
// "near D = 1.1-1.2", which fits 1/Kn rather than D.
TEST(FkTable, KnudsenMinimum) {
  const FkExact exact;
  double lo = 0.5, hi = 2, lo_x = 0.5, hi_x = 2;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi), mid_x = 0.5 * (lo_x + hi_x);
    (dqp_of(mid) < 0 ? lo : hi) = mid;
    (exact.eval(mid_x).dqp_dD < 0 ? lo_x : hi_x) = mid_x;
  }
  RecordProperty("knudsen_minimum_D", std::to_string(lo));
  EXPECT_NEAR(lo, 1.0734, 1e-4);
  EXPECT_NEAR(lo / (0.5 * std::sqrt(M_PI)), 1.211, 1e-3);
  EXPECT_NEAR(lo, lo_x, 1e-6);
  EXPECT_NEAR(qp_of(lo), static_cast<double>(exact.eval(lo_x).qp), 1e-8);
}

// C1: value and derivative agree across every interior node (they share the node
// derivative), and where the table meets its continuations at 1e-8 and 1e3.
TEST(FkTable, ContinuousDerivativeAcrossNodesAndEnds) {
  for (int i = 1; i <= table().cells(); ++i) {
    const double D = table().node_D(i), e = 1e-12;
    const Eval a = at(D * (1 - e)), b = at(D * (1 + e));
    EXPECT_NEAR(a.q / b.q, 1.0, 1e-11) << "node " << i;
    EXPECT_NEAR(a.dq / b.dq, 1.0, 1e-8) << "node " << i;
  }
  for (double D : {FkTable::kDMin, FkTable::kDMax}) {
    const Eval a = at(D * (1 - 1e-12)), b = at(D * (1 + 1e-12));
    EXPECT_NEAR(a.q / b.q, 1.0, 1e-11) << "D = " << D;
    EXPECT_NEAR(a.dq / b.dq, 1.0, 1e-8) << "D = " << D;
  }
}

// The large-D asymptote often quoted, Qbar = 1 + 6.8197K + 8.3114K^2 + 10.9086K^4, is good to
// 1e-5 at D = 100 but 4% off at D = 5. The expansion of the exact rational form has
// -14.8712K^3 - 10.9086K^4 instead (docs/physics/slip.md): 1e-8 at D = 100.
TEST(FkTable, LargeDAsymptote) {
  const double a = 0.5 * std::sqrt(M_PI);
  auto physics = [](double K) { return 1 + 6.8197 * K + 8.3114 * K * K + 10.9086 * K * K * K * K; };
  auto expansion = [](double K) {
    return 1 + K * (6.8197186 + K * (8.3113759 + K * (-14.871235 - 10.908633 * K)));
  };
  EXPECT_NEAR(physics(a / 100) / at(100).q, 1.0, 1.1e-5);
  EXPECT_NEAR(physics(a / 1000) / at(1000).q, 1.0, 1e-8);
  EXPECT_GT(std::fabs(physics(a / 5) / at(5).q - 1), 0.03);
  EXPECT_NEAR(expansion(a / 100) / at(100).q, 1.0, 1e-8);
  // Limited by the 8-digit coefficients: 5e-8 K.
  EXPECT_NEAR(expansion(a / 1e4) / at(1e4).q, 1.0, 1e-11);
}

TEST(FkTable, Limits) {
  EXPECT_EQ(at(std::numeric_limits<double>::infinity()).q, 1.0);
  EXPECT_EQ(at(std::numeric_limits<double>::max()).q, 1.0);
  EXPECT_EQ(at(0.0).q, std::numeric_limits<double>::infinity());
  EXPECT_EQ(at(-1.0).q, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(at(std::numeric_limits<double>::quiet_NaN()).q));
  EXPECT_TRUE(std::isfinite(at(1e-300).q));
}

// It is built at every hdisim start (twice when both FK plugins are loaded).
TEST(FkTable, ConstructionIsCheap) {
  const int reps = 5;
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r) {
    const FkTable t;
    ASSERT_GT(t.cells(), 0);
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / reps;
  RecordProperty("construction_ms", sci(ms));
  std::printf("FkTable construction: %.2f ms\n", ms);
  EXPECT_LT(ms, 50.0);
}

}  // namespace

namespace {

// The field pass (vectorised log and exp) against the one-value eval (libm's): the
// same across the table and its continuations, and the same special values. In the
// table a few ulp of ln D (|ln D| up to 18) move Qbar by |dz/ds| times as much:
// measured 6.2e-15 relative.
TEST(FkTable, FieldPassAgreesWithEvalEverywhere) {
  std::vector<double> D;
  for (double lg = -10; lg <= 5; lg += 0.00137) D.push_back(std::pow(10.0, lg));
  for (double v : {0.0, -0.0, -1.0, FkTable::kDMin, FkTable::kDMax, std::nextafter(FkTable::kDMax, 0.0),
                   std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()})
    D.push_back(v);
  std::vector<double> q(D.size()), dq(D.size()), q_only(D.size());
  table().eval_field(D, q, dq);
  table().eval_field(D, q_only, {});
  double worst = 0, worst_d = 0;
  for (std::size_t k = 0; k < D.size(); ++k) {
    const Eval e = at(D[k]);
    if (std::isnan(e.q)) {
      EXPECT_TRUE(std::isnan(q_only[k])) << D[k];
      EXPECT_TRUE(std::isnan(q[k])) << D[k];
      continue;
    }
    if (std::isinf(e.q) || e.q == 0) {
      EXPECT_EQ(q[k], e.q) << D[k];
      EXPECT_EQ(dq[k], e.dq) << D[k];
      continue;
    }
    EXPECT_EQ(q_only[k], q[k]) << D[k];
    worst = std::max(worst, std::fabs(q[k] / e.q - 1));
    if (e.dq != 0) worst_d = std::max(worst_d, std::fabs(dq[k] / e.dq - 1));
  }
  RecordProperty("max_rel_difference", sci(worst));
  std::printf("%s %s\n", "max_rel_difference", sci(worst).c_str());
  EXPECT_LT(worst, 2e-14);
  EXPECT_LT(worst_d, 2e-14);
}

}  // namespace
