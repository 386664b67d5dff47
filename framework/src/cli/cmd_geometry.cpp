// `hdisim geometry CONFIG`: the ABS depth map on the config's grid, to check a
// geometry by eye before solving.
#include "hdisim/cli/command.hpp"
#include "hdisim/cli/run_options.hpp"
#include "hdisim/results/case_results.hpp"

namespace hdisim::cli {
namespace {

CommandSpec spec() {
  return with_run_options(
      {"geometry", "Draw the ABS: recess depth on the config's grid (CSV and PNG).",
       "Builds the [grid] for the [slider] abs file and writes OUTPUT/geometry.csv (x_m, y_m, depth_m per "
       "node) and, when [output] plots is on, OUTPUT/geometry.png."});
}

int run(const ParsedArgs& args, std::ostream& out) {
  return run_into_results(args, out, "geometry", geometry_results);
}

}  // namespace

Command geometry_command() { return {spec, run}; }

}  // namespace hdisim::cli
