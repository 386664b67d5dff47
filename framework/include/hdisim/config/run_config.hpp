// A validated run description: every framework section's values (defaults filled)
// and the chosen plugin of each physics kind with its validated parameters.
// Produced by load_config() (config/loader.hpp); consumed by the commands.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hdisim/params.hpp"

namespace hdisim {

struct PluginChoice {
  std::string kind;    // hdisim::kind::slip, ...
  std::string name;    // the plugin's name, e.g. "fukui_kaneko"
  Params params;       // validated against the plugin's declaration, defaults filled
};

// Where a value of the config was written: "run.toml:12:6" (line and column set) or
// the override that wrote it ("--set grid.nx=9", "-o out/x"; line 0).
struct ValueOrigin {
  std::string text;
  int line = 0, column = 0;
};

struct RunConfig {
  std::filesystem::path path;                        // the config file (empty: built-in)
  std::string source;                                // its name in messages ("run.toml", "inspect")
  std::map<std::string, Params> sections;            // "air", "slider", "disk", "grid", ...
  std::map<std::string, PluginChoice> plugins;       // by kind; absent kinds are off
  std::vector<std::filesystem::path> plugin_search_path;  // [plugins] search_path, resolved
  std::map<std::string, ValueOrigin> origins;        // by dotted key ("grid.nx"); defaults have none
  // Problems with the parameters of models the config holds but does not use
  // ("run.toml:60:1: warning: [slip.first_order] ..."): they do not stop a run.
  std::vector<std::string> warnings;

  // Throws std::out_of_range naming the section when it is not a known section.
  const Params& section(const std::string& name) const;
  const PluginChoice* plugin(const std::string& kind) const;
  // A path written in the config, resolved against the config file's folder.
  std::filesystem::path resolve(const std::string& path_in_config) const;
  // Where `dotted` was written; for a default, the config's name alone.
  ValueOrigin origin(const std::string& dotted) const;
};

}  // namespace hdisim
