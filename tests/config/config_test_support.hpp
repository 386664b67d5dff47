// Shared by the config tests: a registry of the test-only plugins and a way to get
// the one error a config produces.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "hdisim/config/loader.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace config_test {

inline const std::filesystem::path kFixturePlugins = std::filesystem::path(HDISIM_TEST_PLUGIN_DIR) / "good";

inline hdisim::PluginRegistry fixtures() {
  hdisim::PluginRegistry r;
  r.scan(kFixturePlugins);
  return r;
}

struct Failure {
  std::string message;
  int line = -1, column = -1;
  std::string key;
};

// The ConfigError of `toml` (as file "run.toml") with `overrides`; fails the test if
// the config is accepted.
inline Failure failure(const std::string& toml, const std::vector<std::string>& overrides = {}) {
  auto registry = fixtures();
  try {
    hdisim::load_config_text(hdisim::run_schema(), toml, "run.toml", overrides, registry);
  } catch (const hdisim::ConfigError& e) {
    return {e.what(), e.line(), e.column(), e.key()};
  }
  ADD_FAILURE() << "config accepted:\n" << toml;
  return {};
}

inline hdisim::RunConfig load(const std::string& toml, const std::vector<std::string>& overrides = {}) {
  auto registry = fixtures();
  return hdisim::load_config_text(hdisim::run_schema(), toml, "run.toml", overrides, registry);
}

}  // namespace config_test
