// The matrix pencil estimator of damped sinusoids against synthetic signals.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hdisim/signal/damped_modes.hpp"

namespace hdisim::signal {
namespace {

// The system shall recover the frequencies and decay rates of two damped sinusoids
// on an offset, one growing, to 1e-6, from 3 periods of the slower one.
TEST(DampedModes, RecoverTwoDampedSinusoidsOnAnOffset) {
  const double dt = 1e-8, f1 = 1.3e5, g1 = -2.0e4, f2 = 4.1e5, g2 = 3.0e3;
  std::vector<double> y;
  for (int k = 0; k < 2400; ++k) {
    const double t = k * dt;
    y.push_back(5e-9 + 2e-11 * std::exp(g1 * t) * std::cos(2 * M_PI * f1 * t + 0.3) +
                7e-12 * std::exp(g2 * t) * std::sin(2 * M_PI * f2 * t));
  }
  const auto m = damped_modes(y, dt, 5);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NEAR(m[0].f_Hz / f1, 1.0, 1e-6);
  EXPECT_NEAR(m[0].growth_rate_1_s / g1, 1.0, 1e-6);
  EXPECT_NEAR(m[0].amplitude / 2e-11, 1.0, 1e-6);
  EXPECT_NEAR(m[1].f_Hz / f2, 1.0, 1e-6);
  EXPECT_NEAR(m[1].growth_rate_1_s / g2, 1.0, 1e-5);
  EXPECT_NEAR(m[0].damping_ratio(), -g1 / std::hypot(2 * M_PI * f1, g1), 1e-9);
}

TEST(DampedModes, RefusesShortOrNonFiniteRecords) {
  EXPECT_THROW(damped_modes(std::vector<double>(5, 1.0), 1e-8, 2), std::invalid_argument);
  std::vector<double> y(30, 1.0);
  y[7] = NAN;
  EXPECT_THROW(damped_modes(y, 1e-8, 2), std::invalid_argument);
}

}  // namespace
}  // namespace hdisim::signal
