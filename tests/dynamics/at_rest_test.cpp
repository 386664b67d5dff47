// Started from the steady flying attitude over a flat disk with no friction, the
// slider stays where it is: the time stepper, the squeeze term and the suspension's
// reference state agree with the steady solver. With a little numerical damping
// (Newmark gamma = 0.6 and the backward-Euler film): on this coarse grid the film's
// heave damping is negative at an air-bearing mode (hdisim modes finds it growing,
// docs/physics/modes.md), so without numerical damping that mode grows out of
// round-off, which is a property of the discrete film, not a drift.
#include <gtest/gtest.h>
#include "../support/release_only.hpp"

#include <chrono>
#include <cmath>

#include "dynamics_test_support.hpp"
#include "hdisim/dynamics/slider_forces.hpp"
#include "hdisim/dynamics/time_stepper.hpp"

namespace hdisim {
namespace {

std::string mtp_config(int n) {
  return test::femto_mtp_config(n, R"(refine_x_m = [0.72e-3, 0.85e-3]
refine_x_factor = [3.0]
align_features = false   # the grid these bounds were measured on (they are about the stepper, not the grid)
)",
                                R"(stiffness_x_N_m = 1316.0
stiffness_y_N_m = 1316.0
damping_x_N_s_m = 1e-4
damping_y_N_s_m = 1e-4
yaw_stiffness_N_m_rad = 5e-4
)",
                                R"([disk]
rpm = 10000.0
radius_m = 0.0229
[dynamics]
dt_s = 1e-7
integrator = "newmark"
film_scheme = "backward_euler"   # its damping too: the discrete film of this grid grows a mode otherwise
newmark_gamma = 0.6
newmark_beta = 0.3025
)");
}

TEST(DynamicsAtRest, TheSteadyAttitudeDoesNotDrift) {
  HDISIM_RELEASE_ONLY();
  test::TestCase tc(mtp_config(41));
  const SteadyResult s = solve_steady(steady_problem(tc.c), tc.c.attitude, SteadyOptions{1e-7, 40, false, true, 30});
  ASSERT_TRUE(s.converged) << s.failure;
  const double L = tc.c.grid().x_m.back();
  const Vec6 ref{z_of(s.attitude, tc.c.body, L), s.attitude.pitch_rad, s.attitude.roll_rad, 0, 0, 0};
  SliderForces forces(tc.c, tc.dynamics, ref);
  forces.settle(0.0, ref);
  // In-plane at the suspension's static deflection under the air shear.
  Vec6 q0 = ref;
  const auto ip = forces.static_in_plane(0.0, ref);
  q0[3] = ip[0], q0[4] = ip[1], q0[5] = ip[2];
  EXPECT_GT(std::abs(q0[3]), 1e-8);  // the shear pushes the slider down-track by tens of nm
  StepperState init;
  init.q = q0;
  TimeStepper stepper(forces, tc.dynamics, init);
  stepper.initialise();
  const auto t0 = std::chrono::steady_clock::now();
  double worst_z = 0, worst_pitch = 0, worst_x = 0, worst_x_half = 0;
  const int steps = 10000;
  for (int n = 0; n < steps; ++n) {
    ASSERT_TRUE(stepper.advance()) << stepper.failure();
    worst_z = std::max(worst_z, std::abs(stepper.state().q[0] - q0[0]));
    worst_x = std::max(worst_x, std::abs(stepper.state().q[3] - q0[3]));
    worst_pitch = std::max(worst_pitch, std::abs(stepper.state().q[1] - q0[1]));
    if (n + 1 == steps / 2) worst_x_half = worst_x;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%d steps in %.2f s (%.2f ms/step), %ld coupling, %ld Reynolds iterations; drift z %.3g m pitch %.3g rad\n",
              steps, wall, 1e3 * wall / steps, stepper.state().coupling_iterations,
              stepper.state().reynolds_iterations, worst_z, worst_pitch);
  std::printf("drift x %.3g m (%.3g m in the first half)\n", worst_x, worst_x_half);
  // Bounds over 10,000 steps (1 ms): the coupling iteration stops at a force error of
  // 1e-4 x preload, i.e. a pitch moment of ~1e-9 N m against a pitch stiffness of
  // ~0.02 N m/rad, and an x force of 1.5e-6 N against k_x = 1316 N/m (1.1e-9 m):
  // offsets at that level are the tolerance, not a drift of the scheme. Measured
  // (linearised first trial, one force evaluation per step): z 6.1e-13 m, pitch
  // 2.6e-9 rad, x 4.8e-11 m, reached in the first half and not growing after.
  EXPECT_LT(worst_z, 1e-11);
  EXPECT_LT(worst_pitch, 1e-7);
  EXPECT_LT(worst_x, 2e-10);
  EXPECT_LE(worst_x, 1.2 * worst_x_half + 1e-13);  // no growth in the second half
  // The first trial of each step (the linearised equations of motion with the accepted
  // residual, docs/physics/dynamics.md "Prediction") is within tolerance at rest: one
  // force evaluation per step (measured 10,001 in 10,000 steps, with initialise(); the
  // extrapolated trial took 14,742).
  EXPECT_LE(stepper.state().coupling_iterations, long(1.02 * steps));
}

}  // namespace
}  // namespace hdisim
