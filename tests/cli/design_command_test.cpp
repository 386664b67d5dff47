// `hdisim design`: a bad design file is refused before any solve with its line; a
// small design runs, refuses to overwrite its design.csv, and resumes from it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_support.hpp"
#include "hdisim/core/text_file.hpp"

namespace fs = std::filesystem;

namespace {

fs::path write_design(const fs::path& dir, const std::string& variable_extra = "") {
  const fs::path config = cli_test::write_run_config(dir);
  const fs::path file = dir / "design.toml";
  std::ofstream(file) << "[design]\nconfig = \"" << config.filename().string() << "\"\nalgorithm = \"cobyla\"\n"
                      << "max_evaluations = 4\n"
                      << "[[variable]]\nname = \"preload_N\"\nkey = \"suspension.preload_N\"\nlower = 0.010\nupper = 0.020\n"
                      << variable_extra << "[[objective]]\noutput = \"steady.fh_min_m\"\ntarget = 8e-9\n";
  return file;
}

}  // namespace

TEST(DesignCommand, ABadDesignFileIsRefusedWithItsLine) {
  const fs::path dir = cli_test::fresh_dir("design_cli_bad");
  const fs::path file = write_design(dir, "strat = 0.015\n");
  const auto r = cli_test::run({"design", file.string(), "-o", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(file.string() + ":10:1: error: [[variable]] unknown key 'strat'; did you mean 'start'?"),
            std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "design.csv"));
  fs::remove_all(dir);
}

TEST(DesignCommand, RunsRefusesToOverwriteAndResumes) {
  const fs::path dir = cli_test::fresh_dir("design_cli");
  const fs::path file = write_design(dir);
  const std::string out = (dir / "out").string();
  const auto r = cli_test::run({"design", file.string(), "-o", out, "--cores", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("[4/4] ok"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("best: evaluation"), std::string::npos) << r.out;
  for (const char* f : {"design.csv", "convergence.csv", "summary.json", "best_config.toml"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  const auto again = cli_test::run({"design", file.string(), "-o", out});
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.err.find("--resume"), std::string::npos) << again.err;
  const auto resumed = cli_test::run({"design", file.string(), "-o", out, "--resume"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("4 evaluations (4 from design.csv, 0 failed"), std::string::npos) << resumed.out;
  const auto bad_cores = cli_test::run({"design", file.string(), "-o", out, "--cores", "0"});
  EXPECT_EQ(bad_cores.exit_code, 2);
  fs::remove_all(dir);
}

// The system shall give a design's release outputs as `hdisim run` of its best config
// gives them: the same run, the same summary.json statistics.
TEST(DesignCommand, AReleaseOutputIsWhatRunningTheBestConfigGives) {
  const fs::path dir = cli_test::fresh_dir("design_cli_release");
  const fs::path file = write_design(dir, "[[constraint]]\noutput = \"release.fh_min_m.min\"\nlower = 1e-9\n"
                                          "[[constraint]]\noutput = \"release.contact_N.max\"\nupper = 1e-3\n");
  {  // two evaluations are enough here
    std::string text = hdisim::read_text_file(file).text;
    text.replace(text.find("max_evaluations = 4"), 19, "max_evaluations = 2");
    std::ofstream(file) << text;
  }
  const std::string out = (dir / "out").string();
  const auto r = cli_test::run({"design", file.string(), "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string header = hdisim::read_text_file(dir / "out" / "design.csv").text;
  EXPECT_NE(header.find(",release.fh_min_m.min,release.contact_N.max,"), std::string::npos) << header;
  const auto design = nlohmann::json::parse(hdisim::read_text_file(dir / "out" / "summary.json").text);
  const auto run = cli_test::run({"run", (dir / "out" / "best_config.toml").string(), "-o", (dir / "run").string()});
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const auto summary = nlohmann::json::parse(hdisim::read_text_file(dir / "run" / "summary.json").text);
  const auto& best = design["best"]["outputs"];
  EXPECT_DOUBLE_EQ(best["release.fh_min_m.min"].get<double>(), summary["signals"]["fh_min_m"]["min"].get<double>());
  EXPECT_DOUBLE_EQ(best["release.contact_N.max"].get<double>(), summary["signals"]["contact_N"]["max"].get<double>());
  // Out of contact, 1 nm above the steady state: the lowest point stays above 1 nm.
  EXPECT_GT(best["release.fh_min_m.min"].get<double>(), 1e-9);
  EXPECT_EQ(best["release.contact_N.max"].get<double>(), 0.0);
  fs::remove_all(dir);
}
