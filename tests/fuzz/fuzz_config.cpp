// libFuzzer target: the run-config loader (TOML text -> validated RunConfig) and the
// case checks that read the loaded values. A config is refused with a ConfigError or
// accepted; any other exception, a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "hdisim/assembly/case_checks.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/sections/run_schema.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static hdisim::PluginRegistry registry = hdisim::PluginRegistry::with_defaults();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // [plugins] search_path loads the libraries of any folder it names: not for a
  // fuzzer to roam the file system with (the registry tests cover the scan).
  if (text.find("search_path") != std::string_view::npos) return -1;
  try {
    const hdisim::RunConfig config = hdisim::load_config_text(hdisim::run_schema(), text, "fuzz.toml", {}, registry);
    hdisim::check_case_inputs(config);
  } catch (const hdisim::ConfigError&) {
  }
  return 0;
}
