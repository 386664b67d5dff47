// `hdisim modes CONFIG`: the slider's modes about its steady state, their damping and
// a stability verdict, and the air film's dynamic coefficients (docs/physics/modes.md).
#include "hdisim/cli/cli.hpp"
#include "hdisim/cli/command.hpp"
#include "hdisim/results/result_dir.hpp"
#include "hdisim/cli/run_options.hpp"
#include "hdisim/io/plot.hpp"
#include "hdisim/modes/modes_run.hpp"

namespace hdisim::cli {
namespace {

CommandSpec spec() {
  CommandSpec s{"modes", "Modes of the slider about its steady state: frequency, damping, shape, stability.",
                "Linearises the time-dependent Reynolds equation, the surface physics and the suspension about "
                "the steady flying attitude (or [attitude] with --at attitude) and finds the coupled modes in "
                "[modes] f_min_Hz..f_max_Hz. Writes OUTPUT/modes.json (each mode's frequency, damping ratio, "
                "growth rate and the share of every physics in it, shape, node line, name, and a stability "
                "verdict), OUTPUT/film_coefficients.csv (the air film's stiffness and damping against "
                "frequency), PNG plots, and prints a table."};
  add_run_options(s);
  s.options.push_back({"at", 0, "STATE", "steady (default) or attitude: the state to linearise about ([modes] at)"});
  return s;
}

int run(const ParsedArgs& args, std::ostream& out) {
  auto registry = make_registry(args);
  std::vector<std::string> extra;
  if (const auto at = args.value("at")) extra.push_back("modes.at=" + *at);
  RunConfig config = load_command_config(args, registry, "modes", extra);
  if (const auto at = args.value("at")) config.origins["modes.at"] = {"--at " + *at, 0, 0};
  ResultDir results(config, "modes");
  return results.run([&] {
    SliderCase c = make_case(config, registry, CaseUse::dynamic);
    const ModesRun r = run_modes(c, config);
    const auto dir = results.staging();
    modes_json(r, c).write(dir / "modes.json");
    write_film_coefficients(dir / "film_coefficients.csv", r.analysis);
    if (c.output.plots) io::plot_modes(dir / "film_coefficients.csv", dir / "modes.json", dir / "modes.png");
    out << modes_table(r, c) << "  wrote " << results.final_path("modes.json").string()
        << ", film_coefficients.csv" << (c.output.plots ? " and modes.png" : "") << "\n";
    return kExitOk;
  });
}

}  // namespace

Command modes_command() { return {spec, run}; }

}  // namespace hdisim::cli
