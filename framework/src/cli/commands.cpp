// The hdisim subcommand table.
//
// To add a command `hdisim frob`:
//   1. Write framework/src/cli/cmd_frob.cpp (the build picks it up by itself) with
//        #include "hdisim/cli/command.hpp"
//        #include "hdisim/cli/run_options.hpp"   // if it reads a run config
//        namespace hdisim::cli {
//        namespace {
//        CommandSpec spec() {
//          CommandSpec s{"frob", "One-line summary.", "Longer description (optional)."};
//          add_run_options(s);  // CONFIG, --set, -o/--output, --plugin-path
//          s.options.push_back({"steps", 0, "N", "number of steps"});
//          return s;
//        }
//        int run(const ParsedArgs& args, std::ostream& out) { ...; return kExitOk; }
//        }  // namespace
//        Command frob_command() { return {spec, run}; }
//        }  // namespace hdisim::cli
//   2. Add `X(frob)` to HDISIM_CLI_COMMANDS below, where `hdisim --help` should list it.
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
