#include "hdisim/inspect/plugin_laws.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>
#include <stdexcept>

#include "hdisim/config/reference.hpp"
#include "hdisim/core/air.hpp"
#include "hdisim/io/field_csv.hpp"
#include "hdisim/io/plot.hpp"
#include "hdisim/signal/spectrum.hpp"
#include "hdisim/surface_grid.hpp"

namespace hdisim {

void print_slip_table(const SlipModel& slip, const std::string& model, const std::vector<double>& d,
                      std::ostream& out) {
  const double lambda = AirProperties{}.mean_free_path_m;
  std::vector<double> h(d.size()), qbar(d.size());
  for (std::size_t k = 0; k < d.size(); ++k) h[k] = 2.0 * d[k] * lambda / std::sqrt(M_PI);
  slip.flow_factor(d, h, qbar, {});
  // A law evaluated beyond its range (D subnormal, say) may overflow: refuse the
  // table rather than print inf or nan as if it were a value.
  for (std::size_t k = 0; k < d.size(); ++k)
    if (!std::isfinite(qbar[k]) || !std::isfinite(qbar[k] * d[k] / 6.0))
      throw std::invalid_argument("--D: slip model '" + model + "' gives a non-finite flow factor at D = " +
                                  value_text(d[k]) + " (Qbar = " + value_text(qbar[k]) +
                                  "); expected values of D where its law is finite, such as 1e-6 to 1e6");
  out << "D,Qp,Qbar\n";
  for (std::size_t k = 0; k < d.size(); ++k)
    out << value_text(d[k]) << "," << value_text(qbar[k] * d[k] / 6.0) << "," << value_text(qbar[k]) << "\n";
}

void print_adhesion_table(const AdhesionModel& adhesion, const std::vector<double>& h, std::ostream& out) {
  std::vector<double> p(h.size());
  adhesion.pressure(h, p, {});
  out << "h_m,p_Pa\n";
  for (std::size_t k = 0; k < h.size(); ++k) out << value_text(h[k]) << "," << value_text(p[k]) << "\n";
}

void print_friction_table(const FrictionLaw& law, const std::string& model, const std::vector<double>& p,
                          const std::vector<double>& vx, const std::vector<double>& vy, double h, std::ostream& out) {
  // Every pressure with every velocity, in one field-wise call as the solver makes it.
  std::vector<double> pc, sx, sy;
  for (double pk : p)
    for (std::size_t k = 0; k < vx.size(); ++k) {
      pc.push_back(pk);
      sx.push_back(vx[k]);
      sy.push_back(vy[k]);
    }
  const std::vector<double> spacing(pc.size(), h);
  std::vector<double> tx(pc.size()), ty(pc.size());
  law.traction({pc, sx, sy, spacing}, tx, ty);
  for (std::size_t k = 0; k < pc.size(); ++k)
    if (!std::isfinite(tx[k]) || !std::isfinite(ty[k]))
      throw std::invalid_argument("friction law '" + model + "' gives a non-finite traction at p = " +
                                  value_text(pc[k]) + " Pa, v = (" + value_text(sx[k]) + ", " + value_text(sy[k]) +
                                  ") m/s");
  out << "p_Pa,vx_m_s,vy_m_s,tx_Pa,ty_Pa\n";
  // + 0.0: no traction prints as 0, not as the -0 of a law's -mu p v / |v| at v = 0.
  for (std::size_t k = 0; k < pc.size(); ++k)
    out << value_text(pc[k]) << "," << value_text(sx[k]) << "," << value_text(sy[k]) << ","
        << value_text(tx[k] + 0.0) << "," << value_text(ty[k] + 0.0) << "\n";
}

io::Json contact_probe_json(const std::string& model, const std::string& surface_file, const ContactSurface& surface,
                            const ContactProbe& r, std::optional<double> load_N) {
  const Grid& g = surface.grid;
  io::Json j;
  j.set("model", model)
      .set("surface", surface_file)
      .set("control", load_N ? "load" : "approach")
      .set("force_N", r.force_N)
      .set("approach_m", r.approach_m)
      .set("contact_area_m2", r.report.real_area_m2)
      .set("max_pressure_Pa", r.report.max_pressure_Pa)
      .set("iterations", r.report.iterations)
      .set("residual", r.report.residual)
      .set("converged", r.report.converged)
      .set("evaluations", r.evaluations)
      .set("grid", std::vector<double>{double(g.nx()), double(g.ny())})
      .set("cell_m", std::vector<double>{g.x_m[1] - g.x_m[0], g.y_m[1] - g.y_m[0]});
  if (load_N) j.set("load_N", *load_N);
  return j;
}

io::Json inspect_contact_probe(ContactModel& contact, const std::string& model, const std::string& surface_file,
                               bool by_load, double target, const std::optional<std::string>& dir) {
  const ContactSurface surface = read_contact_surface(surface_file);
  const ContactProbe r = by_load ? contact_at_load(contact, surface, target) : contact_at_approach(contact, surface, target);
  if (!r.report.converged)  // contact_at_* throw first; kept so no unconverged result is ever printed
    throw std::runtime_error("the contact model did not converge");
  const io::Json j = contact_probe_json(model, surface_file, surface, r, by_load ? std::optional(target) : std::nullopt);
  if (dir) write_contact_probe(*dir, model, j, surface, r);
  return j;
}

void write_contact_probe(const std::filesystem::path& dir, const std::string& model, const io::Json& json,
                         const ContactSurface& surface, const ContactProbe& r) {
  std::filesystem::create_directories(dir);
  std::vector<double> gap(surface.gap_m.size());
  for (std::size_t k = 0; k < gap.size(); ++k) gap[k] = surface.gap_m[k] - r.approach_m + r.deformation_m[k];
  const auto csv = dir / "contact_fields.csv";
  io::write_field_csv(csv, surface.grid, {{"p_Pa", r.pressure_Pa}, {"gap_m", gap}, {"deformation_m", r.deformation_m}});
  io::Json file = json;
  file.set("fields", "contact_fields.csv");
  file.write(dir / "contact.json");
  io::plot_field(csv, "p_Pa", dir / "contact_pressure.png", "Contact pressure (" + model + ")", "p (MPa)", 1e-6);
}

std::size_t track_samples(double duration_s, double dt_s) {
  const double samples = std::floor(duration_s / dt_s) + 1;
  if (samples < 16 || samples > 1e8)
    throw std::invalid_argument("--duration / --dt gives " + std::to_string(long(samples)) +
                                " samples; between 16 and 1e8 are allowed");
  return std::size_t(samples);
}

DiskTrack sample_disk_track(DiskProfile& profile, const DiskMotion& motion, std::size_t n, double dt_s) {
  // One node at the slider centre (x = L/2 = 0, y = 0): it sees the track at s = U t.
  const std::vector<double> x{0.0}, y{0.0}, area{1.0};
  profile.bind(SurfaceGrid{1, 1, x, y, area}, motion);
  DiskTrack track;
  track.speed_m_s = nominal_speed_m_s(motion);
  track.t.resize(n);
  track.s.resize(n);
  track.z.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    track.t[k] = double(k) * dt_s;
    track.s[k] = track.speed_m_s * track.t[k];
    profile.height(track.t[k], std::span<double>(&track.z[k], 1));
  }
  return track;
}

