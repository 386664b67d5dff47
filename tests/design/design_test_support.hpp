// The design tests' case: the micro-trailing-pad slider on 41^2 out of contact (the
// run tests' case, 0.05 s a steady solve), written as dir/base.toml, and design files
// written next to it.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/fresh_dir.hpp"
#include "hdisim/design/design.hpp"
#include "hdisim/plugin/registry.hpp"

namespace design_test {

namespace fs = std::filesystem;

inline fs::path fresh_dir(const std::string& name) { return test_support::fresh_dir("design_test_" + name, true); }

inline fs::path write_base(const fs::path& dir) {
  const fs::path file = dir / "base.toml";
  std::ofstream(file) << "[slider]\nabs = \"" << HDISIM_SOURCE_DIR << "/configs/abs/femto_mtp_100um.toml\"\n"
                      << "[grid]\nnx = 41\nny = 41\n[solver]\nspacing_floor_m = 0.05e-9\n"
                      << "[attitude]\nfh_m = 15e-9\npitch_rad = 1.8e-4\n"
                      << "[slip]\nmodel = \"fk_wu_bogy\"\n"
                      << "[suspension]\nmodel = \"linear\"\npreload_N = 0.0147\n"
                      << "[output]\nplots = false\n";
  return file;
}

// dir/design.toml: `text` after a [design] table naming base.toml and output dir/out.
inline fs::path write_design(const fs::path& dir, const std::string& design_keys, const std::string& text) {
  write_base(dir);
  const fs::path file = dir / "design.toml";
  std::ofstream(file) << "[design]\nconfig = \"base.toml\"\noutput_dir = \"" << (dir / "out").string() << "\"\n"
                      << design_keys << "\n" << text;
  return file;
}

inline hdisim::PluginRegistry registry() {
  hdisim::PluginRegistry r;
  r.scan(HDISIM_PLUGIN_DIR);
  return r;
}

// One variable (the preload) and a target minimum spacing.
inline const char* kPreloadDesign =
    "[[variable]]\n"
    "name = \"preload_N\"\n"
    "key = \"suspension.preload_N\"\n"
    "lower = 0.010\n"
    "upper = 0.020\n"
    "\n"
    "[[objective]]\n"
    "output = \"steady.fh_min_m\"\n"
    "target = 8e-9\n";

}  // namespace design_test
