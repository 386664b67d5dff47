// `hdisim steady CONFIG`: the flying attitude at which the air bearing balances the
// suspension's static load, from the initial attitude of [attitude].
#include "hdisim/cli/command.hpp"
#include "hdisim/cli/run_options.hpp"
#include "hdisim/results/case_results.hpp"

namespace hdisim::cli {
namespace {

CommandSpec spec() {
  return with_run_options(
      {"steady", "Find the steady flying attitude (spacing, pitch, roll) for the suspension's static load.",
       "Starts from [attitude] and balances the air-bearing force and moments against the [suspension] "
       "plugin's preload and torques about the load point. Writes OUTPUT/steady.json (attitude, "
       "flying heights, loads, 3x3 air-bearing stiffness), OUTPUT/steady_history.csv, "
       "OUTPUT/steady_fields.csv and PNG maps, and prints a summary."});
}

int run(const ParsedArgs& args, std::ostream& out) {
  return run_into_results(args, out, "steady", steady_results);
}

}  // namespace

Command steady_command() { return {spec, run}; }

}  // namespace hdisim::cli
