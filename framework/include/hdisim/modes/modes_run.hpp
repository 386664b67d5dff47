// `hdisim modes` as a library call: the state to linearise about (the steady flying
// attitude or [attitude]), the linear model there, its modes and film coefficients,
// and the result files (docs/physics/modes.md). The CLI, a design loop and a Python
// binding call these.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/config/run_config.hpp"
#include "hdisim/io/json.hpp"
#include "hdisim/modes/modal_analysis.hpp"
#include "hdisim/steady/snap_in_margin.hpp"

namespace hdisim {

struct ModesRun {
  ModesOptions options;
  ModalAnalysis analysis;
  bool from_steady = false;
  SteadyResult steady;       // when from_steady
  std::optional<SnapInMargin> snap_in;  // when from_steady and [modes] snap_in_margin
  double snap_in_s = 0;      // its wall time
  double steady_s = 0;       // wall time of the steady solve
  double linearise_s = 0;    // of the surface differences and the film's reduced model
  std::vector<LinearTerm> terms;  // the frequency-independent terms, for the report
  // Per mode (analysis.modes' order), film_work_by_region.
  std::vector<std::vector<ModeShare>> film_by_region;
};

// Throws std::runtime_error when the steady state cannot be found (its failure).
ModesRun run_modes(SliderCase& c, const RunConfig& config);

// modes.json: the state, every mode (frequency, damping, growth rate and its shares,
// shape, node line, name), the verdict, the film model's figures, the terms' matrices.
io::Json modes_json(const ModesRun& r, const SliderCase& c);
// film_coefficients.csv: f_Hz and the 9 K and 9 C entries (rows F_z, M_pitch, M_roll
// about the mass centre; columns z, pitch, roll), SI units in the column names.
void write_film_coefficients(const std::filesystem::path& file, const ModalAnalysis& a);
// For each mode, the film pressure's share of its growth rate summed over each named
// part of the ABS (RecessMap::region_at), largest magnitude first; empty when the
// geometry names no parts or the mode has no film work. run_modes fills
// ModesRun::film_by_region with it.
std::vector<std::vector<ModeShare>> film_work_by_region(const ModalAnalysis& a, const SliderCase& c);
// mode_work.csv: per grid node, for each mode with film work, its film pressure share
// per unit area (column "<mode>_growth_1_s_m2", the mode's name with spaces as "_").
// Returns the column of each mode (empty for none), in the order of the modes.
std::vector<std::string> write_mode_work(const std::filesystem::path& file, const ModalAnalysis& a, const SliderCase& c);
// The table printed on stdout.
std::string modes_table(const ModesRun& r, const SliderCase& c);

}  // namespace hdisim
