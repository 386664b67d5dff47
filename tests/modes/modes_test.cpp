// The modal analysis (hdisim modes, docs/physics/modes.md): a spring-mass on the
// incompressible squeeze film of parallel plates against its closed form, and the
// modes of the micro-trailing-pad slider against a time-domain run released from its
// steady state (frequencies and growth rates from the run's history).
#include <gtest/gtest.h>
#include "../support/release_only.hpp"

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>

#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/dynamics/dynamic_run.hpp"
#include "hdisim/dynamics/history.hpp"
#include "hdisim/modes/modes_run.hpp"
#include "hdisim/signal/damped_modes.hpp"
#include "hdisim/sections/run_schema.hpp"
#include "../dynamics/dynamics_test_support.hpp"

namespace hdisim {
namespace {

using test::builtin_registry;

struct Analysis {
  PluginRegistry registry = builtin_registry();
  RunConfig config;
  SliderCase c;
  ModesRun r;
  explicit Analysis(const std::string& toml)
      : config(load_config_text(run_schema(), toml, "test", {}, registry)), c(make_case(config, registry)), r(run_modes(c, config)) {}
  const Mode* find(const std::string& name) const {
    for (const Mode& m : r.analysis.modes)
      if (m.name == name) return &m;
    return nullptr;
  }
};

// The system shall find the mode of a spring-mass (heave only) on the squeeze film of
// parallel plates (the disk at rest), which at these frequencies (squeeze number 0.02) is a
// damper C = mu B L^3 / h^3 (finite-width factor 0.9368 for L/B = 1/4): m s^2 + C s +
// k = 0, to 0.5 % in frequency and damping ratio.
TEST(Modes, SpringMassOnTheSqueezeFilmOfParallelPlates) {
  const double L = 1e-3, B = 4e-3, h = 10e-6, m = 1e-3, k = 1e3, mu = 1.806e-5;
  char toml[2048];
  std::snprintf(toml, sizeof toml, R"(
[slider]
length_m = %g
width_m = %g
thickness_m = 0.2e-3
mass_kg = %g
inertia_pitch_kg_m2 = 1e-10
inertia_roll_kg_m2 = 1e-10
inertia_yaw_kg_m2 = 1e-10
[disk]
rpm = 1e-6   # the disk all but at rest (rpm must be > 0): U = 2e-9 m/s
[grid]
nx = 101
ny = 161
refine_features = false
[attitude]
fh_m = %g
pitch_rad = 0.0
[slip]
model = "continuum"
[suspension]
model = "linear"
preload_N = 0.0
stiffness_z_N_m = %g
[modes]
at = "attitude"
dofs = "z"
f_min_Hz = 10.0
f_max_Hz = 1e4
[output]
plots = false
)",
                L, B, m, h, k);
  const Analysis a(toml);
  ASSERT_EQ(a.r.analysis.modes.size(), 1u);
  const Mode& md = a.r.analysis.modes[0];
  double series = 0;
  for (int n = 1; n < 200; n += 2) series += std::tanh(n * M_PI * B / (2 * L)) / std::pow(n, 5);
  const double C = mu * B * L * L * L / (h * h * h) * (1 - 192 * L / (std::pow(M_PI, 5) * B) * series);
  const double zeta = C / (2 * std::sqrt(k * m)), f = std::sqrt(k / m) * std::sqrt(1 - zeta * zeta) / (2 * M_PI);
  std::printf("spring-mass on squeeze film: f %.6g Hz (closed form %.6g), zeta %.6g (%.6g)\n", md.frequency_Hz, f,
              md.damping_ratio, zeta);
  EXPECT_EQ(md.name, "first pitch");  // the heave-pitch family, heave alone here
  EXPECT_NEAR(md.frequency_Hz / f, 1.0, 5e-3);
  EXPECT_NEAR(md.damping_ratio / zeta, 1.0, 5e-3);
  EXPECT_TRUE(md.stable());
  ASSERT_EQ(md.shares.size(), 3u);  // film pressure, air shear, suspension (no damper)
  EXPECT_NEAR(md.shares[0].growth_rate_1_s / md.growth_rate_1_s, 1.0, 1e-6);

