// One design evaluation: the config at x, then the solves its outputs need (steady,
// pressure, modes, release), as `hdisim steady`, `pressure`, `modes` and `run` do them. Any failure
// (no equilibrium, a solver's, a state past a model's validity, a missing mode) is
// the evaluation's cause, never an exception.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>

#include "abs_file.hpp"
#include "hdisim/assembly/model_range.hpp"
#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/design/design.hpp"
#include "hdisim/dynamics/dynamic_run.hpp"
#include "hdisim/modes/modes_run.hpp"
#include "hdisim/results/run_statistics.hpp"
#include "hdisim/steady/snap_in_margin.hpp"
#include "hdisim/plugin/suggest.hpp"

namespace hdisim::design {

namespace {

// "first pitch" -> first_pitch, "down-track (x)" -> down_track, "second off-track (y)" -> second_off_track.
std::string mode_id(std::string name) {
  for (const char* axis : {" (x)", " (y)"})
    if (const auto p = name.find(axis); p != std::string::npos) name.erase(p, 4);
  for (char& c : name)
    if (c == ' ' || c == '-') c = '_';
  return name;
}

// A state the commands would refuse (results/case_output.hpp, range_warnings) is a
// failed evaluation, with the same words.
void check_validity(const SliderCase& c, const BearingSolution& s, const SurfaceLoads& sl, const std::string& command) {
  if (const InvalidState bad = invalid_solved_state(c, s, range_notes(c, &s, sl), command); !bad.message.empty())
    throw std::runtime_error(bad.message);
}

}  // namespace

void score(const Design& d, Evaluation& e) {
  const std::vector<std::string> names = d.outputs();
  auto value = [&](const Output& o) {
    return e.outputs[std::size_t(std::find(names.begin(), names.end(), o.path) - names.begin())];
  };
  e.objective = e.violation = 0;
  e.violations.assign(d.constraints.size(), 0.0);
  if (!e.ok) return;
  for (const auto& o : d.objectives) e.objective += o.term(value(o.output));
  for (std::size_t j = 0; j < d.constraints.size(); ++j) {
    e.violations[j] = d.constraints[j].violation(value(d.constraints[j].output));
    e.violation += e.violations[j];
  }
}

Evaluation evaluate(const Design& d, PluginRegistry& registry, const std::vector<double>& x,
                    const std::filesystem::path& scratch, int cores) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<std::string> names = d.outputs();
  Evaluation e;
  e.x = x;
  e.outputs.assign(names.size(), std::numeric_limits<double>::quiet_NaN());
  try {
    std::vector<std::string> extra;
    if (cores > 0) extra.push_back("solver.threads=" + std::to_string(cores));
    // run_modes would also find the snap-in margin, which no modes output reads (it is
    // steady.snap_in_margin_m): 9 to 20 Reynolds solves saved per evaluation.
    if (d.needs("modes")) extra.push_back("modes.snap_in_margin=false");
    const RunConfig config = config_at(d, registry, x, scratch, extra);
    std::map<std::string, double> v;
    std::optional<Attitude> steady_attitude;
    if (d.needs("steady")) {
      SliderCase c = make_case(config, registry);
      const SteadyOptions so = SteadyOptions::from(config.section("steady"));
      SteadyResult r = solve_steady(steady_problem(c), c.attitude, so);
      // A search meets designs whose steady iteration stalls from [attitude] in contact
      // and converges from another start: retry from half and twice its spacing.
      for (double factor : {0.5, 2.0}) {
        if (r.converged || !d.retry_steady) break;
        Attitude a = c.attitude;
        a.fh_m *= factor;
        SteadyResult again = solve_steady(steady_problem(c), a, so);
        if (again.converged) r = std::move(again);
      }
      if (!r.converged)
        throw std::runtime_error("steady: " + r.failure + (d.retry_steady ? " (also from half and twice [attitude] fh_m)" : ""));
      const BearingSolution& s = r.bearing;
      const SurfaceLoads& sl = r.loads.surface;
      check_validity(c, s, sl, "steady");
      steady_attitude = r.attitude;
      v["steady.fh_min_m"] = s.fh_min_m;
      v["steady.fh_tec_m"] = r.attitude.fh_m;
      v["steady.fh_transducer_m"] = transducer_spacing_m(c, r.attitude);
      v["steady.pitch_rad"] = r.attitude.pitch_rad;
      v["steady.roll_rad"] = r.attitude.roll_rad;
      v["steady.air_load_N"] = s.loads.load_N;
      v["steady.contact_load_N"] = sl.contact.fz_N;
      v["steady.adhesion_load_N"] = sl.adhesion.fz_N;
      v["steady.contact_area_m2"] = sl.contact_area_m2;
      v["steady.max_contact_pressure_Pa"] = sl.max_contact_pressure_Pa;
      v["steady.center_of_pressure_x_m"] = s.loads.center_of_pressure_m[0];
      if (std::find(names.begin(), names.end(), "steady.snap_in_margin_m") != names.end())
        v["steady.snap_in_margin_m"] = snap_in_margin(steady_problem(c), r, so).margin_m;
    }
    if (d.needs("pressure")) {
      SliderCase c = make_case(config, registry);
      const BearingSolution s = c.solver->solve(c.attitude);
      if (!s.converged) throw std::runtime_error("pressure: the Reynolds solve did not converge (residual " + toml_number(s.residual) + ")");
      v["pressure.load_N"] = s.loads.load_N;
      v["pressure.fh_min_m"] = s.fh_min_m;
      v["pressure.fh_transducer_m"] = transducer_spacing_m(c, c.attitude);
      v["pressure.center_of_pressure_x_m"] = s.loads.center_of_pressure_m[0];
      v["pressure.center_of_pressure_y_m"] = s.loads.center_of_pressure_m[1];
    }
    if (d.needs("modes")) {
      SliderCase c = make_case(config, registry, CaseUse::dynamic);
      if (steady_attitude && ModesOptions::from(config.section("modes")).at == "steady") c.attitude = *steady_attitude;
      ModesRun m;
      try {
        m = run_modes(c, config);
      } catch (const std::exception& ex) {
        throw std::runtime_error(std::string("modes: ") + ex.what());
      }
      double zeta = std::numeric_limits<double>::infinity();
      for (const Mode& md : m.analysis.modes) {
        const std::string id = "modes." + mode_id(md.name) + ".";
        v[id + "frequency_Hz"] = md.frequency_Hz;
        v[id + "damping_ratio"] = md.damping_ratio;
        v[id + "growth_rate_1_s"] = md.growth_rate_1_s;
        zeta = std::min(zeta, md.damping_ratio);
      }
      if (!m.analysis.modes.empty()) v["modes.min_damping_ratio"] = zeta;
    }
    if (d.needs("release")) {
      // `hdisim run` of the config ([dynamics]: its start, offsets, t_end_s), its
      // history's statistics as summary.json has them: the same numbers as `hdisim run
      // best_config.toml` (its steady start from [attitude] too, not from the steady
      // output's state). A run that fails is a failed evaluation; one that snaps into
      // contact is a result, for the constraints to judge.
      const std::filesystem::path dir = scratch / "release";
      std::filesystem::remove_all(dir);
      std::filesystem::create_directories(dir);
      DynamicRun run = make_run(config, registry, dir);
      const DynamicRunResult r = run_dynamics(run.c, run.setup);
      if (!r.failure.empty()) throw std::runtime_error("release: " + r.failure);
      const HistoryTable h = read_history(dir / "history.csv");
      if (h.rows() < 8)
        throw std::runtime_error("release: " + std::to_string(h.rows()) +
                                 " history rows, too few for statistics (8 needed): lengthen [dynamics] t_end_s");
      const io::Json signals =
          history_statistics(h, run.setup.dynamics.dt_s * run.setup.dynamics.output_every, dir / "spectra.csv");
      for (const auto& [signal, stats] : signals.value().items())
        for (const auto& stat : signal_statistic_names()) v["release." + signal + "." + stat] = stats[stat].get<double>();
    }
    for (std::size_t k = 0; k < names.size(); ++k) {
      const auto it = v.find(names[k]);
      if (it == v.end() || !std::isfinite(it->second)) {
        std::vector<std::string> modes;
        for (const auto& [key, value] : v)
          if (key.rfind("modes.", 0) == 0 && key.size() > 13 && key.compare(key.size() - 13, 13, ".frequency_Hz") == 0)
            modes.push_back(key.substr(6, key.size() - 19));
        throw std::runtime_error("no value for " + names[k] +
                                 (names[k].rfind("modes.", 0) == 0 ? " (the modes found: " + join(modes) + ")"
                                  : names[k].find("transducer") != std::string::npos ? " (the config names no [slider] transducer_m)"
                                                                                      : ""));
      }
      e.outputs[k] = it->second;
    }
    e.ok = true;
  } catch (const std::exception& ex) {
    e.ok = false;
    e.cause = ex.what();
    e.outputs.assign(names.size(), std::numeric_limits<double>::quiet_NaN());
  }
  score(d, e);
  e.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return e;
}

}  // namespace hdisim::design
