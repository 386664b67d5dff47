// Validation: CML's femto sample, imported, flies (129 x 129 grid). CML Air's own
// answers (at 257^2 and 513^2) are compared in cml_sample_agreement_test.cpp; here the
// targets are hdisim's own grid study of the sample without the intermolecular force
// (docs/validation.md: fh 9.623 nm, pitch 46.18 urad at 129^2), with room for the
// steady solver's development; the intermolecular force (use_imf = 1, CML's A and B)
// must pull the slider closer; and at 1000 rpm with CML's Greenwood-Williamson contact
// (icmodel = 1), where CML Air's own steady solver ends with its failure flag, ours
// converges in contact.
#include <gtest/gtest.h>

#include "cml_sample.hpp"
#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/cml/cml_import.hpp"
#include "hdisim/geometry/cml_run.hpp"
#include "hdisim/steady/steady_solver.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace hdisim {
namespace {

SteadyResult fly(const CmlRun& run, PluginRegistry& reg, std::vector<std::string> overrides = {},
                 SurfaceLoads* surface = nullptr) {
  const auto rail = test::cml_sample() / "Rail.dat";
  const CmlImport imp = cml_to_config(run, read_cml_rail(rail), rail.string());
  overrides.insert(overrides.begin(), {"grid.nx=129", "grid.ny=129"});
  const RunConfig cfg = load_config_text(run_schema(), imp.toml, "cml_sample.toml", overrides, reg);
  SliderCase c = make_case(cfg, reg);
  const SteadyResult r = solve_steady(steady_problem(c), c.attitude, SteadyOptions::from(cfg.section("steady")));
  if (surface && r.converged) *surface = r.loads.surface;
  return r;
}

SteadyResult fly(const std::filesystem::path& run_file, PluginRegistry& reg) {
  return fly(read_cml_run(run_file), reg);
}

TEST(CmlSample, ImportedSampleFlies) {
  REQUIRE_CML_SAMPLE("cml_runs/run_401_noimf.dat");
  PluginRegistry reg;
  reg.scan(HDISIM_PLUGIN_DIR);
  const SteadyResult r = fly(test::cml_sample() / "cml_runs" / "run_401_noimf.dat", reg);
  ASSERT_TRUE(r.converged);
  std::printf("CML femto sample, no IMF, 129^2: fh %.4f nm, fh min %.4f nm, pitch %.3f urad, roll %.3f urad\n",
              r.attitude.fh_m * 1e9, r.bearing.fh_min_m * 1e9, r.attitude.pitch_rad * 1e6, r.attitude.roll_rad * 1e6);
  EXPECT_NEAR(r.attitude.fh_m, 9.623e-9, 0.03 * 9.623e-9);
  EXPECT_NEAR(r.attitude.pitch_rad, 46.18e-6, 0.03 * 46.18e-6);
  EXPECT_LT(std::abs(r.attitude.roll_rad), 3e-6);
  const SteadyResult imf = fly(test::cml_sample() / "Run.dat", reg);
  ASSERT_TRUE(imf.converged);
  std::printf("with the intermolecular force: fh %.4f nm, pitch %.3f urad\n", imf.attitude.fh_m * 1e9,
              imf.attitude.pitch_rad * 1e6);
  EXPECT_LE(imf.attitude.fh_m, r.attitude.fh_m);
  EXPECT_GT(imf.attitude.fh_m, 0.95 * r.attitude.fh_m);
}

TEST(CmlSample, GreenwoodWilliamsonContactAt1000RpmConverges) {
  REQUIRE_CML_SAMPLE("Run.dat");
  PluginRegistry reg;
  reg.scan(HDISIM_PLUGIN_DIR);
  CmlRun run = read_cml_run(test::cml_sample() / "Run.dat");
  run.icmodel = 1;  // CML's Greenwood-Williamson with the file's stdasp, dnsasp, rdsasp, eyoung
  SurfaceLoads surface;
  const SteadyResult r = fly(run, reg, {"disk.rpm=1000"}, &surface);
  ASSERT_TRUE(r.converged) << r.failure;
  std::printf("CML femto sample, 1000 rpm, GW contact and IMF, 129^2: fh %.4f nm, fh min %.4f nm, contact %.4g N, "
              "adhesion %.4g N\n",
              r.attitude.fh_m * 1e9, r.bearing.fh_min_m * 1e9, surface.contact.fz_N, surface.adhesion.fz_N);
  // In contact, but carried mostly by the air: the asperities within a few sigma (0.5 nm).
  EXPECT_GT(surface.contact.fz_N, 1e-3);
  EXPECT_LT(surface.contact.fz_N, 0.5 * 3.7e-3 * 9.81);
  EXPECT_LT(r.bearing.fh_min_m, 2e-9);
  EXPECT_GT(r.bearing.fh_min_m, 0.0);
}

}  // namespace
}  // namespace hdisim
