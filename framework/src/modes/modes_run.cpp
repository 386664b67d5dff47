#include "hdisim/modes/modes_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "hdisim/io/field_csv.hpp"

namespace hdisim {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

io::Json matrix(const Matrix6d& A) {
  std::vector<io::Json> rows;
  for (int r = 0; r < 6; ++r) {
    std::vector<double> v(6);
    for (int c = 0; c < 6; ++c) v[std::size_t(c)] = A(r, c);
    rows.push_back(io::Json(v));
  }
  return io::Json::array(rows);
}

// "down-track (x)" -> "down-track_x": a CSV column and file name.
std::string slug(const std::string& name) {
  std::string out;
  for (char ch : name) {
    if (ch == '(' || ch == ')') continue;
    out += ch == ' ' ? '_' : ch;
  }
  return out;
}

}  // namespace

std::vector<std::vector<ModeShare>> film_work_by_region(const ModalAnalysis& a, const SliderCase& c) {
  const Grid& g = c.grid();
  const std::size_t nodes = g.nx() * g.ny();
  std::vector<std::vector<ModeShare>> out(a.modes.size());
  if (!c.geometry) return out;
  // Each node's region, looked up once for all modes (index into `names`).
  std::vector<std::string> names;
  std::vector<std::size_t> region(nodes);
  for (std::size_t j = 0; j < g.ny(); ++j)
    for (std::size_t i = 0; i < g.nx(); ++i) {
      const std::string name = c.geometry->region_at(g.x_m[i], g.y_m[j]);
      if (name.empty()) return out;
      const auto it = std::find(names.begin(), names.end(), name);
      region[j * g.nx() + i] = std::size_t(it - names.begin());
      if (it == names.end()) names.push_back(name);
    }
  for (std::size_t k = 0; k < a.modes.size(); ++k) {
    const std::vector<double>& work = a.modes[k].film_pressure_work_1_s;
    if (work.size() != nodes) continue;
    std::vector<double> sum(names.size(), 0.0);
    std::vector<bool> seen(names.size(), false);
    for (std::size_t n = 0; n < nodes; ++n)
      if (work[n] != 0) {
        sum[region[n]] += work[n];
        seen[region[n]] = true;
      }
    for (std::size_t q = 0; q < names.size(); ++q)
      if (seen[q]) out[k].push_back({names[q], sum[q]});
    std::stable_sort(out[k].begin(), out[k].end(), [](const ModeShare& x, const ModeShare& y) {
      return std::abs(x.growth_rate_1_s) > std::abs(y.growth_rate_1_s);
    });
  }
  return out;
}

std::vector<std::string> write_mode_work(const std::filesystem::path& file, const ModalAnalysis& a, const SliderCase& c) {
  const Grid& g = c.grid();
  std::vector<std::string> names(a.modes.size());
  std::vector<std::vector<double>> values(a.modes.size());
  std::vector<io::Column> cols;
  for (std::size_t k = 0; k < a.modes.size(); ++k) {
    const Mode& m = a.modes[k];
    if (m.film_pressure_work_1_s.size() != g.nx() * g.ny()) continue;
    values[k].resize(m.film_pressure_work_1_s.size());
    for (std::size_t n = 0; n < values[k].size(); ++n) values[k][n] = m.film_pressure_work_1_s[n] / g.area_m2[n];
    names[k] = slug(m.name) + "_growth_1_s_m2";
    cols.push_back({names[k], values[k]});
  }
  if (!cols.empty()) io::write_field_csv(file, g, cols);
  return names;
}

ModesRun run_modes(SliderCase& c, const RunConfig& config) {
  ModesRun r;
  r.options = ModesOptions::from(config.section("modes"));
  const DynamicsOptions dyn = DynamicsOptions::from(config.section("dynamics"));
  // The modes are those of the steady state over a flat disk: a disk profile moves
  // the state away from any equilibrium.
  c.disk_profile = {};
  Attitude a = c.attitude;
  std::vector<double> guess;
  auto t0 = std::chrono::steady_clock::now();
  if (r.options.at == "steady") {
    r.steady = solve_steady(steady_problem(c), c.attitude, SteadyOptions::from(config.section("steady")));
    if (!r.steady.converged) throw std::runtime_error("the steady flying attitude to linearise about: " + r.steady.failure);
    a = r.steady.attitude;
    guess = r.steady.bearing.pressure_Pa;
    r.from_steady = true;
  }
  r.steady_s = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  FilmResponseOptions fo;
  fo.f_min_Hz = r.options.f_min_Hz;
  fo.f_max_Hz = r.options.f_max_Hz;
  fo.tolerance = r.options.tolerance;
  LinearSliderModel m = linearise(c, dyn, a, guess, fo);
  r.linearise_s = seconds_since(t0);
  r.analysis = analyse_modes(m, r.options, c.slider);
  r.terms = m.terms;
  r.film_by_region = film_work_by_region(r.analysis, c);
  // Last: its solves move the bearing solver's warm state, which the film model had used.
  if (r.from_steady && r.options.snap_in_margin) {
    t0 = std::chrono::steady_clock::now();
    r.snap_in = snap_in_margin(steady_problem(c), r.steady, SteadyOptions::from(config.section("steady")));
    r.snap_in_s = seconds_since(t0);
  }
  return r;
}

