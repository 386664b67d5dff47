// libFuzzer target: the CML run-file reader (Run.dat text -> CmlRun) and its
// translation into an hdisim config, with a fixed small rail file. A file is refused
// with a GeometryError or accepted, and the config written for an accepted one must
// be TOML (the loader may still refuse a value in it); anything else is a finding.
#include <cstddef>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "hdisim/config/loader.hpp"
#include "hdisim/cml/cml_import.hpp"
#include "hdisim/geometry/cml_run.hpp"
#include "hdisim/geometry/geometry_error.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace {
const char* kRail =
    "fuzz rail\nheader\n1.0e-3 0.8e-3 0.2e-3\n1 0\n4 1\n1e-4 1e-4 0\n9e-4 1e-4 0\n9e-4 7e-4 0\n1e-4 7e-4 0\n0\n"
    "0 0 2e-6\n0 0 0\n5e-4\n4e-4\n";
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const hdisim::CmlRailFile rail = hdisim::parse_cml_rail(kRail, "Rail.dat");
  static hdisim::PluginRegistry registry = hdisim::PluginRegistry::with_defaults();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const hdisim::CmlRun run = hdisim::parse_cml_run(text, "Run.dat");
    hdisim::cml_slip_model(run.imodel);
    const hdisim::CmlImport imported = hdisim::cml_to_config(run, rail, "Rail.dat");
    try {
      hdisim::load_config_text(hdisim::run_schema(), imported.toml, "import.toml", {}, registry);
    } catch (const hdisim::ConfigError& e) {
      if (std::string(e.what()).find("malformed TOML") != std::string::npos) {
        std::fprintf(stderr, "the import wrote malformed TOML: %s\n%s", e.what(), imported.toml.c_str());
        std::abort();
      }
    }
  } catch (const hdisim::GeometryError&) {
  }
  return 0;
}
