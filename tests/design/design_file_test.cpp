// The design file's checks: each problem is a ConfigError naming the file, line and key.
#include <gtest/gtest.h>

#include "design_test_support.hpp"

using namespace design_test;

namespace {

// The message of the ConfigError load_design throws, and its line.
std::pair<std::string, int> error_of(const std::string& design_keys, const std::string& text) {
  const fs::path dir = fresh_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  const fs::path file = write_design(dir, design_keys, text);
  auto reg = registry();
  try {
    hdisim::design::load_design(file, reg);
  } catch (const hdisim::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ":"), std::string::npos) << e.what();
    return {e.what(), e.line()};
  }
  ADD_FAILURE() << "no error";
  return {"", 0};
}

}  // namespace

TEST(DesignFile, AGoodFileLoads) {
  const fs::path dir = fresh_dir("good");
  auto reg = registry();
  const auto d = hdisim::design::load_design(write_design(dir, "algorithm = \"cobyla\"", kPreloadDesign), reg);
  ASSERT_EQ(d.variables.size(), 1u);
  EXPECT_DOUBLE_EQ(d.variables[0].start, 0.0147);  // the base config's value
  EXPECT_EQ(d.outputs(), std::vector<std::string>{"steady.fh_min_m"});
  EXPECT_TRUE(d.needs("steady"));
  EXPECT_FALSE(d.needs("modes"));
}

TEST(DesignFile, UnknownKeyNamesItsLineAndTheValidOnes) {
  const auto [m, line] = error_of("algorithm = \"cobyla\"",
                                  "[[variable]]\nname = \"p_N\"\nkey = \"suspension.preload_N\"\nlowr = 0.01\nupper = 0.02\n"
                                  "[[objective]]\noutput = \"steady.fh_min_m\"\ntarget = 8e-9\n");
  EXPECT_EQ(line, 8);
  EXPECT_NE(m.find("lowr"), std::string::npos) << m;
  EXPECT_NE(m.find("lower"), std::string::npos) << m;  // did you mean
}

TEST(DesignFile, WrongTypeNamesTheKeyAndWhatWasExpected) {
  const auto [m, line] = error_of("algorithm = \"cobyla\"\nmax_evaluations = \"ten\"", kPreloadDesign);
  EXPECT_EQ(line, 5);
  EXPECT_NE(m.find("max_evaluations"), std::string::npos) << m;
  EXPECT_NE(m.find("integer"), std::string::npos) << m;
}

TEST(DesignFile, LowerAboveUpperIsAnError) {
  const auto [m, line] = error_of("algorithm = \"cobyla\"",
                                  "[[variable]]\nname = \"p_N\"\nkey = \"suspension.preload_N\"\nlower = 0.03\nupper = 0.02\n"
                                  "[[objective]]\noutput = \"steady.fh_min_m\"\ntarget = 8e-9\n");
  EXPECT_EQ(line, 9);
  EXPECT_NE(m.find("upper (0.02) must be greater than lower (0.03)"), std::string::npos) << m;
}

TEST(DesignFile, UnknownOutputPathSuggestsTheNearOne) {
  const auto [m, line] = error_of("algorithm = \"cobyla\"",
                                  "[[variable]]\nname = \"p_N\"\nkey = \"suspension.preload_N\"\nlower = 0.01\nupper = 0.02\n"
                                  "[[objective]]\noutput = \"steady.fh_mni_m\"\ntarget = 8e-9\n");
  EXPECT_EQ(line, 11);
  EXPECT_NE(m.find("fh_min_m"), std::string::npos) << m;
  const auto [m2, line2] = error_of("algorithm = \"cobyla\"",
                                    std::string(kPreloadDesign) + "[[constraint]]\noutput = \"modes.first_roll.frequency_Hz\"\nupper = 1e6\n");
  EXPECT_NE(m2.find("first_roll"), std::string::npos) << m2;
  EXPECT_EQ(line2, 15);
}

