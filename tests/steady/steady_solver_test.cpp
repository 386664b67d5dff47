// The steady-attitude solver: sign conventions of the balance, recovery of a known
// equilibrium (the inverse of a fixed-attitude solve), and the stiffness matrix.
#include <gtest/gtest.h>

#include <cmath>

#include "hdisim/core/grid.hpp"
#include "hdisim/reynolds/bearing.hpp"
#include "hdisim/steady/steady_solver.hpp"
#include "steady_test_support.hpp"

namespace {

using namespace hdisim;

// First-order slip, written here so the test depends on no plugin.
class FirstOrderSlip final : public SlipModel {
 public:
  void flow_factor(std::span<const double> D, std::span<const double>, std::span<double> Q,
                   std::span<double> dQ) const override {
    const double c = 6.0 * 0.5 * std::sqrt(M_PI);
    for (std::size_t k = 0; k < D.size(); ++k) {
      Q[k] = 1.0 + c / D[k];
      if (!dQ.empty()) dQ[k] = -c / (D[k] * D[k]);
    }
  }
};

using steady_test::FixedLoad;
using steady_test::kB;
using steady_test::kL;

// A flat slider at a moderate bearing number (Lambda ~ 400): at femto spacings the
// plane slider's load depends on little but the inlet/outlet ratio, which makes the
// attitude nearly indeterminate and the test meaningless. The disk radius is huge so
// the velocity is uniform (10 m/s along x) and the slider is symmetric about y = 0.
struct Bench {
  FlatRecess flat{kL, kB};
  FirstOrderSlip slip;
  AirProperties air;
  DiskMotion disk{1000.0, 10.0 * 60.0 / (2 * M_PI * 1000.0), 0.0};
  BearingSolver solver{Grid::uniform(kL, kB, 65, 57), flat, air, disk, slip};
};

// The static load that the bearing carries at `a`: preload equal to its lift, applied
// at its centre of pressure (a plane slider's centre of pressure lies behind the
// slider centre, so a centred load without torque has no equilibrium at all).
StaticLoad carried_load(Bench& b, const Attitude& a) {
  const BearingSolution ref = b.solver.solve(a);
  StaticLoad load;
  load.preload_N = ref.loads.load_N;
  load.load_dx_m = ref.loads.center_of_pressure_m[0] - 0.5 * kL;
  return load;
}

TEST(SteadyBalance, SignsFollowTheAttitudeConventions) {
  BearingLoads air;
  air.load_N = 0.02;
  air.mx_N_m = 0.02 * 0.5e-3;  // centre of pressure at x = 0.5 mm, behind the centre (0.425 mm)
  air.my_N_m = 0.02 * 1e-5;    // and 10 um toward the OD
  StaticLoad load;
  load.preload_N = 0.015;
  const auto r = balance_residual(air, load, kL);
  EXPECT_NEAR(r[0], 0.005, 1e-15);
  // Lift behind the load point pushes the trailing edge up: the leading edge goes down (negative pitch moment).
  EXPECT_NEAR(r[1], 0.02 * (0.425e-3 - 0.5e-3), 1e-15);
  // Lift on the OD side raises it: negative roll moment (positive roll brings the OD side down).
  EXPECT_NEAR(r[2], -0.02 * 1e-5, 1e-15);
}

TEST(SteadySolver, RecoversTheAttitudeThatCarriesAKnownLoad) {
  Bench b;
  const Attitude target{150e-9, 150e-6, 0.0};
  const StaticLoad load = carried_load(b, target);
  ASSERT_GT(load.preload_N, 1e-3);
  FixedLoad suspension(load);
  const SteadyResult r =
      solve_steady(b.solver, suspension, Attitude{190e-9, 120e-6, 2e-6}, SteadyOptions{1e-7, 40, false});
  ASSERT_TRUE(r.converged);
  EXPECT_NEAR(r.attitude.fh_m / target.fh_m, 1.0, 1e-5);
  EXPECT_NEAR(r.attitude.pitch_rad / target.pitch_rad, 1.0, 1e-5);
  EXPECT_NEAR(r.attitude.roll_rad, 0.0, 1e-10);  // symmetric slider, uniform velocity
  EXPECT_NEAR(r.bearing.loads.load_N / load.preload_N, 1.0, 1e-7);
  EXPECT_LT(r.iterations, 10);  // Newton with the exact Jacobian converges quadratically
}

TEST(SteadySolver, StaticAngleSpringEntersTheMomentBalance) {
  Bench b;
  const StaticLoad load = carried_load(b, Attitude{150e-9, 150e-6, 0.0});
  const FixedLoad sprung_suspension(load, 2e-7, 0.02);
  const SteadyResult sprung = solve_steady(b.solver, sprung_suspension, Attitude{150e-9, 150e-6, 0.0},
                                           SteadyOptions{1e-7, 40, false});
  ASSERT_TRUE(sprung.converged);
  // The spring torque k (0.02 - pitch) ~ 4e-9 N m moves the attitude off the unsprung one...
  EXPECT_GT(std::abs(sprung.attitude.pitch_rad / 150e-6 - 1.0), 1e-2);
  // ...to one where a fresh solve balances force and moment, spring torque included.
  const BearingSolution check = b.solver.solve(sprung.attitude);
  const auto res = balance_residual(check.loads, sprung_suspension.static_load(sprung.attitude.pitch_rad, 0), kL);
  EXPECT_LT(std::abs(res[0]) / load.preload_N, 1e-6);
  EXPECT_LT(std::abs(res[1]) / (load.preload_N * kL), 1e-6);
  EXPECT_LT(sprung.iterations, 10);  // the spring's d(torque)/d(pitch) is in the Jacobian
}

TEST(SteadySolver, StiffnessMatchesFiniteDifferences) {
  Bench b;
  const StaticLoad load = carried_load(b, Attitude{150e-9, 150e-6, 0.0});
  const SteadyResult r = solve_steady(b.solver, FixedLoad(load), Attitude{140e-9, 160e-6, 0.0});
  ASSERT_TRUE(r.converged);
  const double dh = 0.5e-9;
  Attitude up = r.attitude, down = r.attitude;
  up.fh_m += dh;
  down.fh_m -= dh;
  const double kz = -(b.solver.solve(up).loads.load_N - b.solver.solve(down).loads.load_N) / (2 * dh);
  EXPECT_GT(kz, 0.0);  // the bearing pushes back when the slider comes closer
  EXPECT_NEAR(r.stiffness[0][0] / kz, 1.0, 2e-3);
}

TEST(SteadySolver, RefusesAnAttitudeInsideTheDisk) {
  Bench b;
  StaticLoad load;
  load.preload_N = 0.01;
  EXPECT_THROW(solve_steady(b.solver, FixedLoad(load), Attitude{5e-9, -1e-4, 0.0}), std::invalid_argument);
}

}  // namespace

namespace {

TEST(SteadySolver, SaysSoWhenThereIsNoEquilibrium) {
  // A plane slider's centre of pressure is always behind its centre: a centred load
  // with no torque cannot be balanced, and the solver must report that, not a result.
  Bench b;
  StaticLoad load;
  load.preload_N = 0.01;
  const SteadyResult r =
      solve_steady(b.solver, FixedLoad(load), Attitude{150e-9, 150e-6, 0.0}, SteadyOptions{1e-5, 12, false});
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 12);
  ASSERT_EQ(r.history.size(), 12u);
  EXPECT_GT(std::abs(r.history.back().pitch_error), 1e-5);
}

}  // namespace
