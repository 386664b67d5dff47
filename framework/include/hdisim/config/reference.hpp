// Human-readable text generated from the declarations, so that `hdisim plugins`, the
// config reference (docs/configuration.md) and the checker never disagree.
#pragma once

#include <string>

#include "hdisim/config/schema.hpp"
#include "hdisim/params.hpp"
#include "hdisim/plugin/registry.hpp"

namespace hdisim {

// A value as it would be written in a config: 3e-10, 257, true, "text", [0.1, 0.2].
std::string value_text(const ParamValue& v);

// One declared parameter, one line: "cutoff_m (real, m) default 3e-10, > 0: Doc."
std::string param_summary(const ParamSpec& spec);

// The Markdown configuration reference: every framework section from the schema and
// every plugin section with the plugins loaded in `registry` and their parameters.
// docs/configuration.md is this text for the built-in plugins (`hdisim docs config`).
std::string configuration_reference(const ConfigSchema& schema, const PluginRegistry& registry);

}  // namespace hdisim
