#include "hdisim/cli/run_options.hpp"

#include <iostream>

#include "hdisim/results/result_dir.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/text.hpp"
#include "hdisim/sections/run_schema.hpp"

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

CommandSpec with_run_options(CommandSpec spec) {
  add_run_options(spec);
  return spec;
}

PluginRegistry make_registry(const ParsedArgs& args) {
  PluginRegistry registry = PluginRegistry::with_defaults();
  for (const auto& dir : args.values("plugin-path")) registry.scan(dir);
  return registry;
}

RunConfig load_run_config(const ParsedArgs& args, PluginRegistry& registry, const std::vector<std::string>& extra) {
  std::vector<std::string> overrides = args.values("set");
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  const auto dir = args.value("output");
  if (dir) overrides.push_back("output.dir=" + text::toml_quoted(*dir));  // -o takes any path verbatim
  RunConfig config = load_config(run_schema(), args.positional(0), overrides, registry);
  if (dir) config.origins["output.dir"] = {"-o " + *dir, 0, 0};
  for (const auto& w : config.warnings) std::cerr << w << "\n";
  return config;
}

RunConfig load_command_config(const ParsedArgs& args, PluginRegistry& registry, const std::string& command,
                              const std::vector<std::string>& extra) {
  try {
    return load_run_config(args, registry, extra);
  } catch (const ConfigError& e) {
    // A config path that is no file names no folder of its own (unless -o does).
    std::error_code ec;
    if (!args.value("output") && !std::filesystem::is_regular_file(args.positional(0), ec)) throw;
    const auto dir = output_dir_of_unloaded(args.positional(0), args.values("set"), args.value("output"), command);
    throw ConfigError(e.what() + ResultDir::report_config_failure(dir, command, args.positional(0), e), e.file(),
                      e.line(), e.column(), e.key());
  }
}

int run_into_results(const ParsedArgs& args, const std::string& command, const ResultBody& body,
                     const ResultCommand& how) {
  PluginRegistry registry = make_registry(args);
  std::vector<std::string> extra;
  for (const auto& k : how.extra) extra.push_back(k.override_text);
  RunConfig config = load_command_config(args, registry, command, extra);
  for (const auto& k : how.extra) config.origins[k.override_text.substr(0, k.override_text.find('='))] = {k.origin, 0, 0};
  ResultDir results(config, command);
  if (how.lock) results.lock();
  if (how.keep_earlier) results.keep_earlier_results();
  return results.run([&] { return body(config, registry, results); });
}

int run_into_results(const ParsedArgs& args, std::ostream& out, const std::string& command, CaseBody body,
                     const ResultCommand& how) {
  return run_into_results(
      args, command,
      [&](const RunConfig& config, const PluginRegistry& registry, ResultDir& results) {
        return body(config, registry, results, out);
      },
      how);
}

long positive_option(const ParsedArgs& args, const std::string& command, const std::string& name, long max) {
  const auto v = args.value(name);
  if (!v) return 0;
  std::size_t used = 0;
  long n = 0;
  try {
    n = std::stol(*v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v->size() || n < 1 || n > max)
    throw UsageError("hdisim " + command + ": --" + name + " expects a positive integer, got '" + *v + "'");
  return n;
}

std::string repeat_command(const std::string& command, const ParsedArgs& args, const std::filesystem::path& dir,
                           const std::string& extra) {
  std::string line = "hdisim " + command + " " + text::shell_word(args.positional(0));
  for (const auto& s : args.values("set")) line += " --set " + text::shell_word(s);
  for (const auto& p : args.values("plugin-path")) line += " --plugin-path " + text::shell_word(p);
  line += " -o " + text::shell_word(dir.string());
  if (!extra.empty()) line += " " + extra;
  return line;
}

}  // namespace hdisim::cli
