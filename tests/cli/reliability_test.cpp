// The system shall refuse bad input with one message naming the file, line and key,
// what was expected and what was got, before it solves anything: a config path that
// is no file, a case that cannot be built (a missing ABS file, reversed refinement
// bands, a grid too big for the memory), type-correct but physically absurd values,
// an output path that is a file; and `check` shall refuse whatever a run would.
#include <gtest/gtest.h>

#include <regex>

#include "cli_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using cli_test::run;

const fs::path kDir = fs::path(HDISIM_BINARY_DIR) / "tests" / "cli_reliability";

fs::path write_file(const std::string& name, const std::string& text) {
  fs::create_directories(kDir);
  std::ofstream(kDir / name, std::ios::binary) << text;
  return kDir / name;
}

// An output folder of the running test's own: ctest runs the tests in parallel.
fs::path out_dir() {
  return kDir / "out" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
}

// `check`, `pressure` and `steady` refuse the config with the same message (the run
// commands adding where their failure report is).
void expect_refused(const fs::path& config, const std::string& message) {
  for (const std::string command : {"check", "pressure", "steady"}) {
    const auto r = run({command, config.string(), "-o", out_dir().string()});
    EXPECT_EQ(r.exit_code, 1) << command;
    const std::string report =
        command == "check" ? "" : "\n  failure report: " + (out_dir() / (command + "_failure.json")).string();
    EXPECT_EQ(r.err, message + report + "\n") << command;
    EXPECT_EQ(r.out, "") << command;
  }
}

