// The system shall make a command's results visible only when it succeeds: a failed
// command leaves <command>_failure.json (cause, message, diagnostics) and its
// diagnostic files, and no result file of an earlier run of that command; files it
// did not write are never touched; an output path that is not a folder is refused
// before anything runs.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "cli_test_support.hpp"
#include "hdisim/cli/command.hpp"
#include "hdisim/results/result_dir.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/io/json.hpp"
#include "hdisim/reynolds/bearing.hpp"

namespace {

namespace fs = std::filesystem;
using hdisim::ResultDir;
using hdisim::RunFailure;
using cli_test::run;
using cli_test::slurp;

void touch(const fs::path& p, const std::string& text = "x\n") { std::ofstream(p) << text; }

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// Runs a body that writes `files` into the staging folder and then returns or throws.
int stage(ResultDir& r, const std::vector<std::string>& files, const std::function<void()>& then = {}) {
  return r.run([&] {
    for (const auto& f : files) touch(r.staging() / f, f + "\n");
    if (then) then();
    return 0;
  });
}

// Each process stages in a folder of its own (named by its id), so a second run into
// the same folder does not take the first one's staged files; a staging folder whose
// process no longer exists (a killed run) is removed by the next run of the command.
TEST(ResultDir, StagingIsPerProcessAndKilledRunsAreCleanedUp) {
  const auto dir = cli_test::fresh_dir("result_dir_test_staging");
  fs::create_directories(dir);
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ASSERT_GT(dead, 0);
  ASSERT_EQ(::waitpid(dead, nullptr, 0), dead);  // reaped: its id names no process now
  const pid_t parent = ::getppid();                // alive while this test runs
  for (pid_t pid : {dead, parent}) {
    fs::create_directories(dir / (".hdisim_frob_staging_" + std::to_string(pid)));
    touch(dir / (".hdisim_frob_staging_" + std::to_string(pid)) / "frob.json");
  }
  fs::create_directories(dir / ".hdisim_frob_staging");  // an earlier version's name
  fs::create_directories(dir / ".hdisim_other_staging_" / "x");  // not a staging name of this command
  {
    ResultDir r(dir, "frob", "-o x");
    EXPECT_EQ(r.staging(), dir / (".hdisim_frob_staging_" + std::to_string(::getpid())));
    EXPECT_EQ(stage(r, {"frob.json"}), 0);
  }
  EXPECT_EQ(names_in(dir), (std::set<std::string>{".hdisim_frob_files", ".hdisim_frob_staging_" + std::to_string(parent),
                                                  ".hdisim_other_staging_", "frob.json"}));
  EXPECT_TRUE(fs::exists(dir / (".hdisim_frob_staging_" + std::to_string(parent)) / "frob.json"));
  fs::remove_all(dir);
}

TEST(ResultDir, SuccessPublishesTheStagedFilesAndNothingElse) {
  const auto dir = cli_test::fresh_dir("result_dir_test_success");
  {
    ResultDir r(dir / "nested", "frob", "-o x");
    EXPECT_TRUE(fs::is_directory(r.staging()));
    EXPECT_EQ(r.staging().parent_path(), dir / "nested");
    EXPECT_EQ(stage(r, {"frob.json", "frob_fields.csv"}), 0);
  }
  EXPECT_EQ(names_in(dir / "nested"), (std::set<std::string>{".hdisim_frob_files", "frob.json", "frob_fields.csv"}));
  EXPECT_EQ(slurp(dir / "nested" / "frob.json"), "frob.json\n");
  EXPECT_EQ(slurp(dir / "nested" / ".hdisim_frob_files"), "frob.json\nfrob_fields.csv\n");
  fs::remove_all(dir);
}

TEST(ResultDir, FailureLeavesTheReportAndDiagnosticsAndRemovesTheEarlierResults) {
  const auto dir = cli_test::fresh_dir("result_dir_test_failure");
  fs::create_directories(dir);
  touch(dir / "notes.txt");       // the user's, not hdisim's
  touch(dir / "frob_notes.txt");  // even with the command's prefix
  {
    ResultDir r(dir, "frob", "-o x");
    stage(r, {"frob.json", "frob_fields.csv", "frob_contact.png"});
  }
  ResultDir r(dir, "frob", "-o x");
  r.keep_on_failure("frob_history.csv");
  try {
    stage(r, {"frob.json", "frob_history.csv"}, [] {
      throw RunFailure("frob_not_converged", "frob did not converge in 3 iterations",
                       hdisim::io::Json().set("iterations", 3));
    });
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "frob did not converge in 3 iterations\n  failure report: " + (dir / "frob_failure.json").string());
  }
  EXPECT_EQ(names_in(dir), (std::set<std::string>{".hdisim_frob_files", "frob_failure.json", "frob_history.csv",
                                                  "frob_notes.txt", "notes.txt"}));
  EXPECT_EQ(slurp(dir / "frob_failure.json"),
            "{\n"
            "  \"command\": \"frob\",\n"
            "  \"failed\": true,\n"
            "  \"cause\": \"frob_not_converged\",\n"
            "  \"message\": \"frob did not converge in 3 iterations\",\n"
            "  \"diagnostics\": {\n"
            "    \"iterations\": 3\n"
            "  },\n"
            "  \"files\": [\n"
            "    \"frob_history.csv\"\n"
            "  ]\n"
            "}\n");
  // The next success removes the report and the old history it does not rewrite.
  ResultDir again(dir, "frob", "-o x");
  stage(again, {"frob.json"});
  EXPECT_EQ(names_in(dir), (std::set<std::string>{".hdisim_frob_files", "frob.json", "frob_notes.txt", "notes.txt"}));
  fs::remove_all(dir);
}

