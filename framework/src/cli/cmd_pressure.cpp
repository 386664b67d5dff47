// `hdisim pressure CONFIG`: the air bearing at the fixed attitude of [attitude].
#include "hdisim/cli/command.hpp"
#include "hdisim/cli/run_options.hpp"
#include "hdisim/results/case_results.hpp"

namespace hdisim::cli {
namespace {

CommandSpec spec() {
  return with_run_options(
      {"pressure", "Solve the air bearing at a fixed attitude ([attitude] fh_m, pitch_rad, roll_rad).",
       "Writes OUTPUT/pressure.json (load, centre of pressure, minimum spacing, solver figures), "
       "OUTPUT/pressure_fields.csv (pressure, spacing, depth and shear per node) and PNG maps."});
}

int run(const ParsedArgs& args, std::ostream& out) {
  return run_into_results(args, out, "pressure", pressure_results);
}

}  // namespace

Command pressure_command() { return {spec, run}; }

}  // namespace hdisim::cli
