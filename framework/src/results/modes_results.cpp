// `hdisim modes CONFIG`'s body: the modes about the steady state into the result folder.
#include "hdisim/io/plot.hpp"
#include "hdisim/modes/modes_run.hpp"
#include "hdisim/results/case_results.hpp"

namespace hdisim {

int modes_results(const RunConfig& config, const PluginRegistry& registry, ResultDir& results, std::ostream& out) {
  SliderCase c = make_case(config, registry, CaseUse::dynamic);
  const ModesRun r = run_modes(c, config);
  const auto dir = results.staging();
  modes_json(r, c).write(dir / "modes.json");
  write_film_coefficients(dir / "film_coefficients.csv", r.analysis);
  if (c.output.plots) io::plot_modes(dir / "film_coefficients.csv", dir / "modes.json", dir / "modes.png");
  out << modes_table(r, c) << "  wrote " << results.final_path("modes.json").string() << ", film_coefficients.csv"
      << (c.output.plots ? " and modes.png" : "") << "\n";
  return 0;
}

}  // namespace hdisim
