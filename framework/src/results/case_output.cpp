#include "hdisim/results/case_output.hpp"

#include <cstdio>
#include <iostream>

#include "hdisim/assembly/model_range.hpp"
#include "hdisim/results/result_dir.hpp"
#include "hdisim/io/field_csv.hpp"
#include "hdisim/io/hdf5_file.hpp"
#include "hdisim/io/xdmf.hpp"
#include "hdisim/io/plot.hpp"

namespace hdisim {

std::vector<CaseField> case_fields(const SliderCase& c, const BearingSolution& s) {
  std::vector<double> gauge(s.pressure_Pa.size());
  for (std::size_t k = 0; k < gauge.size(); ++k) gauge[k] = s.pressure_Pa[k] - c.air.pressure_Pa;
  std::vector<CaseField> fields{{"p_Pa", s.pressure_Pa},
                                {"p_gauge_Pa", std::move(gauge)},
                                {"h_m", s.spacing_m},
                                {"depth_m", c.solver->depth_m()},
                                {"shear_x_Pa", s.shear_x_Pa},
                                {"shear_y_Pa", s.shear_y_Pa}};
  const SurfaceFields& f = c.surface->fields();
  if (c.contact) fields.push_back({"contact_Pa", f.contact_Pa});
  if (c.adhesion) fields.push_back({"adhesion_Pa", f.adhesion_Pa});
  if (c.friction && c.contact) {
    fields.push_back({"friction_x_Pa", f.friction_x_Pa});
    fields.push_back({"friction_y_Pa", f.friction_y_Pa});
  }
  return fields;
}

namespace {

// <stem>_fields.h5 and the <stem>_fields.xmf that shows it in ParaView.
void write_field_xdmf(const std::filesystem::path& dir, const std::string& stem, const Grid& g,
                      const std::vector<CaseField>& fields) {
  const std::string h5 = stem + "_fields.h5";
  io::Hdf5Writer w(dir / h5);
  w.write("x_m", g.x_m, "m");
  w.write("y_m", g.y_m, "m");
  io::write_grid_mesh(w, g);
  io::XdmfStep step;
  for (const auto& f : fields) {
    // The unit is the name's suffix after its last '_' ("p_gauge_Pa": Pa, "h_m": m).
    w.write(f.name, f.values, f.name.substr(f.name.rfind('_') + 1));
    step.fields.push_back(f.name);
  }
  w.commit();
  step.file = h5;
  step.flat = true;
  io::write_xdmf(dir / (stem + "_fields.xmf"), g, h5, {step}, false);
}

}  // namespace

void write_case_fields(const std::filesystem::path& dir, const std::string& stem, const SliderCase& c,
                       const BearingSolution& s) {
  const Grid& g = c.grid();
  const std::vector<CaseField> fields = case_fields(c, s);
  std::vector<io::Column> columns;
  for (const auto& f : fields) columns.push_back({f.name, f.values});
  const auto csv = dir / (stem + "_fields.csv");
  io::write_field_csv(csv, g, columns);
  write_field_xdmf(dir, stem, g, fields);
  if (!c.output.plots) return;
  io::plot_field(csv, "p_gauge_Pa", dir / (stem + "_pressure.png"),
                 "Air-bearing pressure above ambient (" + c.slip.name + " slip)", "p - p_a (kPa)", 1e-3);
  io::plot_field(csv, "h_m", dir / (stem + "_spacing.png"), "Local spacing h", "h (nm, log scale)", 1e9, true);
  if (c.contact)
    io::plot_field(csv, "contact_Pa", dir / (stem + "_contact.png"), "Contact pressure (" + c.contact.name + ")",
                   "p_contact (MPa)", 1e-6, false, /*zoom_nonzero=*/true);
}

void add_surface_results(io::Json& j, const SliderCase& c, const SurfaceLoads& s) {
  if (c.contact) {
    j.set("contact_model", c.contact.name)
        .set("contact_load_N", s.contact.fz_N)
        .set("contact_area_m2", s.contact_area_m2)
        .set("max_contact_pressure_Pa", s.max_contact_pressure_Pa)
        .set("contact_solver", io::Json()
                                   .set("converged", s.contact_report.converged)
                                   .set("iterations", s.contact_report.iterations)
                                   .set("residual", s.contact_report.residual));
  }
  if (c.adhesion)
    j.set("adhesion_model", c.adhesion.name)
        .set("adhesion_load_N", s.adhesion.fz_N)
        .set("adhesion_area_m2", s.adhesion_area_m2);
  if (c.friction && c.contact)
    j.set("friction_law", c.friction.name)
        .set("friction_N", std::vector<double>{s.friction.fx_N, s.friction.fy_N})
        .set("friction_yaw_moment_N_m", s.friction.mz_N_m);
}

std::string surface_summary(const SliderCase& c, const SurfaceLoads& s) {
  constexpr double g = 9.80665e-3;  // N per gram-force
  char line[512];
  std::string out;
  if (c.contact) {
    std::snprintf(line, sizeof line,
                  "  contact (%s): %.4g N (%.3g g), area %.4g um^2, peak pressure %.4g MPa%s\n", c.contact.name.c_str(),
                  s.contact.fz_N, s.contact.fz_N / g, s.contact_area_m2 * 1e12, s.max_contact_pressure_Pa * 1e-6,
                  s.contact_report.converged ? "" : " (contact solver NOT converged)");
    out += line;
  }
  if (c.adhesion) {
    std::snprintf(line, sizeof line, "  adhesion (%s): %.4g N (%.3g g) over %.4g um^2\n", c.adhesion.name.c_str(),
                  s.adhesion.fz_N, s.adhesion.fz_N / g, s.adhesion_area_m2 * 1e12);
    out += line;
  }
  if (c.friction && c.contact) {
    std::snprintf(line, sizeof line, "  friction (%s): Fx %.4g N, Fy %.4g N\n", c.friction.name.c_str(),
                  s.friction.fx_N, s.friction.fy_N);
    out += line;
  }
  return out;
}

std::vector<std::string> range_warnings(const SliderCase& c, const BearingSolution& s, const SurfaceLoads& sl,
                                        const std::string& command) {
  const std::vector<RangeNote> notes = range_notes(c, &s, sl);
  // The warnings first, also when the state is refused: a pressure far past the
  // hardness explains a refusal for the approach.
  std::vector<std::string> lines;
  for (const RangeNote& n : notes)
    if (!n.range.invalid) {
      lines.push_back(n.line());
      std::cerr << "warning: " << lines.back() << "\n";
    }
  const auto where = [&](double x, double y) {
    return io::Json().set("x_m", x).set("y_m", y).set("fh_min_m", s.fh_min_m).set("warnings", lines);
  };
  if (const InvalidState bad = invalid_solved_state(c, s, notes, command); !bad.message.empty())
    throw RunFailure("physically_invalid", bad.message, where(bad.x_m, bad.y_m));
  return lines;
}

}  // namespace hdisim
