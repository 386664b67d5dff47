// The seed's initial-excitation run (its Fig. 3) through run_dynamics, on the seed
// configuration out of contact and on a coarse grid (the coarse grid does not
// resolve the trailing pad's contact; the in-plane behaviour tested here is the
// suspension's and the shear's): the slider, loaded from 2 nm above its steady
// spacing at zero in-plane displacement, swings down-track about the static
// deflection at the in-plane mode sqrt(k/m)/2pi, which the suspension's damping
// decays and which without it keeps its amplitude (seed Sec. 4.1); the vertical and
// pitch histories show the air-bearing modes, hundreds of kHz.
#include <gtest/gtest.h>
#include "../support/release_only.hpp"

#include <cmath>
#include <filesystem>

#include "dynamics_test_support.hpp"
#include "hdisim/dynamics/dynamic_run.hpp"
#include "hdisim/dynamics/history.hpp"
#include "hdisim/signal/spectrum.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace hdisim {
namespace {

namespace fs = std::filesystem;

struct SeedRun {
  HistoryTable h;
  double mass_kg = 0;
};

SeedRun run_seed(const std::string& name, double damping_x_N_s_m) {
  PluginRegistry registry = test::builtin_registry();
  const std::string d = std::to_string(damping_x_N_s_m);
  const RunConfig config = load_config(run_schema(), fs::path(HDISIM_SOURCE_DIR) / "configs/femto_mtp.toml",
                                       {"grid.nx=65", "grid.ny=65", "dynamics.t_end_s=3e-4", "dynamics.dt_s=1e-7", "dynamics.step_error_tolerance_m=0",
                                        "dynamics.progress=false",
                                        "suspension.preload_N=0.008", "contact.model=none", "adhesion.model=none",
                                        "friction.model=none", "suspension.damping_x_N_s_m=" + d,
                                        "suspension.damping_y_N_s_m=" + d, "suspension.yaw_damping_N_m_s_rad=0"},
                                       registry);
  SliderCase c = make_case(config, registry);
  DynamicRunSetup setup;
  setup.dynamics = DynamicsOptions::from(config.section("dynamics"));
  setup.steady = SteadyOptions::from(config.section("steady"));
  setup.output_dir = fs::temp_directory_path() / ("hdisim_excitation_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(setup.output_dir);
  fs::create_directories(setup.output_dir);
  const DynamicRunResult r = run_dynamics(c, setup);
  EXPECT_TRUE(r.completed) << r.failure;
  SeedRun out;
  out.h = read_history(setup.output_dir / "history.csv");
  out.mass_kg = mass_diagonal(c.body)[3];
  fs::remove_all(setup.output_dir);
  return out;
}

// Times of the local maxima of x (parabolic interpolation), and their values.
void maxima(const std::vector<double>& t, const std::vector<double>& x, std::vector<double>& tm,
            std::vector<double>& xm) {
  for (std::size_t k = 1; k + 1 < x.size(); ++k)
    if (x[k] > x[k - 1] && x[k] >= x[k + 1]) {
      const double a = x[k - 1], b = x[k], c = x[k + 1], den = a - 2 * b + c;
      const double s = den != 0 ? 0.5 * (a - c) / den : 0.0;
      tm.push_back(t[k] + s * (t[k + 1] - t[k]));
      xm.push_back(b - 0.25 * (a - c) * s);
    }
}

TEST(InitialExcitation, InPlaneModeAtTheSuspensionFrequencyDecaysOnlyWithDamping) {
  HDISIM_RELEASE_ONLY();
  const double k = 1316.0;  // configs/femto_mtp.toml [suspension] stiffness_x_N_m
  for (double damping : {0.0, 2.76e-3}) {
    const SeedRun r = run_seed(damping > 0 ? "damped" : "undamped", damping);
    const auto& t = r.h.column("t_s");
    const auto& x = r.h.column("x_m");
    std::vector<double> tm, xm, tn, xn;
    maxima(t, x, tm, xm);
    std::vector<double> negx(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) negx[i] = -x[i];
    maxima(t, negx, tn, xn);
    ASSERT_GE(tm.size(), 2u);
    ASSERT_GE(tn.size(), 2u);
    const double f = 1.0 / (tm[1] - tm[0]), f_suspension = std::sqrt(k / r.mass_kg) / (2 * M_PI);
    // Swing of the first and second periods: maximum minus the following minimum.
    const double first = xm[0] + xn[1 - (tn[0] < tm[0] ? 0 : 1)], second = xm[1] + xn[tn[0] < tm[0] ? 2 : 1];
    std::printf("damping %.3g N s/m: in-plane %.4g kHz (sqrt(k/m)/2pi %.4g kHz), swing %.4g -> %.4g nm\n", damping,
                f / 1e3, f_suspension / 1e3, first * 1e9, second * 1e9);
    EXPECT_NEAR(f / f_suspension, 1.0, 0.02);
    if (damping > 0) {
      // zeta = c / (2 sqrt(k m)) ~ 0.05: one period decays by exp(-2 pi zeta) ~ 0.73.
      const double zeta = damping / (2 * std::sqrt(k * r.mass_kg));
      EXPECT_NEAR(second / first, std::exp(-2 * M_PI * zeta), 0.05);
    } else {
      EXPECT_GT(second / first, 0.98);
    }
    // The air-bearing modes in pitch: the largest peak above 50 kHz sits between
    // 100 and 500 kHz.
    const auto& pitch = r.h.column("pitch_rad");
    const auto peaks = signal::dominant_peaks(pitch, t[1] - t[0], signal::PeakOptions{32, 1e-6, 2});
    double f_ab = 0, a_ab = 0;
    for (const auto& p : peaks)
      if (p.f_Hz > 5e4 && p.amplitude > a_ab) f_ab = p.f_Hz, a_ab = p.amplitude;
    std::printf("  largest pitch peak above 50 kHz: %.4g kHz\n", f_ab / 1e3);
    EXPECT_GT(f_ab, 1e5);
    EXPECT_LT(f_ab, 5e5);
  }
}

}  // namespace
}  // namespace hdisim
