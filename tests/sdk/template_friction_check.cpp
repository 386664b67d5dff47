// The template's friction plugin as a user loads it: built out of tree against the
// installed SDK (by SdkTemplate.BuildsOutOfTreeAndLoads, the fixture of this test),
// found through a config's [plugins] search_path, created from the config's
// parameters and evaluated.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include "hdisim/config/loader.hpp"
#include "hdisim/friction_law.hpp"
#include "hdisim/plugin/registry.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace fs = std::filesystem;

TEST(SdkTemplate, FrictionTractionThroughConfigSearchPath) {
  const fs::path dir = TEMPLATE_WORK_DIR;
  ASSERT_TRUE(fs::exists(dir / "template-build" / "libstribeck_friction.so")) << "run SdkTemplate.BuildsOutOfTreeAndLoads first";
  const fs::path config = dir / "friction_check.toml";
  std::ofstream(config) << "[plugins]\nsearch_path = [\"template-build\"]\n\n"
                           "[friction]\nmodel = \"stribeck\"\nstatic_coefficient = 0.5\n"
                           "kinetic_coefficient = 0.3\nstribeck_speed_m_s = 10.0\n";
  hdisim::PluginRegistry registry = hdisim::PluginRegistry::with_defaults();
  const hdisim::RunConfig run = hdisim::load_config(hdisim::run_schema(), config, {}, registry);
  const hdisim::PluginChoice* choice = run.plugin("friction");
  ASSERT_NE(choice, nullptr);
  EXPECT_EQ(choice->name, "stribeck");
  EXPECT_EQ(fs::canonical(registry.find("friction", "stribeck")->library),
            fs::canonical(dir / "template-build" / "libstribeck_friction.so"));
  auto law = registry.create<hdisim::FrictionLaw>("friction", "stribeck", choice->params);

  // Slider at rest on a disk moving at 20 m/s along +x: sliding at -20 m/s.
  // mu(20) = 0.3 + 0.2 exp(-2) = 0.327067; at 5 m/s (3, -4): 0.3 + 0.2 exp(-0.5) = 0.421306.
  const std::vector<double> p{2e6, 1e6, 1e6, 0.0}, vx{-20.0, 3.0, 0.0, -20.0}, vy{0.0, -4.0, 0.0, 0.0}, h(4, 0.0);
  std::vector<double> tx(4), ty(4);
  law->traction({p, vx, vy, h}, tx, ty);
  EXPECT_NEAR(tx[0], 654134.113, 1e-3);
  EXPECT_EQ(ty[0], 0.0);
  EXPECT_NEAR(tx[1], -0.421306131942527 * 1e6 * 0.6, 1e-6);
  EXPECT_NEAR(ty[1], 0.421306131942527 * 1e6 * 0.8, 1e-6);
  EXPECT_EQ(tx[2], 0.0);  // no sliding
  EXPECT_EQ(tx[3], 0.0);  // no contact
}
