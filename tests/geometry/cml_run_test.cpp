// The CML run reader, writer and importer on files the project wrote itself
// (tests/data/cml): a hand-written file with contact, intermolecular force, several
// radii and suspension stiffnesses; one in the older layouts CML Air still reads; and
// the micro-trailing-pad slider exported by hdisim.
#include <gtest/gtest.h>

#include <cmath>

#include <toml++/toml.h>

#include "hdisim/cml/cml_import.hpp"
#include "hdisim/geometry/cml_run.hpp"
#include "hdisim/geometry/geometry_error.hpp"
#include "test_util.hpp"

namespace hdisim {
namespace {

using test::cml_data;

std::filesystem::path features_run() { return cml_data() / "features" / "Run.dat"; }
std::filesystem::path features_rail() { return cml_data() / "features" / "Rail.dat"; }

double real_at(const toml::table& t, const char* section, const char* key) {
  const auto v = t[section][key].value<double>();
  EXPECT_TRUE(v.has_value()) << section << "." << key;
  return v.value_or(-1e300);
}

std::string string_at(const toml::table& t, const char* section, const char* key) {
  return t[section][key].value<std::string>().value_or("(absent)");
}

std::vector<double> reals_at(const toml::table& t, const char* section, const char* key) {
  std::vector<double> out;
  if (const auto* a = t[section][key].as_array())
    for (const auto& e : *a) out.push_back(e.value<double>().value_or(-1e300));
  return out;
}

TEST(CmlRun, ReadsEveryFieldOfTheFeaturesFile) {
  const CmlRun r = read_cml_run(features_run());
  EXPECT_FALSE(r.has_sbl_block);
  EXPECT_DOUBLE_EQ(r.hm_m, 8e-9);
  EXPECT_DOUBLE_EQ(r.pitch_rad, 1.2e-4);
  EXPECT_DOUBLE_EQ(r.roll_rad, -2e-6);
  EXPECT_EQ(r.radii_m, (std::vector<double>{0.02, 0.03}));
  EXPECT_EQ(r.skews_deg, (std::vector<double>{-2.5, 4.0}));
  EXPECT_EQ(r.rpms, (std::vector<double>{7200.0, 10000.0}));
  EXPECT_EQ(r.altitudes_m, (std::vector<double>{0.0}));
  EXPECT_DOUBLE_EQ(r.p0_Pa, 1e5);
  EXPECT_DOUBLE_EQ(r.mean_free_path_m, 65e-9);
  EXPECT_DOUBLE_EQ(r.viscosity_Pa_s, 1.81e-5);
  EXPECT_DOUBLE_EQ(r.f0_kg, 2.5e-3);
  EXPECT_DOUBLE_EQ(r.xf0_m, 1e-5);
  EXPECT_DOUBLE_EQ(r.yf0_m, -2e-6);
  EXPECT_DOUBLE_EQ(r.psa_rad, 1.5e-2);
  EXPECT_DOUBLE_EQ(r.rsa_rad, -1e-3);
  EXPECT_EQ(r.usestiff, 1);
  EXPECT_DOUBLE_EQ(r.xfs_uN_m, 0.4);
  EXPECT_DOUBLE_EQ(r.yfs_uN_m, -0.1);
  EXPECT_DOUBLE_EQ(r.skp_N_m_rad, 2e-5);
  EXPECT_DOUBLE_EQ(r.skr_N_m_rad, 1.5e-5);
  EXPECT_EQ(r.nx, 300);
  EXPECT_EQ(r.ny, 129);
  ASSERT_EQ(r.x_regions.size(), 2u);
  EXPECT_DOUBLE_EQ(r.x_regions[1].lower_m, 2e-3);
  ASSERT_EQ(r.y_regions.size(), 1u);
  EXPECT_DOUBLE_EQ(r.y_regions[0].amount, 2.0);
  EXPECT_EQ(r.imodel, 22);
  EXPECT_EQ(r.icmodel, 2);
  EXPECT_DOUBLE_EQ(r.asperity_sigma_m, 1e-9);
  EXPECT_DOUBLE_EQ(r.asperity_density_m2, 1e16);
  EXPECT_DOUBLE_EQ(r.imf_a_J, 2e-19);
  EXPECT_DOUBLE_EQ(r.imf_b_J_m6, 1e-76);
  EXPECT_DOUBLE_EQ(r.asperity_radius_m, 1e-8);
  EXPECT_DOUBLE_EQ(r.young_Pa, 1.5e11);
  EXPECT_DOUBLE_EQ(r.yield_Pa, 8e9);
  EXPECT_DOUBLE_EQ(r.friction, 0.25);
  EXPECT_DOUBLE_EQ(r.poisson, 0.28);
  // Additional parameters by name, in the file's own order.
  EXPECT_EQ(r.use_standard_air, 0);
  EXPECT_EQ(r.use_imf, 1);
  EXPECT_EQ(r.output_shear, 1);
  EXPECT_DOUBLE_EQ(r.humidity, 40.0);
  EXPECT_EQ(r.comments, "written by hand for hdisim's tests");
  EXPECT_EQ(r.line("hm"), 8);
  EXPECT_EQ(r.line("RPMs"), 17);
  EXPECT_EQ(r.line("f0"), 25);
  EXPECT_EQ(r.line("nx"), 30);
  EXPECT_EQ(r.line("x region 2"), 55);
  EXPECT_EQ(r.line("eyoung"), 68);
  EXPECT_EQ(r.line("use_imf"), 82);
  EXPECT_EQ(r.line("temperature"), 84);
}

// CML Air's reader decides from each label line's word count how much the record
// holds; icmodel = 3 is its old switch for the intermolecular force; a missing
// Additional Parameters section means CML's defaults (standard air on).
TEST(CmlRun, ReadsTheOlderLayoutsAsCmlAirDoes) {
  const CmlRun r = read_cml_run(cml_data() / "legacy" / "Run.dat");
  EXPECT_TRUE(r.has_sbl_block);
  EXPECT_EQ(r.radii_m, (std::vector<double>{0.025}));
  EXPECT_TRUE(r.altitudes_m.empty());
  EXPECT_DOUBLE_EQ(r.f0_kg, 3e-3);
  EXPECT_DOUBLE_EQ(r.xfs_uN_m, 0.5);
  EXPECT_EQ(r.usestiff, 0);
  EXPECT_DOUBLE_EQ(r.accommodation, 1.0);
  EXPECT_EQ(r.imodel, 1);
  EXPECT_EQ(r.icmodel, 0);
  EXPECT_EQ(r.use_imf, 1);
  EXPECT_TRUE(r.imf_from_icmodel);
  EXPECT_FALSE(r.has_imf_constants);
  EXPECT_DOUBLE_EQ(r.young_Pa, 1.1159e11);
  EXPECT_DOUBLE_EQ(r.potential_V, 0.0);
  EXPECT_EQ(r.use_standard_air, 1);
  EXPECT_TRUE(r.x_regions.empty());
}

TEST(CmlRun, WriteThenReadGivesTheSameValues) {
  for (const auto& file : {features_run(), cml_data() / "legacy" / "Run.dat", cml_data() / "femto_mtp" / "Run.dat"}) {
    SCOPED_TRACE(file.string());
    CmlRun a = read_cml_run(file);
    if (a.altitudes_m.empty()) a.altitudes_m = {0.0};
    const CmlRun b = parse_cml_run(write_cml_run(a), "rewritten.dat");
    EXPECT_EQ(b.istiff, a.istiff);
    EXPECT_EQ(b.isolv, a.isolv);
    EXPECT_EQ(b.iadpt, a.iadpt);
    EXPECT_EQ(b.hm_m, a.hm_m);
    EXPECT_EQ(b.pitch_rad, a.pitch_rad);
    EXPECT_EQ(b.roll_rad, a.roll_rad);
    EXPECT_EQ(b.radii_m, a.radii_m);
    EXPECT_EQ(b.skews_deg, a.skews_deg);
    EXPECT_EQ(b.rpms, a.rpms);
    EXPECT_EQ(b.altitudes_m, a.altitudes_m);
    EXPECT_EQ(b.p0_Pa, a.p0_Pa);
    EXPECT_EQ(b.mean_free_path_m, a.mean_free_path_m);
    EXPECT_EQ(b.viscosity_Pa_s, a.viscosity_Pa_s);
    EXPECT_EQ(b.f0_kg, a.f0_kg);
    EXPECT_EQ(b.xf0_m, a.xf0_m);
    EXPECT_EQ(b.yf0_m, a.yf0_m);
    EXPECT_EQ(b.psa_rad, a.psa_rad);
    EXPECT_EQ(b.rsa_rad, a.rsa_rad);
    EXPECT_EQ(b.usestiff, a.usestiff);
    EXPECT_EQ(b.xfs_uN_m, a.xfs_uN_m);
    EXPECT_EQ(b.yfs_uN_m, a.yfs_uN_m);
    EXPECT_EQ(b.emax, a.emax);
    EXPECT_EQ(b.skp_N_m_rad, a.skp_N_m_rad);
    EXPECT_EQ(b.skr_N_m_rad, a.skr_N_m_rad);
    EXPECT_EQ(b.nx, a.nx);
    EXPECT_EQ(b.ny, a.ny);
    ASSERT_EQ(b.x_regions.size(), a.x_regions.size());
    for (std::size_t k = 0; k < a.x_regions.size(); ++k) EXPECT_EQ(b.x_regions[k].upper_m, a.x_regions[k].upper_m);
    ASSERT_EQ(b.y_regions.size(), a.y_regions.size());
    EXPECT_EQ(b.imodel, a.imodel);
    EXPECT_EQ(b.akmax, a.akmax);
    EXPECT_EQ(b.accommodation, a.accommodation);
    EXPECT_EQ(b.mgnest, a.mgnest);
    EXPECT_EQ(b.icmodel, a.icmodel);
    EXPECT_EQ(b.asperity_sigma_m, a.asperity_sigma_m);
    EXPECT_EQ(b.asperity_density_m2, a.asperity_density_m2);
    EXPECT_EQ(b.imf_a_J, a.imf_a_J);
    EXPECT_EQ(b.imf_b_J_m6, a.imf_b_J_m6);
    EXPECT_EQ(b.asperity_radius_m, a.asperity_radius_m);
    EXPECT_EQ(b.young_Pa, a.young_Pa);
    EXPECT_EQ(b.yield_Pa, a.yield_Pa);
    EXPECT_EQ(b.potential_V, a.potential_V);
    EXPECT_EQ(b.friction, a.friction);
    EXPECT_EQ(b.poisson, a.poisson);
    EXPECT_EQ(b.output_shear, a.output_shear);
    EXPECT_EQ(b.use_imf, a.use_imf);
    EXPECT_EQ(b.use_standard_air, a.use_standard_air);
    EXPECT_EQ(b.do_humidity, a.do_humidity);
    EXPECT_EQ(b.temperature_C, a.temperature_C);
    EXPECT_EQ(b.humidity, a.humidity);
    EXPECT_EQ(b.comments, a.comments);
  }
}

// Every key and unit of the hand-written case, as the config text carries it.
TEST(CmlRun, ImportsContactAdhesionAndFrictionIntoPluginKeys) {
  const CmlImport imp = cml_to_config(read_cml_run(features_run()), read_cml_rail(features_rail()), "Rail.dat");
  const toml::table t = toml::parse(imp.toml);
  EXPECT_DOUBLE_EQ(real_at(t, "air", "pressure_Pa"), 1e5);  // use_standard_air = 0: the file's air
  EXPECT_DOUBLE_EQ(real_at(t, "air", "mean_free_path_m"), 65e-9);
  EXPECT_DOUBLE_EQ(real_at(t, "air", "viscosity_Pa_s"), 1.81e-5);
  EXPECT_DOUBLE_EQ(real_at(t, "disk", "rpm"), 7200.0);
  EXPECT_DOUBLE_EQ(real_at(t, "disk", "radius_m"), 0.02);
  EXPECT_DOUBLE_EQ(real_at(t, "disk", "skew_deg"), -2.5);
  EXPECT_EQ(t["grid"]["nx"].value<int64_t>().value_or(0), 305);  // CML Air runs 300 as 305
  EXPECT_EQ(t["grid"]["ny"].value<int64_t>().value_or(0), 129);
  EXPECT_EQ(reals_at(t, "grid", "refine_x_m"), (std::vector<double>{0.0009, 0.001}));
  EXPECT_EQ(reals_at(t, "grid", "refine_x_factor"), (std::vector<double>{4.0}));
  const auto by = reals_at(t, "grid", "refine_y_m");
  ASSERT_EQ(by.size(), 2u);
  EXPECT_NEAR(by[0], -1e-4, 1e-18);
  EXPECT_NEAR(by[1], 1e-4, 1e-18);
  EXPECT_DOUBLE_EQ(real_at(t, "attitude", "fh_m"), 8e-9);
  EXPECT_DOUBLE_EQ(real_at(t, "attitude", "roll_rad"), -2e-6);
  EXPECT_EQ(string_at(t, "slip", "model"), "wu_bogy_second");  // imodel 22
  EXPECT_EQ(string_at(t, "shear", "mean_free_path"), "ambient");
  EXPECT_DOUBLE_EQ(real_at(t, "suspension", "preload_N"), 2.5e-3 * 9.81);
  EXPECT_DOUBLE_EQ(real_at(t, "suspension", "load_x_offset_m"), 1e-5);
  EXPECT_DOUBLE_EQ(real_at(t, "suspension", "load_y_offset_m"), -2e-6);
  EXPECT_DOUBLE_EQ(real_at(t, "suspension", "pitch_torque_N_m"), 0.4e-6);
  EXPECT_DOUBLE_EQ(real_at(t, "suspension", "roll_torque_N_m"), -0.1e-6);
  EXPECT_EQ(t["suspension"]["use_static_angles"].value<bool>(), std::optional<bool>(true));
  EXPECT_DOUBLE_EQ(real_at(t, "suspension", "pitch_static_rad"), 1.5e-2);
  EXPECT_DOUBLE_EQ(real_at(t, "suspension", "roll_static_rad"), -1e-3);
  EXPECT_DOUBLE_EQ(real_at(t, "suspension", "pitch_stiffness_N_m_rad"), 2e-5);
  EXPECT_DOUBLE_EQ(real_at(t, "suspension", "roll_stiffness_N_m_rad"), 1.5e-5);
  // icmodel 2: Chang-Etsion-Bogy, CML's units are SI.
  EXPECT_EQ(string_at(t, "contact", "model"), "chang_etsion_bogy");
  EXPECT_DOUBLE_EQ(real_at(t, "contact", "asperity_height_std_m"), 1e-9);
  EXPECT_DOUBLE_EQ(real_at(t, "contact", "asperity_density_m2"), 1e16);
  EXPECT_DOUBLE_EQ(real_at(t, "contact", "asperity_radius_m"), 1e-8);
  EXPECT_DOUBLE_EQ(real_at(t, "contact", "youngs_modulus_Pa"), 1.5e11);
  EXPECT_DOUBLE_EQ(real_at(t, "contact", "poisson_ratio"), 0.28);
  EXPECT_DOUBLE_EQ(real_at(t, "contact", "yield_strength_Pa"), 8e9);
  EXPECT_EQ(string_at(t, "friction", "model"), "coulomb");
  EXPECT_DOUBLE_EQ(real_at(t, "friction", "friction_coefficient"), 0.25);
  // use_imf = 1 with a contact model on: CML drops the repulsive constant.
  EXPECT_EQ(string_at(t, "adhesion", "model"), "lennard_jones");
  EXPECT_DOUBLE_EQ(real_at(t, "adhesion", "hamaker_A_J"), 2e-19);
  EXPECT_DOUBLE_EQ(real_at(t, "adhesion", "repulsion_B_J_m6"), 0.0);
  EXPECT_EQ(imp.plugins, (std::map<std::string, std::string>{
                             {"adhesion", "lennard_jones"}, {"contact", "chang_etsion_bogy"}, {"friction", "coulomb"}}));
  const std::string f = features_run().string();
  ASSERT_EQ(imp.warnings.size(), 3u);
  EXPECT_EQ(imp.warnings[0], f + ":13: radii: the run file lists 2 radii and 2 rpms; only the first of each (r = 0.02 "
                                 "m, skew -2.5 deg, 7200 rpm) is imported");
  EXPECT_EQ(imp.warnings[1], f + ":30: nx: nx = 300: CML Air rounds its grid to 16k + 1 nodes, at least 33, and runs "
                                 "305; imported as 305");
  EXPECT_EQ(imp.warnings[2], f + ":55: CML x refinement region 2 [0.002, 0.003] m, amount 3 lies outside the slider; "
                                 "not imported");
  // Where each value came from, for messages about it.
  const CmlImportedKey* rpm = imp.find("disk.rpm");
  ASSERT_NE(rpm, nullptr);
  EXPECT_EQ(rpm->line, 17);
  EXPECT_EQ(rpm->field, "RPMs");
  EXPECT_EQ(imp.find("contact.youngs_modulus_Pa")->line, 68);
  EXPECT_EQ(imp.find("slider.length_m")->file, features_rail().string());
  EXPECT_EQ(imp.find("slider.length_m")->line, 3);
  // Without the plugin sections the text is still a config.
  const toml::table bare = toml::parse(imp.toml_without({"contact", "adhesion", "friction"}));
  EXPECT_FALSE(bare.contains("contact"));
  EXPECT_TRUE(bare.contains("suspension"));
}

TEST(CmlRun, OlderLayoutImportsWithCmlsDefaults) {
  const CmlImport imp =
      cml_to_config(read_cml_run(cml_data() / "legacy" / "Run.dat"), read_cml_rail(features_rail()), "Rail.dat");
  const toml::table t = toml::parse(imp.toml);
  EXPECT_NEAR(real_at(t, "air", "mean_free_path_m"), 68.6348e-9, 1e-13);  // no Additional Parameters: standard air
  EXPECT_EQ(string_at(t, "slip", "model"), "first_order");
  EXPECT_FALSE(t.contains("adhesion"));  // icmodel 3 without Hamaker constants: nothing to import
  ASSERT_EQ(imp.warnings.size(), 1u);
  EXPECT_NE(imp.warnings[0].find("gives no ConstantA and ConstantB"), std::string::npos) << imp.warnings[0];
}

// CML's user-defined law 1 + beta Kn + gamma Kn^2 (imodel 8) maps onto the plugin with
// those coefficients; other coefficients have none.
TEST(CmlRun, UserDefinedSlipLawMapsWhenItIsAKnownOne) {
  CmlRun run = read_cml_run(features_run());
  run.imodel = 8;
  run.beta = 4;
  run.gamma = 3;
  const CmlRailFile rail = read_cml_rail(features_rail());
  EXPECT_EQ(string_at(toml::parse(cml_to_config(run, rail, "r").toml), "slip", "model"), "wu_bogy_second");
  run.gamma = 2;
  const CmlImport other = cml_to_config(run, rail, "r");
  EXPECT_EQ(string_at(toml::parse(other.toml), "slip", "model"), "fukui_kaneko");
  EXPECT_NE(other.warnings.back().find("imodel = 8 (beta = 4.0, gamma = 2.0) has no hdisim plugin"),
            std::string::npos)
      << other.warnings.back();
}

TEST(CmlRun, ContactWithAZeroAsperityParameterIsNoContact) {
  CmlRun run = read_cml_run(features_run());
  run.asperity_radius_m = 0;
  const CmlImport imp = cml_to_config(run, read_cml_rail(features_rail()), "r");
  const toml::table t = toml::parse(imp.toml);
  EXPECT_FALSE(t.contains("contact"));
  EXPECT_FALSE(t.contains("friction"));
  EXPECT_NE(imp.warnings.back().find("CML Air computes no contact then"), std::string::npos);
}

TEST(CmlRun, GridNodesAsCmlAirRoundsThem) {
  EXPECT_EQ(cml_grid_nodes(401), 401);
  EXPECT_EQ(cml_grid_nodes(400), 401);
  EXPECT_EQ(cml_grid_nodes(300), 305);
  EXPECT_EQ(cml_grid_nodes(3), 33);
  EXPECT_EQ(cml_grid_nodes(5000), 993);
  EXPECT_EQ(cml_imodel("fukui_kaneko"), 3);
  EXPECT_EQ(cml_imodel("wu_bogy_first"), 11);
  EXPECT_EQ(cml_imodel("fk_wu_bogy"), -1);
  for (int m : {0, 1, 2, 3, 11, 22}) EXPECT_EQ(cml_imodel(cml_slip_model(m)), m);
}

std::string run_error(const std::string& text) {
  try {
    parse_cml_run(text, "bad_run.dat");
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "no error";
}

// One malformed variant per error class of the reader.
TEST(CmlRun, MalformedFilesNameFileLineAndField) {
  const std::string good = test::read_file(features_run());
  using test::replace_line;
  const struct {
    int line;
    const char* with;
    const char* message;
  } cases[] = {
      {25, "2.5x    1.0E-005    -2.0E-006   1.5E-002    -1.0E-003   1",
       "bad_run.dat:25: Load Parameters (f0 xf0 yf0 psa rsa usestiff): expected a number, got '2.5x'"},
      {25, "2.5E-003    1.0E-005    -2.0E-006   1.5E-002    -1.0E-003   0.5",
       "bad_run.dat:25: usestiff: expected an integer, got 0.5"},
      {30, " 300", "bad_run.dat:31: Grid Control (nx ny): expected a number, got 'nsx'"},
      {30, " 300    0", "bad_run.dat:30: Grid Control (nx ny): expected integers in [1, 100000], got 0"},
      {11, " 0    1    1    0",
       "bad_run.dat:11: Runs (irad irpm ialt sort): expected at least one radius and one rpm (irad, irpm >= 1), got "
       "irad = 0, irpm = 1"},
      {11, " 2    1E+12    1    0",
       "bad_run.dat:11: Runs (irad irpm ialt sort): expected counts >= 0 that the rest of the section can hold (at "
       "most 11), got 1000000000000"},
      {52, "1.5", "bad_run.dat:52: Mesh Refinement in X Direction (numRegions): expected integers in [0, 4], got 1.5"},
      {63, " 2    22.5    1.0E-008    6.0E+000    6.0E+000    1.0E+000   4",
       "bad_run.dat:63: imodel: expected an integer, got 22.5"},
      {82, "  0   1", "bad_run.dat:82: Additional Parameters: expected one value per name (3: use_standard_air   "
                      "use_imf   output_shear), got 2 values"},
      {82, "  0   on   1", "bad_run.dat:82: Additional Parameters (use_standard_air   use_imf   output_shear): expected "
                           "a number, got 'on'"},
      {82, "  0   0.5   1", "bad_run.dat:82: use_imf: expected an integer (0 = off, 1 = on), got 0.5"},
  };
  for (const auto& c : cases) EXPECT_EQ(run_error(replace_line(good, c.line, c.with)), c.message);
  std::string no_load = good;
  no_load.replace(no_load.find("***************Load Parameters***************"), 45, "Load Parameters");
  EXPECT_EQ(run_error(no_load),
            "bad_run.dat: Load Parameters: missing section '***Load Parameters***': is this a CML Air run file "
            "(Run.dat)?");
  EXPECT_EQ(run_error(good.substr(0, good.find("  25.000000"))),
            "bad_run.dat:83: Additional Parameters: expected a line of values below the names 'temperature    "
            "do_humidity    humidity', got the end of the section");
}

// CML's standard air (mult.f90, setAlt), checked against values that do not come from
// its formulas: at 25 C and sea level the figures the project used before it had them
// (68.63 nm, 1.8372e-5 Pa s, from the literature), at 1000 m the U.S. Standard Atmosphere 1976
// pressure (89 874.6 Pa), and the kinetic-theory scaling lambda ~ T / p.
TEST(CmlRun, StandardAirFollowsCmlsFormulas) {
  std::string text = test::replace_line(test::read_file(features_run()), 82, "  1                  1         1");
  const CmlAir sea = cml_air(parse_cml_run(text, "std.dat"));
  EXPECT_EQ(sea.pressure_Pa, 101325.0);
  EXPECT_NEAR(sea.viscosity_Pa_s, 1.8372e-5, 3e-5 * 1.8372e-5);  // 5 digits
  EXPECT_NEAR(sea.mean_free_path_m, 68.63e-9, 1e-4 * 68.63e-9);
  EXPECT_EQ(sea.altitude_m, 0.0);

  // 60 C at 1000 m (the lowest of the two altitudes: CML sorts them and runs the first).
  text = test::replace_line(text, 11, " 2             2              2              0");
  text = test::replace_line(text, 19, "   3.0000E+003  1.0000E+003");
  text = test::replace_line(text, 84, "  60.0      0              40.000000");
  const CmlAir warm = cml_air(parse_cml_run(text, "warm.dat"));
  EXPECT_EQ(warm.altitude_m, 1000.0);
  EXPECT_NEAR(warm.pressure_Pa, 89874.6, 2.0);
  const double T25 = 298.15, T60 = 333.15;
  EXPECT_NEAR(warm.viscosity_Pa_s / sea.viscosity_Pa_s, std::pow(T60 / T25, 1.5) * (T25 + 110.4) / (T60 + 110.4), 1e-12);
  EXPECT_NEAR(warm.mean_free_path_m / sea.mean_free_path_m, (T60 / T25) * (sea.pressure_Pa / warm.pressure_Pa), 1e-12);

  text = test::replace_line(text, 19, "   5.0000E+004  1.0000E+005");
  try {
    cml_air(parse_cml_run(text, "high.dat"));
    FAIL() << "no error";
  } catch (const GeometryError& e) {
    EXPECT_EQ(e.line(), 19);
    EXPECT_NE(std::string(e.what()).find("high.dat:19: altitudes: use_standard_air = 1 at altitude 50000 m: CML's "
                                         "barometric formula holds below 44.3 km"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hdisim
