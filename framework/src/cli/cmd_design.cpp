// `hdisim design DESIGN.toml`: an ABS / suspension optimisation on NLopt (docs/design.md).
#include "hdisim/cli/command.hpp"
#include "hdisim/cli/run_options.hpp"
#include "hdisim/design/design.hpp"

namespace hdisim::cli {
namespace {

CommandSpec spec() {
  CommandSpec s{"design", "Optimise a design: config and ABS keys against targets on steady, pressure, modes and release (dynamic run) outputs.",
                "DESIGN (TOML) names a base config, design variables (config or ABS keys with bounds, optionally a "
                "linked group), objectives and constraints on outputs of steady, pressure, modes and a release (`hdisim run` of the "
                "config: its summary.json statistics), and an NLopt "
                "algorithm (direct_l, bobyqa, cobyla, ...) with an evaluation budget (docs/design.md). Everything is "
                "checked before any solve. Writes DIR/design.csv (one row per evaluation; a failed one is recorded "
                "as infeasible with its cause), DIR/best_config.toml (+ best_abs.toml), DIR/convergence.csv/.png "
                "and DIR/summary.json, and prints a progress line per evaluation and a summary."};
  s.positionals.push_back({"DESIGN", "design file (TOML)", true});
  s.options.push_back({"output", 'o', "DIR", "result folder (overrides [design] output_dir)"});
  s.options.push_back({"resume", 0, "", "continue from DIR/design.csv (its rows are replayed to the algorithm)"});
  s.options.push_back({"cores", 0, "N", "threads of each evaluation's solver ([solver] threads); evaluations run one after another"});
  add_plugin_path_option(s);
  return s;
}

int run(const ParsedArgs& args, std::ostream& out) {
  design::RunOptions options;
  options.resume = args.flag("resume");
  if (args.value("cores")) options.cores = int(positive_option(args, "design", "cores", std::numeric_limits<int>::max()));
  PluginRegistry registry = make_registry(args);
  const design::Design d = design::load_design(args.positional(0), registry, args.value("output").value_or(""));
  design::require_feasible(design::run_design(d, registry, options, out));
  return kExitOk;
}

}  // namespace

Command design_command() { return {spec, run}; }

}  // namespace hdisim::cli
