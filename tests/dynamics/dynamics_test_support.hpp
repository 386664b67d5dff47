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

}  // namespace hdisim::test