TEST(ResultDir, ExceptionTypesKeepTheirKindAndCause) {
  const auto dir = cli_test::fresh_dir("result_dir_test_kinds");
  ResultDir r(dir, "frob", "-o x");
  EXPECT_THROW(stage(r, {}, [] { throw hdisim::ConvergenceError("Reynolds: stuck", {1.0, 0.5, std::nan("")}); }),
               std::runtime_error);
  const std::string report = slurp(dir / "frob_failure.json");
  EXPECT_NE(report.find("\"cause\": \"reynolds_not_converged\""), std::string::npos) << report;
  EXPECT_NE(report.find("\"residual_history\": [\n      1.0,\n      0.5,\n      \"nan\"\n    ]"), std::string::npos)
      << report;
  ResultDir c(dir, "frob", "-o x");
  try {
    stage(c, {}, [] { throw hdisim::ConfigError("run.toml:3:1: error: [grid] nx: too big", "run.toml", 3, 1, "grid.nx"); });
    FAIL();
  } catch (const hdisim::ConfigError& e) {  // still a ConfigError, so printed as it is
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.key(), "grid.nx");
  }
  EXPECT_NE(slurp(dir / "frob_failure.json").find("\"cause\": \"config\""), std::string::npos);
  fs::remove_all(dir);
}

TEST(ResultDir, RefusesAnOutputPathThatIsNotAFolder) {
  const auto dir = cli_test::fresh_dir("result_dir_test_file");
  fs::create_directories(dir);
  touch(dir / "taken");
  try {
    ResultDir r(dir / "taken", "frob", "-o " + (dir / "taken").string());
    FAIL();
  } catch (const hdisim::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "-o " + (dir / "taken").string() + ": error: [output] dir: '" +
                                         (dir / "taken").string() +
                                         "' is a regular file; expected a folder for the results (it is created "
                                         "when missing)");
  }
  try {
    ResultDir r(dir / "taken" / "sub", "frob", "-o y");
    FAIL();
  } catch (const hdisim::ConfigError& e) {
    // The file in the way is named, not the filesystem's "Not a directory".
    EXPECT_EQ(std::string(e.what()), "-o y: error: [output] dir: '" + (dir / "taken" / "sub").string() +
                                         "': its parent '" + (dir / "taken").string() +
                                         "' is a regular file; expected a folder for the results (it is created "
                                         "when missing)");
  }
  fs::remove_all(dir);
}

