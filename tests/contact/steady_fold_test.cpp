// The system shall say that there is no equilibrium, and why, when the steady
// attitude iteration reaches a local minimum of the imbalance instead of a root: the
// seed configuration (configs/femto_mtp.toml) on 129^2 at 6.65 deg skew with a
// friction coefficient of 2 (issue 6). There the Jacobian (friction moments included)
// agrees with central differences of the whole residual, the residual is smooth along
// the Jacobian's null direction, and the roll imbalance of 4.3e-3 x preload x L is
// its minimum: the equilibrium branch has a fold (docs/physics/loads.md). Before, the
// solver spent its 40 iterations and reported only that it had not converged.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace {

// The seed configuration on the grid these cases were found on (the bands before the
// trailing pad's were refined for convergence, nodes not aligned with the features):
// the diagnoses are what is tested, on states known to need them.
hdisim::SteadyResult femto_steady(std::vector<std::string> overrides) {
  static hdisim::PluginRegistry registry = hdisim::PluginRegistry::with_defaults();
  overrides.insert(overrides.begin(), {"grid.align_features=false",
                                       "grid.refine_x_m=[0.72e-3, 0.81e-3, 0.81e-3, 0.835e-3, 0.835e-3, 0.85e-3]",
                                       "grid.refine_x_factor=[3.0, 8.0, 3.0]", "grid.refine_y_factor=[2.0]"});
  const auto config =
      hdisim::load_config(hdisim::run_schema(), std::filesystem::path(HDISIM_SOURCE_DIR) / "configs" / "femto_mtp.toml", overrides, registry);
  auto c = hdisim::make_case(config, registry);
  return hdisim::solve_steady(hdisim::steady_problem(c), c.attitude,
                              hdisim::SteadyOptions::from(config.section("steady")));
}

}  // namespace

TEST(SteadyFold, SkewAndFrictionEndOnAFoldAndSaySo) {
  const auto r = femto_steady({"grid.nx=129", "grid.ny=129", "disk.skew_deg=6.65", "friction.friction_coefficient=2"});
  std::printf("%d iterations, %.2f s: %s\n", r.iterations, r.wall_s, r.failure.c_str());
  ASSERT_FALSE(r.converged);
  EXPECT_NE(r.failure.find("no equilibrium: the imbalance has a local minimum"), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("a fold"), std::string::npos) << r.failure;
  // Diagnosed once the imbalance stops falling, not at the iteration cap (40).
  EXPECT_LE(r.iterations, 30);
  // The remaining imbalance is the roll moment's, 4.3e-3 x preload x L (+-10 %), the
  // force and pitch balanced to 1e-3.
  const auto& h = r.history.back();
  EXPECT_NEAR(h.roll_error, 4.33e-3, 0.43e-3);
  EXPECT_LT(std::fabs(h.force_error), 1e-3);
  EXPECT_LT(std::fabs(h.pitch_error), 1e-3);
}

TEST(SteadyFold, CoarseGridLocalMinimumIsNotCalledAFold) {
  // On 65^2 the trailing pad's contact is a few cells: at 0.7 nm it carries 0.08 mN
  // (0.9 mN on 129^2) against 1.4 mN of adhesion, and the force stays 11-13 % short of
  // the preload near the seed's attitude; the imbalance's minimum is not singular.
  const auto r = femto_steady({"grid.nx=65", "grid.ny=65"});
  std::printf("%d iterations, %.2f s: %s\n", r.iterations, r.wall_s, r.failure.c_str());
  ASSERT_FALSE(r.converged);
  EXPECT_NE(r.failure.find("no equilibrium: the imbalance has a local minimum"), std::string::npos) << r.failure;
  EXPECT_EQ(r.failure.find("a fold"), std::string::npos) << r.failure;
  EXPECT_LE(r.iterations, 30);
  EXPECT_NEAR(r.history.back().force_error, -0.13, 0.02);
}
