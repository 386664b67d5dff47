// Where a step's film solve starts (docs/physics/dynamics.md, "Prediction"): a later
// trial of the same step, one chord correction of the attitude away, starts from the
// last trial's film with its p h kept and divided by the new spacing, as the first
// trial of a step starts from the extrapolated p h. Over one step the squeeze term
// dominates the film, and p h is what it holds.
#include <gtest/gtest.h>

#include <cstdio>

#include "dynamics_test_support.hpp"
#include "hdisim/dynamics/slider_forces.hpp"
#include "hdisim/steady/steady_solver.hpp"

namespace hdisim {
namespace {

std::string mtp_config() {
  return test::femto_mtp_config(65, "", "", R"([disk]
rpm = 10000.0
radius_m = 0.0229
[dynamics]
dt_s = 2.5e-8
)");
}

// A first trial 0.2 nm below the steady attitude, closing at 8 m/s, then a chord
// correction 0.02 nm further down: the second solve takes at most one Newton step.
// Measured: 1 Newton step (the first trial 2); from the first trial's pressure as it
// was, 2.
TEST(DynamicsFilmStart, AChordTrialStartsFromTheLastTrialsFilmMass) {
  test::TestCase tc(mtp_config());
  const SteadyResult s = solve_steady(steady_problem(tc.c), tc.c.attitude, SteadyOptions{1e-7, 40, false, true, 30});
  ASSERT_TRUE(s.converged) << s.failure;
  const double L = tc.c.grid().x_m.back(), dt = tc.dynamics.dt_s;
  const Vec6 ref{z_of(s.attitude, tc.c.body, L), s.attitude.pitch_rad, s.attitude.roll_rad, 0, 0, 0};
  SliderForces forces(tc.c, tc.dynamics, ref);
  forces.settle(0.0, ref);
  Vec6 q1 = ref, v1{};
  q1[0] -= 0.2e-9;
  v1[0] = -0.2e-9 / dt;
  ForceRecord first, second;
  forces.evaluate(dt, dt, q1, v1, first);
  Vec6 q2 = q1, v2 = v1;
  q2[0] -= 0.02e-9;
  v2[0] -= 0.02e-9 / dt;
  forces.evaluate(dt, dt, q2, v2, second);
  std::printf("first trial %d Newton steps, the chord trial %d (fh_min %.4g -> %.4g m)\n", first.reynolds_iterations,
              second.reynolds_iterations, first.fh_min_m, second.fh_min_m);
  EXPECT_LT(second.fh_min_m, first.fh_min_m);
  EXPECT_LE(second.reynolds_iterations, 1);
}

}  // namespace
}  // namespace hdisim
