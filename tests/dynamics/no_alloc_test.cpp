// A whole time step allocates nothing once its buffers exist: the film solve (the
// Reynolds solver's own test, tests/reynolds), the surface physics, the suspension
// and the stepper's backup of the state a cut goes back to (the film and the contact
// model's warm start, copied into buffers kept from step to step). Counts global
// operator new (which the plugin libraries resolve to this executable's replacement)
// around TimeStepper::advance().
#include <gtest/gtest.h>

#include <cstdio>

#include "../support/counting_new.hpp"
#include "dynamics_test_support.hpp"
#include "hdisim/dynamics/slider_forces.hpp"
#include "hdisim/dynamics/time_stepper.hpp"

namespace hdisim {
namespace {

// The femto slider flying at 15 nm with the influence-coefficient contact model, whose
// warm-start state (the stepper backs it up every step) is not empty.
std::string config() {
  return test::femto_mtp_config(25, "align_features = false\n", "", R"([contact]
model = "influence_coefficient"
[contact.influence_coefficient]
fft_planning = "estimate"
[dynamics]
dt_s = 1e-7
start = "attitude"
)");
}

// The system shall make no heap allocation in a time step once the buffers exist.
TEST(DynamicsHotPath, AWarmTimeStepAllocatesNothing) {
  {  // the counter is live
    const long before = test::allocations.load();
    std::vector<double>* volatile v = new std::vector<double>(3);
    delete v;
    ASSERT_GE(test::allocations.load() - before, 2);
  }
  test::TestCase tc(config());
  ASSERT_TRUE(tc.c.contact);
  ASSERT_FALSE(tc.c.contact.get()->state().empty());  // there is a warm start to back up
  Vec6 q{};
  q[0] = z_of(tc.c.attitude, tc.c.body, tc.c.grid().x_m.back());
  q[1] = tc.c.attitude.pitch_rad;
  SliderForces forces(tc.c, tc.dynamics, q);
  forces.settle(0.0, q);
  StepperState s;
  s.q = q;
  TimeStepper stepper(forces, tc.dynamics, s);
  stepper.initialise();
  for (int n = 0; n < 3; ++n) ASSERT_TRUE(stepper.advance()) << stepper.failure();  // sizes the buffers
  test::count_allocations = true;
  const long before = test::allocations.load();
  const int steps = 5;
  for (int n = 0; n < steps; ++n) ASSERT_TRUE(stepper.advance()) << stepper.failure();
  const long during = test::allocations.load() - before;
  std::printf("allocations: %ld in %d warm time steps (%ld coupling iterations in all)\n", during, steps,
              stepper.state().coupling_iterations);
  EXPECT_EQ(during, 0);
  EXPECT_EQ(stepper.state().step, 3 + steps);
}

}  // namespace
}  // namespace hdisim
