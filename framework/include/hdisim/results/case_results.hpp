// The commands that solve a config into a result folder, as library calls: each builds
// the case, solves it, writes its files into `results.staging()` (results/result_dir.hpp)
// and prints its summary on `out`; a failure it diagnoses is a RunFailure. Call them
// inside ResultDir::run (the CLI's commands are these and their argument parsing).
// Returns the command's exit code.
#pragma once

#include <ostream>
#include <string>

#include "hdisim/config/run_config.hpp"
#include "hdisim/plugin/registry.hpp"
#include "hdisim/results/result_dir.hpp"

namespace hdisim {

// `hdisim check`: everything a run does short of solving (each chosen plugin created,
// the ABS read, the grid and the solver built, the dynamic start checked) and the
// output folder refused if it cannot be one. Returns the chosen plugins,
// "slip=fukui_kaneko suspension=linear contact=off ...".
std::string check_results(const RunConfig& config, const PluginRegistry& registry);

// `hdisim pressure`: the air bearing at [attitude]. pressure.json, pressure_fields.csv, maps.
int pressure_results(const RunConfig& config, const PluginRegistry& registry, ResultDir& results, std::ostream& out);

// `hdisim steady`: the flying attitude. steady.json, steady_history.csv (kept on
// failure), steady_fields.csv, maps; "no equilibrium" names the inputs that matter
// (assembly/equilibrium_hint.hpp).
int steady_results(const RunConfig& config, const PluginRegistry& registry, ResultDir& results, std::ostream& out);

// `hdisim geometry`: the ABS depth on the config's grid. geometry.csv, geometry.png.
int geometry_results(const RunConfig& config, const PluginRegistry& registry, ResultDir& results, std::ostream& out);

// `hdisim modes`: modes.json, film_coefficients.csv, modes.png (modes/modes_run.hpp).
int modes_results(const RunConfig& config, const PluginRegistry& registry, ResultDir& results, std::ostream& out);

struct RunRequest {
  bool resume = false;         // continue from OUTPUT/checkpoint.h5
  std::string resume_command;  // the command line that continues this run (printed when interrupted)
  // Ctrl-C (SIGINT) and SIGTERM during the time loop end the run after the current
  // step, with a checkpoint there (a second signal stops at once).
  bool stop_on_signals = true;
};

// `hdisim run`: make_run, run_dynamics with a progress line on stderr, then
// spectra.csv, summary.json (settings, counts, each signal's statistics:
// results/run_statistics.hpp) and figures. history.csv and checkpoint.h5 are written
// in place (ResultDir::live). Returns 130 when interrupted.
int run_results(const RunConfig& config, const PluginRegistry& registry, ResultDir& results, const RunRequest& request,
                std::ostream& out);

}  // namespace hdisim
