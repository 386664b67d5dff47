// Validation against CML's own femto sample (cml_sample.hpp says where it comes
// from): its run files read as CML Air reads them, imported into hdisim keys,
// exported back in CML's layout, and round-tripped.
#include <gtest/gtest.h>

#include <toml++/toml.h>

#include "../cli/cml_test_support.hpp"
#include "../geometry/test_util.hpp"
#include "cml_sample.hpp"
#include "hdisim/cml/cml_exchange.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/geometry/cml_run.hpp"
#include "hdisim/geometry/geometry_error.hpp"

namespace hdisim {
namespace {

double real_at(const toml::table& t, const char* section, const char* key) {
  const auto v = t[section][key].value<double>();
  EXPECT_TRUE(v.has_value()) << section << "." << key;
  return v.value_or(-1e300);
}

std::vector<double> reals_at(const toml::table& t, const char* section, const char* key) {
  std::vector<double> out;
  if (const auto* a = t[section][key].as_array())
    for (const auto& e : *a) out.push_back(e.value<double>().value_or(-1e300));
  return out;
}

TEST(CmlSample, ReadsTheSampleWithItsSblBlock) {
  REQUIRE_CML_SAMPLE("Run.dat");
  const CmlRun r = read_cml_run(test::cml_sample() / "Run.dat");
  EXPECT_TRUE(r.has_sbl_block);
  EXPECT_DOUBLE_EQ(r.hm_m, 9e-9);
  EXPECT_DOUBLE_EQ(r.pitch_rad, 4.5e-5);
  EXPECT_DOUBLE_EQ(r.roll_rad, 0.0);
  ASSERT_EQ(r.radii_m.size(), 1u);
  EXPECT_DOUBLE_EQ(r.radii_m[0], 0.027);
  EXPECT_DOUBLE_EQ(r.skews_deg[0], 0.943);
  EXPECT_DOUBLE_EQ(r.rpms[0], 5400.0);
  EXPECT_DOUBLE_EQ(r.altitudes_m[0], 0.0);
  EXPECT_DOUBLE_EQ(r.p0_Pa, 101325.0);
  EXPECT_DOUBLE_EQ(r.mean_free_path_m, 63.5e-9);
  EXPECT_DOUBLE_EQ(r.viscosity_Pa_s, 1.86e-5);
  EXPECT_DOUBLE_EQ(r.f0_kg, 3.7e-3);
  EXPECT_EQ(r.usestiff, 0);
  EXPECT_DOUBLE_EQ(r.xfs_uN_m, 0.65);
  EXPECT_DOUBLE_EQ(r.skp_N_m_rad, 1.745e-5);
  EXPECT_EQ(r.nx, 401);
  EXPECT_EQ(r.ny, 401);
  ASSERT_EQ(r.x_regions.size(), 1u);
  EXPECT_DOUBLE_EQ(r.x_regions[0].lower_m, 0.000785);
  EXPECT_DOUBLE_EQ(r.x_regions[0].upper_m, 0.0008435);
  EXPECT_DOUBLE_EQ(r.x_regions[0].amount, 6.0);
  ASSERT_EQ(r.y_regions.size(), 1u);
  EXPECT_DOUBLE_EQ(r.y_regions[0].amount, 5.0);
  EXPECT_EQ(r.imodel, 3);
  EXPECT_EQ(r.icmodel, 0);
  EXPECT_DOUBLE_EQ(r.asperity_sigma_m, 5e-10);
  EXPECT_DOUBLE_EQ(r.young_Pa, 1.1159e11);
  EXPECT_DOUBLE_EQ(r.friction, 0.3);
  EXPECT_DOUBLE_EQ(r.imf_a_J, 1e-19);
  EXPECT_DOUBLE_EQ(r.imf_b_J_m6, 1e-76);
  EXPECT_EQ(r.use_imf, 1);
  EXPECT_EQ(r.use_standard_air, 1);
  EXPECT_DOUBLE_EQ(r.temperature_C, 25.0);
  EXPECT_EQ(r.line("RPMs"), 17);
  EXPECT_EQ(r.line("f0"), 25);
  EXPECT_NE(r.comments.find("PTorque value changed"), std::string::npos);
}

TEST(CmlSample, ReadsEveryStandardVariant) {
  REQUIRE_CML_SAMPLE("cml_runs/run_401.dat");
  const std::vector<std::pair<std::string, int>> files = {{"run_129.dat", 129}, {"run_257.dat", 257},
                                                          {"run_401.dat", 401}, {"run_401_noimf.dat", 401},
                                                          {"run_401_userair.dat", 401}, {"run_513.dat", 513}};
  for (const auto& [name, n] : files) {
    SCOPED_TRACE(name);
    const CmlRun r = read_cml_run(test::cml_sample() / "cml_runs" / name);
    EXPECT_FALSE(r.has_sbl_block);
    EXPECT_EQ(r.nx, n);
    EXPECT_EQ(r.ny, n);
    EXPECT_EQ(r.use_imf, name == "run_401_noimf.dat" ? 0 : 1);
    EXPECT_EQ(r.use_standard_air, name == "run_401_userair.dat" ? 0 : 1);
    EXPECT_DOUBLE_EQ(r.f0_kg, 3.7e-3);
  }
}

TEST(CmlSample, ImportsTheSampleIntoHdisimKeys) {
  REQUIRE_CML_SAMPLE("Run.dat");
  const CmlRun run = read_cml_run(test::cml_sample() / "Run.dat");
  const CmlRailFile rail = read_cml_rail(test::cml_sample() / "Rail.dat");
  const CmlImport imp = cml_to_config(run, rail, "Rail.dat");
  const toml::table t = toml::parse(imp.toml);
  // Standard air at 25 C (docs/physics/conventions.md), not the file's 63.5 nm and 1.86e-5 Pa s.
  EXPECT_DOUBLE_EQ(real_at(t, "air", "pressure_Pa"), 101325.0);
  EXPECT_NEAR(real_at(t, "air", "viscosity_Pa_s"), 1.837234e-5, 1e-11);
  EXPECT_NEAR(real_at(t, "air", "mean_free_path_m"), 68.6348e-9, 1e-13);
  EXPECT_DOUBLE_EQ(real_at(t, "slider", "length_m"), 8.435e-4);
  EXPECT_DOUBLE_EQ(real_at(t, "slider", "width_m"), 7.0e-4);
  EXPECT_DOUBLE_EQ(real_at(t, "slider", "thickness_m"), 2.3e-4);
  EXPECT_EQ(t["slider"]["abs"].value<std::string>().value_or(""), "Rail.dat");
  EXPECT_DOUBLE_EQ(real_at(t, "disk", "rpm"), 5400.0);
  EXPECT_DOUBLE_EQ(real_at(t, "disk", "radius_m"), 0.027);
  EXPECT_DOUBLE_EQ(real_at(t, "disk", "skew_deg"), 0.943);
  EXPECT_EQ(t["grid"]["nx"].value<int64_t>().value_or(0), 401);
  EXPECT_EQ(t["grid"]["ny"].value<int64_t>().value_or(0), 401);
  EXPECT_EQ(reals_at(t, "grid", "refine_x_m"), (std::vector<double>{0.000785, 0.0008435}));
  EXPECT_EQ(reals_at(t, "grid", "refine_x_factor"), (std::vector<double>{6.0}));
  const auto by = reals_at(t, "grid", "refine_y_m");
  ASSERT_EQ(by.size(), 2u);
  EXPECT_NEAR(by[0], -0.5e-4, 1e-18);  // 0.3 mm from the ID edge of a 0.7 mm slider
  EXPECT_NEAR(by[1], 0.5e-4, 1e-18);
  EXPECT_DOUBLE_EQ(real_at(t, "attitude", "fh_m"), 9e-9);
  EXPECT_DOUBLE_EQ(real_at(t, "attitude", "pitch_rad"), 4.5e-5);
  EXPECT_EQ(t["slip"]["model"].value<std::string>().value_or(""), "fukui_kaneko");
  EXPECT_EQ(t["shear"]["mean_free_path"].value<std::string>().value_or(""), "ambient");
  EXPECT_DOUBLE_EQ(real_at(t, "suspension", "preload_N"), 3.7e-3 * 9.81);
  EXPECT_DOUBLE_EQ(real_at(t, "suspension", "pitch_torque_N_m"), 0.65e-6);
  EXPECT_DOUBLE_EQ(real_at(t, "suspension", "pitch_stiffness_N_m_rad"), 1.745e-5);
  // use_imf = 1 with no contact model: the Lennard-Jones force with both constants.
  EXPECT_EQ(t["adhesion"]["model"].value<std::string>().value_or(""), "lennard_jones");
  EXPECT_DOUBLE_EQ(real_at(t, "adhesion", "hamaker_A_J"), 1e-19);
  EXPECT_DOUBLE_EQ(real_at(t, "adhesion", "repulsion_B_J_m6"), 1e-76);
  EXPECT_FALSE(t.contains("contact"));  // icmodel = 0
  EXPECT_FALSE(t.contains("friction"));
  EXPECT_TRUE(imp.warnings.empty()) << imp.warnings.front();
}

TEST(CmlSample, UserAirKeepsTheFileValuesAndNoImfHasNoAdhesion) {
  REQUIRE_CML_SAMPLE("cml_runs/run_401_userair.dat");
  const CmlRailFile rail = read_cml_rail(test::cml_sample() / "Rail.dat");
  const CmlImport user = cml_to_config(read_cml_run(test::cml_sample() / "cml_runs" / "run_401_userair.dat"), rail, "x");
  const toml::table t = toml::parse(user.toml);
  EXPECT_DOUBLE_EQ(real_at(t, "air", "viscosity_Pa_s"), 1.86e-5);
  EXPECT_DOUBLE_EQ(real_at(t, "air", "mean_free_path_m"), 63.5e-9);
  const CmlImport noimf = cml_to_config(read_cml_run(test::cml_sample() / "cml_runs" / "run_401_noimf.dat"), rail, "x");
  EXPECT_TRUE(noimf.warnings.empty());
  EXPECT_FALSE(toml::parse(noimf.toml).contains("adhesion"));
}

// Exported from its import, the sample's run file has CML's own layout line by line:
// the same labels at the same lines (so CML Air's positional reader takes it) and the
// same values where hdisim maps them.
TEST(CmlSample, ExportOfTheImportHasCmlsLayout) {
  REQUIRE_CML_SAMPLE("cml_runs/run_401_userair.dat");
  const auto run_file = test::cml_sample() / "cml_runs" / "run_401_userair.dat";
  const CmlRun run = read_cml_run(run_file);
  const CmlImport imp = cml_to_config(run, read_cml_rail(test::cml_sample() / "Rail.dat"), (test::cml_sample() / "Rail.dat").string());
  PluginRegistry reg;
  reg.scan(HDISIM_PLUGIN_DIR);
  const RunConfig cfg = test::imported_config(imp, test::temp_path("sample/cml.toml"), reg);
  const CmlExport e = cml_from_config(cfg, reg);
  const std::string text = write_cml_run(e.run);
  // Line by line up to the Comments section, after the two free header lines.
  const std::string sample = test::read_file(run_file);
  const auto ours = test::line_kinds(text.substr(0, text.find("Comments")));
  const auto theirs = test::line_kinds(sample.substr(0, sample.find("Comments")));
  ASSERT_EQ(ours.size(), theirs.size());
  for (std::size_t k = 2; k < ours.size(); ++k) {
    // CML's blank "xnt(i)" lines hold one space; both are empty records.
    EXPECT_EQ(ours[k], theirs[k]) << "line " << k + 1;
  }
  const CmlRun back = parse_cml_run(text, "exported.dat");
  EXPECT_EQ(back.nx, run.nx);
  EXPECT_EQ(back.radii_m, run.radii_m);
  EXPECT_EQ(back.skews_deg, run.skews_deg);
  EXPECT_EQ(back.rpms, run.rpms);
  EXPECT_DOUBLE_EQ(back.f0_kg, run.f0_kg);
  EXPECT_DOUBLE_EQ(back.xfs_uN_m, run.xfs_uN_m);
  EXPECT_EQ(back.p0_Pa, run.p0_Pa);
  EXPECT_EQ(back.mean_free_path_m, run.mean_free_path_m);
  EXPECT_EQ(back.imodel, run.imodel);
  EXPECT_EQ(back.use_imf, run.use_imf);
  EXPECT_EQ(back.imf_a_J, run.imf_a_J);
  EXPECT_EQ(back.imf_b_J_m6, run.imf_b_J_m6);
  EXPECT_EQ(back.x_regions.size(), 1u);
  EXPECT_DOUBLE_EQ(back.y_regions[0].lower_m, run.y_regions[0].lower_m);
}

}  // namespace
}  // namespace hdisim
