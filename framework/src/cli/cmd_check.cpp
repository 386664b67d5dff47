// hdisim check CONFIG: validate a run config, and everything it implies, without
// solving anything.
#include "hdisim/cli/command.hpp"
#include "hdisim/cli/run_options.hpp"
#include "hdisim/results/case_results.hpp"

namespace hdisim::cli {

namespace {

CommandSpec spec() {
  return with_run_options(
      {"check", "Validate a run config without running it.",
       "Reads CONFIG with the --set overrides, checks every section and plugin table\n"
       "against the declarations, then does everything a run does short of solving:\n"
       "creates each chosen plugin (so its own cross-parameter checks run), reads and\n"
       "checks the ABS file, builds the grid and the solver, checks the bearing\n"
       "numbers the inputs imply and that the output folder can be one. Prints\n"
       "\"CONFIG: ok\" and the chosen plugins."});
}

int run(const ParsedArgs& args, std::ostream& out) {
  PluginRegistry registry = make_registry(args);
  const RunConfig config = load_run_config(args, registry);
  const std::string plugins = check_results(config, registry);
  out << args.positional(0) << ": ok\nplugins: " << plugins << "\n";
  return kExitOk;
}

}  // namespace

Command check_command() { return {spec, run}; }

}  // namespace hdisim::cli
