// `hdisim inspect KIND MODEL ...`: one plugin's law on its own, outside any case.
// Each kind is one file framework/src/cli/inspect_<kind>.cpp defining an
// InspectKind (its options and a run function); cmd_inspect.cpp lists them.
//
// To add a kind: write inspect_<kind>.cpp with `InspectKind inspect_<kind>()`, and
// add one X(<kind>) line to HDISIM_INSPECT_KINDS in cmd_inspect.cpp.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "hdisim/cli/command.hpp"
#include "hdisim/config/run_config.hpp"
#include "hdisim/plugin/registry.hpp"

namespace hdisim::cli {

struct InspectKind {
  const char* kind;                  // "slip"
  const char* summary;               // one line for --help: what it prints
  std::vector<Option> options;       // the kind's own options (--D, --h, ...)
  int (*run)(const ParsedArgs& args, std::ostream& out);
};

// The plugin's parameters from --set KEY=VALUE (or SECTION.KEY=VALUE), through the
// config checker, so a bad value gets the message it would get in a config file.
// Throws PluginError for an unknown model, listing the valid ones.
Params inspect_plugin_params(const std::string& kind, const std::string& model, const ParsedArgs& args,
                             PluginRegistry& registry);

// Comma-separated numbers of option --NAME (or `fallback` when absent); each finite
// and > 0 unless `allow_any_sign`. A malformed item is a UsageError naming the option.
std::vector<double> number_list(const ParsedArgs& args, const std::string& name, const std::string& fallback,
                                bool allow_any_sign = false);

}  // namespace hdisim::cli
