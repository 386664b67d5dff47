// `hdisim pressure CONFIG`'s body: the air bearing at the fixed attitude of [attitude].
#include <cmath>
#include <cstdio>

#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/results/case_output.hpp"
#include "hdisim/results/case_results.hpp"
#include "hdisim/results/case_solutions.hpp"
#include "hdisim/results/result_dir.hpp"
#include "hdisim/io/json.hpp"

namespace hdisim {

PressureSolve solve_pressure(SliderCase& c) {
  PressureSolve out{c.solver->solve(c.attitude), SurfaceLoads{}, io::Json()};
  const BearingSolution& s = out.bearing;
  SurfaceLoads& sl = out.surface;
  c.surface->evaluate(s.spacing_m, InPlaneMotion{}, sl);
  const std::vector<std::string> warnings = range_warnings(c, s, sl, "pressure");
  const double fh_transducer = transducer_spacing_m(c, c.attitude);

  io::Json& j = out.json;
  j.set("load_N", s.loads.load_N)
      .set("center_of_pressure_m", std::vector<double>{s.loads.center_of_pressure_m[0], s.loads.center_of_pressure_m[1]})
      .set("fh_min_m", s.fh_min_m)
      .set("fh_min_location_m", std::vector<double>{s.fh_min_location_m[0], s.fh_min_location_m[1]})
      .set("shear_force_N", std::vector<double>{s.loads.shear_fx_N, s.loads.shear_fy_N})
      .set("shear_yaw_moment_N_m", s.loads.shear_mz_N_m);
  if (std::isfinite(fh_transducer)) j.set("fh_transducer_m", fh_transducer);
  add_surface_results(j, c, sl);
  j.set("iterations", s.iterations)
      .set("residual", s.residual)
      .set("converged", s.converged)
      .set("wall_s", s.wall_s)
      .set("attitude", io::Json().set("fh_m", c.attitude.fh_m).set("pitch_rad", c.attitude.pitch_rad)
                           .set("roll_rad", c.attitude.roll_rad))
      .set("slip_model", c.slip.name)
      .set("grid", std::vector<double>{double(c.solver->grid().nx()), double(c.solver->grid().ny())})
      .set("fields", "pressure_fields.csv")
      .set("warnings", warnings);
  return out;
}

int pressure_results(const RunConfig& config, const PluginRegistry& registry, ResultDir& results,
                    std::ostream& out) {
  SliderCase c = make_case(config, registry);
  const PressureSolve solved = solve_pressure(c);
  const BearingSolution& s = solved.bearing;
  const SurfaceLoads& sl = solved.surface;
  const std::filesystem::path dir = results.staging();
  solved.json.write(dir / "pressure.json");
  write_case_fields(dir, "pressure", c, s);

  char line[1024];
  std::snprintf(line, sizeof line,
                "pressure: fh %.3f nm, pitch %.2f urad, roll %.2f urad (%s slip, %zux%zu grid)\n"
                "  air load %.5g N (%.4g g), centre of pressure x %.4f mm y %.4f mm\n"
                "  minimum spacing %.3f nm at x %.4f mm y %.4f mm\n"
                "  %d Newton iterations, residual %.2e, %.3f s\n",
                c.attitude.fh_m * 1e9, c.attitude.pitch_rad * 1e6, c.attitude.roll_rad * 1e6, c.slip.name.c_str(),
                c.solver->grid().nx(), c.solver->grid().ny(), s.loads.load_N, s.loads.load_N / 9.80665e-3,
                s.loads.center_of_pressure_m[0] * 1e3, s.loads.center_of_pressure_m[1] * 1e3, s.fh_min_m * 1e9,
                s.fh_min_location_m[0] * 1e3, s.fh_min_location_m[1] * 1e3, s.iterations, s.residual, s.wall_s);
  out << line << surface_summary(c, sl) << "  wrote " << results.final_path("pressure.json").string()
      << ", pressure_fields.csv" << (c.output.plots ? ", PNG maps" : "") << "\n";
  return 0;
}

}  // namespace hdisim
