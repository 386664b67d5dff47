// The system shall list every loaded plugin with its declarations (`plugins`),
// validate a config without running it (`check`), and tabulate any slip plugin as
// CSV D,Qp,Qbar (`inspect slip`), each with the documented exit codes.
#include <gtest/gtest.h>

#include <cmath>

#include "cli_test_support.hpp"

namespace fs = std::filesystem;
using cli_test::kFixturePlugins;
using cli_test::run;

namespace {

const std::string kFixtureSlip = fs::canonical(kFixturePlugins / "libfixture_slip.so").string();

fs::path write_config(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(HDISIM_BINARY_DIR) / "tests" / "cli_files";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

std::vector<std::vector<double>> csv_rows(const std::string& text, std::string* header) {
  std::istringstream in(text);
  std::getline(in, *header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

const double kKn1 = 0.5 * std::sqrt(M_PI);  // Kn at D = 1

}  // namespace

TEST(CliPlugins, ListsMetadataAndEveryParameter) {
  const auto r = run({"plugins", "--plugin-path", kFixturePlugins.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("slip fixture_linear 2.1.0\n"
                       "  Test fixture: Qbar = f (1 + scale Kn^order).\n"
                       "  library: " + kFixtureSlip + "\n"
                       "  parameters:\n"
                       "    scale (real, 1) default 6, >= 0: Coefficient of Kn^order.\n"
                       "    order (integer, 1) default 1, in [1, 3]: Power of Kn.\n"
                       "    mode (string, 1) default \"plain\", one of {plain, doubled}: Overall factor: plain (1) or "
                       "doubled (2).\n"
                       "    report_spacing (boolean, 1) default false: Return Qbar = h / 1 nm instead of the law.\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("contact fixture_penalty 1.0.0\n"), std::string::npos);
  EXPECT_NE(r.out.find("    stiffness_Pa_m (real, Pa/m) required, > 0: Penalty stiffness (required).\n"),
            std::string::npos);
  // Built-in plugins come from the folder next to the binary.
  EXPECT_NE(r.out.find("suspension linear "), std::string::npos);
  EXPECT_NE(r.out.find("  library: " + (fs::path(HDISIM_PLUGIN_DIR) / "libhdisim_suspension_linear.so").string()),
            std::string::npos);
}

TEST(CliPlugins, KindFilterAndEnvironmentPath) {
  const auto r = run({"plugins", "--kind", "contact"}, "HDISIM_PLUGIN_PATH=" + kFixturePlugins.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // The fixture beside the built-in contact models, nothing of another kind.
  EXPECT_NE(r.out.find("\ncontact fixture_penalty 1.0.0\n"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.rfind("contact ", 0), 0u) << r.out;
  EXPECT_EQ(r.out.find("slip "), std::string::npos);
  const auto bad = run({"plugins", "--kind", "slpi"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err.rfind("hdisim plugins: unknown kind 'slpi'; did you mean 'slip'? kinds: adhesion, ", 0), 0u)
      << bad.err;
}

TEST(CliCheck, ValidConfigPrintsOkAndTheChosenPlugins) {
  const auto file = write_config("ok.toml", "[slip]\nmodel = \"fixture_linear\"\nscale = 2\n");
  const auto r = run({"check", file.string(), "--plugin-path", kFixturePlugins.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, file.string() +
                       ": ok\nplugins: slip=fixture_linear suspension=linear contact=off adhesion=off friction=off "
                       "disk_profile=off\n");
  EXPECT_EQ(r.err, "");
}

TEST(CliCheck, DefaultSlipModelIsTheBuiltinFukuiKaneko) {
  const auto file = write_config("empty.toml", "");
  const auto r = run({"check", file.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, file.string() +
                       ": ok\nplugins: slip=fukui_kaneko suspension=linear contact=off adhesion=off friction=off "
                       "disk_profile=off\n");
}

TEST(CliCheck, ConfigErrorsExitOneWithTheLocatedMessage) {
  const auto file = write_config("bad.toml", "[slip]\nmodel = \"fixture_linear\"\nscael = 2\n");
  auto r = run({"check", file.string(), "--plugin-path", kFixturePlugins.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, file.string() +
                       ":3:1: error: [slip] unknown key 'scael'; did you mean 'scale'? valid keys: mode, model, "
                       "order, report_spacing, scale\n");
  const auto good = write_config("good.toml", "[disk]\nrpm = 5400\n");
  r = run({"check", good.string(), "--set", "disk.rpm=fast"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "--set disk.rpm=fast: error: [disk] rpm: expected a real, got string \"fast\"\n");
  r = run({"check", (file.parent_path() / "absent.toml").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, (file.parent_path() / "absent.toml").string() + ": error: cannot read the config file: no such file\n");
}

TEST(CliCheck, PluginConstructorErrorsAreReported) {
  const auto file = write_config("refused.toml", "[slip]\nmodel = \"fixture_linear\"\nmode = \"doubled\"\norder = 3\n");
  const auto r = run({"check", file.string(), "--plugin-path", kFixturePlugins.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "hdisim check: error: slip plugin 'fixture_linear' (" + kFixtureSlip +
                       ") refused its parameters: mode \"doubled\" needs order <= 2\n");
}

TEST(CliCheck, OutputOptionIsAStringEvenWhenItLooksLikeANumber) {
  const auto file = write_config("out.toml", "[output]\ndir = 5\n");
  auto r = run({"check", file.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, file.string() + ":2:7: error: [output] dir: expected a string, got integer 5\n");
  r = run({"check", file.string(), "-o", "123"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(CliInspect, PrintsDQpQbarForEachD) {
  const auto r = run({"inspect", "slip", "fixture_linear", "--D", "0.5,1,2", "--plugin-path", kFixturePlugins.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  const auto rows = csv_rows(r.out, &header);
  EXPECT_EQ(header, "D,Qp,Qbar");
  ASSERT_EQ(rows.size(), 3u);
  const double d[] = {0.5, 1, 2};
  for (std::size_t k = 0; k < 3; ++k) {
    const double qbar = 1 + 6 * kKn1 / d[k];
    ASSERT_EQ(rows[k].size(), 3u);
    EXPECT_EQ(rows[k][0], d[k]);
    EXPECT_NEAR(rows[k][2], qbar, 1e-13 * qbar);
    EXPECT_NEAR(rows[k][1], qbar * d[k] / 6, 1e-13 * qbar);
  }
}

TEST(CliInspect, SetsPluginParameters) {
  const auto r = run({"inspect", "slip", "fixture_linear", "--D", "1", "--set", "mode=doubled", "--set",
                      "slip.order=2", "--plugin-path", kFixturePlugins.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  const auto rows = csv_rows(r.out, &header);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NEAR(rows[0][2], 2 * (1 + 6 * kKn1 * kKn1), 1e-13);
}

TEST(CliInspect, PassesTheSpacingAtAmbientPressure) {
  // h = 2 D lambda / sqrt(pi), lambda = 63.5 nm; the fixture returns h in nm.
  const auto r = run({"inspect", "slip", "fixture_linear", "--D", "0.01,3", "--set", "report_spacing=true",
                      "--plugin-path", kFixturePlugins.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  const auto rows = csv_rows(r.out, &header);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_NEAR(rows[0][2], 2 * 0.01 * 63.5 / std::sqrt(M_PI), 1e-12);
  EXPECT_NEAR(rows[1][2], 2 * 3 * 63.5 / std::sqrt(M_PI), 1e-10);
}

TEST(CliInspect, BuiltinSlipPlugin) {
  // Burgdorfer's first-order law, Qbar = 1 + 6 Kn: the built-in plugins/slip/first_order.
  const auto r = run({"inspect", "slip", "first_order", "--D", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  const auto rows = csv_rows(r.out, &header);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NEAR(rows[0][2], 1 + 6 * kKn1, 1e-12);
}

TEST(CliInspect, Errors) {
  const std::string path = kFixturePlugins.string();
  auto r = run({"inspect", "slip", "fixture_linear", "--set", "scale=abc", "--plugin-path", path});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "--set slip.scale=abc: error: [slip] scale: expected a real, got string \"abc\"\n");
  r = run({"inspect", "slip", "fixture_lin", "--plugin-path", path});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("hdisim inspect: error: unknown slip model 'fixture_lin'; did you mean 'fixture_linear'? "
                        "valid slip models: ",
                        0),
            0u)
      << r.err;
  r = run({"inspect", "slip", "fixture_linear", "--D", "0.1,x", "--plugin-path", path});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "hdisim inspect: --D: 'x' is not a number (expected e.g. --D 0.01,0.1,1,10,100)\n"
                   "(see `hdisim inspect --help`)\n");
  r = run({"inspect", "slip", "fixture_linear", "--D", "0,1", "--plugin-path", path});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "hdisim inspect: error: --D: every value must be a finite number > 0, got 0\n");
  r = run({"inspect", "slpi", "fixture_linear"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "hdisim inspect: unknown kind 'slpi'; did you mean 'slip'? supported: slip, adhesion, contact, friction, disk_profile\n"
                   "(see `hdisim inspect --help`)\n");
}

TEST(CliDocs, ConfigurationReferenceInDocsIsUpToDate) {
  const auto r = run({"docs", "config"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string committed = cli_test::slurp(fs::path(HDISIM_SOURCE_DIR) / "docs" / "configuration.md");
  // On failure, regenerate: build/bin/hdisim docs config > docs/configuration.md
  EXPECT_EQ(committed, r.out) << "docs/configuration.md is stale; regenerate it with `hdisim docs config`";
  EXPECT_NE(r.out.find("### [air]\n"), std::string::npos);
  EXPECT_NE(r.out.find("| `pressure_Pa` | real | Pa | `101325` | > 0 | Ambient pressure p_a. |\n"), std::string::npos);
}