  // Where the film takes the energy out: per unit area, -3 mu x (L - x) / (m h^3)
  // for the incompressible squeeze pressure -6 mu zdot x (L - x) / h^3 (less the short
  // edges' correction, 0.4 % at the centre line), summing to the film's share.
  const Grid& g = a.c.grid();
  ASSERT_EQ(md.film_pressure_work_1_s.size(), g.nx() * g.ny());
  double total = 0;
  for (double v : md.film_pressure_work_1_s) total += v;
  EXPECT_NEAR(total / md.shares[0].growth_rate_1_s, 1.0, 1e-9);
  const std::size_t jc = g.ny() / 2;
  ASSERT_NEAR(g.y_m[jc], 0.0, 1e-12);
  double worst = 0;
  for (std::size_t i = g.nx() / 5; i <= 4 * g.nx() / 5; ++i) {
    const double x = g.x_m[i];
    double p = x * (L - x);
    for (int n = 1; n < 40; n += 2)
      p -= 8 * L * L / std::pow(n * M_PI, 3) * std::sin(n * M_PI * x / L) / std::cosh(n * M_PI * B / (2 * L));
    const double expected = -3 * mu * p / (m * h * h * h);
    const double got = md.film_pressure_work_1_s[jc * g.nx() + i] / g.area_m2[jc * g.nx() + i];
    worst = std::max(worst, std::abs(got / expected - 1));
  }
  std::printf("film work on the centre line against the closed form: worst %.2e\n", worst);
  EXPECT_LT(worst, 5e-3);
}

// The micro-trailing-pad slider out of contact (1.5 g) on a 41 x 41 grid: its first
// pitch, roll and second pitch, which on this grid grows (the film's negative damping
// there, docs/physics/modes.md).
const char* kMtp = R"(
[slider]
abs = "@SRC@/configs/abs/femto_mtp_100um.toml"
[grid]
nx = 41
ny = 41
[solver]
spacing_floor_m = 0.05e-9
[attitude]
fh_m = 15e-9
pitch_rad = 1.8e-4
[slip]
model = "fk_wu_bogy"
[suspension]
model = "linear"
preload_N = 0.0147
yaw_stiffness_N_m_rad = 5e-4
damping_x_N_s_m = 2e-3
damping_y_N_s_m = 2e-3
yaw_damping_N_m_s_rad = 1e-9
[output]
plots = false
)";

std::string mtp(const std::string& extra = "") {
  std::string s = kMtp;
  s.replace(s.find("@SRC@"), 5, HDISIM_SOURCE_DIR);
  return s + extra;
}

