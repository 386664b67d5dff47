// The seed configuration's steady state with the trailing pad's edge resolved
// ([grid] edge_x_m, docs/physics/modes.md "Where the second pitch's grid error sits"):
// the pad's pressure falls from 12.6 MPa to ambient over about 80 nm at its trailing
// edge, inside one cell of the config's grids. With edge cells halved as the grid is
// (5 nm at 257^2, 2.5 nm at 513^2) the minimum spacing converges to the resolved
// 769^2 value (0.539 nm, 1.67 nm cells: `hdisim modes`, whose grid differs only at the
// outer edges); the config's 257^2 grid without it is 0.015 nm high.
#include <gtest/gtest.h>
#include "../support/release_only.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace {

double min_spacing_m(std::vector<std::string> overrides) {
  static hdisim::PluginRegistry registry = hdisim::PluginRegistry::with_defaults();
  const auto config = hdisim::load_config(
      hdisim::run_schema(), std::filesystem::path(HDISIM_SOURCE_DIR) / "configs" / "femto_mtp.toml", overrides, registry);
  auto c = hdisim::make_case(config, registry);
  const auto r = hdisim::solve_steady(hdisim::steady_problem(c), c.attitude,
                                      hdisim::SteadyOptions::from(config.section("steady")));
  EXPECT_TRUE(r.converged) << r.failure;
  return r.bearing.fh_min_m;
}

}  // namespace

// The system shall converge the seed slider's steady minimum spacing when the trailing
// pad's edge layer is resolved, where a grid without it stays high.
TEST(TrailingEdgeGrid, ResolvingThePadsEdgeConvergesTheMinimumSpacing) {
  HDISIM_RELEASE_ONLY();
  const double ref = 0.539e-9;
  const double plain = min_spacing_m({});
  const double e257 = min_spacing_m({"grid.edge_x_m=[0.83e-3]", "grid.edge_spacing_m=5e-9"});
  const double e513 =
      min_spacing_m({"grid.edge_x_m=[0.83e-3]", "grid.edge_spacing_m=2.5e-9", "grid.nx=513", "grid.ny=513"});
  std::printf("minimum spacing: 257^2 %.4f nm; edge resolved 257^2 %.4f, 513^2 %.4f (769^2: 0.539)\n", plain * 1e9,
              e257 * 1e9, e513 * 1e9);
  EXPECT_LT(std::abs(e513 - ref), 0.004e-9);
  EXPECT_LT(std::abs(e513 - ref), std::abs(e257 - ref) / 2);
  EXPECT_LT(std::abs(e257 - ref), 0.015e-9);
  EXPECT_GT(plain - ref, 0.012e-9);
}
