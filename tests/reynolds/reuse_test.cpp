// Work kept from one solve to the next (docs/reynolds.md, "Newton"): the lagged
// multigrid preconditioner and its safeguards, and the first-step forcing that lets a
// nearby warm start converge in one Newton step. They shall change the cost, never
// the answer beyond the tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "hdisim/reynolds/bearing.hpp"
#include "test_models.hpp"

namespace hdisim {
namespace {

using namespace hdisim::test;

double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::fabs(a[k] - b[k]) / std::fabs(b[k]));
  return d;
}

// A flight of time steps (dt = 1e-7 s, the slider moving by ~1e-3 of its spacing per
// step) with the preconditioner kept shall give the same pressures as one built at
// every Newton step, to the Newton tolerance, and after the first steps shall build
// none (a step reuses the last one's).
TEST(ReynoldsReuse, KeptPreconditionerGivesTheSameTimeSteps) {
  const FemtoLike abs;
  const FukuiKanekoFit slip;
  const Grid g = femto_grid(129);
  std::vector<BearingSolution> last(2);
  std::vector<int> setups_late(2, 0), setups_total(2, 0), newton_total(2, 0);
  for (int reuse = 0; reuse < 2; ++reuse) {
    ReynoldsOptions o;
    o.reuse_preconditioner = reuse == 1;
    o.tolerance = 1e-10;
    BearingSolver s(g, abs, standard_air(), cml_femto_disk(), slip, o);
    BearingSolution sol = s.solve({9e-9, 45e-6, 0});
    for (int n = 1; n <= 12; ++n) {
      const double w = 2 * M_PI * 1e5 * 1e-7 * n;  // 100 kHz, 0.2 nm
      const Attitude a{9e-9 + 0.2e-9 * std::sin(w), 45e-6 + 0.2e-9 / abs.length_m() * std::sin(w + 1), 0};
      const std::vector<double> p = sol.pressure_Pa, ph = sol.ph_Pa_m;
      const Transient tr{1e-7, ph};
      s.solve_into(sol, a, p, {}, &tr);
      ASSERT_TRUE(sol.converged);
      setups_total[reuse] += sol.linear_setups;
      newton_total[reuse] += sol.iterations;
      if (n > 2) setups_late[reuse] += sol.linear_setups;
    }
    last[reuse] = sol;
    std::printf("reuse %s: %d Newton iterations, %d preconditioners built (%d after step 2), load %.12e N\n",
                reuse ? "on " : "off", newton_total[reuse], setups_total[reuse], setups_late[reuse],
                sol.loads.load_N);
  }
  const double d = max_relative_difference(last[1].pressure_Pa, last[0].pressure_Pa);
  std::printf("max relative pressure difference after 12 steps: %.2e\n", d);
  EXPECT_LT(d, 1e-8);
  EXPECT_NEAR(last[1].loads.load_N / last[0].loads.load_N, 1.0, 1e-9);
  EXPECT_EQ(setups_total[0], newton_total[0]);  // off: one per Newton step
  EXPECT_EQ(setups_late[1], 0);                 // on: the flight reuses one
}

// A preconditioner kept from far away (another attitude, or the steady problem
// before a time step) shall be rebuilt when it no longer converges well, and the
// answer shall be that of a solve that builds its own.
TEST(ReynoldsReuse, PreconditionerFromFarAwayIsRebuiltAndAgrees) {
  const FemtoLike abs;
  const FukuiKanekoFit slip;
  const Grid g = femto_grid(129);
  ReynoldsOptions keep, fresh;
  fresh.reuse_preconditioner = false;
  BearingSolver a(g, abs, standard_air(), cml_femto_disk(), slip, keep);
  BearingSolver b(g, abs, standard_air(), cml_femto_disk(), slip, fresh);
  // The kept hierarchy comes from a film 10 times thicker (nearly incompressible,
  // diffusion-dominated): on the 9 nm film it converges too slowly and is rebuilt.
  const BearingSolution thick = a.solve({90e-9, 45e-6, 0});
  const Attitude flying{9e-9, 45e-6, 1e-6};
  const BearingSolution start = b.solve({9e-9, 45e-6, 0});
  const BearingSolution ka = a.solve(flying, start.pressure_Pa), kb = b.solve(flying, start.pressure_Pa);
  std::printf("warm start under a kept preconditioner from 90 nm: %d Newton / %d FGMRES / %d built; fresh "
              "every step: %d / %d / %d\n",
              ka.iterations, ka.linear_iterations, ka.linear_setups, kb.iterations, kb.linear_iterations,
              kb.linear_setups);
  EXPECT_TRUE(ka.converged);
  EXPECT_GE(ka.linear_setups, 1);
  EXPECT_EQ(ka.linear_fallbacks, 0);
  EXPECT_LT(max_relative_difference(ka.pressure_Pa, kb.pressure_Pa), 1e-7);
  (void)thick;
  // Steady to transient: the squeeze term changes which couplings are strong, so the
  // first step builds a new hierarchy.
  const Attitude next{9.01e-9, 45e-6, 1e-6};
  const Transient tr{1e-7, ka.ph_Pa_m};
  const BearingSolution ta = a.solve(next, ka.pressure_Pa, {}, &tr), tb = b.solve(next, ka.pressure_Pa, {}, &tr);
  EXPECT_GE(ta.linear_setups, 1);
  EXPECT_LT(max_relative_difference(ta.pressure_Pa, tb.pressure_Pa), 1e-7);
}