// The system shall predict, from the linearised model, the frequencies (to 1 %) and
// the growth or decay rates (to 10 %) that a run released from the steady state shows
// (generalized-alpha without numerical damping, BDF2 film, dt 1e-8 s: omega dt <= 0.03).
TEST(Modes, AgreeWithTheFreeResponseOfARun) {
  HDISIM_RELEASE_ONLY();
  const Analysis a(mtp());
  const Mode *p1 = a.find("first pitch"), *r1 = a.find("roll"), *p2 = a.find("second pitch");
  ASSERT_TRUE(p1 && r1 && p2);
  EXPECT_TRUE(p2->unstable());
  EXPECT_GT(p2->shares[0].growth_rate_1_s / p2->growth_rate_1_s, 0.9);  // film pressure drives it

  PluginRegistry registry = builtin_registry();
  const RunConfig config = load_config_text(run_schema(),
      mtp("[dynamics]\ndt_s = 1e-8\nt_end_s = 4e-5\nspectral_radius = 1.0\nstart_in_plane = \"static\"\n"
          "start_fh_offset_m = 2e-11\nstart_pitch_offset_rad = 2e-8\nstart_roll_offset_rad = 2e-8\n"
          "force_tolerance = 1e-7\nfilm_tolerance = 1e-9\nprogress = false\ncheckpoint_every_s = 0\n"),
      "test", {}, registry);
  SliderCase c = make_case(config, registry);
  const auto dir = std::filesystem::temp_directory_path() / ("hdisim_modes_run_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  DynamicRunSetup setup;
  setup.dynamics = DynamicsOptions::from(config.section("dynamics"));
  setup.steady = SteadyOptions::from(config.section("steady"));
  setup.output_dir = dir;
  const DynamicRunResult run = run_dynamics(c, setup);
  ASSERT_TRUE(run.completed) << run.failure;
  const HistoryTable h = read_history(dir / "history.csv");
  std::filesystem::remove_all(dir);
  struct Check {
    const Mode* mode;
    const char* column;
  };
  for (const Check& k : {Check{p1, "pitch_rad"}, Check{p2, "pitch_rad"}, Check{r1, "roll_rad"}}) {
    const auto found = signal::damped_modes(h.column(k.column), 1e-8, 9);
    const signal::DampedMode* best = nullptr;
    for (const auto& d : found)
      if (!best || std::fabs(std::log(d.f_Hz / k.mode->frequency_Hz)) < std::fabs(std::log(best->f_Hz / k.mode->frequency_Hz)))
        best = &d;
    ASSERT_TRUE(best);
    std::printf("%s: modes %.6g kHz, %.4g 1/s; run (%s) %.6g kHz, %.4g 1/s\n", k.mode->name.c_str(),
                k.mode->frequency_Hz * 1e-3, k.mode->growth_rate_1_s, k.column, best->f_Hz * 1e-3,
                best->growth_rate_1_s);
    EXPECT_NEAR(best->f_Hz / k.mode->frequency_Hz, 1.0, 0.01) << k.mode->name;
    EXPECT_NEAR(best->growth_rate_1_s / k.mode->growth_rate_1_s, 1.0, 0.1) << k.mode->name;
  }
}

}  // namespace
}  // namespace hdisim

