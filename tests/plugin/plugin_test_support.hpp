// Shared by the plugin tests.
#pragma once

#include <functional>
#include <string>

#include "hdisim/plugin/registry.hpp"

namespace plugin_test {

// The message of the PluginError `f` throws, or "(no PluginError)".
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const hdisim::PluginError& e) {
    return e.what();
  }
  return "(no PluginError)";
}

}  // namespace plugin_test
