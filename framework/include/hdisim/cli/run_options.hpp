// Options shared by every command that reads a run config (check and the commands
// that solve one): CONFIG, --set SECTION.KEY=VALUE (repeatable), -o/--output DIR
// (overrides [output] dir), --plugin-path DIR (repeatable, scanned after the built-in
// folder and $HDISIM_PLUGIN_PATH). Use them so all commands agree:
//   CommandSpec spec() { return with_run_options({"steady", "...", "..."}); }
//   int run(const ParsedArgs& args, std::ostream& out) {
//     return run_into_results(args, "steady", [&](const RunConfig& c, const PluginRegistry& r, ResultDir& d) {
//       return steady_results(c, r, d, out);  // results/case_results.hpp
//     });
//   }
#pragma once

#include <filesystem>
#include <functional>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "hdisim/cli/command.hpp"
#include "hdisim/config/run_config.hpp"
#include "hdisim/plugin/registry.hpp"
#include "hdisim/results/result_dir.hpp"

namespace hdisim::cli {

void add_plugin_path_option(CommandSpec& spec);
void add_set_option(CommandSpec& spec, const std::string& value_name, const std::string& help);
// CONFIG positional, --set, -o/--output, --plugin-path.
void add_run_options(CommandSpec& spec);
// `spec` with them added.
CommandSpec with_run_options(CommandSpec spec);

// Built-in plugins, $HDISIM_PLUGIN_PATH, then each --plugin-path.
PluginRegistry make_registry(const ParsedArgs& args);

// Loads and validates CONFIG with the --set overrides, then `extra` ones (a command's
// own options that stand for config keys); -o becomes output.dir. Warnings (the
// tables of models not in use) go to stderr.
RunConfig load_run_config(const ParsedArgs& args, PluginRegistry& registry, const std::vector<std::string>& extra = {});
// The same for a command that writes results: a config that does not load leaves
// <command>_failure.json in the folder the command would have written to, as any
// other failure does (results/result_dir.hpp), and the error names the report; a config
// path that is no file leaves none unless -o names the folder.
RunConfig load_command_config(const ParsedArgs& args, PluginRegistry& registry, const std::string& command,
                              const std::vector<std::string>& extra = {});

// A command's own option that stands for a config key: the override ("modes.at=steady")
// and what messages name as its origin ("--at steady").
struct CommandKey {
  std::string override_text, origin;
};

// How a command that solves CONFIG into a result folder runs.
struct ResultCommand {
  std::vector<CommandKey> extra;  // applied after the --set overrides
  bool lock = false;              // ResultDir::lock: files written in place, one such command per folder
  bool keep_earlier = false;      // ResultDir::keep_earlier_results: a failure keeps the earlier run's results
};
using ResultBody = std::function<int(const RunConfig&, const PluginRegistry&, ResultDir&)>;

// Every command that writes results (pressure, steady, geometry, modes, run): the
// registry, the config (load_command_config), its ResultDir, then `body` inside
// ResultDir::run. Returns the body's exit code.
int run_into_results(const ParsedArgs& args, const std::string& command, const ResultBody& body,
                     const ResultCommand& how = {});
// The same for a body of results/case_results.hpp that prints on `out`.
using CaseBody = int (*)(const RunConfig&, const PluginRegistry&, ResultDir&, std::ostream&);
int run_into_results(const ParsedArgs& args, std::ostream& out, const std::string& command, CaseBody body,
                     const ResultCommand& how = {});

// Option --NAME as a positive integer (at most `max`), 0 when absent; anything else is
// a UsageError "hdisim COMMAND: --NAME expects a positive integer, got 'VALUE'".
long positive_option(const ParsedArgs& args, const std::string& command, const std::string& name,
                     long max = std::numeric_limits<long>::max());

// The command line that repeats this one: `hdisim COMMAND CONFIG`, every --set and
// --plugin-path as given, `-o DIR`, and `extra`, each word shell-quoted when it needs it.
std::string repeat_command(const std::string& command, const ParsedArgs& args, const std::filesystem::path& dir,
                           const std::string& extra = "");

}  // namespace hdisim::cli
