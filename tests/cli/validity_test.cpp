// The system shall never report a physically impossible state as a result
// (docs/reliability.md, "A run stops where its physics does", "Models out of their
// range"): a run whose slider enters the disk without a contact model, or goes past
// the contact model's validity, stops there naming the time, the place and the cause,
// with its failure report and history; `check` refuses a start into the disk; a model
// used out of its range is a one-line warning, also in the result's `warnings`; and
// the messages print finite numbers and name the key the user wrote.
#include <gtest/gtest.h>

#include <regex>

#include "cli_test_support.hpp"
#include "hdisim/dynamics/history.hpp"
#include "hdisim/io/hdf5_file.hpp"
#include "hdisim/io/json.hpp"

namespace {

namespace fs = std::filesystem;
using cli_test::run;
using cli_test::slurp;

const std::string kSeed = std::string(HDISIM_SOURCE_DIR) + "/configs/femto_mtp.toml";

// cli_test::write_run_config's case, 1000 steps of 0.1 us (about a second).
fs::path write_validity_config(const fs::path& dir) { return cli_test::write_run_config(dir); }

// A disk track flat but for a bump `height_m` high from s = 3.0 to 3.2 mm, which
// reaches the slider's leading edge after about 89 us at 24 m/s.
fs::path write_bump(const fs::path& dir, double height_m) {
  const fs::path file = dir / "bump.csv";
  std::ofstream out(file);
  out << "s_m,z_m\n";
  for (int i = 0; i <= 2000; ++i) {
    const double s = i * 5e-6;
    out << s << "," << (s >= 3.0e-3 - 1e-12 && s <= 3.2e-3 + 1e-12 ? height_m : 0.0) << "\n";
  }
  return file;
}

std::vector<std::string> bump_args(const fs::path& track) {
  return {"--set", "disk_profile.model=\"track_file\"", "--set", "disk_profile.track_file.file=\"" + track.string() + "\"",
          "--set", "disk_profile.track_file.remove_mean=false"};
}

// What a stopped run leaves: the failure report with the place, its history so far,
// a readable checkpoint, and no summary.
void expect_stopped_invalid(const fs::path& out, std::size_t min_rows, std::size_t max_rows) {
  const auto f = hdisim::io::read_json(out / "run_failure.json");
  EXPECT_EQ(f["cause"].get<std::string>(), "physically_invalid");
  const auto& d = f["diagnostics"];
  EXPECT_GE(d["x_m"].get<double>(), 0.0);
  EXPECT_LE(d["x_m"].get<double>(), 0.85e-3);
  EXPECT_LE(std::abs(d["y_m"].get<double>()), 0.35e-3);
  EXPECT_TRUE(d["warnings"].is_array());
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  const auto rows = hdisim::read_history(out / "history.csv").rows();
  EXPECT_GE(rows, min_rows);
  EXPECT_LE(rows, max_rows);
  EXPECT_GE(hdisim::io::Hdf5Reader(out / "checkpoint.h5").integer_attribute("/", "step"), 0);
}

TEST(Validity, ARunStartedIntoTheDiskWithoutContactStopsAtItsStart) {
  const fs::path dir = cli_test::fresh_dir("validity_test_start_low", true), out = dir / "out";
  const auto r = run({"run", write_validity_config(dir).string(), "-o", out.string(), "--set", "dynamics.start_fh_offset_m=-5e-8"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("hdisim run: error: run: the slider is in the disk at t = 0 s: the spacing is -44.", 0), 0u)
      << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("at x = 0\\.8\\d+ mm, y = -?0\\.\\d+ mm, and without a contact model")))
      << r.err;
  EXPECT_NE(r.err.find("cause: the start 50 nm below the steady flying attitude ([dynamics] start_fh_offset_m = -5e-08 "
                       "m); start higher, or choose a [contact] model"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("nan"), std::string::npos) << r.err;
  expect_stopped_invalid(out, 1, 1);
  EXPECT_EQ(hdisim::io::read_json(out / "run_failure.json")["diagnostics"]["t_s"].get<double>(), 0.0);
  EXPECT_LT(hdisim::io::read_json(out / "run_failure.json")["diagnostics"]["fh_min_m"].get<double>(), -40e-9);
  fs::remove_all(dir);
}

TEST(Validity, CheckRefusesAStartIntoTheDisk) {
  const fs::path dir = cli_test::fresh_dir("validity_test_check_start", true);
  const fs::path cfg = write_validity_config(dir);
  auto r = run({"check", cfg.string(), "--set", "dynamics.start=\"attitude\"", "--set", "dynamics.start_fh_offset_m=-5e-8"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "--set dynamics.start_fh_offset_m=-5e-8: error: [dynamics] start_fh_offset_m: expected a [dynamics] "
                   "start = \"attitude\" above the disk; the start (fh -35 nm, pitch 180 urad, roll 0 urad) puts the "
                   "ABS at x = 0.8224 mm, y = -0.0426 mm 30.03 nm into the disk, and without a [contact] model every "
                   "node must be above the disk (the air bearing needs a film there)\n");
  // A disk 1 um up under the whole slider: the disk profile is what puts it there.
  std::ofstream(dir / "high.csv") << "s_m,z_m\n-1,1e-6\n1,1e-6\n";
  r = run({"check", cfg.string(), "--set", "dynamics.start=\"attitude\"", "--set", "disk_profile.model=\"track_file\"",
           "--set", "disk_profile.track_file.file=\"" + (dir / "high.csv").string() + "\"", "--set",
           "disk_profile.track_file.remove_mean=false"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("--set disk_profile.model=\"track_file\": error: [disk_profile] model: expected a [dynamics] "
                        "start = \"attitude\" above the disk; ",
                        0),
            0u)
      << r.err;
  EXPECT_NE(r.err.find("into the disk (the disk profile is 1000 nm high there)"), std::string::npos) << r.err;
  // The run refuses it as check does, before anything is written.
  r = run({"run", cfg.string(), "-o", (dir / "out").string(), "--set", "dynamics.start=\"attitude\"", "--set",
           "dynamics.start_fh_offset_m=-5e-8"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("[dynamics] start_fh_offset_m: expected a [dynamics] start = \"attitude\" above the disk"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "history.csv"));
  fs::remove_all(dir);
}

// The issue's case: a track with a 1 um bump "completed" with a mean minimum spacing
// of -885,651 nm. It stops where the bump reaches the leading edge.
TEST(Validity, ARunOverABumpWithoutContactStopsWhereTheSliderMeetsIt) {
  const fs::path dir = cli_test::fresh_dir("validity_test_bump", true), out = dir / "out";
  std::vector<std::string> args{"run", write_validity_config(dir).string(), "-o", out.string()};
  for (const auto& a : bump_args(write_bump(dir, 1e-6))) args.push_back(a);
  const auto r = run(args);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(std::regex_search(r.err, std::regex("^hdisim run: error: run: the slider is in the disk at t = 8\\.9\\de-05 "
                                                  "s: the spacing is -\\d+(\\.\\d+)? nm at x = 0\\.0000 mm")))
      << r.err;
  EXPECT_NE(r.err.find("and the disk profile (track_file) is "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("; cause: the disk profile's height there (a [contact] model gives the impact's forces)"),
            std::string::npos)
      << r.err;
  expect_stopped_invalid(out, 850, 950);
  fs::remove_all(dir);
}

// With a contact model the same bump is an interference of hundreds of nanometres, past
// what the elastic model is valid for (0.5 % of the contact's size): the run stops there.
TEST(Validity, ARunOverABumpWithContactStopsPastTheModelsValidity) {
  const fs::path dir = cli_test::fresh_dir("validity_test_bump_contact", true), out = dir / "out";
  std::vector<std::string> args{"run", write_validity_config(dir).string(), "-o", out.string(), "--set",
                                "contact.model=\"influence_coefficient\""};
  for (const auto& a : bump_args(write_bump(dir, 1e-6))) args.push_back(a);
  const auto r = run(args);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(std::regex_search(
      r.err, std::regex("hdisim run: error: run: the contact is past what its model is valid for at t = 8\\.9\\de-05 s: "
                        "\\[contact\\] influence_coefficient: elastic approach \\(interference of the undeformed "
                        "surfaces\\) 2\\.\\d+e-07 m at x = 0\\.0\\d+ mm, y = -0\\.\\d+ mm is above 1\\.\\d+e-07 m, "
                        "max_approach_over_contact_size x the contact patch's size")))
      << r.err;
  EXPECT_NE(r.err.find("cause: the disk profile's height there"), std::string::npos) << r.err;
  expect_stopped_invalid(out, 850, 950);
  fs::remove_all(dir);
}

// The asperity models' bound: a separation far below their fitted range (-15.7 sigma
// here) describes merged asperities, which neither statistics has.
TEST(Validity, AnAsperityContactPastItsSeparationBoundIsRefused) {
  const fs::path dir = cli_test::fresh_dir("validity_test_asperity", true);
  const auto r = run({"pressure", kSeed, "--set", "attitude.fh_m=-1e-8", "--set", "contact.model=\"greenwood_williamson\"",
                      "--set", "grid.nx=65", "--set", "grid.ny=65", "--set", "output.plots=false", "-o",
                      (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("hdisim pressure: error: pressure: the contact is past what its model is valid for: [contact] "
                        "greenwood_williamson: asperity separation (h - asperity_mean_height_m) / sigma -15.72 at x = "
                        "0.8286 mm, y = -0.0457 mm is below -3, min_separation_sigma, below which nearly every summit is "
                        "in contact and the asperities are no longer independent\n",
                        0),
            0u)
      << r.err;
  EXPECT_EQ(hdisim::io::read_json(dir / "out" / "pressure_failure.json")["cause"].get<std::string>(),
            "physically_invalid");
  // Within it (1 nm above the disk) the solve is a result, without a word.
  const auto ok = run({"pressure", kSeed, "--set", "attitude.fh_m=1e-9", "--set", "contact.model=\"greenwood_williamson\"",
                       "--set", "grid.nx=65", "--set", "grid.ny=65", "--set", "output.plots=false", "-o",
                       (dir / "ok").string()});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ok.err.find("[contact]"), std::string::npos) << ok.err;
  fs::remove_all(dir);
}

// The warnings of the issue, each one line on stderr and in the result's `warnings`.
void expect_warning(const std::string& err, const fs::path& result, const std::string& start) {
  const auto w = hdisim::io::read_json(result)["warnings"];
  ASSERT_TRUE(w.is_array()) << result;
  bool found = false;
  for (const auto& line : w) found = found || line.get<std::string>().rfind(start, 0) == 0;
  EXPECT_TRUE(found) << start << "\n" << w.dump();
  EXPECT_NE(err.find("warning: " + start), std::string::npos) << err;
}

TEST(Validity, ContactPressureAboveTheHardnessIsAWarning) {
  // The seed slider flying in contact (129^2): 15.58 MPa at the trailing pad, against
  // a hardness set below it (the default 10 GPa is not reached within the model's
  // validity on this slider: the pressure is a strain of E* times it).
  const fs::path dir = cli_test::fresh_dir("validity_test_hardness", true);
  const std::vector<std::string> args{"steady", kSeed, "--set", "grid.nx=129", "--set", "grid.ny=129", "--set",
                                      "output.plots=false", "--set", "contact.influence_coefficient.hardness_Pa=1e7"};
  auto with = [&](std::vector<std::string> more) {
    std::vector<std::string> a = args;
    a.insert(a.end(), more.begin(), more.end());
    return run(a);
  };
  const auto r = with({"-o", (dir / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_warning(r.err, dir / "out" / "steady.json",
                 "[contact] influence_coefficient: elastic contact pressure 1.558e+07 Pa at x = ");
  EXPECT_NE(r.err.find(" is above 1e+07 Pa, the hardness (hardness_Pa): the surfaces would yield\n"), std::string::npos)
      << r.err;
  // Past max_pressure_over_hardness times the hardness it is no answer.
  const auto hard = with({"--set", "contact.influence_coefficient.max_pressure_over_hardness=1.2", "-o",
                          (dir / "hard").string()});
  EXPECT_EQ(hard.exit_code, 1);
  EXPECT_NE(hard.err.find("steady: the contact is past what its model is valid for: [contact] influence_coefficient: "
                          "elastic contact pressure 1.558e+07 Pa at x = "),
            std::string::npos)
      << hard.err;
  EXPECT_NE(hard.err.find(" is above 1.2e+07 Pa, max_pressure_over_hardness x hardness_Pa, past which the elastic answer "
                          "has no meaning"),
            std::string::npos)
      << hard.err;
  EXPECT_EQ(hdisim::io::read_json(dir / "hard" / "steady_failure.json")["cause"].get<std::string>(),
            "physically_invalid");
  EXPECT_FALSE(fs::exists(dir / "hard" / "steady.json"));
  fs::remove_all(dir);
}

// The issue's slider rolled 10 mrad into the disk, whose 12.9 GPa was reported without a
// word: an interference of 2.9 um, a strain of 1 % (against the contact's size), past
// the elastic model's validity. Refused, with the hardness warning beside it.
TEST(Validity, AContactPastTheElasticModelsValidityIsRefused) {
  const fs::path dir = cli_test::fresh_dir("validity_test_roll", true);
  const auto bad = run({"pressure", kSeed, "--set", "attitude.roll_rad=0.01", "--set", "output.plots=false", "-o",
                        (dir / "bad").string()});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("warning: [contact] influence_coefficient: elastic contact pressure 1.299e+10 Pa at x = "
                         "0.6389 mm, y = 0.3086 mm is above 1e+10 Pa"),
            std::string::npos)
      << bad.err;
  EXPECT_NE(bad.err.find("hdisim pressure: error: pressure: the contact is past what its model is valid for: [contact] "
                         "influence_coefficient: elastic approach (interference of the undeformed surfaces) 2.916e-06 m "
                         "at x = 0.6389 mm, y = 0.3086 mm is above 1.476e-06 m, max_approach_over_contact_size x the contact "
                         "patch's size, the square root of its real area (0.0002952 m)"),
            std::string::npos)
      << bad.err;
  const auto f = hdisim::io::read_json(dir / "bad" / "pressure_failure.json");
  EXPECT_EQ(f["cause"].get<std::string>(), "physically_invalid");
  EXPECT_EQ(f["diagnostics"]["warnings"].size(), 1u);
  EXPECT_FALSE(fs::exists(dir / "bad" / "pressure.json"));
  fs::remove_all(dir);
}

TEST(Validity, AKnudsenNumberOutsideTheSlipLawsRangeIsAWarning) {
  const fs::path dir = cli_test::fresh_dir("validity_test_knudsen", true);
  const auto r = run({"pressure", kSeed, "--set", "slip.model=\"first_order\"", "--set", "contact.model=\"none\"",
                      "--set", "grid.nx=65", "--set", "grid.ny=65", "--set", "attitude.fh_m=10e-9", "--set",
                      "output.plots=false", "-o", (dir / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_warning(r.err, dir / "out" / "pressure.json",
                 "[slip] first_order: local Knudsen number lambda_a p_a / (p h) 1.347 at x = 0.5742 mm, y = -0.2346 mm "
                 "is above 0.1, the law's range: first-order slip is derived for the slip-flow regime, Kn <= 0.1");
  // The exact law has no range to leave.
  const auto exact = run({"pressure", kSeed, "--set", "contact.model=\"none\"", "--set", "grid.nx=65", "--set",
                          "grid.ny=65", "--set", "attitude.fh_m=10e-9", "--set", "output.plots=false", "-o",
                          (dir / "exact").string()});
  ASSERT_EQ(exact.exit_code, 0) << exact.err;
  EXPECT_EQ(exact.err.find("warning: [slip]"), std::string::npos) << exact.err;
  fs::remove_all(dir);
}

TEST(Validity, AGridTooCoarseForTheContactPatchIsAWarning) {
  // The seed configuration's trailing-pad contact is 2 nodes across at 65^2.
  const fs::path dir = cli_test::fresh_dir("validity_test_coarse", true);
  const auto r = run({"steady", kSeed, "--set", "grid.nx=65", "--set", "grid.ny=65", "--set", "output.plots=false",
                      "-o", (dir / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_warning(r.err, dir / "out" / "steady.json",
                 "[grid]: nodes across the contact patch (in x) 2 at x = 0.8260 mm, y = -0.0366 mm is below 4, the "
                 "fewest that resolve it; refine the grid there ([grid] refine_x_m and refine_y_m bands, or nx and ny)");
  fs::remove_all(dir);
}

TEST(Validity, AWarningFreeRunListsNone) {
  const fs::path dir = cli_test::fresh_dir("validity_test_no_warnings", true);
  const auto r = run({"run", write_validity_config(dir).string(), "-o", (dir / "out").string(), "--set", "dynamics.t_end_s=1e-5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto w = hdisim::io::read_json(dir / "out" / "summary.json")["warnings"];
  ASSERT_TRUE(w.is_array());
  EXPECT_TRUE(w.empty());
  fs::remove_all(dir);
}

// The issue's messages: a negative or zero fh named as the key the user wrote, with
// finite numbers (they printed "nane+nan" and blamed [air] viscosity_Pa_s).
TEST(Validity, MessagesNameTheKeyWrittenAndPrintFiniteNumbers) {
  for (const std::string fh : {"-1e-8", "0"}) {
    const auto r = run({"check", kSeed, "--set", "attitude.fh_m=" + fh, "--set", "attitude.pitch_rad=0"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "--set attitude.fh_m=" + fh + ": error: [attitude] fh_m: expected an attitude whose ABS plane "
                     "lies above the disk somewhere, got fh_m = " + (fh == "0" ? "0" : "-1e-08") +
                     " m with pitch 0 rad and roll 0 rad: the plane is at or below the disk everywhere (raise fh_m "
                     "or pitch_rad)\n");
  }
  // dt_s against t_end_s at the one the user wrote last, with readable figures
  // (std::to_string printed 0.000000 s).
  const fs::path cfg_dir = cli_test::fresh_dir("validity_test_times", true);
  const fs::path cfg = write_validity_config(cfg_dir);
  auto t = run({"check", cfg.string(), "--set", "dynamics.t_end_s=1e-9"});
  EXPECT_EQ(t.err, "--set dynamics.t_end_s=1e-9: error: [dynamics] t_end_s: expected at least dt_s (1e-07 s), got "
                   "1e-09 s\n");
  t = run({"check", cfg.string(), "--set", "dynamics.dt_s=1e-3"});
  EXPECT_EQ(t.err, "--set dynamics.dt_s=1e-3: error: [dynamics] dt_s: expected at most t_end_s (0.0001 s), got 0.001 s\n");
  fs::remove_all(cfg_dir);
  // Pitched up, a negative fh is a slider in contact: without a contact model the
  // pressure solve refuses it, naming where it is in the disk.
  const fs::path dir = cli_test::fresh_dir("validity_test_messages", true);
  const auto r = run({"pressure", kSeed, "--set", "attitude.fh_m=-1e-8", "--set", "contact.model=\"none\"", "--set",
                      "grid.nx=65", "--set", "grid.ny=65", "-o", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("hdisim pressure: error: pressure: the slider is in the disk: the spacing is -7.86 nm at x = "
                        "0.8286 mm, y = -0.0457 mm",
                        0),
            0u)
      << r.err;
  EXPECT_EQ(r.err.find("nan"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("viscosity"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

// The issue's skew of 45 degrees: "no equilibrium" names the skew as what moved the
// slider out of the range where its ABS balances the load.
TEST(Validity, NoEquilibriumNamesTheInputsThatMostChangeTheImbalance) {
  const fs::path dir = cli_test::fresh_dir("validity_test_skew", true);
  const auto r = run({"steady", kSeed, "--set", "disk.skew_deg=45", "--set", "grid.nx=65", "--set", "grid.ny=65",
                      "--set", "output.plots=false", "-o", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("steady attitude no equilibrium: "), std::string::npos) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("the inputs that most change the imbalance there \\(scaled 0\\.\\d+\\): "
                                                  "\\[disk\\] skew_deg = 45 deg \\(--set disk\\.skew_deg=45; with its "
                                                  "default 0 deg it is 0\\.0\\d+\\)")))
      << r.err;
  EXPECT_NE(r.err.find("; [disk] skew_deg moves the slider out of the range where the ABS can balance the load; see "
                       "steady_history.csv"),
            std::string::npos)
      << r.err;
  // The preload's default makes it worse: named with its figure, not as the cause.
  EXPECT_EQ(r.err.find("preload_N moves"), std::string::npos) << r.err;
  const auto f = hdisim::io::read_json(dir / "out" / "steady_failure.json");
  EXPECT_NE(f["diagnostics"]["failure"].get<std::string>().find("[disk] skew_deg moves"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
