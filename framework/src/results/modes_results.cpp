// `hdisim modes CONFIG`'s body: the modes about the steady state into the result folder.
#include <algorithm>
#include <cstdio>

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
  const auto work = write_mode_work(dir / "mode_work.csv", r.analysis, c);
  const bool have_work = std::any_of(work.begin(), work.end(), [](const std::string& w) { return !w.empty(); });
  std::vector<io::FieldMap> maps;
  if (c.output.plots) {
    io::plot_modes(dir / "film_coefficients.csv", dir / "modes.json", dir / "modes.png");
    // Where the film pumps energy into each air-bearing mode: the in-plane modes,
    // which the film barely works on, get no map.
    for (std::size_t k = 0; k < work.size(); ++k) {
      const Mode& m = r.analysis.modes[k];
      if (work[k].empty() || m.participation[3] + m.participation[4] + m.participation[5] > 0.5) continue;
      char title[256];
      std::snprintf(title, sizeof title, "%s, %.4g kHz, zeta %.3g: the film's work", m.name.c_str(),
                    m.frequency_Hz * 1e-3, m.damping_ratio);
      const std::string stem = work[k].substr(0, work[k].size() - std::string("_growth_1_s_m2").size());
      maps.push_back({work[k], dir / ("mode_" + stem + "_work.png"), title});
    }
    if (!io::plot_fields(dir / "mode_work.csv", maps, "growth rate per area, 1/(s mm^2) (> 0 pumps energy in)", 1e-6,
                         true, true, true))
      maps.clear();
  }
  out << modes_table(r, c) << "  wrote " << results.final_path("modes.json").string() << ", film_coefficients.csv"
      << (have_work ? ", mode_work.csv" : "") << (c.output.plots ? " and modes.png" : "");
  if (!maps.empty())
    out << " and " << maps.size() << " film work map" << (maps.size() > 1 ? "s" : "") << " (mode_*_work.png)";
  out << "\n";
  return 0;
}

}  // namespace hdisim
