// The air-bearing commands end to end through the real binary: `hdisim pressure` and
// `hdisim steady` on the micro-trailing-pad slider (coarse grid to stay quick), their
// result files, and how they fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <string>

#include "cli_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using cli_test::run;
using cli_test::slurp;

// The number after "key": in a JSON text (our writer puts one key per line).
double json_number(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\": ([-+0-9.eE]+)")))
    ADD_FAILURE() << "no number for " << key << " in\n" << json;
  return m.empty() ? 0.0 : std::stod(m[1]);
}

std::string first_line(const fs::path& p) {
  const std::string s = slurp(p);
  return s.substr(0, s.find('\n'));
}

std::size_t line_count(const fs::path& p) {
  const std::string s = slurp(p);
  return std::size_t(std::count(s.begin(), s.end(), '\n'));
}

// The config's slider out of contact (no contact, adhesion or friction, 1.5 g) on a coarse grid.
const std::vector<std::string> kRunCoarse = {"--set", "grid.nx=97",           "--set", "grid.ny=81",
                                          "--set", "output.plots=false",   "--set", "contact.model=none",
                                          "--set", "adhesion.model=none",  "--set", "friction.model=none",
                                          "--set", "suspension.preload_N=0.0147"};

std::vector<std::string> run_args(std::vector<std::string> a, const std::vector<std::string>& more = {}) {
  a.insert(a.end(), kRunCoarse.begin(), kRunCoarse.end());
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

TEST(RunCommands, SteadyBalancesThePreloadAndWritesItsFiles) {
  const auto dir = cli_test::fresh_dir("run_test_steady");
  const auto r = run(run_args({"steady", cli_test::kFemtoConfig, "-o", dir.string()}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("converged after"), std::string::npos) << r.out;
  const std::string json = slurp(dir / "steady.json");
  EXPECT_NE(json.find("\"converged\": true"), std::string::npos);
  // The config's preload is 0.0147 N; the steady tolerance is 1e-5 of it.
  EXPECT_NEAR(json_number(json, "air_load_N") / 0.0147, 1.0, 2e-5);
  const double fh = json_number(json, "fh_min_m"), pitch = json_number(json, "pitch_rad");
  EXPECT_GT(fh, 2e-9);  // a flying slider: about 4 nm minimum spacing on this grid
  EXPECT_LT(fh, 10e-9);
  EXPECT_GT(pitch, 100e-6);
  EXPECT_LT(pitch, 300e-6);
  EXPECT_GT(json_number(json, "fh_min_m"), 0.0);
  EXPECT_EQ(first_line(dir / "steady_history.csv"),
            "iteration_1,fh_m,pitch_rad,roll_rad,force_error_1,pitch_moment_error_1,roll_moment_error_1,"
            "reynolds_iterations_1,step_fraction_1");
  EXPECT_EQ(first_line(dir / "steady_fields.csv"), "x_m,y_m,p_Pa,p_gauge_Pa,h_m,depth_m,shear_x_Pa,shear_y_Pa");
  EXPECT_EQ(line_count(dir / "steady_fields.csv"), 97u * 81u + 1u);
  fs::remove_all(dir);
}

TEST(RunCommands, PressureReportsLoadAndFieldsAtTheFixedAttitude) {
  const auto dir = cli_test::fresh_dir("run_test_pressure");
  const auto r = run(run_args({"pressure", cli_test::kFemtoConfig, "-o", dir.string()},
                          {"--set", "attitude.fh_m=12e-9", "--set", "attitude.pitch_rad=1.8e-4"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string json = slurp(dir / "pressure.json");
  const double load = json_number(json, "load_N");
  EXPECT_GT(load, 0.005);  // a 12 nm femto bearing carries grams, not milligrams
  EXPECT_LT(load, 0.1);
  EXPECT_GT(json_number(json, "iterations"), 0.0);
  EXPECT_LT(json_number(json, "residual"), 1e-8);  // the [solver] tolerance
  // Closer means more lift: the same slider at 10 nm carries more.
  const auto dir2 = cli_test::fresh_dir("run_test_pressure_closer");
  ASSERT_EQ(run(run_args({"pressure", cli_test::kFemtoConfig, "-o", dir2.string()},
                     {"--set", "attitude.fh_m=10e-9", "--set", "attitude.pitch_rad=1.8e-4"}))
                .exit_code,
            0);
  EXPECT_GT(json_number(slurp(dir2 / "pressure.json"), "load_N"), load * 1.05);
  fs::remove_all(dir);
  fs::remove_all(dir2);
}

TEST(RunCommands, PressureThatDoesNotConvergeFailsWithItsHistoryAndWritesNothing) {
  const auto dir = cli_test::fresh_dir("run_test_pressure_fail");
  const auto r = run(run_args({"pressure", cli_test::kFemtoConfig, "-o", dir.string()},
                          {"--set", "solver.max_iterations=1", "--set", "solver.grid_sequencing=false"}));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("did not converge in 1 Newton iterations"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("history"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "pressure.json"));
  fs::remove_all(dir);
}

TEST(RunCommands, SteadyThatDoesNotConvergeSaysSoAndWritesNoResult) {
  const auto dir = cli_test::fresh_dir("run_test_steady_fail");
  const auto r = run(run_args({"steady", cli_test::kFemtoConfig, "-o", dir.string()}, {"--set", "steady.max_iterations=1"}));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("steady attitude did not converge in 1 attitude iterations"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "steady.json"));
  EXPECT_TRUE(fs::exists(dir / "steady_failure.json"));
  EXPECT_TRUE(fs::exists(dir / "steady_history.csv"));
  fs::remove_all(dir);
}

}  // namespace