io::Json modes_json(const ModesRun& r, const SliderCase& c) {
  const ModalAnalysis& a = r.analysis;
  io::Json j;
  j.set("state", r.from_steady ? "steady" : "attitude")
      .set("fh_tec_m", a.attitude.fh_m)
      .set("pitch_rad", a.attitude.pitch_rad)
      .set("roll_rad", a.attitude.roll_rad)
      .set("fh_min_m", a.fh_min_m)
      .set("stable", a.stable)
      .set("verdict", a.verdict)
      .set("band_Hz", std::vector<double>{r.options.f_min_Hz, r.options.f_max_Hz});
  if (r.snap_in)
    j.set("snap_in_margin_m", r.snap_in->margin_m)
        .set("snap_in_found", r.snap_in->found)
        .set("snap_in_film_failed", r.snap_in->film_failed)
        .set("snap_in_note", "heave below the state, at its pitch and roll with the film at rest, to the static "
                             "unstable equilibrium; without snap_in_found a lower bound (the search's end)");
  std::vector<io::Json> modes;
  for (std::size_t k = 0; k < a.modes.size(); ++k) {
    const Mode& m = a.modes[k];
    io::Json mj;
    mj.set("name", m.name)
        .set("frequency_Hz", m.frequency_Hz)
        .set("damping_ratio", m.damping_ratio)
        .set("growth_rate_1_s", m.growth_rate_1_s)
        .set("stable", m.stable())
        .set("neutral", m.neutral());
    io::Json shape, part;
    for (int k = 0; k < 6; ++k) {
      shape.set(kDofNames[std::size_t(k)], std::vector<double>{m.shape[std::size_t(k)].real(), m.shape[std::size_t(k)].imag()});
      part.set(kDofNames[std::size_t(k)], m.participation[std::size_t(k)]);
    }
    mj.set("shape", shape.set("units", "[re, im] per unit of the largest ABS displacement; z, x, y in m per m, "
                                       "rotations in rad per m of that displacement"))
        .set("participation", part);
    mj.set("node_x_m", std::isfinite(m.node_x_m) ? io::Json(m.node_x_m) : io::Json(nullptr));
    io::Json shares;
    for (const auto& s : m.shares) shares.set(s.physics, s.growth_rate_1_s);
    mj.set("growth_rate_shares_1_s", shares);
    if (k < r.film_by_region.size() && !r.film_by_region[k].empty()) {
      io::Json by;
      for (const auto& s : r.film_by_region[k]) by.set(s.physics, s.growth_rate_1_s);
      mj.set("film_pressure_by_region_1_s", by);
    }
    if (!m.without.empty()) {
      io::Json w;
      for (const auto& s : m.without) w.set(s.physics, std::isfinite(s.growth_rate_1_s) ? io::Json(s.growth_rate_1_s) : io::Json(nullptr));
      mj.set("growth_rate_without_1_s", w);
    }
    mj.set("residue", m.residue).set("film_model_residual", m.film_residual);
    modes.push_back(mj);
  }
  j.set("modes", io::Json::array(modes));
  io::Json terms;
  for (const auto& t : r.terms)
    terms.set(t.name, io::Json().set("K", matrix(t.K)).set("C", matrix(t.C)));
  j.set("linear_terms",
        terms.set("convention", "dF = -K dq - C dv about the mass centre; rows and columns z, pitch, roll, x, y, yaw "
                                "(m, rad); N, N m"));
  j.set("film_model", io::Json()
                          .set("shifts", a.film_shifts)
                          .set("basis", a.film_basis)
                          .set("tolerance", r.options.tolerance)
                          .set("build_s", a.film_build_s));
  j.set("grid", std::vector<double>{double(c.grid().nx()), double(c.grid().ny())})
      .set("slip_model", c.slip.name)
      .set("steady_s", r.steady_s)
      .set("linearise_s", r.linearise_s)
      .set("modes_s", a.wall_s)
      .set("snap_in_s", r.snap_in_s)
      .set("film_coefficients", "film_coefficients.csv");
  return j;
}

