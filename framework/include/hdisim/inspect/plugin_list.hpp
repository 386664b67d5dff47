// The loaded plugins as `hdisim plugins` lists them, and a plugin's parameters checked
// as a config file's would be (`hdisim inspect`).
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "hdisim/config/run_config.hpp"
#include "hdisim/plugin/registry.hpp"

namespace hdisim {

// Every plugin of `registry` (of `kind` only, when given): kind, name, version,
// description, library and each declared parameter as
//   name (type, unit) default VALUE, RANGE: description
// or where the registry searched when there is none.
void print_plugins(const PluginRegistry& registry, const std::optional<std::string>& kind, std::ostream& out);

// The config of one plugin on its own: `[kind] model = "model"` with `sets` (KEY=VALUE
// for the plugin's parameters, SECTION.KEY=VALUE for any section, e.g.
// disk.rpm=7200) through the config checker, so a bad value gets the message it
// would get in a config file; defaults filled. Throws PluginError for an unknown
// model, listing the valid ones.
RunConfig plugin_config(const std::string& kind, const std::string& model, const std::vector<std::string>& sets,
                        PluginRegistry& registry);

}  // namespace hdisim
