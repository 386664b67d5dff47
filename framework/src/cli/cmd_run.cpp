// `hdisim run CONFIG`: the six-DOF dynamic simulation (docs/physics/dynamics.md).
#include "hdisim/cli/command.hpp"
#include "hdisim/cli/run_options.hpp"
#include "hdisim/results/case_results.hpp"

namespace hdisim::cli {
namespace {

CommandSpec spec() {
  CommandSpec s{"run", "Simulate the slider's six-DOF motion over time (air bearing, contact, suspension).",
                "Starts from the steady flying attitude (or [attitude]) plus the [dynamics] offsets and "
                "integrates the equations of motion to [dynamics] t_end_s. Writes OUTPUT/history.csv (a row "
                "per output step) and OUTPUT/checkpoint.h5 as it goes, then OUTPUT/spectra.csv, "
                "OUTPUT/summary.json and PNG figures. Ctrl-C or SIGTERM stops after the current step and writes "
                "a checkpoint there (continue with --resume, as the message says); a run killed in any other way "
                "resumes from its last checkpoint. --resume with a later [dynamics] t_end_s continues a finished "
                "run. A failed resume keeps the results of the run it continued."};
  add_run_options(s);
  s.options.push_back({"resume", 0, "", "continue from OUTPUT/checkpoint.h5 (same config and overrides)"});
  return s;
}

int run(const ParsedArgs& args, std::ostream& out) {
  ResultCommand how;
  how.lock = true;  // history.csv and checkpoint.h5 are written in place: one run per folder
  how.keep_earlier = args.flag("resume");
  return run_into_results(
      args, "run",
      [&](const RunConfig& config, const PluginRegistry& registry, ResultDir& results) {
        RunRequest request;
        request.resume = args.flag("resume");
        request.resume_command = repeat_command("run", args, results.dir(), "--resume");
        return run_results(config, registry, results, request, out);
      },
      how);
}

}  // namespace

Command run_command() { return {spec, run}; }

}  // namespace hdisim::cli
