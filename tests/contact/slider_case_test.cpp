// The system shall evaluate the influence-coefficient model on a real slider's
// air-bearing grid through the framework's surface loads: the femto micro-trailing-
// pad slider (configs/femto_mtp.toml, 257 x 257 clustered nodes) at 0.5 nm, with a
// contact datum 3 nm above the mean planes so that the trailing pad touches. The
// patch lies over the pad, the force reaches the nodes in full, and the steady
// solver's central-difference sensitivities are those of larger, independent steps.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace {

hdisim::SliderCase femto_in_contact() {
  static hdisim::PluginRegistry registry = hdisim::PluginRegistry::with_defaults();
  const auto config = hdisim::load_config(hdisim::run_schema(), std::filesystem::path(HDISIM_SOURCE_DIR) / "configs" / "femto_mtp.toml",
                                          {"contact.model=\"influence_coefficient\"", "contact.offset_m=3e-9",
                                           "contact.fft_planning=\"estimate\"", "attitude.fh_m=0.5e-9",
                                           "adhesion.model=none", "friction.model=none"},
                                          registry);
  return hdisim::make_case(config, registry);
}

}  // namespace

TEST(SliderContact, TrailingPadThroughSurfaceForces) {
  auto c = femto_in_contact();
  const auto s = c.solver->solve(c.attitude);
  ASSERT_TRUE(s.converged);
  const auto& g = c.grid();
  hdisim::SurfaceLoads loads;
  const auto t0 = std::chrono::steady_clock::now();
  c.surface->evaluate(s.spacing_m, {}, loads);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const auto& rep = loads.contact_report;
  ASSERT_TRUE(rep.converged);
  EXPECT_GT(loads.contact.fz_N, 0.0);
  EXPECT_GT(rep.real_area_m2, 0.0);
  // The force reaches the nodes in full: sum p A is the field's integral, and every
  // loaded node lies where the spacing is within a few cells of the datum.
  double F = 0, hmin = INFINITY;
  std::size_t loaded = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    F += c.surface->fields().contact_Pa[k] * g.area_m2[k];
    hmin = std::min(hmin, s.spacing_m[k]);
    if (c.surface->fields().contact_Pa[k] > 0) {
      ++loaded;
      EXPECT_LT(s.spacing_m[k], 3e-9 + 1e-9) << "x " << g.x_m[k % g.nx()] << " y " << g.y_m[k / g.nx()];
    }
  }
  EXPECT_NEAR(F / loads.contact.fz_N, 1.0, 1e-12);
  EXPECT_LT(hmin, 3e-9);
  std::printf("femto trailing pad: %.4g N on %zu nodes, real area %.4g um^2, peak %.4g MPa, %d iterations, %.0f ms "
              "(first evaluation: patch laid out)\n",
              loads.contact.fz_N, loaded, rep.real_area_m2 * 1e12, rep.max_pressure_Pa * 1e-6, rep.iterations, ms);

  // Sensitivities by the framework's central differences (its smallest steps) against
  // steps 100 times larger in fh, and the state left as it was.
  const hdisim::Point3 about{0.5 * g.x_m.back(), 0.0, 0.0};
  const auto S = c.surface->attitude_sensitivity(s.spacing_m, {}, about, false);
  auto fz_at = [&](double dfh) {
    std::vector<double> h(s.spacing_m);
    for (double& v : h) v += dfh;
    hdisim::SurfaceLoads l;
    c.surface->evaluate(h, {}, l);
    EXPECT_TRUE(l.contact_report.converged);
    return l.contact.fz_N;
  };
  const double step = 1e-11;
  const double big = (fz_at(step) - fz_at(-step)) / (2 * step);
  std::printf("dFz/dfh: %.6g N/m (framework), %.6g N/m (steps of 10 pm)\n", S[0][0], big);
  EXPECT_LT(S[0][0], 0.0);
  EXPECT_NEAR(S[0][0] / big, 1.0, 0.01);
  hdisim::SurfaceLoads again;
  c.surface->evaluate(s.spacing_m, {}, again);
  EXPECT_NEAR(again.contact.fz_N / loads.contact.fz_N, 1.0, 1e-7);
}
