// A whole dynamic run: the initial state (steady flying attitude plus offsets, or a
// given attitude), the time loop, history.csv as it goes, checkpoints, interruption,
// divergence and physically invalid states (validity.hpp), the models' range
// warnings. The CLI's `hdisim run` and any other driver call run_dynamics().
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>

#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/dynamics/dynamics_options.hpp"
#include "hdisim/dynamics/time_stepper.hpp"
#include "hdisim/dynamics/validity.hpp"
#include "hdisim/steady/steady_solver.hpp"

namespace hdisim {

struct DynamicRunSetup {
  DynamicsOptions dynamics;
  SteadyOptions steady;               // for start = "steady"
  std::filesystem::path output_dir;   // history.csv, checkpoint.h5 go here
  bool resume = false;                // continue from output_dir/checkpoint.h5
  const std::atomic<bool>* interrupt = nullptr;  // set by a signal handler: stop cleanly
  // Called after every nominal step (progress display); may be empty.
  std::function<void(const StepperState&, const ForceRecord&)> on_step;
};

struct DynamicRunResult {
  bool completed = false;    // reached t_end_s
  bool interrupted = false;  // stopped by *interrupt
  std::string failure;       // why it stopped early (diverged, failed step, invalid); empty otherwise
  // "diverged" (a failed step, a spacing past max_spacing_m) or "physically_invalid"
  // (in the disk without contact, or past the contact model's validity: `invalid`).
  std::string failure_cause;
  InvalidState invalid;
  std::vector<std::string> warnings;  // the models' range warnings, each at its worst (RangeLog)
  StepperState final;
  Vec6 reference{};          // the state the suspension springs rest at
  Attitude initial_attitude;
  bool started_from_steady = false;
  Attitude steady_attitude;  // when started from steady
  long rows = 0;             // history rows written
  double wall_s = 0;
  double resumed_at_s = -1;  // simulated time the run resumed from (-1: fresh)
};

DynamicRunResult run_dynamics(SliderCase& c, const DynamicRunSetup& setup);

// A run ready to start: the case built for dynamics (CaseUse::dynamic) and its setup
// from the config's [dynamics] and [steady] sections, writing into `output_dir`. What
// `hdisim run`, a design loop and a Python binding call (a study's cases are `hdisim
// run` processes); add `interrupt` and `on_step` to the setup, then run_dynamics(run.c,
// run.setup). A fresh run checks its start first (check_dynamic_start: the start's
// spacing against the ABS and the disk); a resumed one starts from its checkpoint.
struct DynamicRun {
  SliderCase c;
  DynamicRunSetup setup;
};
DynamicRun make_run(const RunConfig& config, const PluginRegistry& registry, const std::filesystem::path& output_dir,
                    bool resume = false);

}  // namespace hdisim
