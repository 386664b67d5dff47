// The optimisation loop on the 41^2 micro-trailing-pad slider out of contact: it finds
// the preload that flies the slider at a given minimum spacing (against bisection),
// records a failed evaluation as infeasible (and goes on past one), and resumes to the
// same result.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

#include "design_test_support.hpp"
#include "hdisim/core/text_file.hpp"
#include "hdisim/sections/run_schema.hpp"

using namespace design_test;
using hdisim::design::Evaluation;

namespace {

std::vector<std::string> lines_of(const fs::path& file) {
  std::istringstream in(hdisim::read_text_file(file).text);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// A design.csv row without its wall time and status columns (the last four: wall_s,
// status, cause come last; wall_s differs from run to run).
std::string without_wall_time(const std::string& row) {
  std::string r = row;
  for (int k = 0; k < 3; ++k) r = r.substr(0, r.rfind(','));
  return r;
}

// The preload that flies at 8 nm, by bisection on [0.010, 0.020] N (the minimum
// spacing falls as the preload grows): `steps` halvings, to 0.01 / 2^steps N.
void bisect_preload(const hdisim::design::Design& d, hdisim::PluginRegistry& reg, const fs::path& scratch, int steps,
                    double& bisected) {
  double lo = 0.010, hi = 0.020;
  for (int k = 0; k < steps; ++k) {
    const double mid = 0.5 * (lo + hi);
    const Evaluation e = hdisim::design::evaluate(d, reg, {mid}, scratch);
    ASSERT_TRUE(e.ok) << e.cause;
    (e.outputs[0] > 8e-9 ? lo : hi) = mid;
  }
  bisected = 0.5 * (lo + hi);
}

// A whole design run, its progress into `progress`, without the convergence plot.
hdisim::design::Outcome run_without_plots(const hdisim::design::Design& d, hdisim::PluginRegistry& reg,
                                          std::ostringstream& progress) {
  hdisim::design::RunOptions options;
  options.plots = false;
  return hdisim::design::run_design(d, reg, options, progress);
}

}  // namespace

TEST(DesignRun, FindsThePreloadOfAGivenSpacingAsBisectionDoes) {
  const fs::path dir = fresh_dir("preload");
  auto reg = registry();
  const auto d = hdisim::design::load_design(
      write_design(dir, "algorithm = \"cobyla\"\nmax_evaluations = 15", kPreloadDesign), reg);
  double bisected = 0;
  ASSERT_NO_FATAL_FAILURE(bisect_preload(d, reg, dir / "scratch", 12, bisected));  // well inside the 0.5 % asked
  std::ostringstream progress;
  const auto r = run_without_plots(d, reg, progress);
  ASSERT_GE(r.best, 0) << progress.str();
  const Evaluation& best = r.evaluations[std::size_t(r.best)];
  EXPECT_NEAR(best.x[0], bisected, 0.005 * bisected) << progress.str();
  EXPECT_NEAR(best.outputs[0], 8e-9, 0.005 * 8e-9);
  EXPECT_LE(int(r.evaluations.size()), 15);
  // One row per evaluation, units in the header, and the best design as a config.
  const auto rows = lines_of(dir / "out" / "design.csv");
  EXPECT_EQ(rows.size(), r.evaluations.size() + 1);
  EXPECT_EQ(rows[0], "evaluation_1,preload_N,steady.fh_min_m,objective_1,violation_1,merit_1,feasible_1,wall_s,status,cause");
  EXPECT_TRUE(fs::exists(dir / "out" / "summary.json"));
  // The best config runs: the same spacing from it.
  auto reg2 = registry();
  const auto again = hdisim::load_config(hdisim::run_schema(), dir / "out" / "best_config.toml", {}, reg2);
  EXPECT_DOUBLE_EQ(again.plugin("suspension")->params.real("preload_N"), best.x[0]);
}

TEST(DesignRun, AFailedEvaluationIsRecordedAsInfeasible) {
  const fs::path dir = fresh_dir("failed");
  auto reg = registry();
  std::string text = kPreloadDesign;
  text.replace(text.find("upper = 0.020"), 13, "upper = 0.300");
  const auto d = hdisim::design::load_design(write_design(dir, "algorithm = \"direct_l\"\nmax_evaluations = 5", text), reg);
  // 0.25 N is past what this air bearing carries without contact: no equilibrium.
  const Evaluation e = hdisim::design::evaluate(d, reg, {0.25}, dir / "scratch");
  EXPECT_FALSE(e.ok);
  EXPECT_NE(e.cause.find("no equilibrium"), std::string::npos) << e.cause;
  EXPECT_FALSE(e.feasible());
  std::ostringstream progress;
  const auto r = run_without_plots(d, reg, progress);
  int failed = 0;
  for (const auto& ev : r.evaluations) failed += !ev.ok;
  EXPECT_GE(failed, 1) << progress.str();
  ASSERT_GE(r.best, 0);
  EXPECT_TRUE(r.evaluations[std::size_t(r.best)].feasible());
  const std::string csv = hdisim::read_text_file(dir / "out" / "design.csv").text;
  EXPECT_NE(csv.find(",0,"), std::string::npos);  // feasible_1 = 0
  EXPECT_NE(csv.find(",failed,"), std::string::npos) << csv;
  EXPECT_NE(progress.str().find("cause: steady: "), std::string::npos) << progress.str();
}

// The system shall finish a design whose every evaluation fails with its summary
// written (the outputs null), and say that none is feasible.
TEST(DesignRun, EveryEvaluationFailingStillWritesTheSummary) {
  const fs::path dir = fresh_dir("all_failed");
  auto reg = registry();
  std::string text = kPreloadDesign;
  text.replace(text.find("lower = 0.010"), 13, "lower = 0.250");
  text.replace(text.find("upper = 0.020"), 13, "upper = 0.300");
  const auto d = hdisim::design::load_design(write_design(dir, "algorithm = \"cobyla\"\nmax_evaluations = 3", text), reg);
  std::ostringstream progress;
  const auto r = run_without_plots(d, reg, progress);
  ASSERT_FALSE(r.evaluations.empty());
  for (const auto& ev : r.evaluations) EXPECT_FALSE(ev.ok) << progress.str();
  const auto j = nlohmann::json::parse(hdisim::read_text_file(dir / "out" / "summary.json").text);
  EXPECT_EQ(j["feasible"], 0);
  EXPECT_EQ(j["failed"], int(r.evaluations.size()));
  EXPECT_TRUE(j["best"]["outputs"]["steady.fh_min_m"].is_null()) << j.dump();
  EXPECT_FALSE(j["best"]["feasible"].get<bool>());
  EXPECT_THROW(hdisim::design::require_feasible(r), std::runtime_error);
}

TEST(DesignRun, AFailedFirstPointDoesNotHoldDirectBack) {
  // DIRECT-L's first point is the box's centre; here 0.255 N, which has no equilibrium
  // (the test above). It must not look better than the designs found after it: the
  // search goes on to the preload that flies at 8 nm, near the lower bound.
  const fs::path dir = fresh_dir("failed_centre");
  auto reg = registry();
  std::string text = kPreloadDesign;
  text.replace(text.find("upper = 0.020"), 13, "upper = 0.500");
  text += "scale = 0.1e-9\n";  // designs away from 8 nm score far above 10, the old failure score
  const auto d = hdisim::design::load_design(write_design(dir, "algorithm = \"direct_l\"\nmax_evaluations = 40", text), reg);
  double bisected = 0;
  ASSERT_NO_FATAL_FAILURE(bisect_preload(d, reg, dir / "scratch", 10, bisected));
  std::ostringstream progress;
  const auto r = run_without_plots(d, reg, progress);
  ASSERT_FALSE(r.evaluations.empty());
  EXPECT_FALSE(r.evaluations[0].ok) << progress.str();
  // With a failure scored at 10 (below every design here), 7 of the 40 fell within 2 % of
  // the range of the centre and 17 failed; scored above every design, 1 and 10.
  int near_centre = 0, failed = 0;
  for (const auto& ev : r.evaluations) {
    near_centre += std::abs(ev.x[0] - 0.255) < 0.02 * 0.49;
    failed += !ev.ok;
  }
  EXPECT_LE(near_centre, 2) << progress.str();
  EXPECT_LE(failed, 12) << progress.str();
  ASSERT_GE(r.best, 0);
  EXPECT_NEAR(r.evaluations[std::size_t(r.best)].x[0], bisected, 0.01 * bisected) << progress.str();
}

TEST(DesignRun, ResumeAfterAnInterruptionGivesTheSameRowsAndBest) {
  auto reg = registry();
  const std::string keys = "algorithm = \"direct_l\"\nmax_evaluations = 9";
  hdisim::design::RunOptions options;
  options.plots = false;
  std::ostringstream progress;
  const fs::path whole = fresh_dir("whole");
  const auto dw = hdisim::design::load_design(write_design(whole, keys, kPreloadDesign), reg);
  const auto rw = hdisim::design::run_design(dw, reg, options, progress);

  // The same design stopped after 4 evaluations, in the middle of writing the 5th row.
  const fs::path cut = fresh_dir("cut");
  const auto dc = hdisim::design::load_design(write_design(cut, keys, kPreloadDesign), reg);
  const auto rows = lines_of(whole / "out" / "design.csv");
  ASSERT_EQ(rows.size(), 10u);
  {
    std::ofstream f(cut / "out" / "design.csv");
    for (int k = 0; k < 5; ++k) f << rows[std::size_t(k)] << "\n";
    f << rows[5].substr(0, 12);
  }
  // Without --resume an existing design.csv is not overwritten.
  EXPECT_THROW(hdisim::design::run_design(dc, reg, options, progress), std::runtime_error);
  options.resume = true;
  std::ostringstream resumed;
  const auto rc = hdisim::design::run_design(dc, reg, options, resumed);
  EXPECT_EQ(rc.replayed, 4);
  EXPECT_NE(resumed.str().find("(from design.csv)"), std::string::npos);
  ASSERT_EQ(rc.evaluations.size(), rw.evaluations.size());
  EXPECT_EQ(rc.best, rw.best);
  EXPECT_EQ(rc.evaluations[std::size_t(rc.best)].x, rw.evaluations[std::size_t(rw.best)].x);
  const auto again = lines_of(cut / "out" / "design.csv");
  ASSERT_EQ(again.size(), rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) EXPECT_EQ(without_wall_time(again[k]), without_wall_time(rows[k]));
}

// The system shall write a best config that runs from its output folder when [set]
// names a file relative to the base config (an ABS beside it): the override's path is
// re-pointed as the config's own paths are (it once stayed relative to the base
// config's folder and the best config could not find its ABS).
TEST(DesignRun, TheBestConfigFindsAFileThatSetNamed) {
  const fs::path dir = fresh_dir("set_path");
  fs::create_directories(dir / "abs");
  fs::copy_file(fs::path(HDISIM_SOURCE_DIR) / "configs/abs/femto_mtp_100um.toml", dir / "abs" / "pad.toml");
  auto reg = registry();
  const auto d = hdisim::design::load_design(
      write_design(dir, "algorithm = \"cobyla\"\nmax_evaluations = 2",
                   std::string("[set]\nslider.abs = \"abs/pad.toml\"\n\n") + kPreloadDesign),
      reg);
  std::ostringstream progress;
  const auto r = run_without_plots(d, reg, progress);
  ASSERT_GE(r.best, 0) << progress.str();
  auto reg2 = registry();
  const auto again = hdisim::load_config(hdisim::run_schema(), dir / "out" / "best_config.toml", {}, reg2);
  EXPECT_EQ(fs::canonical(again.resolve(again.section("slider").string("abs"))), fs::canonical(dir / "abs" / "pad.toml"));
}

// The system shall give a design the statistics of a dynamic release (`hdisim run` of
// the config), and they agree with the modes: the 41^2 slider released 2 nm above its
// steady state settles at 8 mN, where `hdisim modes` damps every air-bearing mode
// (second pitch zeta 0.008, its decay e^(-1.1e4 t) the slowest: 0.08 from the first
// tenth's middle to the last's), and does not at 14.7 mN, where the second pitch grows
// (zeta -0.0005) into a limit cycle.
TEST(DesignRun, AReleaseSettlesWhereTheModesAreDampedAndNotWhereOneGrows) {
  const fs::path dir = fresh_dir("release");
  auto reg = registry();
  const std::string text = std::string(kPreloadDesign) +
                           "\n[[constraint]]\noutput = \"modes.second_pitch.damping_ratio\"\nlower = 0.0\n"
                           "\n[[constraint]]\noutput = \"release.fh_min_m.last_tenth_peak_to_peak\"\nupper = 1e-9\n"
                           "\n[[constraint]]\noutput = \"release.fh_min_m.first_tenth_peak_to_peak\"\nupper = 10e-9\n"
                           "\n[set]\nsuspension.yaw_stiffness_N_m_rad = 3.3e-4\n"
                           "dynamics.start_fh_offset_m = 2e-9\ndynamics.start_in_plane = \"static\"\n"
                           "dynamics.dt_s = 2e-7\ndynamics.t_end_s = 0.25e-3\n";
  std::string lower_bound = text;
  lower_bound.replace(lower_bound.find("lower = 0.010"), 13, "lower = 0.005");
  const auto d = hdisim::design::load_design(write_design(dir, "algorithm = \"cobyla\"", lower_bound), reg);
  ASSERT_EQ(d.outputs().size(), 4u);  // steady.fh_min_m, the damping ratio, the two peak-to-peaks
  const Evaluation damped = hdisim::design::evaluate(d, reg, {0.008}, dir / "scratch");
  const Evaluation growing = hdisim::design::evaluate(d, reg, {0.0147}, dir / "scratch");
  ASSERT_TRUE(damped.ok) << damped.cause;
  ASSERT_TRUE(growing.ok) << growing.cause;
  EXPECT_GT(damped.outputs[1], 0.004);
  EXPECT_LT(growing.outputs[1], 0.0);
  // The release starts 2 nm up: the first tenth swings by about that much in both.
  for (const Evaluation* e : {&damped, &growing}) EXPECT_NEAR(e->outputs[3], 3e-9, 1e-9);
  EXPECT_LT(damped.outputs[2] / damped.outputs[3], 0.2);
  EXPECT_GT(growing.outputs[2] / growing.outputs[3], 0.8);
  // The constraints judge it: the growing one breaks the settling bound (1 nm).
  EXPECT_EQ(damped.violations[1], 0.0);
  EXPECT_GT(growing.violations[1], 1.0);
  EXPECT_EQ(growing.violations[2], 0.0);
}

// The system shall solve the film where the Krylov directions stall Newton. A point
// of a DIRECT-L search of the micro-trailing-pad family (configs/femto_mtp.toml, 129^2;
// 53 of its 300 evaluations failed so): the 65^2 sequencing level took steps of 0.23,
// 0.095, 0.011, ... of Newton's for 100 iterations, "residual 1.29 x101"; with LU steps
// after two steps under 0.1 it converges in three more.
TEST(DesignRun, APadThatStalledTheKrylovNewtonIsSolved) {
  const fs::path dir = fresh_dir("krylov_stall");
  auto reg = registry();
  const fs::path file = dir / "design.toml";
  std::ofstream(file)
      << "[design]\nconfig = \"" << HDISIM_SOURCE_DIR << "/configs/femto_mtp.toml\"\nalgorithm = \"cobyla\"\n"
      << "output_dir = \"" << (dir / "out").string() << "\"\n"
      << "[set]\ngrid.nx = 129\ngrid.ny = 129\noutput.plots = false\n"
      << "[[variable]]\nname = \"pad_half_width_m\"\n"
      << "keys = [\"abs.region[trailing pad].polygon_m[0][1]\", \"abs.region[trailing pad].polygon_m[1][1]\", "
         "\"abs.region[trailing pad].polygon_m[2][1]\", \"abs.region[trailing pad].polygon_m[3][1]\"]\n"
      << "scale = [-1.0, -1.0, 1.0, 1.0]\nlower = 30e-6\nupper = 80e-6\n"
      << "[[variable]]\nname = \"pad_leading_edge_m\"\n"
      << "keys = [\"abs.region[trailing pad].polygon_m[0][0]\", \"abs.region[trailing pad].polygon_m[3][0]\"]\n"
      << "lower = 0.64e-3\nupper = 0.79e-3\n"
      << "[[variable]]\nname = \"trailing_step_depth_m\"\nkey = \"abs.region[trailing step].depth_m\"\n"
      << "lower = 0.1e-6\nupper = 0.6e-6\n"
      << "[[variable]]\nname = \"cavity_depth_m\"\nkey = \"abs.base_depth_m\"\nlower = 0.8e-6\nupper = 3.0e-6\n"
      << "[[variable]]\nname = \"rail_end_m\"\n"
      << "keys = [\"abs.region[side rail ID].polygon_m[1][0]\", \"abs.region[side rail ID].polygon_m[2][0]\", "
         "\"abs.region[side rail OD].polygon_m[1][0]\", \"abs.region[side rail OD].polygon_m[2][0]\"]\n"
      << "lower = 0.25e-3\nupper = 0.62e-3\n"
      << "[[objective]]\noutput = \"pressure.load_N\"\ntarget = 0.03\n";
  const auto d = hdisim::design::load_design(file, reg);
  const Evaluation e =
      hdisim::design::evaluate(d, reg, {55e-6, 0.715e-3, 1.8333333333333333e-07, 1.9e-6, 0.435e-3}, dir / "scratch");
  ASSERT_TRUE(e.ok) << e.cause;
  // At [attitude] (10 nm, 100 urad) this pad carries a few mN; the solve is what is tested.
  EXPECT_GT(e.outputs[0], 1e-3);
  EXPECT_LT(e.outputs[0], 0.1);
}
