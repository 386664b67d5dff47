// `hdisim design DESIGN.toml` as a library call: a design file (a base config, design
// variables on config or ABS keys, objectives and constraints on outputs of steady,
// pressure, modes and a dynamic release, an NLopt algorithm and a budget), checked as a whole before any
// solve, then optimised with one evaluation per row of design.csv (docs/design.md).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "hdisim/config/loader.hpp"
#include "hdisim/plugin/registry.hpp"

namespace hdisim::design {

// Where a value of the design file was written (file:line:column).
struct Where {
  std::string file;
  int line = 0, column = 0;
  std::string text() const;
};

// One target of a design variable: a config key ("suspension.preload_N",
// "slip.fk_wu_bogy.cutoff_m") or an ABS key ("abs.base_depth_m",
// "abs.region[trailing pad].polygon_m[0][1]"), set to scale * x + offset.
struct Target {
  std::string key;
  double scale = 1, offset = 0;
  bool abs = false;
  // For an ABS key: the top-level key or the region (by name or index) and its key,
  // and up to two array indices.
  std::string region;  // empty: a top-level key of the ABS file
  std::string abs_key;
  std::vector<std::size_t> index;
  Where at;  // the key in the design file
};

struct Variable {
  std::string name;
  std::vector<Target> targets;  // a linked group: one value, several keys
  double lower = 0, upper = 0, start = 0;
  Where at;
};

// An output of one evaluation: "steady.fh_min_m", "pressure.load_N",
// "modes.first_pitch.frequency_Hz", "modes.min_damping_ratio",
// "release.fh_min_m.last_tenth_peak_to_peak" (design_outputs() lists them).
struct Output {
  std::string path;
  std::string command;  // steady, pressure, modes or release
  std::string mode;     // modes.<mode>.<field>: the mode's id (first_pitch, roll, ...)
  std::string field;
};

struct Objective {
  Output output;
  enum class Kind { target, minimize, maximize } kind = Kind::target;
  double target = 0, scale = 1, weight = 1;
  Where at;
  // This objective's term at output value y (the merit adds the terms).
  double term(double y) const;
};

struct Constraint {
  Output output;
  std::optional<double> lower, upper;
  double scale = 1;
  Where at;
  // max(0, (lower - y) / scale, (y - upper) / scale).
  double violation(double y) const;
};

struct Design {
  std::filesystem::path file;     // the design file
  std::filesystem::path config;   // the base config (absolute)
  std::vector<std::string> fixed;            // [set] as --set text
  std::vector<OverrideOrigin> fixed_at;
  std::vector<Variable> variables;
  std::vector<Objective> objectives;
  std::vector<Constraint> constraints;
  std::string algorithm = "bobyqa";  // direct_l, bobyqa, cobyla
  int max_evaluations = 50;
  double penalty = 1e3;        // weight of the squared violations in the merit (not cobyla)
  double x_tolerance = 1e-4;   // of each variable's range (normalised to 1)
  double initial_step = 0.25;  // of each range, the local algorithms' first step
  bool retry_steady = true;    // a steady solve that fails from [attitude]: again from fh_m x 0.5 and x 2
  std::filesystem::path output_dir;
  std::filesystem::path abs_file;  // the base config's ABS file (absolute; empty: none)
  bool plots = true;               // the base config's [output] plots (with [set]): convergence.png

  std::vector<std::string> outputs() const;  // every output path named, in file order, once
  bool needs(const std::string& command) const;
};

// Every output path a design may name (modes: <mode> is first_pitch, second_pitch,
// roll, second_roll, down_track, off_track, yaw, ... as `hdisim modes` names them).
std::vector<std::string> design_outputs();

// Reads and checks the design file: every key, type, bound and output path, then the
// base config with [set] and every variable at its start and both bounds, the ABS keys
// against the ABS file. Throws ConfigError naming the file, line and key.
// `output_dir` (non-empty) overrides [design] output_dir.
Design load_design(const std::filesystem::path& file, PluginRegistry& registry, const std::string& output_dir = "");

struct RunOptions {
  bool resume = false;
  int cores = 0;       // [solver] threads of each evaluation (0: the config's)
  bool plots = true;   // false: no convergence.png even when the config's [output] plots is on
};

struct Evaluation {
  std::vector<double> x;        // the variables' values
  std::vector<double> outputs;  // by Design::outputs(); NaN when failed
  std::vector<double> violations;  // by Design::constraints, scaled (0: met)
  double objective = 0, violation = 0, merit = 0, wall_s = 0;  // violation: their sum
  bool ok = false;
  std::string cause;  // why it failed
  bool feasible() const { return ok && violation <= 0; }
};

struct Outcome {
  std::vector<Evaluation> evaluations;
  int best = -1;  // index of the best evaluation (feasible first, then lowest merit); -1: none ran
  int replayed = 0;
  std::string stop;  // NLopt's reason
};

// One evaluation at x (the variables' values): the config and ABS written under
// `scratch`, then the commands the outputs need. A failure is returned, never thrown.
Evaluation evaluate(const Design& d, PluginRegistry& registry, const std::vector<double>& x,
                    const std::filesystem::path& scratch, int cores = 0);

// The objective, the violations and their sum from the outputs of an evaluation that ran.
void score(const Design& d, Evaluation& e);

// The optimisation: design.csv, progress on `out`, then best_config.toml (+ best_abs.toml),
// convergence.csv/.png and summary.json in d.output_dir.
Outcome run_design(const Design& d, PluginRegistry& registry, const RunOptions& options, std::ostream& out);

// Throws std::runtime_error naming the count when no evaluation was feasible.
void require_feasible(const Outcome& r);

}  // namespace hdisim::design