// End to end through the real commands.
const std::vector<std::string> kResultCoarse = {"--set", "grid.nx=65", "--set", "grid.ny=49", "--set", "output.plots=false"};

std::vector<std::string> result_args(std::vector<std::string> a, const std::vector<std::string>& more = {}) {
  a.insert(a.end(), kResultCoarse.begin(), kResultCoarse.end());
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

TEST(ResultDirCommands, FailedPressureRemovesTheEarlierResultAndReportsTheCause) {
  const auto dir = cli_test::fresh_dir("result_dir_test_pressure");
  ASSERT_EQ(run(result_args({"pressure", cli_test::kFemtoConfig, "-o", dir.string()})).exit_code, 0);
  ASSERT_TRUE(fs::exists(dir / "pressure.json"));
  const auto r = run(result_args({"pressure", cli_test::kFemtoConfig, "-o", dir.string()},
                          {"--set", "solver.max_iterations=1", "--set", "solver.grid_sequencing=false"}));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("\n  failure report: " + (dir / "pressure_failure.json").string() + "\n"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(names_in(dir), (std::set<std::string>{".hdisim_pressure_files", "pressure_failure.json"}));
  const std::string report = slurp(dir / "pressure_failure.json");
  EXPECT_NE(report.find("\"cause\": \"reynolds_not_converged\""), std::string::npos) << report;
  EXPECT_NE(report.find("\"config\": \"" + cli_test::kFemtoConfig + "\""), std::string::npos) << report;
  EXPECT_NE(report.find("\"residual_history\": ["), std::string::npos) << report;
  fs::remove_all(dir);
}

TEST(ResultDirCommands, SteadyThatDoesNotConvergeLeavesItsHistoryAndNoResult) {
  const auto dir = cli_test::fresh_dir("result_dir_test_steady");
  fs::create_directories(dir);
  touch(dir / "notes.txt");
  const auto r = run(result_args({"steady", cli_test::kFemtoConfig, "-o", dir.string()}, {"--set", "steady.max_iterations=1"}));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("steady attitude did not converge in 1 attitude iterations"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(names_in(dir), (std::set<std::string>{".hdisim_steady_files", "notes.txt", "steady_failure.json",
                                                  "steady_history.csv"}));
  const std::string report = slurp(dir / "steady_failure.json");
  EXPECT_NE(report.find("\"cause\": \"steady_not_converged\""), std::string::npos) << report;
  EXPECT_NE(report.find("\"iterations\": 1,"), std::string::npos) << report;
  EXPECT_NE(report.find("\"files\": [\n    \"steady_history.csv\"\n  ]"), std::string::npos) << report;
  const std::string history = slurp(dir / "steady_history.csv");
  EXPECT_EQ(std::count(history.begin(), history.end(), '\n'), 2);  // header and the one iteration
  fs::remove_all(dir);
}

TEST(ResultDirCommands, FailedGeometryRemovesTheEarlierMap) {
  const auto dir = cli_test::fresh_dir("result_dir_test_geometry");
  ASSERT_EQ(run(result_args({"geometry", cli_test::kFemtoConfig, "-o", dir.string()})).exit_code, 0);
  ASSERT_TRUE(fs::exists(dir / "geometry.csv"));
  const auto r = run(result_args({"geometry", cli_test::kFemtoConfig, "-o", dir.string()}, {"--set", "slider.length_m=1e-3"}));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(names_in(dir), (std::set<std::string>{".hdisim_geometry_files", "geometry_failure.json"}));
  EXPECT_NE(slurp(dir / "geometry_failure.json").find("\"cause\": \"geometry\""), std::string::npos);
  fs::remove_all(dir);
}

// A config that does not load: the report goes where the command would have written
// (-o, --set output.dir, the file's [output] dir), names the cause and the message,
// and the results of the earlier run stay (nothing ran that could replace them).
TEST(ResultDirCommands, AConfigErrorLeavesAReportAndKeepsTheEarlierResults) {
  const auto dir = cli_test::fresh_dir("result_dir_test_config_error");
  ASSERT_EQ(run(result_args({"geometry", cli_test::kFemtoConfig, "-o", dir.string()})).exit_code, 0);
  auto r = run(result_args({"geometry", cli_test::kFemtoConfig, "-o", dir.string()}, {"--set", "grid.nx=3"}));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "--set grid.nx=3: error: [grid] nx: expected a value >= 5, got 3\n  failure report: " +
                       (dir / "geometry_failure.json").string() + "\n");
  EXPECT_EQ(names_in(dir), (std::set<std::string>{".hdisim_geometry_files", "geometry.csv", "geometry_failure.json"}));
  const auto report = hdisim::io::read_json(dir / "geometry_failure.json");
  EXPECT_EQ(report["cause"].get<std::string>(), "config");
  EXPECT_EQ(report["message"].get<std::string>(), "--set grid.nx=3: error: [grid] nx: expected a value >= 5, got 3");
  EXPECT_EQ(report["config"].get<std::string>(), cli_test::kFemtoConfig);
  // The next good run takes the report away.
  ASSERT_EQ(run(result_args({"geometry", cli_test::kFemtoConfig, "-o", dir.string()})).exit_code, 0);
  EXPECT_FALSE(fs::exists(dir / "geometry_failure.json"));

  // Without -o: the folder the overrides or the file name.
  const auto set_dir = dir / "by_set", file_dir = dir / "by_file";
  r = run({"steady", cli_test::kFemtoConfig, "--set", "output.dir=\"" + set_dir.string() + "\"", "--set", "slip.modle=x"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(fs::exists(set_dir / "steady_failure.json")) << r.err;
  fs::create_directories(dir);
  const auto cfg = dir / "bad.toml";
  std::ofstream(cfg) << "[output]\ndir = \"" << file_dir.string() << "\"\n[grid]\nnx = 3\n";
  r = run({"pressure", cfg.string()});
  EXPECT_EQ(r.err, cfg.string() + ":4:6: error: [grid] nx: expected a value >= 5, got 3\n  failure report: " +
                       (file_dir / "pressure_failure.json").string() + "\n");
  fs::remove_all(dir);
}

// Without [output] dir each command writes into out/<config name>/<command>: steady
// and run of one config keep apart, and `hdisim compare` takes the steady folders.
TEST(ResultDirCommands, EachCommandHasItsOwnDefaultFolder) {
  const auto dir = cli_test::fresh_dir("result_dir_test_default_folders");
  fs::create_directories(dir);
  const auto cfg = dir / "pad.toml";
  std::ofstream(cfg) << "[slider]\nabs = \"" << HDISIM_SOURCE_DIR << "/configs/abs/femto_mtp_100um.toml\"\n"
                     << "[grid]\nnx = 41\nny = 41\n[slip]\nmodel = \"first_order\"\n[output]\nplots = false\n";
  const std::string in_dir = "cd " + cli_test::shell_quote(dir.string()) + " && HDISIM_PLUGIN_PATH=";
  ASSERT_EQ(run({"steady", "pad.toml"}, in_dir).exit_code, 0);
  ASSERT_EQ(run({"geometry", "pad.toml"}, in_dir).exit_code, 0);
  ASSERT_EQ(run({"steady", "pad.toml", "--set", "slip.model=second_order", "-o", "out/second_order"}, in_dir).exit_code, 0);
  EXPECT_TRUE(fs::exists(dir / "out" / "pad" / "steady" / "steady.json"));
  EXPECT_TRUE(fs::exists(dir / "out" / "pad" / "geometry" / "geometry.csv"));
  EXPECT_FALSE(fs::exists(dir / "out" / "pad" / "steady" / "geometry.csv"));
  const auto r = run({"compare", "out/pad/steady", "out/second_order", "-o", "out/compare"}, in_dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "compare" / "results.csv"));
  fs::remove_all(dir);
}

}  // namespace