void write_film_coefficients(const std::filesystem::path& file, const ModalAnalysis& a) {
  static const char* dof[3] = {"z", "pitch", "roll"};
  // Units of K (force or moment per displacement or rotation) and of C (per rate).
  static const char* ku[3][3] = {{"N_m", "N_rad", "N_rad"}, {"N", "N_m_rad", "N_m_rad"}, {"N", "N_m_rad", "N_m_rad"}};
  static const char* cu[3][3] = {{"N_s_m", "N_s_rad", "N_s_rad"}, {"N_s", "N_m_s_rad", "N_m_s_rad"},
                                 {"N_s", "N_m_s_rad", "N_m_s_rad"}};
  std::vector<double> f;
  std::vector<std::vector<double>> cols(18);
  for (const auto& c : a.film) {
    f.push_back(c.f_Hz);
    for (int r = 0; r < 3; ++r)
      for (int q = 0; q < 3; ++q) {
        cols[std::size_t(3 * r + q)].push_back(c.K(r, q));
        cols[std::size_t(9 + 3 * r + q)].push_back(c.C(r, q));
      }
  }
  std::vector<std::string> names;
  for (int r = 0; r < 3; ++r)
    for (int q = 0; q < 3; ++q) names.push_back(std::string("K_") + dof[r] + "_" + dof[q] + "_" + ku[r][q]);
  for (int r = 0; r < 3; ++r)
    for (int q = 0; q < 3; ++q) names.push_back(std::string("C_") + dof[r] + "_" + dof[q] + "_" + cu[r][q]);
  std::vector<io::Column> table{{"f_Hz", f}};
  for (std::size_t k = 0; k < 18; ++k) table.push_back({names[k], cols[k]});
  io::write_table_csv(file, table);
}

std::string modes_table(const ModesRun& r, const SliderCase& c) {
  const ModalAnalysis& a = r.analysis;
  std::string s;
  char line[512];
  std::snprintf(line, sizeof line,
                "modes about the %s state (%zux%zu grid, %s slip): fh %.3f nm at the trailing-edge centre, "
                "minimum %.3f nm, pitch %.2f urad, roll %.2f urad\n",
                r.from_steady ? "steady" : "[attitude]", c.grid().nx(), c.grid().ny(), c.slip.name.c_str(),
                a.attitude.fh_m * 1e9, a.fh_min_m * 1e9, a.attitude.pitch_rad * 1e6, a.attitude.roll_rad * 1e6);
  s += line;
  s += "  mode                   f (kHz)    zeta      growth (1/s)  z    pitch roll x    y    yaw   node x/L\n";
  for (const Mode& m : a.modes) {
    const double L = c.slider.length_m;
    char node[32];
    if (std::isfinite(m.node_x_m))
      std::snprintf(node, sizeof node, "%.3f", m.node_x_m / L);
    else
      std::snprintf(node, sizeof node, "-");
    const auto& p = m.participation;
    std::snprintf(line, sizeof line, "  %-22s %9.4g  %8.4f  %12.4g  %.2f %.2f  %.2f %.2f %.2f %.2f  %s\n",
                  m.name.c_str(), m.frequency_Hz * 1e-3, m.damping_ratio, m.growth_rate_1_s, p[0], p[1], p[2], p[3],
                  p[4], p[5], node);
    s += line;
  }
  s += "  " + a.verdict + "\n";
  if (r.snap_in) {
    if (r.snap_in->found)
      std::snprintf(line, sizeof line,
                    "  snap-in margin %.3f nm: that far below the state the attraction outweighs the air and contact "
                    "forces (a static unstable equilibrium); a disturbance past it pulls the slider into contact, "
                    "whatever the modes' damping\n",
                    r.snap_in->margin_m * 1e9);
    else
      std::snprintf(line, sizeof line, "  snap-in margin: no unstable equilibrium within %.3g nm below the state%s\n",
                    r.snap_in->margin_m * 1e9,
                    r.snap_in->film_failed ? " (the film could not be solved deeper: a lower bound)" : "");
    s += line;
  }
  // Where the film drives each growing mode: its five largest regions.
  for (std::size_t k = 0; k < a.modes.size(); ++k) {
    const Mode& m = a.modes[k];
    if (!m.unstable() || k >= r.film_by_region.size() || r.film_by_region[k].empty()) continue;
    const auto& regions = r.film_by_region[k];
    std::snprintf(line, sizeof line, "  %s: film pressure by ABS region (1/s):", m.name.c_str());
    s += line;
    for (std::size_t q = 0; q < regions.size() && q < 5; ++q) {
      std::snprintf(line, sizeof line, "%s %s %+.3g", q ? "," : "", regions[q].physics.c_str(), regions[q].growth_rate_1_s);
      s += line;
    }
    s += "\n";
  }
  char snap[48] = "";
  if (r.snap_in) std::snprintf(snap, sizeof snap, ", snap-in margin %.2f s", r.snap_in_s);
  std::snprintf(line, sizeof line,
                "  film model: %d shifts, basis %d, tolerance %.0e; steady %.2f s, linearisation %.2f s, modes %.2f s%s\n",
                a.film_shifts, a.film_basis, r.options.tolerance, r.steady_s, r.linearise_s, a.wall_s, snap);
  s += line;
  return s;
}

}  // namespace hdisim