// A warm start from the solution at an attitude 1e-4 away shall converge in one
// Newton step: the first linear solve is as tight as the residual (eta = r), and the
// trial that converges is checked without a Jacobian.
TEST(ReynoldsReuse, NearbyWarmStartTakesOneNewtonStep) {
  const FemtoLike abs;
  const FukuiKanekoFit slip;
  BearingSolver s(femto_grid(129), abs, standard_air(), cml_femto_disk(), slip);
  const BearingSolution base = s.solve({9e-9, 45e-6, 0});
  const BearingSolution near = s.solve({9.0009e-9, 45.0045e-6, 0}, base.pressure_Pa);
  std::printf("warm start 1e-4 away: residuals");
  for (double r : near.residual_history) std::printf(" %.2e", r);
  std::printf(" (%d FGMRES)\n", near.linear_iterations);
  EXPECT_TRUE(near.converged);
  EXPECT_EQ(near.iterations, 1);
  // The sensitivity after such a solve uses the Jacobian at the converged pressure
  // (re-evaluated, since the last step skipped it): same as after a cold solve there.
  const LoadSensitivity S1 = s.load_sensitivity();
  s.solve({9.0009e-9, 45.0045e-6, 0});
  const LoadSensitivity S2 = s.load_sensitivity();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(S1[i][0] / S2[i][0], 1.0, 1e-5) << "row " << i;
}

// The squeeze term sigma A H / dt sits on the diagonal: a hierarchy built for one
// time step serves steps within a quarter of it, and a step that changes by more
// (BDF2's 2/3 dt after a backward-Euler first step; a refined or cut step) builds a
// new one. Kept across the 1.5x change, the first step's hierarchy took 4 FGMRES
// iterations per step for a whole run where a rebuilt one takes 2-3
// (BM_StepperCmlFemto/257, docs/performance.md).
TEST(ReynoldsReuse, ASqueezeStepAQuarterAwayBuildsANewHierarchy) {
  const FemtoLike abs;
  const FukuiKanekoFit slip;
  BearingSolver s(femto_grid(129), abs, standard_air(), cml_femto_disk(), slip);
  BearingSolution sol = s.solve({9e-9, 45e-6, 0});
  const double dts[] = {1e-7, 1e-7, 1e-7 * 2 / 3, 0.62e-7, 0.62e-7 * 1.2};
  std::vector<int> built;
  for (int n = 0; n < 5; ++n) {
    const Attitude a{9e-9 + 0.01e-9 * (n + 1), 45e-6, 0};
    const std::vector<double> p = sol.pressure_Pa, ph = sol.ph_Pa_m;
    const Transient tr{dts[n], ph, 3e-6};
    s.solve_into(sol, a, p, {}, &tr);
    ASSERT_TRUE(sol.converged) << "step " << n;
    built.push_back(sol.linear_setups);
    std::printf("dt %.3g s: %d Newton, %d FGMRES, %d built\n", dts[n], sol.iterations, sol.linear_iterations,
                sol.linear_setups);
  }
  EXPECT_GE(built[0], 1);  // steady -> transient
  EXPECT_EQ(built[1], 0);  // the same dt
  EXPECT_GE(built[2], 1);  // 2/3 of it
  EXPECT_EQ(built[3], 0);  // 7 % less
  EXPECT_EQ(built[4], 0);  // 20 % more
}

// A time step's film from a nearby start (the residual ~1e-3 against a film tolerance
// of 3e-6) takes one Newton step, its linear solve only as tight as landing within the
// tolerance needs (tolerance / (2 r), between 0.1 r and r; newton.cpp): measured 12
// FGMRES iterations in 12 steps here, 23 with the linear solve to 0.1 r.
TEST(ReynoldsReuse, ATimeStepsFilmTakesOneNewtonStepWithALooseLinearSolve) {
  const FemtoLike abs;
  const FukuiKanekoFit slip;
  BearingSolver s(femto_grid(129), abs, standard_air(), cml_femto_disk(), slip);
  BearingSolution sol = s.solve({9e-9, 45e-6, 0});
  int newton = 0, fgmres = 0;
  double r0_max = 0;
  const int steps = 12;
  for (int n = 1; n <= steps + 2; ++n) {
    const double w = 2 * M_PI * 1e5 * 2.5e-8 * n;  // 100 kHz, 0.1 nm, 25 ns steps
    const Attitude a{9e-9 + 0.1e-9 * std::sin(w), 45e-6, 0};
    const std::vector<double> p = sol.pressure_Pa, ph = sol.ph_Pa_m;
    const Transient tr{2.5e-8, ph, 3e-6};
    s.solve_into(sol, a, p, {}, &tr);
    ASSERT_TRUE(sol.converged);
    if (n <= 2) continue;  // the first steps build the hierarchy
    newton += sol.iterations;
    fgmres += sol.linear_iterations;
    r0_max = std::max(r0_max, sol.residual_history.front());
  }
  std::printf("%d steps: %d Newton, %d FGMRES, start residual up to %.2e\n", steps, newton, fgmres, r0_max);
  EXPECT_LT(r0_max, 3e-3);  // the regime the rule is for
  EXPECT_EQ(newton, steps);
  EXPECT_LE(fgmres, 3 * steps / 2);
}

}  // namespace
}  // namespace hdisim
