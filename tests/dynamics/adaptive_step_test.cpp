// Error-controlled sub-steps ([dynamics] step_error_tolerance_m): a slider (no air
// bearing) pressed by its preload onto asperity contact bounces; each impact lasts a
// few microseconds. With the error control the coarse nominal step resolves the
// impacts, and the bounce comes out as with a fine fixed step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dynamics_test_support.hpp"
#include "hdisim/dynamics/slider_forces.hpp"
#include "hdisim/dynamics/time_stepper.hpp"

namespace hdisim {
namespace {

struct Bounce {
  double z_end_m = 0, v_end_m_s = 0;  // the state at the end
  int impacts = 0;
  long substeps = 0, refined = 0;
};

// 20 us from 3 nm at rest, preload 10 mN, z spring 18 N/m: the slider falls, strikes
// the asperities (GW, CML's sample surface) and rebounds; no damping anywhere.
Bounce bounce(double dt, double tol) {
  char toml[1024];
  std::snprintf(toml, sizeof toml, R"(
[grid]
nx = 9
ny = 9
refine_features = false
[suspension]
model = "linear"
preload_N = 0.01
[contact]
model = "greenwood_williamson"
[dynamics]
air_bearing = false
start = "attitude"
dt_s = %.17g
t_end_s = 2e-5
step_error_tolerance_m = %.17g
max_step_cuts = 10
[attitude]
fh_m = 3e-9
pitch_rad = 0.0
)",
                dt, tol);
  test::TestCase tc(toml);
  Vec6 q{};
  q[0] = z_of(tc.c.attitude, tc.c.body, tc.c.grid().x_m.back());
  SliderForces forces(tc.c, tc.dynamics, q);
  forces.settle(0.0, q);
  StepperState s;
  s.q = q;
  TimeStepper stepper(forces, tc.dynamics, s);
  stepper.initialise();
  Bounce b;
  bool struck = false;
  const long n = std::lround(2e-5 / dt);
  for (long k = 0; k < n; ++k) {
    EXPECT_TRUE(stepper.advance()) << stepper.failure();
    const bool touching = stepper.record().surface.contact.fz_N > 1e-6;
    if (touching && !struck) ++b.impacts;
    struck = touching;
  }
  b.z_end_m = stepper.state().q[0];
  b.v_end_m_s = stepper.state().v[0];
  b.substeps = stepper.state().substeps;
  b.refined = stepper.state().steps_refined;
  return b;
}

// The system shall resolve the impacts of a coarse nominal step by its error control:
// after 23 impacts the slider is where a step 64 times finer puts it to a tenth of
// the fixed coarse step's error, for under a quarter of the fine step's sub-steps
// (spent around the impacts).
TEST(AdaptiveStep, ResolvesImpactsThatAFixedStepStepsOver) {
  const Bounce fine = bounce(1e-9, 0.0), coarse = bounce(6.4e-8, 0.0), adaptive = bounce(6.4e-8, 1e-13);
  std::printf("impacts %d %d %d; z at the end: fine %.6f nm (%ld steps), coarse %.6f nm, adaptive %.6f nm (%ld "
              "sub-steps, %ld steps refined); v %.4g %.4g %.4g m/s\n",
              fine.impacts, coarse.impacts, adaptive.impacts, fine.z_end_m * 1e9, fine.substeps, coarse.z_end_m * 1e9,
              adaptive.z_end_m * 1e9, adaptive.substeps, adaptive.refined, fine.v_end_m_s, coarse.v_end_m_s,
              adaptive.v_end_m_s);
  EXPECT_EQ(fine.impacts, 23);
  EXPECT_EQ(adaptive.impacts, fine.impacts);
  const double coarse_error = std::fabs(coarse.z_end_m - fine.z_end_m), error = std::fabs(adaptive.z_end_m - fine.z_end_m);
  EXPECT_GT(coarse_error, 0.3e-9);
  EXPECT_LT(error, 0.1 * coarse_error);
  EXPECT_GT(adaptive.refined, 0);
  EXPECT_LT(adaptive.substeps, fine.substeps / 4);
}

}  // namespace
}  // namespace hdisim
