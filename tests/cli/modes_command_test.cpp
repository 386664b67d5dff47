// `hdisim modes` end to end through the real binary: the micro-trailing-pad slider
// out of contact on a coarse grid (its result files and table, the state it
// linearises about), and how it refuses bad [modes] values.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using cli_test::run;
using cli_test::slurp;

// Out of contact, 1.5 g, 65 x 65: a second or two.
const std::vector<std::string> kModesCoarse = {"--set", "grid.nx=65",          "--set", "grid.ny=65",
                                          "--set", "contact.model=none",  "--set", "adhesion.model=none",
                                          "--set", "friction.model=none", "--set", "suspension.preload_N=0.0147"};

std::vector<std::string> modes_args(std::vector<std::string> a, const std::vector<std::string>& more = {}) {
  a.insert(a.end(), kModesCoarse.begin(), kModesCoarse.end());
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

TEST(ModesCommand, WritesModesFilmCoefficientsAndPlotsAndPrintsTheTable) {
  const auto dir = cli_test::fresh_dir("modes_test_ok");
  const auto r = run(modes_args({"modes", cli_test::kFemtoConfig, "-o", dir.string()}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("first pitch"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("roll"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("down-track (x)"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(slurp(dir / "modes.json"));
  EXPECT_EQ(j["state"], "steady");
  ASSERT_GE(j["modes"].size(), 5u);
  for (const auto& m : j["modes"]) {
    const double f = m["frequency_Hz"], zeta = m["damping_ratio"], g = m["growth_rate_1_s"];
    EXPECT_GT(f, 1e3);
    EXPECT_LT(f, 3e6);
    // zeta = -Re s / |s|
    EXPECT_NEAR(zeta, -g / std::hypot(2 * M_PI * f, g), 1e-9);
    double sum = 0;
    for (const auto& [k, v] : m["growth_rate_shares_1_s"].items()) sum += v.get<double>();
    EXPECT_NEAR(sum, g, 1e-6 * std::hypot(2 * M_PI * f, g)) << m["name"];
    double part = 0;
    for (const auto& [k, v] : m["participation"].items()) part += v.get<double>();
    EXPECT_NEAR(part, 1.0, 1e-12);
  }
  // The suspension's in-plane mode: sqrt(k_x / m) / 2 pi = 7.57 kHz with the 0.58 mg slider.
  bool x_mode = false;
  for (const auto& m : j["modes"])
    if (m["name"] == "down-track (x)") {
      x_mode = true;
      EXPECT_NEAR(m["frequency_Hz"].get<double>() / 7.57e3, 1.0, 0.02);
    }
  EXPECT_TRUE(x_mode);
  const std::string csv = slurp(dir / "film_coefficients.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')).substr(0, 40), "f_Hz,K_z_z_N_m,K_z_pitch_N_rad,K_z_roll_");
  EXPECT_NE(csv.find("C_pitch_pitch_N_m_s_rad"), std::string::npos);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 101);  // the header and [modes] points = 100
  EXPECT_TRUE(fs::exists(dir / "modes.png"));
  // Where the film works on each air-bearing mode: by the ABS file's region names,
  // summing to the film pressure's share, with a map per mode.
  const std::vector<std::string> regions = {"leading taper", "leading step", "side step ID", "side step OD",
                                            "leading pad",   "side rail ID", "side rail OD", "trailing step",
                                            "trailing pad",  "base recess"};
  int mapped = 0;
  for (const auto& m : j["modes"]) {
    if (!m.contains("film_pressure_by_region_1_s")) continue;
    double sum = 0;
    for (const auto& [k, v] : m["film_pressure_by_region_1_s"].items()) {
      EXPECT_NE(std::find(regions.begin(), regions.end(), k), regions.end()) << k;
      sum += v.get<double>();
    }
    const double film = m["growth_rate_shares_1_s"]["film pressure"];
    EXPECT_NEAR(sum, film, 1e-9 * std::abs(film) + 1e-9) << m["name"];
    const std::string name = m["name"];
    if (name == "first pitch" || name == "roll" || name == "second pitch") {
      std::string stem = name;
      std::replace(stem.begin(), stem.end(), ' ', '_');
      EXPECT_TRUE(fs::exists(dir / ("mode_" + stem + "_work.png"))) << stem;
      ++mapped;
    }
  }
  EXPECT_GE(mapped, 2);
  const std::string work = slurp(dir / "mode_work.csv");
  EXPECT_NE(work.find("first_pitch_growth_1_s_m2"), std::string::npos);
  EXPECT_NE(r.out.find("film work map"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

TEST(ModesCommand, LinearisesAboutTheAttitudeWhenAsked) {
  const auto dir = cli_test::fresh_dir("modes_test_attitude");
  const auto r = run(modes_args({"modes", cli_test::kFemtoConfig, "-o", dir.string(), "--at", "attitude", "--set", "output.plots=false",
                           "--set", "modes.dofs=z,pitch,roll"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir / "modes.json"));
  EXPECT_EQ(j["state"], "attitude");
  EXPECT_DOUBLE_EQ(j["fh_tec_m"].get<double>(), 10e-9);  // femto_mtp.toml's [attitude]
  for (const auto& m : j["modes"]) EXPECT_LT(m["participation"]["x"].get<double>(), 1e-20) << m["name"];
  fs::remove_all(dir);
}

TEST(ModesCommand, RefusesABadDofListAndABandTheWrongWayRound) {
  const auto dir = cli_test::fresh_dir("modes_test_bad");
  auto r = run(modes_args({"modes", cli_test::kFemtoConfig, "-o", dir.string(), "--set", "modes.dofs=z,heave"}));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--set modes.dofs=z,heave: error: [modes] dofs: unknown degree of freedom 'heave'; valid: z, "
                       "pitch, roll, x, y, yaw"),
            std::string::npos)
      << r.err;
  r = run(modes_args({"modes", cli_test::kFemtoConfig, "-o", dir.string(), "--set", "modes.f_max_Hz=100.0"}));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("[modes] f_max_Hz: expected more than f_min_Hz (1000 Hz), got 100 Hz"), std::string::npos)
      << r.err;
  r = run(modes_args({"modes", cli_test::kFemtoConfig, "-o", dir.string(), "--at", "rest"}));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("steady, attitude"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "modes.json"));
  fs::remove_all(dir);
}

}  // namespace