namespace hdisim {
namespace {

using test::builtin_registry;

// A plane slider (flat ABS, 20 nm, 100 urad, no rails): its leading edge is at 105 nm,
// where the squeeze film's edge layer at 1 MHz is 0.9 um, a seventh of a 65^2 cell.
std::string plane(int n, double squeeze_Hz) {
  char toml[1024];
  std::snprintf(toml, sizeof toml, R"(
[grid]
nx = %d
ny = %d
squeeze_frequency_Hz = %g
[disk]
rpm = 10000.0
radius_m = 0.0229
[attitude]
fh_m = 20e-9
pitch_rad = 1.0e-4
[slip]
model = "fk_wu_bogy"
[suspension]
model = "linear"
[modes]
at = "attitude"
dofs = "z,pitch,roll"
[output]
plots = false
)",
                n, n, squeeze_Hz);
  return toml;
}

struct PlaneModes {
  PluginRegistry registry = builtin_registry();
  RunConfig config;
  SliderCase c;
  ModesRun r;
  explicit PlaneModes(const std::string& toml)
      : config(load_config_text(run_schema(), toml, "test", {}, registry)),
        c(make_case(config, registry, CaseUse::dynamic)),
        r(run_modes(c, config)) {}
  const Mode& mode(const std::string& name) const {
    for (const Mode& m : r.analysis.modes)
      if (m.name == name) return m;
    throw std::runtime_error("no mode " + name);
  }
};

// The system shall resolve the squeeze film's edge layers by clustering the dynamic
// grid at the outer edges: with it, a 65^2 grid's modes are within 1 % of 129^2's in
// frequency and 5 % in damping; without it, the roll's damping (carried by the edge
// layers at the sides) is half what it should be (docs/physics/modes.md).
TEST(Modes, EdgeLayerClusteringResolvesTheAirBearingModesDamping) {
  HDISIM_RELEASE_ONLY();
  const PlaneModes fine(plane(129, 1e6)), coarse(plane(65, 1e6)), bare(plane(65, 0));
  for (const char* name : {"first pitch", "roll", "second pitch"}) {
    const Mode &f = fine.mode(name), &c = coarse.mode(name), &b = bare.mode(name);
    std::printf("%s: 129^2 %.5g kHz zeta %.4g; 65^2 clustered %.5g kHz zeta %.4g; 65^2 not %.5g kHz zeta %.4g\n", name,
                f.frequency_Hz * 1e-3, f.damping_ratio, c.frequency_Hz * 1e-3, c.damping_ratio, b.frequency_Hz * 1e-3,
                b.damping_ratio);
    EXPECT_NEAR(c.frequency_Hz / f.frequency_Hz, 1.0, 0.01) << name;
  }
  EXPECT_NEAR(coarse.mode("first pitch").damping_ratio / fine.mode("first pitch").damping_ratio, 1.0, 0.05);
  EXPECT_NEAR(coarse.mode("roll").damping_ratio / fine.mode("roll").damping_ratio, 1.0, 0.05);
  EXPECT_LT(bare.mode("roll").damping_ratio / fine.mode("roll").damping_ratio, 0.6);
}

// The system shall give the same modes for the same case every time, with the
// solver's threads on: the film's factorisations once ran side by side and UMFPACK
// from two threads gave run-to-run different factors (a basis of 251 to 457 vectors
// where one thread takes 142, on this case). The products over the film's basis run
// on the solver's threads by fixed row blocks, so one thread gives the same bits.
TEST(Modes, TheSameCaseGivesTheSameModes) {
  HDISIM_RELEASE_ONLY();
  PluginRegistry registry = builtin_registry();
  const std::string path = std::string(HDISIM_SOURCE_DIR) + "/configs/femto_mtp.toml";
  std::vector<ModesRun> runs;
  for (const char* threads : {"solver.threads=2", "solver.threads=2", "solver.threads=1"}) {
    const RunConfig config = load_config(run_schema(), path, {"grid.nx=129", "grid.ny=129", threads, "output.plots=false"}, registry);
    SliderCase c = make_case(config, registry, CaseUse::dynamic);
    runs.push_back(run_modes(c, config));
  }
  for (const ModesRun& r : runs) {
    std::printf("film model: %d shifts, basis %d\n", r.analysis.film_shifts, r.analysis.film_basis);
    EXPECT_EQ(r.analysis.film_basis, runs[0].analysis.film_basis);
    EXPECT_EQ(r.analysis.film_shifts, runs[0].analysis.film_shifts);
    ASSERT_EQ(r.analysis.modes.size(), runs[0].analysis.modes.size());
    for (std::size_t m = 0; m < r.analysis.modes.size(); ++m) {
      EXPECT_EQ(r.analysis.modes[m].frequency_Hz, runs[0].analysis.modes[m].frequency_Hz);
      EXPECT_EQ(r.analysis.modes[m].growth_rate_1_s, runs[0].analysis.modes[m].growth_rate_1_s);
    }
  }
  // One thread's basis on this case: a handful of shifts, not the dozen of a bad factor.
  EXPECT_LE(runs[0].analysis.film_shifts, 6);
}

// The system shall report as slider modes only roots whose residue in the slider's
// receptance marks them as such (about 1), not the film's relaxation roots that couple
// to the heave-pitch motion on fine grids with residues of 0.1-0.2. On this 40 um pad at
// 257^2 one of those sits at 333 kHz with zeta 0.27 and residue 0.13; with the cut at
// 0.1 (before 2026-12-25) it was named "second pitch" ahead of the real one at 434 kHz.
TEST(Modes, TheFilmsRelaxationRootsAreNotNamedAsModes) {
  HDISIM_RELEASE_ONLY();
  PluginRegistry registry = builtin_registry();
  const std::string src = HDISIM_SOURCE_DIR;
  const RunConfig config = load_config(run_schema(), src + "/configs/femto_mtp.toml",
                                       {"slider.abs=\"" + src + "/tests/data/narrow_pad_mtp.toml\"", "grid.nx=257",
                                        "grid.ny=257", "suspension.preload_N=8.66e-3",
                                        "suspension.load_x_offset_m=-76e-6", "output.plots=false"},
                                       registry);
  SliderCase c = make_case(config, registry, CaseUse::dynamic);
  const ModesRun r = run_modes(c, config);
  const Mode* second = nullptr;
  for (const Mode& m : r.analysis.modes) {
    std::printf("%-14s %9.4g kHz zeta %8.4f residue %.3f\n", m.name.c_str(), m.frequency_Hz * 1e-3, m.damping_ratio,
                m.residue);
    EXPECT_GT(m.residue, 0.9) << m.name;
    if (m.name == "second pitch") second = &m;
  }
  ASSERT_NE(second, nullptr);
  EXPECT_NEAR(second->frequency_Hz, 433.8e3, 0.01 * 433.8e3);
  EXPECT_LT(std::abs(second->damping_ratio), 0.02);  // nearly neutral; the relaxation root had 0.27
}

// The system shall find every mode of configs/abs/centre_cut_32um.toml damped in contact
// (docs/design.md, "What sets the second pitch's damping"): its 32 um pad ends on a
// half-wave of the film's work that takes energy out, where the 30 um pad of
// centre_cut_100um.toml ends on one that pumps it in. At 257^2: 0.556 nm; first pitch
// 133.9 kHz and roll 152.0 (within 15 % of the seed's 126 and 133); the heave-pitch
// pair at 480 and 512 kHz damped at zeta 0.21 and 0.062, the trailing pad's film taking
// energy out of both.
TEST(Modes, TheCentreCut32umPadDampsEveryModeInContact) {
  HDISIM_RELEASE_ONLY();
  PluginRegistry registry = builtin_registry();
  const std::string src = HDISIM_SOURCE_DIR;
  const RunConfig config =
      load_config(run_schema(), src + "/configs/femto_mtp.toml",
                  {"slider.abs=\"abs/centre_cut_32um.toml\"", "suspension.preload_N=3.0e-3",
                   "suspension.load_x_offset_m=-170e-6", "output.plots=false"},
                  registry);
  SliderCase c = make_case(config, registry, CaseUse::dynamic);
  const ModesRun r = run_modes(c, config);
  EXPECT_GT(r.analysis.fh_min_m, 0.4e-9);
  EXPECT_LT(r.analysis.fh_min_m, 0.6e-9);
  EXPECT_TRUE(r.analysis.stable) << r.analysis.verdict;
  int fast = 0;
  ASSERT_EQ(r.film_by_region.size(), r.analysis.modes.size());
  for (std::size_t k = 0; k < r.analysis.modes.size(); ++k) {
    const Mode& m = r.analysis.modes[k];
    std::printf("%-14s %9.4g kHz zeta %8.4f residue %.3f\n", m.name.c_str(), m.frequency_Hz * 1e-3, m.damping_ratio,
                m.residue);
    EXPECT_GT(m.damping_ratio, 0.0) << m.name;
    if (m.name == "first pitch") {
      EXPECT_NEAR(m.frequency_Hz / 126e3, 1.0, 0.15);
    }
    if (m.name == "roll") {
      EXPECT_NEAR(m.frequency_Hz / 133e3, 1.0, 0.15);
    }
    if (m.participation[1] > 0.8 && m.frequency_Hz > 400e3) {
      ++fast;
      double pad = 0;
      for (const auto& s : r.film_by_region[k])
        if (s.physics == "trailing pad") pad = s.growth_rate_1_s;
      EXPECT_LT(pad, -1e4) << m.name;
    }
  }
  EXPECT_GE(fast, 1);
  // Damped modes, yet a static unstable equilibrium 0.1 nm below: its 0.1 and 0.3 nm
  // releases snap in (docs/design.md, "Snap-in").
  ASSERT_TRUE(r.snap_in.has_value());
  EXPECT_TRUE(r.snap_in->found);
  EXPECT_NEAR(r.snap_in->margin_m, 0.105e-9, 0.01e-9);
}

}  // namespace
}  // namespace hdisim
