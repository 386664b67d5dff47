// Cases for the time-stepper tests: a config text made into a SliderCase with the
// built-in plugins.
#pragma once

#include <string>

#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/dynamics/dynamics_options.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace hdisim::test {

inline PluginRegistry builtin_registry() {
  PluginRegistry r;
  r.scan(HDISIM_PLUGIN_DIR);
  return r;
}

struct TestCase {
  PluginRegistry registry = builtin_registry();
  RunConfig config;
  SliderCase c;
  DynamicsOptions dynamics;
  explicit TestCase(const std::string& toml)
      : config(load_config_text(run_schema(), toml, "test", {}, registry)),
        c(make_case(config, registry)),
        dynamics(DynamicsOptions::from(config.section("dynamics"))) {}
};

// The dynamics tests' common case: the femto micro-trailing-pad slider
// (configs/abs/femto_mtp_100um.toml) at 15 nm and 180 urad on an n x n grid, the
// fk_wu_bogy slip and a linear suspension (14.7 mN preload, 18 N/m). `grid` and
// `suspension` are more keys of those sections; `rest` more sections.
inline std::string femto_mtp_config(int n, const std::string& grid, const std::string& suspension,
                                    const std::string& rest) {
  return std::string("[slider]\nabs = \"") + HDISIM_SOURCE_DIR + "/configs/abs/femto_mtp_100um.toml\"\n" +
         "[grid]\nnx = " + std::to_string(n) + "\nny = " + std::to_string(n) + "\n" + grid + R"(
[attitude]
fh_m = 15e-9
pitch_rad = 1.8e-4
roll_rad = 0.0
[slip]
model = "fk_wu_bogy"
[suspension]
model = "linear"
preload_N = 0.0147
stiffness_z_N_m = 18.0
)" + suspension + rest;
}

}  // namespace hdisim::test
