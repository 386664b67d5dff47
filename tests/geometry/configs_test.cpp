#include <gtest/gtest.h>

#include "hdisim/config/loader.hpp"
#include "hdisim/core/disk_velocity.hpp"
#include "hdisim/geometry/abs_geometry.hpp"
#include "hdisim/cml/cml_import.hpp"
#include "hdisim/geometry/cml_run.hpp"
#include "hdisim/geometry/grid_builder.hpp"
#include "hdisim/geometry/load.hpp"
#include "hdisim/sections/run_schema.hpp"
#include "test_util.hpp"

namespace hdisim {
namespace {

const std::filesystem::path configs = test::source_dir() / "configs";

PluginRegistry registry() {
  PluginRegistry r;
  r.scan(HDISIM_PLUGIN_DIR);
  return r;
}

TEST(FemtoMtp, TrailingPadWidthsAndRegionDepths) {
  for (const int w : {100, 80, 60}) {
    SCOPED_TRACE(w);
    const auto file = configs / "abs" / ("femto_mtp_" + std::to_string(w) + "um.toml");
    const AbsGeometry g(read_abs_toml(file, 0.85e-3, 0.70e-3));
    const double half = 0.5 * w * 1e-6;
    // The pad is exactly w wide (0.1 um inside: ABS; 0.1 um outside: the 0.3 um step).
    EXPECT_EQ(g.depth_m(0.80e-3, half - 1e-7), 0.0);
    EXPECT_EQ(g.depth_m(0.80e-3, -half + 1e-7), 0.0);
    EXPECT_DOUBLE_EQ(g.depth_m(0.80e-3, half + 1e-7), 0.3e-6);
    EXPECT_DOUBLE_EQ(g.depth_m(0.80e-3, -half - 1e-7), 0.3e-6);
    EXPECT_DOUBLE_EQ(g.depth_m(0.845e-3, 0.0), 0.3e-6);      // step behind the pad
    EXPECT_DOUBLE_EQ(g.depth_m(0.40e-3, 0.0), 1.5e-6);       // cavity
    EXPECT_EQ(g.depth_m(0.40e-3, 0.25e-3), 0.0);             // side rail
    EXPECT_DOUBLE_EQ(g.depth_m(0.40e-3, 0.30e-3), 0.15e-6);  // its step
    EXPECT_EQ(g.depth_m(0.15e-3, 0.0), 0.0);                 // leading pad
    EXPECT_NEAR(g.depth_m(0.0, 0.0), 0.4e-6, 1e-21);         // taper at the leading edge
    EXPECT_NEAR(g.depth_m(0.015e-3, 0.1e-3), 0.275e-6, 1e-21);
    EXPECT_DOUBLE_EQ(g.depth_m(0.40e-3, 0.34e-3), 1.5e-6);   // outside the rails
    // Left-right symmetric.
    for (double x : {0.05e-3, 0.3e-3, 0.62e-3, 0.78e-3})
      for (double y : {0.05e-3, 0.22e-3, 0.27e-3, 0.305e-3}) EXPECT_EQ(g.depth_m(x, y), g.depth_m(x, -y));
  }
}

TEST(FemtoMtp, RunConfigLoadsAndBuildsItsGrid) {
  PluginRegistry reg = registry();
  const RunConfig cfg = load_config(run_schema(), configs / "femto_mtp.toml", {}, reg);
  const DiskMotion disk = disk_motion_from(cfg.section("disk"));
  EXPECT_NEAR(nominal_speed_m_s(disk), 23.98, 0.01);  // seed §4.2: 24 m/s at 10,000 rpm
  EXPECT_EQ(cfg.plugin("slip")->name, "fk_wu_bogy");
  EXPECT_EQ(cfg.plugin("suspension")->name, "linear");
  EXPECT_DOUBLE_EQ(cfg.plugin("suspension")->params.real("preload_N"), 0.035);
  // The seed's partial-contact physics (docs/seed-configuration.md).
  EXPECT_EQ(cfg.plugin("contact")->name, "influence_coefficient");
  EXPECT_EQ(cfg.plugin("adhesion")->name, "bounded_intermolecular");
  EXPECT_EQ(cfg.plugin("friction")->name, "coulomb");
  EXPECT_DOUBLE_EQ(cfg.plugin("friction")->params.real("friction_coefficient"), 0.3);
  EXPECT_DOUBLE_EQ(cfg.plugin("suspension")->params.real("stiffness_x_N_m"), 1316.0);
  const SliderSpec slider = SliderSpec::from(cfg.section("slider"));
  const auto geo = make_geometry(slider, cfg.path.parent_path());
  const Grid grid = build_grid(*geo, GridSpec::from(cfg.section("grid")));
  EXPECT_EQ(grid.nx(), 257u);
  EXPECT_EQ(grid.ny(), 257u);
  EXPECT_EQ(geo->depth_m(0.80e-3, 0.0), 0.0);
}

// The slider exported to CML's files and imported back is a config the checker takes,
// flying the same ABS.
TEST(FemtoMtp, ImportedCmlConfigPassesTheChecker) {
  const auto dir = test::cml_data() / "femto_mtp";
  const CmlImport imp = cml_to_config(read_cml_run(dir / "Run.dat"), read_cml_rail(dir / "Rail.dat"),
                                      (dir / "Rail.dat").string());
  const auto config = test::write_temp("checked/cml.toml", imp.toml);
  PluginRegistry reg = registry();
  const RunConfig cfg = load_config(run_schema(), config, {}, reg);
  EXPECT_EQ(cfg.plugin("slip")->name, "fukui_kaneko");
  EXPECT_DOUBLE_EQ(cfg.plugin("suspension")->params.real("preload_N"), 0.0147);
  EXPECT_EQ(cfg.section("shear").string("mean_free_path"), "ambient");
  const auto geo = make_geometry(SliderSpec::from(cfg.section("slider")), cfg.path.parent_path());
  EXPECT_DOUBLE_EQ(geo->length_m(), 0.85e-3);
  EXPECT_EQ(geo->depth_m(0.80e-3, 0.0), 0.0);          // the trailing pad
  EXPECT_DOUBLE_EQ(geo->depth_m(0.40e-3, 0.0), 1.5e-6);  // the cavity
}

}  // namespace
}  // namespace hdisim