TEST(DesignFile, AnUnknownReleaseSignalOrStatisticSuggestsTheNearOne) {
  const auto [m, line] = error_of("algorithm = \"cobyla\"",
                                  std::string(kPreloadDesign) + "[[constraint]]\noutput = \"release.fh_min.min\"\nupper = 1\n");
  EXPECT_EQ(line, 15);
  EXPECT_NE(m.find("release (its signals: history.csv's columns) has no output 'fh_min'; did you mean 'fh_min_m'?"),
            std::string::npos) << m;
  const auto [m2, line2] = error_of("algorithm = \"cobyla\"",
                                    std::string(kPreloadDesign) + "[[constraint]]\noutput = \"release.contact_N.maximum\"\nupper = 1\n");
  EXPECT_NE(m2.find("has no output 'maximum'"), std::string::npos) << m2;
  EXPECT_NE(m2.find("last_tenth_peak_to_peak"), std::string::npos) << m2;  // the valid statistics
  const auto [m3, line3] = error_of("algorithm = \"cobyla\"",
                                    std::string(kPreloadDesign) + "[[constraint]]\noutput = \"release\"\nupper = 1\n");
  EXPECT_NE(m3.find("release.SIGNAL.STATISTIC"), std::string::npos) << m3;
}

TEST(DesignFile, UnknownAlgorithmListsTheChoices) {
  const auto [m, line] = error_of("algorithm = \"simplex\"", kPreloadDesign);
  EXPECT_EQ(line, 4);
  EXPECT_NE(m.find("direct_l"), std::string::npos) << m;
  EXPECT_NE(m.find("cobyla"), std::string::npos) << m;
}

TEST(DesignFile, BobyqaNeedsTwoVariables) {
  const auto [m, line] = error_of("algorithm = \"bobyqa\"", kPreloadDesign);
  EXPECT_EQ(line, 4);
  EXPECT_NE(m.find("cobyla"), std::string::npos) << m;
}

TEST(DesignFile, UnknownConfigKeyIsReportedAtTheVariable) {
  const auto [m, line] = error_of("algorithm = \"cobyla\"",
                                  "[[variable]]\nname = \"p_N\"\nkey = \"suspension.preload\"\nlower = 0.01\nupper = 0.02\n"
                                  "[[objective]]\noutput = \"steady.fh_min_m\"\ntarget = 8e-9\n");
  EXPECT_EQ(line, 7) << m;
  EXPECT_NE(m.find("preload"), std::string::npos) << m;
}

TEST(DesignFile, AbsKeysAreCheckedAgainstTheAbsFile) {
  const std::string head = "[[variable]]\nname = \"w_m\"\n";
  const std::string tail = "lower = 30e-6\nupper = 60e-6\n[[objective]]\noutput = \"steady.fh_min_m\"\ntarget = 8e-9\n";
  {
    const auto [m, line] = error_of("algorithm = \"cobyla\"", head + "key = \"abs.region[trailing pads].polygon_m[0][1]\"\n" + tail);
    EXPECT_EQ(line, 7);
    EXPECT_NE(m.find("'trailing pad'"), std::string::npos) << m;  // the names there
  }
  {
    const auto [m, line] = error_of("algorithm = \"cobyla\"", head + "key = \"abs.region[trailing pad].polygon_m[9][1]\"\n" + tail);
    EXPECT_NE(m.find("index 9"), std::string::npos) << m;
  }
  {
    const auto [m, line] = error_of("algorithm = \"cobyla\"", head + "key = \"abs.region[trailing pad].polygon_m\"\n" + tail);
    EXPECT_NE(m.find("add [INDEX]"), std::string::npos) << m;
  }
  // A linked group: both edges of the pad, -w and +w.
  const fs::path dir = fresh_dir("linked");
  auto reg = registry();
  const auto d = hdisim::design::load_design(
      write_design(dir, "algorithm = \"cobyla\"",
                   head + "keys = [\"abs.region[trailing pad].polygon_m[0][1]\", \"abs.region[trailing pad].polygon_m[2][1]\"]\n"
                          "scale = [-1.0, 1.0]\n" + tail),
      reg);
  ASSERT_EQ(d.variables[0].targets.size(), 2u);
  EXPECT_DOUBLE_EQ(d.variables[0].start, 50e-6);  // from -(-0.05e-3)
}