TEST(Reliability, AConfigPathThatIsAFolderOrADeviceIsRefused) {
  fs::create_directories(kDir / "a_folder");
  const std::string folder = (kDir / "a_folder").string();
  for (const char* command : {"check", "pressure", "geometry"}) {
    const auto r = run({command, folder});
    EXPECT_EQ(r.exit_code, 1) << command;
    EXPECT_EQ(r.err, folder + ": error: cannot read the config file: it is a folder, expected a file\n") << command;
  }
  const auto r = run({"check", "/dev/null"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "/dev/null: error: cannot read the config file: it is not a regular file (a device, pipe or "
                   "socket)\n");
}

TEST(Reliability, CheckReadsTheAbsFile) {
  const auto config = write_file("missing_abs.toml", "[slider]\nabs = \"nope.toml\"\n");
  expect_refused(config, config.string() + ":2:7: error: [slider] abs: cannot read the ABS geometry file '" +
                             (kDir / "nope.toml").string() + "': no such file");
  fs::create_directories(kDir / "abs_folder");
  const auto folder = write_file("folder_abs.toml", "[slider]\nabs = \"abs_folder\"\n");
  expect_refused(folder, folder.string() + ":2:7: error: [slider] abs: cannot read the ABS geometry file '" +
                             (kDir / "abs_folder").string() + "': it is a folder, expected a file");
  // An ABS file that reads but is wrong: the geometry's own message.
  write_file("bowtie.toml", "length_m = 0.85e-3\nbase_depth_m = 1e-6\n[[region]]\ndepth_m = 0\n"
                            "polygon_m = [[1e-4, -1e-4], [3e-4, 1e-4], [3e-4, -1e-4], [1e-4, 1e-4]]\n");
  const auto bowtie = write_file("bowtie_abs.toml", "[slider]\nabs = \"bowtie.toml\"\n");
  const auto r = run({"check", bowtie.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "hdisim check: error: " + (kDir / "bowtie.toml").string() +
                       ":3: region[1]: the polygon crosses itself: edge 1 (vertices 1-2) and edge 3 (vertices 3-4) "
                       "meet at (0.0002, 0) m; list the vertices in order around the outline\n");
}

TEST(Reliability, CheckBuildsTheGrid) {
  const auto reversed = write_file("reversed.toml", "[grid]\nrefine_x_m = [0.8e-3, 0.7e-3]\nrefine_x_factor = [2.0]\n");
  expect_refused(reversed, reversed.string() + ":2:14: error: [grid] refine_x_m band 1 is [0.0008, 0.0007]; expected "
                                               "lo < hi");
  const auto count = write_file("count.toml", "[grid]\nrefine_y_m = [-1e-4, 1e-4]\nrefine_y_factor = [2.0, 3.0]\n");
  expect_refused(count, count.string() + ":2:14: error: [grid] refine_y_m has 2 entries but refine_y_factor has 2; give "
                                         "two entries (lo, hi) per band and one factor per band");
  const auto outside = write_file("outside.toml", "[grid]\nrefine_x_m = [1e-2, 2e-2]\nrefine_x_factor = [2.0]\n");
  expect_refused(outside, outside.string() + ":2:14: error: [grid] refine_x_m band 1 [0.01, 0.02] m lies outside the "
                                             "slider's x range [0, 0.00085] m");
}

TEST(Reliability, SliderListsOfTheWrongLengthAreLocated) {
  // Found by fuzzing: SliderSpec refused them with no file or line.
  const auto f = write_file("mass_centre.toml", "[slider]\nmass_centre_m = [0.5e-3, 0.0, 0, 15e-3]\n");
  expect_refused(f, f.string() + ":2:17: error: [slider] mass_centre_m: expected 3 values [x, y, z] in metres (or "
                                 "none), got 4");
  const auto t = write_file("transducer.toml", "[slider]\ntransducer_m = [0.8e-3]\n");
  expect_refused(t, t.string() + ":2:16: error: [slider] transducer_m: expected 2 values [x, y] in metres (or none), "
                                 "got 1");
}

TEST(Reliability, AGridTooBigForTheMemoryIsRefusedBeforeAllocating) {
  const auto config = write_file("huge.toml", "[grid]\nnx = 1000000\nny = 1000000\n");
  for (const char* command : {"check", "pressure", "geometry"}) {
    const auto r = run({command, config.string(), "-o", out_dir().string()});
    EXPECT_EQ(r.exit_code, 1) << command;
    EXPECT_TRUE(std::regex_search(
        r.err, std::regex("^" + config.string() +
                          R"(:2:6: error: \[grid\] nx x ny: expected a grid whose solve fits in the memory available \([0-9.]+ [kMGT]B\), got 1000000 x 1000000 = 1e\+12 nodes, which need about 3 PB \(257 x 257 needs about 218.1 MB\)\n)")))
        << command << ": " << r.err;
  }
}

TEST(Reliability, PhysicallyAbsurdValuesAreRefusedNamingTheInput) {
  auto f = write_file("rpm.toml", "[disk]\nrpm = 1e300\n");
  expect_refused(f, f.string() + ":2:7: error: [disk] rpm: expected a value for which the disk speed U = 2 pi radius "
                                 "rpm / 60 is at most 343 m/s (the speed of sound; disks run below 100 m/s; 10000 "
                                 "rev/min gives 23.98 m/s), got 1e+300 rev/min, which gives 2.398e+297 m/s");
  f = write_file("viscosity.toml", "[air]\nviscosity_Pa_s = 1e10\n");
  expect_refused(f, f.string() + ":2:18: error: [air] viscosity_Pa_s: expected a value for which the bearing number 6 "
                                 "mu U L / (p_a fh^2) is at most 1e+10 (air bearings stay below 1e9; 1.806e-05 Pa s "
                                 "gives 2.18e+05), got 1e+10 Pa s, which gives 1.207e+20");
  f = write_file("mfp.toml", "[air]\nmean_free_path_m = 1e3\n");
  expect_refused(f, f.string() + ":2:20: error: [air] mean_free_path_m: expected a value for which the Knudsen number "
                                 "lambda / fh is at most 10000 (a slider touching the disk stays below 1e3; 6.35e-08 m "
                                 "gives 6.35), got 1000 m, which gives 1e+11");
  // Several inputs enter the bearing number; the one furthest from its usual value is named.
  f = write_file("pressure.toml", "[air]\npressure_Pa = 1e-300\n[attitude]\nfh_m = 5e-9\n");
  expect_refused(f, f.string() + ":2:15: error: [air] pressure_Pa: expected a value for which the bearing number 6 mu "
                                 "U L / (p_a fh^2) is at most 1e+10 (air bearings stay below 1e9; 101325 Pa gives "
                                 "8.72e+05), got 1e-300 Pa, which gives 8.835e+310");
  // A slider in contact whose recessed trailing edge puts the ABS plane's fh below
  // zero is valid; a plane below the disk everywhere is not (and no NaN is printed).
  EXPECT_EQ(run({"check", write_file("contact.toml", "[attitude]\nfh_m = -1.6e-9\npitch_rad = 1.1e-4\n").string()})
                .exit_code,
            0);
  f = write_file("below.toml", "[attitude]\nfh_m = -1e-8\npitch_rad = 0.0\n");
  expect_refused(f, f.string() + ":2:8: error: [attitude] fh_m: expected an attitude whose ABS plane lies above the "
                                 "disk somewhere, got fh_m = -1e-08 m with pitch 0 rad and roll 0 rad: the plane is at "
                                 "or below the disk everywhere (raise fh_m or pitch_rad)");
  f = write_file("fh.toml", "[attitude]\nfh_m = 1e-3\n");
  expect_refused(f, f.string() + ":2:8: error: [attitude] fh_m: expected a spacing for which the largest spacing of "
                                 "the ABS plane is at most 0.1 x the slider length 0.00085 m (the Reynolds equation is "
                                 "a thin-film theory), got 0.001 m (largest spacing 0.001 m)");
  // From --set, the override is named.
  const auto r = run({"check", write_file("plain.toml", "").string(), "--set", "disk.radius_m=1e300"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("--set disk.radius_m=1e300: error: [disk] radius_m: expected a value for which the disk speed", 0),
            0u)
      << r.err;
}

TEST(Reliability, AnOutputPathThatIsAFileIsRefusedBeforeTheSolve) {
  const auto file = write_file("taken", "not a folder\n");
  const auto config = write_file("plain.toml", "");
  for (const char* command : {"check", "pressure", "steady", "geometry"}) {
    const auto r = run({command, config.string(), "-o", file.string()});
    EXPECT_EQ(r.exit_code, 1) << command;
    EXPECT_EQ(r.err, "-o " + file.string() + ": error: [output] dir: '" + file.string() +
                         "' is a regular file; expected a folder for the results (it is created when missing)\n")
        << command;
  }
  const auto in_config = write_file("out_file.toml", "[output]\ndir = \"" + file.string() + "\"\n");
  const auto r = run({"pressure", in_config.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, in_config.string() + ":2:7: error: [output] dir: '" + file.string() +
                       "' is a regular file; expected a folder for the results (it is created when missing)\n");
}

TEST(Reliability, InspectSlipRefusesANonFiniteFlowFactor) {
  const auto r = run({"inspect", "slip", "fukui_kaneko", "--D", "1,1e-310"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "hdisim inspect: error: --D: slip model 'fukui_kaneko' gives a non-finite flow factor at D = "
                   "1e-310 (Qbar = inf); expected values of D where its law is finite, such as 1e-6 to 1e6\n");
  // Every built-in law is finite over the range the message offers.
  for (const char* model : {"continuum", "first_order", "second_order", "fukui_kaneko", "fk_wu_bogy", "wu_bogy_first",
                            "wu_bogy_second"})
    EXPECT_EQ(run({"inspect", "slip", model, "--D", "1e-6,1e6"}).exit_code, 0) << model;
}

}  // namespace
