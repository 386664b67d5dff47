// `hdisim modes CONFIG`: the slider's modes about its steady state, their damping and
// a stability verdict, and the air film's dynamic coefficients (docs/physics/modes.md).
#include "hdisim/cli/command.hpp"
#include "hdisim/cli/run_options.hpp"
#include "hdisim/results/case_results.hpp"

namespace hdisim::cli {
namespace {

CommandSpec spec() {
  CommandSpec s{"modes", "Modes of the slider about its steady state: frequency, damping, shape, stability.",
                "Linearises the time-dependent Reynolds equation, the surface physics and the suspension about "
                "the steady flying attitude (or [attitude] with --at attitude) and finds the coupled modes in "
                "[modes] f_min_Hz..f_max_Hz. Writes OUTPUT/modes.json (each mode's frequency, damping ratio, "
                "growth rate and the share of every physics in it, shape, node line, name, and a stability "
                "verdict), OUTPUT/film_coefficients.csv (the air film's stiffness and damping against "
                "frequency), PNG plots, and prints a table."};
  add_run_options(s);
  s.options.push_back({"at", 0, "STATE", "steady (default) or attitude: the state to linearise about ([modes] at)"});
  return s;
}

int run(const ParsedArgs& args, std::ostream& out) {
  ResultCommand how;
  if (const auto at = args.value("at")) how.extra.push_back({"modes.at=" + *at, "--at " + *at});
  return run_into_results(args, out, "modes", modes_results, how);
}

}  // namespace

Command modes_command() { return {spec, run}; }

}  // namespace hdisim::cli
