// The system shall check a study's metric paths against what its command's result
// file holds before running any case (a misspelt path used to run every case and then
// fail them all), and that list of paths shall be the commands' own: every value the
// real commands write is in it.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>

#include "hdisim/io/json.hpp"
#include "hdisim/study/result_schema.hpp"
#include "hdisim/study/study.hpp"
#include "study_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using hdisim::study::metric_schema_problem;

// Every value's path in a result file: keys joined by '.', list entries as [0].
void leaves(const nlohmann::ordered_json& j, const std::string& at, std::vector<std::string>& out) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) leaves(v, at.empty() ? k : at + "." + k, out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) leaves(j[i], at + "[" + std::to_string(i) + "]", out);
  } else {
    out.push_back(at);
  }
}

// A small case of every command (41^2, out of contact, a warning-free short run).
TEST(ResultSchema, HoldsEveryValueTheCommandsWrite) {
  const fs::path dir = study_test::fresh_dir("schema");
  const std::vector<std::string> common{
      std::string(HDISIM_SOURCE_DIR) + "/configs/femto_mtp.toml", "--set", "grid.nx=41", "--set", "grid.ny=41",
      "--set", "contact.model=\"none\"", "--set", "adhesion.model=\"none\"", "--set", "friction.model=\"none\"",
      "--set", "suspension.preload_N=0.008", "--set", "output.plots=false", "--set", "attitude.fh_m=15e-9",
      "--set", "attitude.pitch_rad=1.8e-4"};
  for (const std::string command : {"pressure", "steady", "run"}) {
    std::vector<std::string> args{command};
    args.insert(args.end(), common.begin(), common.end());
    if (command == "run")
      args.insert(args.end(), {"--set", "dynamics.t_end_s=2e-6", "--set", "dynamics.dt_s=1e-7", "--set",
                               "dynamics.step_error_tolerance_m=0", "--set", "dynamics.progress=false"});
    args.insert(args.end(), {"-o", (dir / command).string()});
    const auto r = study_test::hdisim(args, dir / (command + ".log"), 240);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const auto j = hdisim::io::read_json(dir / command / hdisim::study::result_file(command));
    std::vector<std::string> paths;
    leaves(j, "", paths);
    EXPECT_GT(paths.size(), 20u) << command;
    for (const auto& p : paths) EXPECT_EQ(metric_schema_problem(command, p), "") << command << ": " << p;
  }
  fs::remove_all(dir);
}

TEST(ResultSchema, NamesWhatIsWrongWithAPath) {
  EXPECT_EQ(metric_schema_problem("steady", "fh_min_m"), "");
  EXPECT_EQ(metric_schema_problem("run", "signals.off_track_m.peaks[0].f_Hz"), "");
  EXPECT_EQ(metric_schema_problem("pressure", "center_of_pressure_m[1]"), "");
  const std::string misspelt = metric_schema_problem("run", "signals.of_track_m.rms");
  EXPECT_EQ(misspelt.rfind("summary.json has no 'signals.of_track_m.rms' ('signals' has no key 'of_track_m'", 0), 0u)
      << misspelt;
  EXPECT_NE(misspelt.find("off_track_m"), std::string::npos) << misspelt;
  EXPECT_EQ(metric_schema_problem("steady", "grid"),
            "steady.json: 'grid' is a list, not a value: name one of its entries");
  EXPECT_EQ(metric_schema_problem("steady", "fh_min_m[0]"),
            "steady.json has no 'fh_min_m[0]': 'fh_min_m' is a value, not a list");
}

// Refused at the study line before anything runs (no case folder is made).
TEST(ResultSchema, AStudyWithAMetricNoResultHasIsRefusedBeforeRunning) {
  const fs::path dir = study_test::fresh_dir("schema_study");
  const fs::path study = dir / "s.toml", out = dir / "out";
  std::ofstream(study) << "[study]\nbase = \"" HDISIM_SOURCE_DIR "/configs/femto_mtp.toml\"\n"
                          "command = \"steady\"\nmetrics = [\"fh_min_m\", \"fh_tec\"]\n"
                          "[[axis]]\nkey = \"disk.rpm\"\nvalues = [7200.0]\n";
  const auto r = study_test::hdisim({"study", study.string(), "-o", out.string()}, dir / "study.log", 60);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out.rfind(study.string() + ":4:24: error: [study] metrics: steady.json has no 'fh_tec' (the file has "
                                         "no key 'fh_tec'; did you mean 'fh_tec_m'?",
                        0),
            0u)
      << r.out;
  EXPECT_FALSE(fs::exists(out / "cases"));
  fs::remove_all(dir);
}

}  // namespace
