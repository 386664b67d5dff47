// `hdisim steady CONFIG`'s body: the flying attitude at which the air bearing balances
// the suspension's static load, from the initial attitude of [attitude].
#include <cmath>
#include <cstdio>
#include <iostream>

#include "hdisim/assembly/model_range.hpp"
#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/results/case_output.hpp"
#include "hdisim/assembly/equilibrium_hint.hpp"
#include "hdisim/results/case_results.hpp"
#include "hdisim/results/case_solutions.hpp"
#include "hdisim/results/result_dir.hpp"
#include "hdisim/io/field_csv.hpp"
#include "hdisim/io/json.hpp"
#include "hdisim/io/plot.hpp"
#include "hdisim/steady/steady_solver.hpp"

namespace hdisim {
namespace {

io::Json matrix(const std::array<std::array<double, 3>, 3>& m) {
  return io::Json::array({std::vector<double>(m[0].begin(), m[0].end()), std::vector<double>(m[1].begin(), m[1].end()),
                          std::vector<double>(m[2].begin(), m[2].end())});
}

void write_history(const std::filesystem::path& file, const SteadyResult& r) {
  std::vector<double> it, fh, pitch, roll, ef, ep, er, newton, step;
  for (std::size_t k = 0; k < r.history.size(); ++k) {
    const auto& h = r.history[k];
    it.push_back(double(k));
    fh.push_back(h.attitude.fh_m);
    pitch.push_back(h.attitude.pitch_rad);
    roll.push_back(h.attitude.roll_rad);
    ef.push_back(h.force_error);
    ep.push_back(h.pitch_error);
    er.push_back(h.roll_error);
    newton.push_back(h.reynolds_iterations);
    step.push_back(h.step_fraction);
  }
  io::write_table_csv(file, {{"iteration_1", it}, {"fh_m", fh}, {"pitch_rad", pitch}, {"roll_rad", roll},
                             {"force_error_1", ef}, {"pitch_moment_error_1", ep}, {"roll_moment_error_1", er},
                             {"reynolds_iterations_1", newton}, {"step_fraction_1", step}});
}

// The failure of an unconverged solve: its cause, the hint for "no equilibrium", and
// the models' ranges at the last attitude.
RunFailure failure_of(const SteadyResult& r, const SliderCase& c, const RunConfig& config,
                      const PluginRegistry& registry) {
  const BearingSolution& s = r.bearing;
  const SurfaceLoads& sl = r.loads.surface;
  const auto& last = r.history.back();
  std::string failure = r.failure;
  if (failure.rfind("no equilibrium", 0) == 0)
    failure += equilibrium_hint(config, registry, last.attitude,
                                {last.force_error, last.pitch_error, last.roll_error},
                                SteadyOptions::from(config.section("steady")));
  // The models' ranges at the last attitude explain a stall too (a grid too coarse
  // for the contact patch).
  std::vector<std::string> warnings;
  for (const RangeNote& n : range_notes(c, &s, sl)) {
    warnings.push_back(n.line());
    std::cerr << "warning: " << warnings.back() << "\n";
  }
  return RunFailure("steady_not_converged", "steady attitude " + failure + "; see steady_history.csv",
                   io::Json()
                       .set("failure", failure)
                       .set("warnings", warnings)
                       .set("iterations", r.iterations)
                       .set("reynolds_iterations", r.reynolds_iterations)
                       .set("last_attitude", io::Json()
                                                 .set("fh_m", last.attitude.fh_m)
                                                 .set("pitch_rad", last.attitude.pitch_rad)
                                                 .set("roll_rad", last.attitude.roll_rad))
                       .set("last_scaled_errors", io::Json()
                                                      .set("force", last.force_error)
                                                      .set("pitch_moment", last.pitch_error)
                                                      .set("roll_moment", last.roll_error))
                       .set("history", "steady_history.csv"));
}

io::Json result_json(const SteadyResult& r, const SliderCase& c, double fh_transducer,
                     const std::vector<std::string>& warnings) {
  const BearingSolution& s = r.bearing;
  const SurfaceLoads& sl = r.loads.surface;
  io::Json j;
  j.set("converged", r.converged);
  j.set("fh_tec_m", r.attitude.fh_m)
      .set("fh_min_m", s.fh_min_m)
      .set("fh_min_location_m", std::vector<double>{s.fh_min_location_m[0], s.fh_min_location_m[1]});
  if (std::isfinite(fh_transducer))
    j.set("fh_transducer_m", fh_transducer).set("transducer_m", c.slider.transducer_m);
  j.set("pitch_rad", r.attitude.pitch_rad)
      .set("roll_rad", r.attitude.roll_rad)
      .set("air_load_N", s.loads.load_N)
      .set("preload_N", r.load.preload_N)
      .set("center_of_pressure_m", std::vector<double>{s.loads.center_of_pressure_m[0], s.loads.center_of_pressure_m[1]})
      .set("shear_force_N", std::vector<double>{s.loads.shear_fx_N, s.loads.shear_fy_N})
      .set("shear_yaw_moment_N_m", s.loads.shear_mz_N_m);
  add_surface_results(j, c, sl);
  j.set("air_bearing_stiffness", io::Json()
                                     .set("rows", "F_z (N), M_pitch (N m), M_roll (N m) about the load point")
                                     .set("columns", "fh (m), pitch (rad), roll (rad)")
                                     .set("K", matrix(r.stiffness)));
  if (c.surface->any()) j.set("surface_stiffness", matrix(r.surface_stiffness));
  j.set("iterations", r.iterations)
      .set("reynolds_iterations", r.reynolds_iterations)
      .set("wall_s", r.wall_s)
      .set("slip_model", c.slip.name)
      .set("grid", std::vector<double>{double(c.grid().nx()), double(c.grid().ny())})
      .set("fields", "steady_fields.csv")
      .set("warnings", warnings);
  return j;
}

void print_steady(const SteadyResult& r, const SliderCase& c, double fh_transducer, const ResultDir& results,
                  std::ostream& out) {
  const BearingSolution& s = r.bearing;
  const SurfaceLoads& sl = r.loads.surface;
  char line[2048];
  std::snprintf(line, sizeof line,
                "steady flying attitude (%s slip, %zux%zu grid, %.0f rpm, r %.2f mm, skew %.3f deg):\n"
                "  %s after %d attitude iterations (%d Newton iterations), %.2f s\n"
                "  flying height at trailing-edge centre %.3f nm, minimum %.3f nm at x %.4f mm y %.4f mm\n",
                c.slip.name.c_str(), c.grid().nx(), c.grid().ny(), c.disk.rpm, c.disk.radius_m * 1e3,
                c.disk.skew_rad * 180 / M_PI, r.converged ? "converged" : "NOT CONVERGED", r.iterations,
                r.reynolds_iterations, r.wall_s, r.attitude.fh_m * 1e9, s.fh_min_m * 1e9, s.fh_min_location_m[0] * 1e3,
                s.fh_min_location_m[1] * 1e3);
  out << line;
  if (std::isfinite(fh_transducer)) {
    std::snprintf(line, sizeof line, "  transducer spacing %.3f nm at x %.4f mm y %.4f mm\n", fh_transducer * 1e9,
                  c.slider.transducer_m[0] * 1e3, c.slider.transducer_m[1] * 1e3);
    out << line;
  }
  std::snprintf(line, sizeof line,
                "  pitch %.3f urad, roll %.3f urad\n"
                "  air load %.5g N (%.4g g) against preload %.5g N\n",
                r.attitude.pitch_rad * 1e6, r.attitude.roll_rad * 1e6, s.loads.load_N, s.loads.load_N / 9.80665e-3,
                r.load.preload_N);
  out << line << surface_summary(c, sl);
  std::snprintf(line, sizeof line, "  air-bearing stiffness: vertical %.4g N/m, pitch %.4g N m/rad, roll %.4g N m/rad\n",
                r.stiffness[0][0], r.stiffness[1][1], r.stiffness[2][2]);
  out << line << "  wrote " << results.final_path("steady.json").string() << " and fields, history"
      << (c.output.plots ? " and PNG plots" : "") << "\n";
}

}  // namespace

SteadyResult solve_case_steady(SliderCase& c, const RunConfig& config) {
  return solve_steady(steady_problem(c), c.attitude, SteadyOptions::from(config.section("steady")));
}

io::Json steady_result_json(const SteadyResult& r, const SliderCase& c, const RunConfig& config,
                            const PluginRegistry& registry) {
  if (!r.converged) throw failure_of(r, c, config, registry);
  const std::vector<std::string> warnings = range_warnings(c, r.bearing, r.loads.surface, "steady");
  return result_json(r, c, transducer_spacing_m(c, r.attitude), warnings);
}

int steady_results(const RunConfig& config, const PluginRegistry& registry, ResultDir& results, std::ostream& out) {
  SliderCase c = make_case(config, registry);
  const SteadyResult r = solve_case_steady(c, config);
  const std::filesystem::path dir = results.staging();
  // The history explains a failure as well as a result.
  results.keep_on_failure("steady_history.csv");
  results.keep_on_failure("steady_history.png");
  write_history(dir / "steady_history.csv", r);
  if (c.output.plots)
    io::plot_lines(dir / "steady_history.csv", "iteration_1", {"fh_m", "pitch_rad", "roll_rad", "force_error_1"},
                   dir / "steady_history.png", "Steady attitude iterations");
  steady_result_json(r, c, config, registry).write(dir / "steady.json");
  write_case_fields(dir, "steady", c, r.bearing);

  print_steady(r, c, transducer_spacing_m(c, r.attitude), results, out);
  return 0;
}

}  // namespace hdisim
