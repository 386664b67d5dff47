// Options shared by every command that reads a run config (check, and the run
// commands as they land): CONFIG, --set SECTION.KEY=VALUE (repeatable), -o/--output
// DIR (overrides [output] dir), --plugin-path DIR (repeatable, scanned after the
// built-in folder and $HDISIM_PLUGIN_PATH). Use them so all commands agree:
//   CommandSpec spec() { CommandSpec s{"steady", "...", "..."}; add_run_options(s); return s; }
//   int run(const ParsedArgs& a, std::ostream& out) {
//     auto registry = make_registry(a);
//     RunConfig config = load_run_config(a, registry);  ...
#pragma once

#include <filesystem>
#include <string>

#include "hdisim/cli/command.hpp"
#include "hdisim/config/run_config.hpp"
#include "hdisim/plugin/registry.hpp"

namespace hdisim::cli {

void add_plugin_path_option(CommandSpec& spec);
void add_set_option(CommandSpec& spec, const std::string& value_name, const std::string& help);
// CONFIG positional, --set, -o/--output, --plugin-path.
void add_run_options(CommandSpec& spec);

// Built-in plugins, $HDISIM_PLUGIN_PATH, then each --plugin-path.
PluginRegistry make_registry(const ParsedArgs& args);

// Loads and validates CONFIG with the --set overrides, then `extra` ones (a command's
// own options that stand for config keys); -o becomes output.dir. Warnings (the
// tables of models not in use) go to stderr.
RunConfig load_run_config(const ParsedArgs& args, PluginRegistry& registry, const std::vector<std::string>& extra = {});
// The same for a command that writes results: a config that does not load leaves
// <command>_failure.json in the folder the command would have written to, as any
// other failure does (cli/result_dir.hpp), and the error names the report; a config
// path that is no file leaves none unless -o names the folder.
RunConfig load_command_config(const ParsedArgs& args, PluginRegistry& registry, const std::string& command,
                              const std::vector<std::string>& extra = {});

// The command line that repeats this one: `hdisim COMMAND CONFIG`, every --set and
// --plugin-path as given, `-o DIR`, and `extra`, each word shell-quoted when it needs it.
std::string repeat_command(const std::string& command, const ParsedArgs& args, const std::filesystem::path& dir,
                           const std::string& extra = "");

}  // namespace hdisim::cli
