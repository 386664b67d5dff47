#include "hdisim/cli/run_options.hpp"

#include <iostream>

#include "hdisim/config/loader.hpp"

namespace hdisim::cli {

void add_plugin_path_option(CommandSpec& spec) {
  spec.options.push_back({"plugin-path", 0, "DIR",
                          "also load the plugins in DIR (after the built-in ones and $HDISIM_PLUGIN_PATH)", true});
}

void add_set_option(CommandSpec& spec, const std::string& value_name, const std::string& help) {
  spec.options.push_back({"set", 0, value_name, help, true});
}

void add_run_options(CommandSpec& spec) {
  spec.positionals.insert(spec.positionals.begin(), {"CONFIG", "run configuration (TOML)", true});
  add_set_option(spec, "SECTION.KEY=VALUE",
                 "override a config value; VALUE in TOML syntax, bare words are strings");
  spec.options.push_back({"output", 'o', "DIR", "output folder (overrides [output] dir)"});
  add_plugin_path_option(spec);
}

PluginRegistry make_registry(const ParsedArgs& args) {
  PluginRegistry registry = PluginRegistry::with_defaults();
  for (const auto& dir : args.values("plugin-path")) registry.scan(dir);
  return registry;
}

namespace {
// -o takes any path verbatim, so write it as a TOML string rather than a bare word
// (a folder named `123` or `true` must not turn into a number or a boolean).
std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}
}  // namespace

RunConfig load_run_config(const ParsedArgs& args, PluginRegistry& registry) {
  std::vector<std::string> overrides = args.values("set");
  const auto dir = args.value("output");
  if (dir) overrides.push_back("output.dir=" + toml_string(*dir));
  RunConfig config = load_config(args.positional(0), overrides, registry);
  if (dir) config.origins["output.dir"] = {"-o " + *dir, 0, 0};
  for (const auto& w : config.warnings) std::cerr << w << "\n";
  return config;
}

}  // namespace hdisim::cli
