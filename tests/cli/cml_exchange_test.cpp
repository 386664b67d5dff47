// `hdisim import cml` and `hdisim export cml` on files the project wrote itself
// (tests/data/cml): round trips import -> export -> import, the check of what the
// importer writes (a refused value is reported at its CML line), what export refuses,
// and that neither command writes over its inputs.
#include <gtest/gtest.h>

#include <toml++/toml.h>

#include <cmath>

#include "cli_test_support.hpp"
#include "cml_test_support.hpp"
#include "hdisim/cml/cml_exchange.hpp"
#include "hdisim/geometry/cml_rail.hpp"
#include "hdisim/geometry/geometry_error.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace hdisim {
namespace {

namespace fs = std::filesystem;
using cli_test::run;
using cli_test::slurp;

const fs::path kExchangeData = fs::path(HDISIM_SOURCE_DIR) / "tests" / "data" / "cml";

PluginRegistry registry() {
  PluginRegistry r;
  r.scan(HDISIM_PLUGIN_DIR);
  return r;
}

// The test data of the exporter is what the exporter writes today.
TEST(CmlExport, TestDataIsAFreshExportOfItsConfig) {
  const fs::path out = cli_test::fresh_dir("cml_exchange_fresh", true);
  const auto r = run({"export", "cml", (kExchangeData / "femto_mtp_fk.toml").string(), "-o", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(out / "Rail.dat"), slurp(kExchangeData / "femto_mtp" / "Rail.dat"))
      << "regenerate tests/data/cml/femto_mtp (tests/data/cml/femto_mtp_fk.toml says how)";
  EXPECT_EQ(slurp(out / "Run.dat"), slurp(kExchangeData / "femto_mtp" / "Run.dat"));
  EXPECT_NE(r.err.find("note: [shear] mean_free_path = \"local\""), std::string::npos) << r.err;
}

std::map<std::string, std::string> flat(const toml::table& t) {
  std::map<std::string, std::string> out;
  for (const auto& [s, sec] : t)
    if (const auto* tab = sec.as_table())
      for (const auto& [k, v] : *tab) {
        std::ostringstream os;
        if (auto d = v.value<double>(); d && !v.is_boolean()) os.precision(17), os << *d;
        else if (const auto* a = v.as_array())
          for (const auto& e : *a) os << e.value<double>().value_or(0) << ",";
        else if (auto str = v.value<std::string>()) os << *str;
        else if (auto b = v.value<bool>()) os << *b;
        out[std::string(s.str()) + "." + std::string(k.str())] = os.str();
      }
  return out;
}

// import -> export -> import: the second config has the first's values (the rail file
// named differently, nothing else), and the exported rail file has the same geometry
// node by node.
void round_trip(const fs::path& run_file, const fs::path& rail_file) {
  SCOPED_TRACE(run_file.string());
  PluginRegistry reg = registry();
  const fs::path dir = cli_test::fresh_dir("cml_exchange_round_trip", true);
  const CmlImport first = cml_to_config(read_cml_run(run_file), read_cml_rail(rail_file), rail_file.string());
  const RunConfig cfg = test::imported_config(first, dir / "first.toml", reg);
  const CmlExport e = cml_from_config(cfg, reg);
  write_cml_files(e, dir / "cml", false, {});
  const CmlImport second =
      cml_to_config(read_cml_run(dir / "cml" / "Run.dat"), read_cml_rail(dir / "cml" / "Rail.dat"), rail_file.string());
  auto a = flat(toml::parse(first.toml)), b = flat(toml::parse(second.toml));
  for (const auto& [k, v] : a) {
    const auto it = b.find(k);
    ASSERT_NE(it, b.end()) << k << " lost on the way";
    const double x = std::atof(v.c_str()), y = std::atof(it->second.c_str());
    if (std::isfinite(x) && x != 0 && v.find_first_not_of("0123456789.e+-") == std::string::npos)
      EXPECT_NEAR(y, x, 1e-14 * std::abs(x)) << k;
    else
      EXPECT_EQ(it->second, v) << k;
  }
  EXPECT_EQ(a.size(), b.size());
  const CmlRailGeometry ga(read_cml_rail(rail_file)), gb(read_cml_rail(dir / "cml" / "Rail.dat"));
  std::size_t differ = 0;
  for (int i = 0; i <= 200; ++i)
    for (int j = 0; j <= 160; ++j) {
      const double x = ga.length_m() * i / 200, y = ga.width_m() * j / 160;
      differ += ga.depth_cml_m(x, y) != gb.depth_cml_m(x, y);
    }
  EXPECT_EQ(differ, 0u);
}

TEST(CmlExport, ImportExportImportKeepsEveryValue) {
  round_trip(kExchangeData / "femto_mtp" / "Run.dat", kExchangeData / "femto_mtp" / "Rail.dat");
  round_trip(kExchangeData / "features" / "Run.dat", kExchangeData / "features" / "Rail.dat");
  round_trip(kExchangeData / "legacy" / "Run.dat", kExchangeData / "features" / "Rail.dat");
}

// The run values as CML reads them back: units converted, y bands from the ID edge.
TEST(CmlExport, RunValuesInCmlsUnits) {
  PluginRegistry reg = registry();
  const RunConfig cfg = load_config(run_schema(), kExchangeData / "femto_mtp_fk.toml", {}, reg);
  const CmlExport e = cml_from_config(cfg, reg);
  const CmlRun back = parse_cml_run(write_cml_run(e.run), "Run.dat");
  EXPECT_DOUBLE_EQ(back.f0_kg, 0.0147 / 9.81);
  EXPECT_EQ(back.rpms, (std::vector<double>{10000.0}));
  EXPECT_EQ(back.radii_m, (std::vector<double>{0.0229}));
  EXPECT_EQ(back.imodel, 3);
  EXPECT_EQ(back.use_standard_air, 0);
  EXPECT_EQ(back.mean_free_path_m, 63.5e-9);
  EXPECT_EQ(back.nx, 257);
  ASSERT_EQ(back.y_regions.size(), 1u);
  EXPECT_NEAR(back.y_regions[0].lower_m, 0.29e-3, 1e-18);  // -0.06 mm from the centre line
  EXPECT_NEAR(back.y_regions[0].upper_m, 0.41e-3, 1e-18);
  EXPECT_EQ(back.y_regions[0].amount, 2.0);
  EXPECT_EQ(back.icmodel, 0);
  EXPECT_EQ(back.use_imf, 0);
}

TEST(CmlExport, RefusesWhatCmlCannotExpressAtTheConfigLine) {
  const fs::path out = cli_test::fresh_dir("cml_exchange_refused", true);
  auto r = run({"export", "cml", (fs::path(HDISIM_SOURCE_DIR) / "configs" / "femto_mtp.toml").string(), "-o",
                out.string()});
  EXPECT_EQ(r.exit_code, 1);
  int model_line = 0;  // where the config chooses its slip model
  {
    std::ifstream config(fs::path(HDISIM_SOURCE_DIR) / "configs" / "femto_mtp.toml");
    std::string line;
    for (int n = 1; std::getline(config, line); ++n)
      if (line.rfind("model = \"fk_wu_bogy\"", 0) == 0) model_line = n;
  }
  EXPECT_NE(r.err.find("femto_mtp.toml:" + std::to_string(model_line) +
                       ": [slip] model: CML Air's files cannot express this: CML Air has no such "
                       "slip model: expected one of continuum, first_order, second_order, fukui_kaneko, "
                       "wu_bogy_first, wu_bogy_second (CML imodel 0, 1, 2, 3, 11, 22), got \"fk_wu_bogy\"; choose one "
                       "of them (e.g. --set slip.model=fukui_kaneko)"),
            std::string::npos)
      << r.err;
  // CML's own laws, each one --set away in the config: then it can.
  r = run({"export", "cml", (fs::path(HDISIM_SOURCE_DIR) / "configs" / "femto_mtp.toml").string(), "--set",
           "slip.model=fukui_kaneko", "--set", "contact.model=greenwood_williamson", "--set",
           "adhesion.model=lennard_jones", "-o", out.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "Run.dat"));
  fs::remove(out / "Run.dat");
  fs::remove(out / "Rail.dat");
  EXPECT_FALSE(fs::exists(out / "Run.dat"));
  r = run({"export", "cml", (kExchangeData / "femto_mtp_fk.toml").string(), "--set", "slip.table=fit1990", "-o",
           out.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("[slip] table: CML Air's files cannot express this: CML Air interpolates a table of the exact "
                       "Fukui-Kaneko solution: expected \"exact\", got \"fit1990\""),
            std::string::npos)
      << r.err;
  r = run({"export", "cml", (kExchangeData / "femto_mtp_fk.toml").string(), "--set", "grid.nx=300", "-o", out.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("note: [grid] nx = 300: CML Air rounds it to 16k + 1 nodes (at least 33) and runs 305"),
            std::string::npos)
      << r.err;
}

TEST(CmlExport, NeverWritesOverItsInputsAndNeedsForceForExistingFiles) {
  const fs::path dir = cli_test::fresh_dir("cml_exchange_protect", true);
  // A config whose ABS is DIR/Rail.dat: exporting into DIR would overwrite it.
  fs::copy_file(kExchangeData / "features" / "Rail.dat", dir / "Rail.dat");
  std::string cfg = "[slider]\nlength_m = 1e-3\nwidth_m = 0.8e-3\nabs = \"Rail.dat\"\n";
  std::ofstream(dir / "case.toml") << cfg;
  auto r = run({"export", "cml", (dir / "case.toml").string(), "-o", dir.string(), "--force"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("Rail.dat: -o: refusing to write over an input ("), std::string::npos) << r.err;
  const fs::path out = dir / "out";
  r = run({"export", "cml", (dir / "case.toml").string(), "-o", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run({"export", "cml", (dir / "case.toml").string(), "-o", out.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("Rail.dat: -o: the file exists; pass --force to overwrite it"), std::string::npos) << r.err;
  r = run({"export", "cml", (dir / "case.toml").string(), "-o", out.string(), "--force"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(CmlImport, WritesAConfigTheCheckerTakesNamingTheRailFileRelatively) {
  const fs::path dir = cli_test::fresh_dir("cml_exchange_import", true);
  const fs::path config = dir / "sub" / "mtp.toml";
  fs::create_directories(config.parent_path());
  auto r = run({"import", "cml", (kExchangeData / "femto_mtp" / "Run.dat").string(), (kExchangeData / "femto_mtp" / "Rail.dat").string(),
                "-o", config.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(0 warnings)"), std::string::npos) << r.out;
  const toml::table t = toml::parse_file(config.string());
  const std::string abs = t["slider"]["abs"].value<std::string>().value_or("");
  EXPECT_TRUE(fs::path(abs).is_relative()) << abs;
  EXPECT_TRUE(fs::exists(config.parent_path() / abs)) << abs;
  r = run({"check", config.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// The importer checks what it writes as `check` would, and reports a refused value at
// the line of the CML file that holds it.
TEST(CmlImport, RefusedValuesAreReportedAtTheirCmlLine) {
  const fs::path dir = cli_test::fresh_dir("cml_exchange_refused_import", true);
  const std::string good = slurp(kExchangeData / "femto_mtp" / "Run.dat");
  const auto bad_run = [&](int line, const std::string& with) {
    std::string text = good;
    std::size_t start = 0;
    for (int k = 1; k < line; ++k) start = text.find('\n', start) + 1;
    text.replace(start, text.find('\n', start) - start, with);
    std::ofstream(dir / "Run.dat") << text;
    return run({"import", "cml", (dir / "Run.dat").string(), (kExchangeData / "femto_mtp" / "Rail.dat").string(), "-o",
                (dir / "out.toml").string(), "--force"});
  };
  auto r = bad_run(17, "-1e+04");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find((dir / "Run.dat").string() + ":17: RPMs: hdisim cannot run this value: [disk] rpm: expected "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("got -10000"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out.toml"));
  r = bad_run(15, "60");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(":15: skews: hdisim cannot run this value: [disk] skew_deg: expected "), std::string::npos)
      << r.err;
  r = bad_run(22, "1.01325e+05    -6.35e-08    1.806e-05");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(":22: al: hdisim cannot run this value: [air] mean_free_path_m: expected "), std::string::npos)
      << r.err;
  // A 3 x 3 grid is what CML Air runs as 33 x 33: imported so, with a warning.
  r = bad_run(30, "3 3");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(":30: nx: nx = 3: CML Air rounds its grid to 16k + 1 nodes, at least 33, and runs 33"),
            std::string::npos)
      << r.err;
  EXPECT_NE(slurp(dir / "out.toml").find("nx = 33"), std::string::npos);
}

TEST(CmlImport, NeverWritesOverItsInputsAndNeedsForceForAnExistingConfig) {
  const fs::path dir = cli_test::fresh_dir("cml_exchange_protect_import", true);
  fs::copy_file(kExchangeData / "femto_mtp" / "Run.dat", dir / "Run.dat");
  fs::copy_file(kExchangeData / "femto_mtp" / "Rail.dat", dir / "Rail.dat");
  const std::string run_file = (dir / "Run.dat").string(), rail_file = (dir / "Rail.dat").string();
  const std::string rail_before = slurp(dir / "Rail.dat");
  for (const std::string& target : {rail_file, run_file, (dir / "." / "Rail.dat").string()}) {
    auto r = run({"import", "cml", run_file, rail_file, "-o", target, "--force"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("refusing to write over the CML"), std::string::npos) << r.err;
  }
  EXPECT_EQ(slurp(dir / "Rail.dat"), rail_before);
  const std::string config = (dir / "case.toml").string();
  auto r = run({"import", "cml", run_file, rail_file, "-o", config});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run({"import", "cml", run_file, rail_file, "-o", config});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("case.toml: -o: the file exists; pass --force to overwrite it, or choose another -o"),
            std::string::npos)
      << r.err;
  r = run({"import", "cml", run_file, rail_file, "-o", config, "--force"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// The contact, adhesion and friction plugins come from another part of the project;
// without them the import still writes those sections, and says it could not check them.
TEST(CmlImport, NewPhysicsSectionsAreWrittenAndCheckedWhenTheirPluginsExist) {
  const fs::path dir = cli_test::fresh_dir("cml_exchange_physics", true);
  const auto r = run({"import", "cml", (kExchangeData / "features" / "Run.dat").string(),
                      (kExchangeData / "features" / "Rail.dat").string(), "-o", (dir / "f.toml").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const toml::table t = toml::parse_file((dir / "f.toml").string());
  EXPECT_EQ(t["contact"]["model"].value<std::string>().value_or(""), "chang_etsion_bogy");
  EXPECT_EQ(t["adhesion"]["model"].value<std::string>().value_or(""), "lennard_jones");
  EXPECT_EQ(t["friction"]["model"].value<std::string>().value_or(""), "coulomb");
  PluginRegistry reg = registry();
  for (const char* kind : {"contact", "adhesion", "friction"}) {
    const std::string model = t[kind]["model"].value<std::string>().value_or("");
    const bool missing = reg.find(kind, model) == nullptr;
    EXPECT_EQ(r.err.find("[" + std::string(kind) + "] model = \"" + model + "\": this build has no such plugin") !=
                  std::string::npos,
              missing)
        << r.err;
  }
}

}  // namespace
}  // namespace hdisim
