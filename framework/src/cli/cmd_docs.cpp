// hdisim docs config: the configuration reference, generated from the declarations.
// docs/configuration.md is its output (a test compares them).
#include "hdisim/cli/cli.hpp"
#include "hdisim/cli/command.hpp"
#include "hdisim/config/reference.hpp"
#include "hdisim/sections/run_schema.hpp"
#include "hdisim/plugin/suggest.hpp"

namespace hdisim::cli {

namespace {

CommandSpec spec() {
  return {"docs", "Print generated documentation: `docs config` is the configuration reference.",
          "Prints Markdown built from the parameter declarations of the framework sections\n"
          "and of the built-in plugins only ($HDISIM_PLUGIN_PATH is ignored, so the output\n"
          "is the same on every machine). Regenerate docs/configuration.md with\n"
          "  build/bin/hdisim docs config > docs/configuration.md",
          {{"TOPIC", "what to print; supported: config", true}}};
}

int run(const ParsedArgs& args, std::ostream& out) {
  const std::string& topic = args.positional(0);
  if (topic != "config")
    throw UsageError("hdisim docs: unknown topic '" + topic + "'" + did_you_mean_then(topic, {"config"}, "topics: config"));
  PluginRegistry registry;
  if (std::filesystem::is_directory(builtin_plugin_dir())) registry.scan(builtin_plugin_dir());
  out << configuration_reference(run_schema(), registry);
  return kExitOk;
}

}  // namespace

Command docs_command() { return {spec, run}; }

}  // namespace hdisim::cli
