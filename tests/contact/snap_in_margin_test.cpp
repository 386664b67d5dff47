// The snap-in margin (steady/snap_in_margin.hpp): how far below its steady state a
// slider in light contact can be pushed before the attraction outweighs the air and
// contact forces. configs/abs/centre_cut_32um.toml at 3 mN has every mode damped
// (tests/modes) yet snaps into contact from a 0.3 nm and even a 0.1 nm release: its
// margin is 0.105 nm (at 257^2; the net force, by `hdisim pressure` at the steady pitch
// and roll, is +0.027 mN 0.05 nm down, +0.006 mN at 0.1 nm, -0.32 mN at 0.2 nm).
// The seed configuration at 35 mN, which holds a 2 nm release, has none within 4 nm;
// nor has the 3 mN design with a weaker attraction in contact (surface energy
// difference 0.001 J/m^2 for 0.005: bounded at 2.75 MPa, not 30.7 MPa).
#include <gtest/gtest.h>
#include "../support/release_only.hpp"

#include <cstdio>
#include <filesystem>
#include <string>

#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/sections/run_schema.hpp"
#include "hdisim/steady/snap_in_margin.hpp"

namespace {

struct Margin {
  hdisim::SnapInMargin m;
  std::array<double, 3> above{}, below{};  // scaled imbalance 10 % above and below the margin
};

Margin margin_of(std::vector<std::string> overrides) {
  static hdisim::PluginRegistry registry = hdisim::PluginRegistry::with_defaults();
  overrides.push_back("output.plots=false");
  const auto config = hdisim::load_config(
      hdisim::run_schema(), std::filesystem::path(HDISIM_SOURCE_DIR) / "configs" / "femto_mtp.toml", overrides, registry);
  auto c = hdisim::make_case(config, registry);
  const auto so = hdisim::SteadyOptions::from(config.section("steady"));
  const auto r = hdisim::solve_steady(hdisim::steady_problem(c), c.attitude, so);
  EXPECT_TRUE(r.converged) << r.failure;
  Margin out;
  out.m = hdisim::snap_in_margin(hdisim::steady_problem(c), r, so);
  std::vector<double> film = r.bearing.pressure_Pa;
  for (double f : {0.9, 1.1}) {
    hdisim::Attitude a = r.attitude;
    a.fh_m -= f * out.m.margin_m;
    (f < 1 ? out.above : out.below) = hdisim::scaled_imbalance(hdisim::steady_problem(c), a, so, &film);
  }
  std::printf("snap-in margin %.4f nm (%s, %d solves); scaled force 10 %% above %.3g, below %.3g\n",
              out.m.margin_m * 1e9, out.m.found ? "found" : out.m.film_failed ? "the film failed deeper" : "none within the search",
              out.m.solves, out.above[0],
              out.below[0]);
  return out;
}

}  // namespace

// The system shall find the unstable equilibrium below a light-contact slider's steady
// state, where the net vertical force changes sign.
TEST(SnapInMargin, TheCentreCut32umPadSnapsInWithinATenthOfANanometre) {
  HDISIM_RELEASE_ONLY();
  const Margin r = margin_of({"slider.abs=\"abs/centre_cut_32um.toml\"", "suspension.preload_N=3.0e-3",
                              "suspension.load_x_offset_m=-170e-6"});
  EXPECT_TRUE(r.m.found);
  EXPECT_NEAR(r.m.margin_m, 0.105e-9, 0.01e-9);
  EXPECT_GT(r.above[0], 0.0);  // still pushed back up
  EXPECT_LT(r.below[0], 0.0);  // pulled in
  EXPECT_LE(r.m.solves, 14);
}

// The system shall report no snap-in within the search where the slider's load
// outweighs the attraction (the search's 4 nm, a lower bound).
TEST(SnapInMargin, TheSeedConfigurationHasNoneWithinFourNanometres) {
  const Margin r = margin_of({"grid.nx=129", "grid.ny=129"});
  EXPECT_FALSE(r.m.found);
  EXPECT_FALSE(r.m.film_failed);  // solved all the way down
  EXPECT_DOUBLE_EQ(r.m.margin_m, 4e-9);
  EXPECT_GT(r.above[0], 0.0);
  EXPECT_GT(r.below[0], 0.0);
}

// The system shall tie the margin to the attraction near contact: with the bounded
// law's contact value 11 times lower, the same 3 mN design has no snap-in within 4 nm.
TEST(SnapInMargin, AWeakerAttractionInContactRemovesIt) {
  HDISIM_RELEASE_ONLY();
  const Margin r = margin_of({"slider.abs=\"abs/centre_cut_32um.toml\"", "suspension.preload_N=3.0e-3",
                              "suspension.load_x_offset_m=-170e-6",
                              "adhesion.bounded_intermolecular.surface_energy_difference_J_m2=0.001"});
  EXPECT_FALSE(r.m.found);
  EXPECT_FALSE(r.m.film_failed);
  EXPECT_DOUBLE_EQ(r.m.margin_m, 4e-9);
}

// The system shall say when the search stopped because the film could not be solved
// deeper (here: no spacing floor, so the trailing pad reaching the disk ends it), and
// give the depth reached as a lower bound.
TEST(SnapInMargin, AFilmThatCannotBeSolvedDeeperEndsTheSearchAsALowerBound) {
  const Margin r = margin_of({"grid.nx=129", "grid.ny=129", "solver.spacing_floor_m=0"});
  EXPECT_FALSE(r.m.found);
  EXPECT_TRUE(r.m.film_failed);
  EXPECT_GT(r.m.margin_m, 0.1e-9);
  EXPECT_LT(r.m.margin_m, 0.6e-9);  // short of the 0.57 nm minimum spacing
}
