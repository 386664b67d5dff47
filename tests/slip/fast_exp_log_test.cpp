// The inline exp and log of the Fukui-Kaneko table (slip_common/fast_exp_log.hpp)
// against libm over the ranges the table evaluates them on: ln D for D from 1e-8 to
// 1e3 (and beyond, every binade of the normal doubles), e^z for ln Qbar, whose range
// there is about -13 to 21 (and the whole clamp range).
#include "slip_common/fast_exp_log.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using hdisim::slip::fast_exp;
using hdisim::slip::fast_log;

// Relative error in units of the double epsilon.
double ulps(double got, double want) { return std::fabs(got - want) / (std::fabs(want) * 2.220446049250313e-16); }

TEST(FastExpLog, LogIsWithinFourUlpOfLibmOverEveryBinade) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(1.0, 2.0);
  double worst = 0;
  for (int e = -1020; e <= 1020; ++e)
    for (int k = 0; k < 200; ++k) {
      const double x = std::ldexp(u(rng), e);
      const double want = std::log(x);
      if (std::fabs(want) < 1e-3) continue;  // near x = 1: absolute error below
      worst = std::max(worst, ulps(fast_log(x), want));
    }
  RecordProperty("max_ulp", std::to_string(worst));
  EXPECT_LT(worst, 4.0);
  // Next to 1, where ln x ~ x - 1: absolute error of a few 1e-17.
  for (double x : {1.0, 1.0 + 1e-12, 1.0 - 1e-12, 1.001, 0.999, 1.4142135623730951, 0.7071067811865476})
    EXPECT_NEAR(fast_log(x), std::log(x), 4e-17 + 4 * 2.2e-16 * std::fabs(std::log(x))) << x;
}

TEST(FastExpLog, ExpIsWithinFourUlpOfLibmOverItsRange) {
  double worst = 0;
  for (int k = -70800; k < 70800; ++k) {
    const double x = k * 0.01 + 0.0037;  // inside the clamp at +-708
    worst = std::max(worst, ulps(fast_exp(x), std::exp(x)));
  }
  RecordProperty("max_ulp", std::to_string(worst));
  EXPECT_LT(worst, 4.0);
  EXPECT_EQ(fast_exp(0.0), 1.0);
  EXPECT_EQ(fast_exp(800.0), fast_exp(708.0));  // clamped, finite
}

}  // namespace
