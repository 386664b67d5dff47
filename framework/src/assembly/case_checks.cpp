#include "hdisim/assembly/case_checks.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "hdisim/config/loader.hpp"
#include "hdisim/core/air.hpp"
#include "hdisim/core/attitude.hpp"
#include "hdisim/core/disk_velocity.hpp"
#include "hdisim/core/dofs.hpp"
#include "hdisim/core/slider.hpp"
#include "hdisim/core/text_file.hpp"
#include "hdisim/geometry/grid_builder.hpp"

namespace hdisim {

namespace {

namespace fs = std::filesystem;

std::string num(double v) {
  char buf[32];
  const bool whole = std::abs(v) < 1e7 && v == std::round(v);
  std::snprintf(buf, sizeof buf, whole ? "%.0f" : "%.4g", v);
  return buf;
}

// 10^x as text, also beyond the range of a double.
std::string pow10_text(double log10_value) {
  if (std::abs(log10_value) < 300) return num(std::pow(10.0, log10_value));
  const double e = std::floor(log10_value);
  return num(std::pow(10.0, log10_value - e)) + "e+" + num(e);
}

std::string bytes_text(double b) {
  const char* units[] = {"bytes", "kB", "MB", "GB", "TB", "PB"};
  int u = 0;
  while (u < 5 && b >= 1000) {
    b /= 1000;
    ++u;
  }
  return num(b) + " " + units[u];
}

// One input of a product of powers: its key ("air.viscosity_Pa_s"), value, the
// power it enters with, and its typical value (the declared default).
struct Input {
  std::string key;
  double value = 0, power = 1, typical = 1;
  std::string unit;
};

Input input(const RunConfig& config, const ParamList& declared, const std::string& section, const std::string& key,
            double power) {
  const ParamSpec* spec = declared.find(key);
  return {section + "." + key, config.section(section).real(key), power, std::get<double>(*spec->default_value),
          spec->unit};
}

// A dimensionless number constant * prod value^power, checked in logarithms so that
// absurd inputs cannot overflow it. `what` names it with its formula.
void check_product(const RunConfig& config, const std::string& what, double constant, const std::vector<Input>& in,
                   double limit, const std::string& unit, const std::string& why) {
  double log10_value = std::log10(constant);
  for (const auto& x : in) log10_value += x.power * std::log10(x.value);
  // A zero input gives -inf (the number is 0: below the limit); a negative one NaN,
  // which has no magnitude to judge: its own range check or another check (the ABS
  // plane above the disk) names it, and this message must not print "nan".
  if (!(log10_value > std::log10(limit))) return;
  // The input that pushes the number up most, relative to its typical value.
  std::size_t worst = 0;
  double push = -INFINITY;
  for (std::size_t k = 0; k < in.size(); ++k) {
    const double p = in[k].power * std::log10(in[k].value / in[k].typical);
    if (p > push) push = p, worst = k;
  }
  const Input& x = in[worst];
  const std::string section = x.key.substr(0, x.key.find('.')), key = x.key.substr(x.key.find('.') + 1);
  const double with_typical = log10_value - x.power * std::log10(x.value / x.typical);
  fail_at(config, x.key,
          "[" + section + "] " + key + ": expected a value for which " + what + " is at most " + num(limit) + unit +
              " (" + why + "; " + num(x.typical) + " " + x.unit + " gives " + pow10_text(with_typical) + unit +
              "), got " + num(x.value) + " " + x.unit + ", which gives " + pow10_text(log10_value) + unit);
}

// What SliderSpec::from would refuse without a location (fuzzing found it).
void check_slider(const RunConfig& config) {
  const Params& s = config.section("slider");
  const auto count = [&](const char* key, std::size_t n, const char* what) {
    const std::size_t got = s.reals(key).size();
    if (got != 0 && got != n)
      fail_at(config, std::string("slider.") + key,
              std::string("[slider] ") + key + ": expected " + std::to_string(n) + " values " + what +
                  " in metres (or none), got " + std::to_string(got));
  };
  count("mass_centre_m", 3, "[x, y, z]");
  count("transducer_m", 2, "[x, y]");
}

void check_files(const RunConfig& config) {
  const std::string abs = config.section("slider").string("abs");
  if (abs.empty()) return;
  fs::path p(abs);
  // As make_geometry resolves it.
  if (p.is_relative() && !config.path.parent_path().empty()) p = config.path.parent_path() / p;
  if (const std::string why = input_file_problem(p); !why.empty())
    fail_at(config, "slider.abs", "[slider] abs: cannot read the ABS geometry file '" + p.string() + "': " + why);
}

void check_grid(const RunConfig& config) {
  const Params& g = config.section("grid");
  const SliderSpec slider = SliderSpec::from(config.section("slider"));
  if (auto problem = GridSpec::read(g).problem(slider.length_m, slider.width_m))
    fail_at(config, "grid." + problem->key, "[grid] " + problem->message);
  const double nx = double(g.integer("nx")), ny = double(g.integer("ny"));
  const double need = solve_memory_bytes(nx, ny), have = available_memory_bytes();
  if (need > have)
    fail_at(config, nx >= ny ? "grid.nx" : "grid.ny",
            "[grid] nx x ny: expected a grid whose solve fits in the memory available (" + bytes_text(have) +
                "), got " + num(nx) + " x " + num(ny) + " = " + num(nx * ny) + " nodes, which need about " +
                bytes_text(need) + " (257 x 257 needs about " + bytes_text(solve_memory_bytes(257, 257)) + ")");
}

void check_bearing(const RunConfig& config) {
  const ParamList air = AirProperties::params(), disk = disk_params(), slider = SliderSpec::params(),
                  attitude = Attitude::params();
  const Input rpm = input(config, disk, "disk", "rpm", 1), radius = input(config, disk, "disk", "radius_m", 1);
  check_product(config, "the disk speed U = 2 pi radius rpm / 60", 2 * M_PI / 60, {rpm, radius}, kMaxDiskSpeed_m_s,
                " m/s", "the speed of sound; disks run below 100 m/s");
  // The spacing scale of these numbers: fh, or where fh (at the trailing-edge centre)
  // is zero or negative, as for a slider in contact whose trailing edge is recessed,
  // the ABS plane's largest spacing; the plane must be above the disk somewhere.
  const Attitude a = Attitude::from(config.section("attitude"));
  const SliderSpec s = SliderSpec::from(config.section("slider"));
  const double h_max = std::max(a.fh_m, a.fh_m + a.pitch_rad * s.length_m) + std::abs(a.roll_rad) * 0.5 * s.width_m;
  if (!(h_max > 0))
    fail_at(config, "attitude.fh_m",
            "[attitude] fh_m: expected an attitude whose ABS plane lies above the disk somewhere, got fh_m = " +
                num(a.fh_m) + " m with pitch " + num(a.pitch_rad) + " rad and roll " + num(a.roll_rad) +
                " rad: the plane is at or below the disk everywhere (raise fh_m or pitch_rad)");
  Input spacing = input(config, attitude, "attitude", "fh_m", -2);
  const bool plane = !(a.fh_m > 0);
  if (plane) spacing.value = h_max;
  const std::string h = plane ? "h" : "fh", where = plane ? " (h: the ABS plane's largest spacing, fh_m <= 0)" : "";
  check_product(config, "the bearing number 6 mu U L / (p_a " + h + "^2)" + where, 6 * 2 * M_PI / 60,
                {input(config, air, "air", "viscosity_Pa_s", 1), rpm, radius,
                 input(config, slider, "slider", "length_m", 1), input(config, air, "air", "pressure_Pa", -1), spacing},
                kMaxBearingNumber, "", "air bearings stay below 1e9");
  spacing.power = -1;
  check_product(config, "the Knudsen number lambda / " + h + where, 1.0,
                {input(config, air, "air", "mean_free_path_m", 1), spacing}, kMaxKnudsenNumber, "",
                "a slider touching the disk stays below 1e3");
  // The Reynolds equation is a thin-film theory: every spacing of the ABS plane
  // (pitch and roll are bounded by their declarations) well below the length.
  if (!(h_max <= kMaxSpacingOverLength * s.length_m))
    fail_at(config, "attitude.fh_m",
            "[attitude] fh_m: expected a spacing for which the largest spacing of the ABS plane is at most " +
                num(kMaxSpacingOverLength) + " x the slider length " + num(s.length_m) +
                " m (the Reynolds equation is a thin-film theory), got " + num(a.fh_m) +
                " m (largest spacing " + num(h_max) + " m)");
}

// [modes]: the degree-of-freedom list and the band (ModesOptions::from's checks, at
// the line that wrote them).
void check_modes(const RunConfig& config) {
  const Params& p = config.section("modes");
  try {
    parse_dofs(p.string("dofs"));
  } catch (const std::invalid_argument& e) {
    fail_at(config, "modes.dofs", e.what());
  }
  if (!(p.real("f_max_Hz") > p.real("f_min_Hz")))
    fail_at(config, "modes.f_max_Hz",
            "[modes] f_max_Hz: expected more than f_min_Hz (" + num(p.real("f_min_Hz")) + " Hz), got " +
                num(p.real("f_max_Hz")) + " Hz");
}

// [dynamics]: the Newmark keys act only with integrator = "newmark"; written with the
// default generalized-alpha they would be ignored, silently changing a run.
void check_integrator(const RunConfig& config) {
  const std::string integrator = config.section("dynamics").string("integrator");
  for (const char* key : {"dynamics.newmark_beta", "dynamics.newmark_gamma"})
    if (integrator != "newmark" && config.origins.count(key))
      fail_at(config, key,
              std::string("[dynamics] ") + (key + 9) + ": applies with integrator = \"newmark\" only, and the "
              "integrator is \"" + integrator + "\"; set [dynamics] integrator = \"newmark\" to use it, or "
              "spectral_radius for generalized-alpha's numerical damping");
  if (integrator == "newmark" && config.origins.count("dynamics.spectral_radius"))
    fail_at(config, "dynamics.spectral_radius",
            "[dynamics] spectral_radius: applies with integrator = \"generalized_alpha\" only, and the integrator "
            "is \"newmark\" (its damping is newmark_gamma)");
}

// [dynamics] dt_s at most t_end_s, at the line of the one the user wrote (the
// other's default is what made them clash).
void check_times(const RunConfig& config) {
  const Params& d = config.section("dynamics");
  const double dt = d.real("dt_s"), t_end = d.real("t_end_s");
  if (dt <= t_end) return;
  // The one written last: an override on the command line over the file, a key
  // written over a default.
  const auto written = [&](const char* key) { return config.origins.count(key) != 0; };
  const auto overridden = [&](const char* key) { return written(key) && config.origin(key).text.rfind("--set", 0) == 0; };
  const bool blame_t_end = written("dynamics.t_end_s") &&
                           (!written("dynamics.dt_s") || (overridden("dynamics.t_end_s") && !overridden("dynamics.dt_s")));
  if (!blame_t_end)
    fail_at(config, "dynamics.dt_s",
            "[dynamics] dt_s: expected at most t_end_s (" + num(t_end) + " s), got " + num(dt) + " s");
  fail_at(config, "dynamics.t_end_s",
          "[dynamics] t_end_s: expected at least dt_s (" + num(dt) + " s), got " + num(t_end) + " s");
}

double meminfo_available_bytes() {
  std::ifstream in("/proc/meminfo");
  for (std::string key; in >> key;) {
    double kb = 0;
    std::string unit;
    in >> kb >> unit;
    if (key == "MemAvailable:") return kb * 1024;
  }
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? double(pages) * double(page) : INFINITY;
}

// A container's cgroup (v2) limit, when it has one.
double cgroup_available_bytes() {
  std::ifstream max("/sys/fs/cgroup/memory.max"), current("/sys/fs/cgroup/memory.current");
  std::string m;
  double used = 0;
  if (!(max >> m) || m == "max" || !(current >> used)) return INFINITY;
  try {
    return std::stod(m) - used;
  } catch (const std::exception&) {
    return INFINITY;
  }
}

}  // namespace

double solve_memory_bytes(double nx, double ny) {
  // Measured peak resident memory (GNU time, femto_mtp.toml, docs/reliability.md):
  // pressure 1.45 kB per node at 513^2 and 1.34 at 1025^2; steady 2.7 kB per node
  // at 513^2 (either linear solver) and 2.55 at 1025^2. 3 kB per node covers both,
  // plus the executable and its plugins.
  return 20e6 + 3000.0 * nx * ny;
}

double available_memory_bytes() { return std::min(meminfo_available_bytes(), cgroup_available_bytes()); }

void check_case_inputs(const RunConfig& config) {
  check_slider(config);
  check_files(config);
  check_grid(config);
  check_bearing(config);
  check_modes(config);
  check_integrator(config);
  check_times(config);
}

}  // namespace hdisim
