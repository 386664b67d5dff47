// The hdisim subcommand table.
//
// To add a command `hdisim frob`:
//   1. Write its work as a framework call, in the system it belongs to (one that
//      writes results into a folder: `int frob_results(config, registry, results, out)`
//      beside the others in framework/include/hdisim/results/case_results.hpp).
//   2. Write framework/src/cli/cmd_frob.cpp (the build picks it up by itself): a
//      CommandSpec (add_run_options(s): CONFIG, --set, -o/--output, --plugin-path)
//      and `int run(const ParsedArgs&, std::ostream& out)` that parses the arguments
//      and makes that call, through run_into_results (cli/run_options.hpp) for a
//      result-writing one; then `Command frob_command() { return {spec, run}; }`.
//      cmd_steady.cpp is the pattern.
//   3. Add `X(frob)` to HDISIM_CLI_COMMANDS below, where `hdisim --help` should list it.
//
// The dispatcher (cli.cpp) handles --help, parses options from the spec, and turns
// exceptions into exit codes: UsageError -> 2, any other std::exception -> 1, each
// with its message on stderr. Commands write their results to `out` (stdout).
#include "hdisim/cli/command.hpp"

#define HDISIM_CLI_COMMANDS(X) \
  X(pressure)                  \
  X(steady)                    \
  X(run)                       \
  X(modes)                     \
  X(study)                     \
  X(design)                    \
  X(compare)                   \
  X(geometry)                  \
  X(import)                    \
  X(export)                    \
  X(plugins)                   \
  X(check)                     \
  X(inspect)                   \
  X(docs)

namespace hdisim::cli {

#define HDISIM_CLI_DECLARE(name) Command name##_command();
HDISIM_CLI_COMMANDS(HDISIM_CLI_DECLARE)
#undef HDISIM_CLI_DECLARE

const std::vector<Command>& commands() {
#define HDISIM_CLI_ENTRY(name) name##_command(),
  static const std::vector<Command> table = {HDISIM_CLI_COMMANDS(HDISIM_CLI_ENTRY)};
#undef HDISIM_CLI_ENTRY
  return table;
}

}  // namespace hdisim::cli
