// `hdisim study STUDY.toml`: every case of a comparison study, checked, then run
// through Snakemake (locally or on Slurm), then tabulated and drawn (docs/studies.md).
#include <boost/dll/runtime_symbol_info.hpp>

#include "hdisim/cli/cli.hpp"
#include "hdisim/cli/command.hpp"
#include "hdisim/cli/run_options.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/plugin/suggest.hpp"
#include "hdisim/study/runner.hpp"
#include "hdisim/study/study.hpp"

namespace hdisim::cli {
namespace {

CommandSpec spec() {
  CommandSpec s{"study", "Run a comparison study: one case per combination of axis values.",
                "STUDY (TOML) names a base config, axes of values for some of its keys and the command each case "
                "runs (docs/studies.md). Every case's config is checked first, with hdisim check's messages at the "
                "study line that wrote the value; then Snakemake runs the cases that are not done yet, one job per "
                "case, on this machine (--cores) or as Slurm jobs (--slurm), and a failed case does not stop the "
                "others. Writes DIR/cases/ID/ (each case's own output and hdisim.log), DIR/results.csv (axis values, "
                "status and metrics per case), overlay figures DIR/*.png and DIR/cases.json (each case's command "
                "line). Run the same command again to resume an interrupted study or redo failed cases."};
  s.positionals.push_back({"STUDY", "study file (TOML)", true});
  add_set_option(s, "SECTION.KEY=VALUE", "override a config value in every case (after the study's [set])");
  s.options.push_back({"output", 'o', "DIR", "study folder (overrides [study] output_dir)"});
  add_plugin_path_option(s);
  s.options.push_back({"cores", 0, "N", "run on this machine with N cores (default: all of them)"});
  s.options.push_back({"slurm", 0, "", "submit each case as a Slurm job (Snakemake's --slurm; [slurm] resources)"});
  s.options.push_back({"jobs", 0, "N", "with --slurm: at most N case jobs queued at once (default: all cases)"});
  s.options.push_back({"profile", 0, "DIR", "a Snakemake profile with site settings (passed to snakemake)"});
  s.options.push_back({"dry-run", 'n', "", "check the cases and list them, run nothing"});
  return s;
}

bool has_command(const std::string& name) {
  for (const auto& c : commands())
    if (c.spec().name == name) return true;
  return false;
}

int run(const ParsedArgs& args, std::ostream& out) {
  if (args.flag("slurm") && args.value("cores")) throw UsageError("hdisim study: --cores is for local runs; with --slurm use --jobs");
  if (args.value("jobs") && !args.flag("slurm")) throw UsageError("hdisim study: --jobs goes with --slurm; locally use --cores");
  const std::string file = args.positional(0);
  const study::Study s = study::load_study(file, args.values("set"), args.value("output").value_or(""));
  if (!has_command(s.command)) {
    const auto& at = s.command_at;
    throw ConfigError(at.file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
                          ": error: [study] command: this hdisim has no `" + s.command + "` command",
                      at.file, at.line, at.column, "study.command");
  }
  PluginRegistry registry = make_registry(args);
  study::check_cases(s, registry);

  study::RunOptions options;
  options.hdisim = boost::dll::program_location().string();
  options.plugin_paths = args.values("plugin-path");
  options.cores = positive_option(args, "study", "cores");
  options.slurm = args.flag("slurm");
  options.jobs = positive_option(args, "study", "jobs");
  options.profile = args.value("profile").value_or("");

  if (args.flag("dry-run")) {
    study::dry_run(s, options, file, out);
    return kExitOk;
  }
  const study::Outcome r = study::run_study(s, options, out);
  if (r.interrupted) return kExitError;
  if (const std::string error = study::outcome_error(s, r); !error.empty()) throw std::runtime_error(error);
  return kExitOk;
}

}  // namespace

Command study_command() { return {spec, run}; }

}  // namespace hdisim::cli