TEST(DesignFile, ObjectiveNeedsExactlyOneGoal) {
  const auto [m, line] = error_of("algorithm = \"cobyla\"",
                                  "[[variable]]\nname = \"p_N\"\nkey = \"suspension.preload_N\"\nlower = 0.01\nupper = 0.02\n"
                                  "[[objective]]\noutput = \"steady.fh_min_m\"\ntarget = 8e-9\nminimize = true\n");
  EXPECT_EQ(line, 10);
  EXPECT_NE(m.find("exactly one"), std::string::npos) << m;
}

// A result folder that is a file is refused before any solve, at the key or option
// that named it (not as the filesystem's "Not a directory").
TEST(DesignFile, AnOutputFolderThatIsAFileIsRefusedWhereItWasNamed) {
  const fs::path dir = fresh_dir("output_is_a_file");
  const fs::path file = write_design(dir, "algorithm = \"cobyla\"", kPreloadDesign);
  std::ofstream(dir / "out") << "a file\n";
  auto reg = registry();
  try {
    hdisim::design::load_design(file, reg);
    ADD_FAILURE() << "no error";
  } catch (const hdisim::ConfigError& e) {
    EXPECT_EQ(e.line(), 3);  // [design] output_dir
    EXPECT_NE(std::string(e.what()).find("[design] output_dir: '" + (dir / "out").string() +
                                         "' is a regular file; expected a folder"),
              std::string::npos)
        << e.what();
  }
  try {
    hdisim::design::load_design(file, reg, (dir / "out" / "deeper").string());
    ADD_FAILURE() << "no error";
  } catch (const hdisim::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("-o " + (dir / "out" / "deeper").string() + ": error: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("its parent '" + (dir / "out").string() + "' is a regular file"),
              std::string::npos)
        << e.what();
  }
}

// The system shall keep the design files it ships valid: each of configs/designs loads
// with every check short of a solve (keys, outputs, the base config with [set] and
// every variable at its start and bounds, every ABS key against its ABS file).
TEST(DesignFile, TheShippedDesignFilesLoad) {
  auto reg = registry();
  int files = 0;
  for (const auto& e : fs::directory_iterator(fs::path(HDISIM_SOURCE_DIR) / "configs" / "designs")) {
    if (e.path().extension() != ".toml") continue;
    ++files;
    try {
      const auto d = hdisim::design::load_design(e.path(), reg);
      EXPECT_FALSE(d.variables.empty()) << e.path();
      EXPECT_FALSE(d.outputs().empty()) << e.path();
    } catch (const hdisim::ConfigError& err) {
      ADD_FAILURE() << err.what();
    }
  }
  EXPECT_GE(files, 3);
}

// The system shall not leave the scratch folder of the checks that build the case
// behind when they refuse a design file (here [set] names an ABS file that is not
// there): it once stayed, out/check, with the ABS files of the variables' bounds in it.
TEST(DesignFile, ARefusedDesignFileLeavesNoScratchFolder) {
  const fs::path dir = fresh_dir("refused_scratch");
  const fs::path file = write_design(dir, "algorithm = \"cobyla\"",
                                     std::string("[set]\nslider.abs = \"nope.toml\"\n\n") + kPreloadDesign);
  auto reg = registry();
  try {
    hdisim::design::load_design(file, reg);
    ADD_FAILURE() << "no error";
  } catch (const hdisim::ConfigError& e) {
    EXPECT_EQ(e.line(), 6);
    EXPECT_NE(std::string(e.what()).find("nope.toml': no such file"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(dir / "design.toml"));
  EXPECT_FALSE(fs::exists(dir / "out" / "check"));
}