void print_disk_track(const DiskTrack& track, const std::string& model, const DiskMotion& motion, double dt_s,
                      std::ostream& out) {
  const std::vector<double>& z = track.z;
  const std::size_t n = z.size();
  const double u = track.speed_m_s;
  double mean = 0;
  for (double v : z) mean += v / double(n);
  double var = 0;
  for (double v : z) var += (v - mean) * (v - mean) / double(n);
  const auto [lo, hi] = std::minmax_element(z.begin(), z.end());

  char line[512];
  std::snprintf(line, sizeof line,
                "disk profile '%s' under the slider centre: %.0f rpm at r %.2f mm (U = %.4g m/s), %zu samples of "
                "%.3g s over %.4g s (%.4g mm of track)\n"
                "  RMS %.4g nm, peak to valley %.4g nm, mean %.4g nm\n",
                model.c_str(), motion.rpm, motion.radius_m * 1e3, u, n, dt_s, track.t.back(), track.s.back() * 1e3,
                std::sqrt(var) * 1e9, (*hi - *lo) * 1e9, mean * 1e9);
  out << line;
  if (var > 0) {
    out << "  dominant components (f kHz, wavelength um, amplitude nm):";
    for (const auto& p : signal::dominant_peaks(z, dt_s)) {
      std::snprintf(line, sizeof line, " (%.4g, %.4g, %.3g)", p.f_Hz * 1e-3, u / p.f_Hz * 1e6, p.amplitude * 1e9);
      out << line;
    }
    out << "\n";
  }
}

void write_disk_track(const std::filesystem::path& dir, const DiskTrack& track, const std::string& model, double dt_s,
                      std::ostream& out) {
  io::write_table_csv(dir / "disk_track.csv", {{"t_s", track.t}, {"s_m", track.s}, {"z_m", track.z}});
  signal::write_spectra_csv(dir / "disk_track_spectra.csv", dt_s, {{"z_m", track.z}});
  const bool plotted = io::plot_track(dir / "disk_track.csv", dir / "disk_track_spectra.csv", dir / "disk_track.png",
                                      "Disk track: " + model, track.speed_m_s);
  out << "  wrote " << (dir / "disk_track.csv").string() << ", disk_track_spectra.csv"
      << (plotted ? ", disk_track.png" : "") << "\n";
}

}  // namespace hdisim
