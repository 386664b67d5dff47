// The system shall run a study's cases through Snakemake on this machine, resume an
// interrupted study without redoing finished cases, report a failed case without
// stopping or losing the others, and tabulate and overlay the results of a study or
// of runs made by hand (`hdisim compare`).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "hdisim/study/runner.hpp"
#include "hdisim/study/study.hpp"
#include "study_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using study_test::count;
using study_test::csv_rows;
using study_test::fresh_dir;
using study_test::hdisim;
using study_test::Process;
using study_test::slurp;

std::string status_of(const fs::path& out, const std::string& id) {
  const std::string s = slurp(out / "cases" / id / "status");
  return s.substr(0, s.find_first_of(" \n"));
}

TEST(StudyRun, ThreeCasesInterruptedAndResumedWithoutRedoingFinishedOnes) {
  const fs::path dir = fresh_dir("resume");
  const fs::path study = study_test::three_case_study(dir), out = dir / "out";
  const std::vector<std::string> ids{"pad_100um", "pad_80um", "pad_60um"};

  // One core: the cases run one after the other, so when one is running the one
  // before is finished and recorded by Snakemake. Interrupt then, as Ctrl-C would.
  Process first(HDISIM_CLI, {"study", study.string(), "-o", out.string(), "--cores", "1"}, dir / "first.log");
  std::string finished;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(240);
  while (finished.empty() && first.running() && std::chrono::steady_clock::now() < deadline) {
    std::string ok, running;
    for (const auto& id : ids) {
      const std::string s = status_of(out, id);
      if (s == "ok" && ok.empty()) ok = id;
      if (s == "running") running = id;
    }
    if (!ok.empty() && !running.empty()) finished = ok;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_FALSE(finished.empty()) << "never saw one case finished and another running:\n" << first.output();
  first.signal(SIGINT);
  EXPECT_EQ(first.wait(120), 1);
  const std::string first_out = first.output();
  EXPECT_NE(first_out.find("interrupted with "), std::string::npos) << first_out;
  EXPECT_NE(first_out.find("run the same command again to do the rest"), std::string::npos) << first_out;
  const fs::path kept = out / "cases" / finished / "steady.json";
  ASSERT_TRUE(fs::exists(kept)) << first_out;
  const auto kept_time = fs::last_write_time(kept);
  const std::string kept_json = slurp(kept);
  // What was interrupted is not lost: the finished case is in the table already.
  EXPECT_NE(slurp(out / "results.csv").find(finished + ",abs/"), std::string::npos);

  // The same command again (here on two cores) does the rest only.
  const auto second = hdisim({"study", study.string(), "-o", out.string(), "--cores", "2"}, dir / "second.log", 240);
  ASSERT_EQ(second.exit_code, 0) << second.out;
  const std::string engine_log = slurp(out / "snakemake.log");
  EXPECT_EQ(engine_log.find("case=" + finished), std::string::npos) << engine_log;
  const std::size_t rerun = count(engine_log, "\nrule case:");
  EXPECT_GE(rerun, 1u);
  EXPECT_LE(rerun, 2u);
  EXPECT_EQ(fs::last_write_time(kept), kept_time);
  EXPECT_EQ(slurp(kept), kept_json);
  EXPECT_NE(second.out.find("3 of 3 cases done, 0 running, 0 failed"), std::string::npos) << second.out;
  EXPECT_NE(second.out.find("| pad_60um | abs/femto_mtp_60um.toml | ok |"), std::string::npos) << second.out;
  study_test::expect_three_case_results(out / "results.csv");
  EXPECT_GT(fs::file_size(out / "metrics.png"), 10000u);
  // The cases' command lines are recorded for rerunning one by hand.
  const std::string manifest = slurp(out / "cases.json");
  EXPECT_NE(manifest.find("\"slider.abs=\\\"abs/femto_mtp_80um.toml\\\"\""), std::string::npos) << manifest;
  fs::remove_all(dir);
}

TEST(StudyRun, AFailedCaseIsReportedAndTheOthersStillRun) {
  const fs::path dir = fresh_dir("failure");
  const fs::path study = dir / "iterations.toml", out = dir / "out";
  std::ofstream(study) << "[study]\nbase = \"" HDISIM_SOURCE_DIR "/configs/femto_mtp.toml\"\n"
                          "metrics = [\"fh_min_m\", \"iterations\"]\n"
                          "[set]\ngrid.nx = 49\ngrid.ny = 49\noutput.plots = false\nsuspension.preload_N = 0.008\n"
                          "contact.model = \"none\"\nadhesion.model = \"none\"\nfriction.model = \"none\"\n"
                          "[[axis]]\nkey = \"steady.max_iterations\"\nvalues = [1, 40]\nlabels = [\"one_step\", \"enough\"]\n";
  const auto r = hdisim({"study", study.string(), "-o", out.string(), "--cores", "2"}, dir / "run.log", 240);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("case one_step failed (exit code 1); " + (out / "cases/one_step/hdisim.log").string()),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("hdisim steady: error: steady attitude did not converge in 1 attitude iterations"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("1 of 2 cases done, 0 running, 1 failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("hdisim study: error: 1 of 2 cases failed; the others are in results.csv"), std::string::npos)
      << r.out;
  const auto rows = csv_rows(out / "results.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1], (std::vector<std::string>{"one_step", "1", "failed", "", ""}));
  ASSERT_EQ(rows[2].size(), 5u);
  EXPECT_EQ(rows[2][2], "ok");
  EXPECT_GT(std::stod(rows[2][3]), 5e-9);
  EXPECT_EQ(rows[2][4], "6");  // steady iterations to converge from [attitude]

  // A rerun retries the failed case only.
  const auto again = hdisim({"study", study.string(), "-o", out.string()}, dir / "again.log", 240);
  EXPECT_EQ(again.exit_code, 1);
  const std::string engine_log = slurp(out / "snakemake.log");
  EXPECT_EQ(count(engine_log, "\nrule case:"), 1u) << engine_log;
  EXPECT_NE(engine_log.find("case=one_step"), std::string::npos);
  fs::remove_all(dir);
}

TEST(StudyRun, ExampleStudiesCheckAndListTheirCases) {
  std::vector<fs::path> studies;
  for (const char* folder : {"configs/studies", "bench"})
    for (const auto& e : fs::directory_iterator(fs::path(HDISIM_SOURCE_DIR) / folder))
      if (e.path().extension() == ".toml") {
        // Studies of CML's femto sample need it imported first (their header says
        // how); the repository does not hold it.
        std::ifstream in(e.path());
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (text.find("cml_femto.toml\"") != std::string::npos &&
            !fs::exists(fs::path(HDISIM_SOURCE_DIR) / "cml_femto.toml"))
          continue;
        studies.push_back(e.path());
      }
  EXPECT_GE(studies.size(), 3u);
  for (const auto& path : studies) {
    const fs::directory_entry e(path);
    const fs::path dir = fresh_dir("example_" + e.path().stem().string());
    const auto r = hdisim({"study", e.path().string(), "--dry-run", "-o", (dir / "out").string()}, dir / "log", 120);
    EXPECT_EQ(r.exit_code, 0) << e.path() << ":\n" << r.out;
    EXPECT_NE(r.out.find("cases, all checked (nothing run)"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(dir / "out/cases.json"));
    EXPECT_FALSE(fs::exists(dir / "out/cases"));
    fs::remove_all(dir);
  }
}

// Run folders in the format of `hdisim run` (summary.json, history.csv,
// spectra.csv), written here so that compare and the study overlays are tested
// before the time stepper exists. `k` scales the vibration.
void write_run_folder(const fs::path& dir, double k, std::size_t x_peaks = 2) {
  fs::create_directories(dir);
  std::string peaks;
  for (std::size_t n = 0; n < x_peaks; ++n)
    peaks += std::string(n ? ", " : "") + "{\"f_Hz\": " + std::to_string(8000.0 * (n + 1) + k) +
             ", \"amplitude\": " + std::to_string(1e-9 * k / (n + 1)) + "}";
  std::ofstream(dir / "summary.json")
      << "{\n  \"steps\": 2000,\n  \"steps_cut\": 0,\n  \"wall_s\": 3.5,\n  \"wall_per_step_s\": 0.00175,\n"
         "  \"signals\": {\n"
         "    \"fh_min_m\": {\"mean\": " << 5e-9 + 1e-10 * k << ", \"rms\": 5e-09, \"peak_to_peak\": " << 2e-10 * k
      << ", \"peaks\": []},\n"
         "    \"down_track_m\": {\"mean\": 0.0, \"rms\": 1e-8, \"peak_to_peak\": " << 1e-7 * k << ", \"peaks\": []},\n"
         "    \"off_track_m\": {\"mean\": 0.0, \"rms\": 1e-9, \"peak_to_peak\": " << 1e-8 * k << ", \"peaks\": []},\n"
         "    \"x_m\": {\"mean\": 0.0, \"rms\": 1e-9, \"peak_to_peak\": 3e-9, \"peaks\": [" << peaks << "]}\n  }\n}\n";
  const std::vector<std::string> columns{"t_s", "fh_min_m", "fh_tec_m", "fh_transducer_m", "z_m", "pitch_rad",
                                         "roll_rad", "x_m", "y_m", "yaw_rad", "down_track_m", "off_track_m",
                                         "air_load_N", "contact_N", "adhesion_N", "friction_x_N", "friction_y_N",
                                         "shear_x_N", "shear_y_N"};
  std::ofstream h(dir / "history.csv");
  for (std::size_t c = 0; c < columns.size(); ++c) h << (c ? "," : "") << columns[c];
  h << "\n";
  for (int n = 0; n <= 200; ++n) {
    const double t = n * 5e-6, s = std::sin(2 * M_PI * 8000 * t);
    h << t;
    for (std::size_t c = 1; c < columns.size(); ++c) h << "," << (c == 1 ? 5e-9 + 1e-10 * k * s : 1e-9 * k * s * c);
    h << "\n";
  }
  std::ofstream sp(dir / "spectra.csv");
  sp << "f_Hz,fh_min_m2_per_Hz,down_track_m2_per_Hz,off_track_m2_per_Hz,x_m2_per_Hz\n";
  for (int n = 0; n <= 100; ++n) {
    const double f = n * 1000.0, peak = 1e-22 * k / (1 + std::pow((f - 8000) / 500, 2));
    sp << f << "," << peak << "," << 10 * peak << "," << peak << "," << 2 * peak << "\n";
  }
}

TEST(StudyCompare, RunsMadeByHandGetTheStudysTableAndOverlays) {
  const fs::path dir = fresh_dir("compare");
  for (const auto& [name, k] : std::vector<std::pair<std::string, double>>{{"mu_0", 0.0}, {"mu_0.3", 1.0}, {"mu_1", 3.0}})
    write_run_folder(dir / name, k);
  const fs::path out = dir / "out";
  const auto r = hdisim({"compare", (dir / "mu_0").string(), (dir / "mu_0.3").string(), (dir / "mu_1").string(), "-o",
                         out.string(), "--metric", "signals.off_track_m.peak_to_peak", "--metric",
                         "signals.x_m.peaks[1].f_Hz", "--metric", "steps", "--label", "0", "--label", "0.3", "--label",
                         "1"},
                        dir / "log", 120);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto rows = csv_rows(out / "results.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"run", "folder", "status", "signals.off_track_m.peak_to_peak",
                                               "signals.x_m.peaks[1].f_Hz", "steps"}));
  EXPECT_EQ(rows[2][0], "0.3");
  EXPECT_EQ(rows[2][1], (dir / "mu_0.3").string());
  EXPECT_EQ(rows[2][2], "ok");
  EXPECT_DOUBLE_EQ(std::stod(rows[2][3]), 1e-8);
  EXPECT_DOUBLE_EQ(std::stod(rows[3][3]), 3e-8);
  EXPECT_DOUBLE_EQ(std::stod(rows[3][4]), 16003.0);
  EXPECT_EQ(rows[1][5], "2000");
  for (const char* png : {"metrics.png", "histories.png", "spectra.png"})
    EXPECT_GT(fs::file_size(out / png), 10000u) << png;

  // Defaults: the run metrics of a study; folder names as labels.
  const auto d = hdisim({"compare", (dir / "mu_0").string(), (dir / "mu_1").string(), "-o", (dir / "d").string()},
                        dir / "d.log", 120);
  ASSERT_EQ(d.exit_code, 0) << d.out;
  auto header = hdisim::study::default_metrics("run");
  header.insert(header.begin(), {"run", "folder", "status"});
  const auto drows = csv_rows(dir / "d/results.csv");
  EXPECT_EQ(drows[0], header);
  EXPECT_EQ(drows[2][0], "mu_1");
  fs::remove_all(dir);
}

TEST(StudyCompare, AMissingMetricNamesTheRunAndThePath) {
  const fs::path dir = fresh_dir("compare_missing");
  write_run_folder(dir / "a", 1.0, 2);
  write_run_folder(dir / "b", 1.0, 1);
  const auto r = hdisim({"compare", (dir / "a").string(), (dir / "b").string(), "-o", (dir / "out").string(),
                         "--metric", "signals.x_m.peaks[1].f_Hz", "--metric", "signals.of_track_m.rms"},
                        dir / "log", 120);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("hdisim: error: case b: summary.json has no 'signals.x_m.peaks[1].f_Hz': 'signals.x_m.peaks' "
                       "has 1 entry"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("hdisim: error: case a: summary.json has no 'signals.of_track_m.rms' ('signals' has no key "
                       "'of_track_m'; did you mean 'off_track_m'?"),
            std::string::npos)
      << r.out;
  // The values that were found are kept.
  const auto rows = csv_rows(dir / "out/results.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_DOUBLE_EQ(std::stod(rows[1][3]), 16001.0);
  EXPECT_EQ(rows[2][3], "");

  const fs::path steady = dir / "steady_run";
  fs::create_directories(steady);
  std::ofstream(steady / "steady.json") << "{\"fh_min_m\": 1e-8}\n";
  const auto mixed = hdisim({"compare", (dir / "a").string(), steady.string(), "-o", (dir / "m").string()},
                            dir / "m.log", 60);
  EXPECT_EQ(mixed.exit_code, 1);
  EXPECT_NE(mixed.out.find("is a `steady` result and " + (dir / "a").string() + " a `run` one"), std::string::npos)
      << mixed.out;
  // steady and run written into one folder (with one -o): which result is meant is not guessed.
  std::ofstream(steady / "summary.json") << "{\"t_s\": 1e-4}\n";
  const auto both = hdisim({"compare", steady.string(), "-o", (dir / "b").string()}, dir / "b.log", 60);
  EXPECT_EQ(both.exit_code, 1);
  EXPECT_NE(both.out.find(steady.string() + " holds the results of several commands (steady.json, summary.json): "
                                            "give one command's folders (without -o each command writes into its "
                                            "own, out/<config name>/<command>)"),
            std::string::npos)
      << both.out;
  const auto empty = hdisim({"compare", dir.string(), "-o", (dir / "e").string()}, dir / "e.log", 60);
  EXPECT_EQ(empty.exit_code, 1);
  EXPECT_NE(empty.out.find(dir.string() + " holds no result file (steady.json, pressure.json or summary.json)"),
            std::string::npos)
      << empty.out;
  fs::remove_all(dir);
}

// The overlays of a study of `run` cases: the manifest hdisim study writes, case
// folders as the run command will fill them, and the collecting step.
TEST(StudyCompare, StudyOfRunCasesOverlaysTheirHistoriesAndSpectra) {
  const fs::path dir = fresh_dir("run_study");
  const fs::path file = dir / "friction.toml";
  std::ofstream(file) << "[study]\nbase = \"" HDISIM_SOURCE_DIR "/configs/femto_mtp.toml\"\ncommand = \"run\"\n"
                         "metrics = [\"signals.off_track_m.peak_to_peak\", \"signals.x_m.peaks[0].f_Hz\"]\n"
                         "[[axis]]\nkey = \"disk.skew_deg\"\nvalues = [0.0, 6.65]\n"
                         "[plot]\nsignals = [\"fh_min_m\", \"off_track_m\", \"x_m\"]\n";
  const auto study = hdisim::study::load_study(file, {}, dir / "out");
  hdisim::study::RunOptions options;
  options.hdisim = "/usr/bin/hdisim";
  hdisim::study::write_manifest(study, options);
  const std::string manifest = slurp(dir / "out/cases.json");
  EXPECT_NE(manifest.find("\"/usr/bin/hdisim\",\n        \"run\",\n        \"" HDISIM_SOURCE_DIR
                          "/configs/femto_mtp.toml\",\n        \"--set\",\n        \"disk.skew_deg=6.65\",\n        "
                          "\"-o\",\n        \"cases/6.65\""),
            std::string::npos)
      << manifest;
  write_run_folder(dir / "out/cases/0", 1.0);
  write_run_folder(dir / "out/cases/6.65", 2.0);
  for (const char* id : {"0", "6.65"}) std::ofstream(dir / "out/cases" / id / "status") << "ok\n";
  Process collect("/usr/bin/python3",
                  {HDISIM_SOURCE_DIR "/tools/study/collect.py", "study", (dir / "out/cases.json").string()},
                  dir / "collect.log");
  ASSERT_EQ(collect.wait(120), 0) << collect.output();
  const auto rows = csv_rows(dir / "out/results.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"case", "disk.skew_deg", "status", "signals.off_track_m.peak_to_peak",
                                               "signals.x_m.peaks[0].f_Hz"}));
  EXPECT_EQ(rows[2][1], "6.65");
  EXPECT_DOUBLE_EQ(std::stod(rows[2][3]), 2e-8);
  EXPECT_DOUBLE_EQ(std::stod(rows[2][4]), 8002.0);
  for (const char* png : {"metrics.png", "histories.png", "spectra.png"})
    EXPECT_GT(fs::file_size(dir / "out" / png), 10000u) << png;
  fs::remove_all(dir);
}

}  // namespace
