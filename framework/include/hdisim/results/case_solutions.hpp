// The result objects of the commands as library calls, without a result folder:
// pressure.json's, steady.json's and summary.json's fields with the solutions they
// describe. The commands (case_results.hpp) write these; the Python module returns
// them. A failure the commands diagnose is the same RunFailure here.
#pragma once

#include <filesystem>
#include <string>

#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/config/run_config.hpp"
#include "hdisim/dynamics/dynamic_run.hpp"
#include "hdisim/dynamics/history.hpp"
#include "hdisim/io/json.hpp"
#include "hdisim/plugin/registry.hpp"
#include "hdisim/results/result_dir.hpp"

namespace hdisim {

// `hdisim pressure`: the air bearing and the surface physics at [attitude], and
// pressure.json. Throws RunFailure "physically_invalid" (results/case_output.hpp,
// range_warnings); prints the models' range warnings on stderr.
struct PressureSolve {
  BearingSolution bearing;
  SurfaceLoads surface;
  io::Json json;
};
PressureSolve solve_pressure(SliderCase& c);

// `hdisim steady`: the flying attitude from [attitude] with [steady]'s options.
SteadyResult solve_case_steady(SliderCase& c, const RunConfig& config);
// steady.json of a solve. Throws RunFailure "steady_not_converged" (its cause, the
// "no equilibrium" hint, the last attitude) when it did not converge, and
// "physically_invalid" as pressure does.
io::Json steady_result_json(const SteadyResult& r, const SliderCase& c, const RunConfig& config,
                            const PluginRegistry& registry);

// `hdisim run`: summary.json of a finished run (settings, counts, each signal's
// statistics over `history`, its spectra written to `spectra_csv`). `resume_command`
// is what an interrupted run's summary says continues it.
io::Json run_summary(const DynamicRun& run, const DynamicRunResult& r, const HistoryTable& history,
                     const std::filesystem::path& spectra_csv, const std::string& resume_command);
// The failure of a run that stopped early (r.failure not empty): "diverged" or
// "physically_invalid", naming `history_file` for the history so far.
RunFailure run_failure(const DynamicRunResult& r, const std::filesystem::path& history_file);

}  // namespace hdisim
