// What a run config may contain. The loader validates against it and `hdisim docs
// config` (docs/configuration.md) is generated from it.
//
// Framework section: a table whose keys are declared by a ParamList, e.g.
//   {"air", "Ambient air ...", &AirProperties::params}
// Each system declares its own section; the list of them is a ConfigSchema, handed to
// the loader by the layer above them all (sections/run_schema.hpp), so that config
// links none of the systems it validates for. Every framework section is present in a
// RunConfig, defaults filled, even when the file omits it.
//
// Plugin section: a table naming a plugin of one kind with `model = "name"`. The
// parameters of any model of the kind go in a sub-table named after it
// ([slip.fk_wu_bogy] cutoff_m = ...), so that one config holds several models' and
// `--set slip.model=NAME` swaps between them; the sub-tables of the models not chosen
// are checked against their own plugin and reported as warnings. The flat form,
// parameters beside `model`, belongs to the model the file names. With a default
// model the section may be omitted (the default is used when loaded); without one,
// omitting it turns the physics off, as does `model = "none"`.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hdisim/params.hpp"

namespace hdisim {

struct FrameworkSection {
  std::string name;
  std::string doc;
  ParamList (*params)();
};

// One per plugin kind, in the order of HDISIM_PLUGIN_KINDS (hdisim/plugin_kinds.hpp).
struct PluginSection {
  std::string kind;                          // hdisim::kind::*, also the section name
  std::optional<std::string> default_model;  // empty: the physics is off unless chosen
  std::string doc;
};

struct ConfigSchema {
  std::vector<FrameworkSection> sections;

  const FrameworkSection* find(const std::string& name) const;  // null: no such section
  // Every top-level name a config may use, plugin sections and [plugins] included,
  // sorted (for "valid sections: ...").
  std::vector<std::string> section_names() const;
};

// The plugin sections come from the plugin kinds (plugin/kinds.hpp), which config links.
const std::vector<PluginSection>& plugin_sections();
const PluginSection* find_plugin_section(const std::string& name);

// [plugins] search_path = ["dir", ...]: folders of extra plugin libraries, relative to
// the config file, scanned before any plugin section is validated.
inline constexpr const char* kPluginsSection = "plugins";
inline constexpr const char* kSearchPathKey = "search_path";
// The key naming the plugin of a plugin section, and the word that turns it off.
inline constexpr const char* kModelKey = "model";
inline constexpr const char* kModelNone = "none";

// A config key as `--set` and study files write it: SECTION.KEY, or KIND.MODEL.KEY for
// a parameter in a plugin section's sub-table of one model (`slip.fk_wu_bogy.cutoff_m`).
struct ConfigKeyPath {
  std::string section;
  std::string model;  // empty for SECTION.KEY
  std::string key;
  std::string table() const { return model.empty() ? section : section + "." + model; }
};
// nullopt unless `dotted` is one of the two forms (every part non-empty, three parts
// only when the first names a plugin section).
std::optional<ConfigKeyPath> parse_config_key(std::string_view dotted);

}  // namespace hdisim
