// `hdisim run` end to end: its files, a resume that repeats the uninterrupted run
// (after a clean stop, after Ctrl-C or SIGTERM at any step, after kill -9, past the
// end of a finished run, in contact at the flying spacing), a failed resume that keeps
// the results it was continuing, and a diverging run that keeps its history and says why.
#include <gtest/gtest.h>
#include "../support/release_only.hpp"
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <thread>

#include "cli_test_support.hpp"
#include "hdisim/dynamics/dynamics_options.hpp"
#include "hdisim/dynamics/history.hpp"
#include "hdisim/io/hdf5_file.hpp"
#include "hdisim/io/json.hpp"

namespace {

namespace fs = std::filesystem;
using cli_test::run;
using cli_test::slurp;
using cli_test::checkpoint_step;

// cli_test::write_run_config's case, 1000 steps of 0.1 us by default.
fs::path write_resume_config(const fs::path& dir, double t_end_s, const std::string& extra = "") {
  return cli_test::write_run_config(dir, t_end_s, 0.2, extra);
}

// Largest difference of the state columns between two histories over their common rows.
double worst_difference(const hdisim::HistoryTable& a, const hdisim::HistoryTable& b, const std::string& col) {
  const auto& x = a.column(col);
  const auto& y = b.column(col);
  double worst = 0;
  for (std::size_t k = 0; k < std::min(x.size(), y.size()); ++k) worst = std::max(worst, std::abs(x[k] - y[k]));
  return worst;
}

struct Reference {
  fs::path dir = cli_test::fresh_dir("run_test_reference");
  hdisim::HistoryTable history;
  Reference() {
    const fs::path cfg = write_resume_config(dir, 1e-4);
    const auto r = run({"run", cfg.string(), "-o", (dir / "out").string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    history = hdisim::read_history(dir / "out" / "history.csv");
  }
  ~Reference() { fs::remove_all(dir); }
};

const Reference& reference() {
  static const Reference ref;
  return ref;
}

// How close a resumed run stays to the uninterrupted one. The film and every
// integrator state are restored exactly; what differs is the Reynolds solver's warm
// state (kept preconditioners, the film extrapolated along its last change), dropped on
// resume. A restart point (every 100 steps: where periodic checkpoints are written)
// drops it in the uninterrupted run too, so a resume from there differs at the level
// of the solve tolerance only; from any other step (Ctrl-C, SIGTERM, the end of a run)
// the first steps' iterations differ within the coupling tolerance: on this 41^2 case,
// whose first air-bearing mode grows, by up to 9.4e-15 m in z and 4.5e-11 rad in
// pitch (of 2e-4) when stopped at 2, 13.7, 20.3, 34.1, 55.5 or 77.7 us.
enum class ResumedAt { RestartPoint, AnyStep };

void expect_same_history(const hdisim::HistoryTable& h, ResumedAt at = ResumedAt::RestartPoint) {
  const auto& ref = reference().history;
  ASSERT_EQ(h.rows(), ref.rows());
  const double k = at == ResumedAt::RestartPoint ? 1.0 : 10.0;
  EXPECT_LT(worst_difference(h, ref, "z_m"), k * 1e-14);
  EXPECT_LT(worst_difference(h, ref, "pitch_rad"), k * 1e-11);
  EXPECT_LT(worst_difference(h, ref, "x_m"), k * 1e-13);
  EXPECT_LT(worst_difference(h, ref, "fh_min_m"), k * 1e-14);
}

TEST(RunCommand, WritesItsHistorySpectraAndSummary) {
  const auto& ref = reference();
  EXPECT_EQ(ref.history.rows(), 1001u);
  EXPECT_EQ(ref.history.names, hdisim::history_columns());
  const auto s = hdisim::io::read_json(ref.dir / "out" / "summary.json");
  EXPECT_TRUE(s["completed"].get<bool>());
  EXPECT_EQ(s["steps"].get<long>(), 1000);
  EXPECT_GT(s["wall_per_step_s"].get<double>(), 0.0);
  // Loaded from 1 nm above its steady spacing (about 4 nm): the minimum spacing swings about it.
  const double fh = s["signals"]["fh_min_m"]["mean"].get<double>();
  EXPECT_GT(fh, 1e-9);
  EXPECT_LT(fh, 10e-9);
  EXPECT_GT(s["signals"]["fh_min_m"]["peak_to_peak"].get<double>(), 0.1e-9);
  // The first tenth holds the loading transient: most of the swing, within the whole.
  const auto& fh_sig = s["signals"]["fh_min_m"];
  EXPECT_LE(fh_sig["first_tenth_peak_to_peak"].get<double>(), fh_sig["peak_to_peak"].get<double>());
  EXPECT_GT(fh_sig["first_tenth_peak_to_peak"].get<double>(), 0.1e-9);
  EXPECT_GE(fh_sig["last_tenth_peak_to_peak"].get<double>(), 0.0);
  EXPECT_FALSE(s["signals"]["fh_min_m"]["peaks"].empty());
  EXPECT_TRUE(fs::exists(ref.dir / "out" / "spectra.csv"));
  EXPECT_EQ(slurp(ref.dir / "out" / "spectra.csv").substr(0, 22), "f_Hz,fh_min_m2_per_Hz,");
  ASSERT_TRUE(fs::exists(ref.dir / "out" / "checkpoint.h5"));
  // The checkpoint keeps every [dynamics] setting, as the declarations write them.
  const hdisim::io::Hdf5Reader cp(ref.dir / "out" / "checkpoint.h5");
  const auto& table = hdisim::DynamicsOptions::table();
  for (const auto& spec : table.list().specs())
    EXPECT_TRUE(cp.has_attribute("settings/dynamics", spec.name)) << spec.name;
  EXPECT_EQ(cp.real_attribute("settings/dynamics", "dt_s"), s["settings"]["dt_s"].get<double>());
  EXPECT_EQ(cp.string_attribute("settings/dynamics", "integrator"), s["settings"]["integrator"].get<std::string>());
  EXPECT_EQ(cp.integer_attribute("settings/dynamics", "progress"), 0);
}

TEST(RunCommand, ResumeContinuesAsTheUninterruptedRun) {
  const fs::path dir = cli_test::fresh_dir("run_test_resume");
  const fs::path half = write_resume_config(dir, 5e-5);
  ASSERT_EQ(run({"run", half.string(), "-o", (dir / "out").string()}).exit_code, 0);
  EXPECT_EQ(hdisim::read_history(dir / "out" / "history.csv").rows(), 501u);
  const fs::path full = write_resume_config(dir, 1e-4);
  const auto r = run({"run", full.string(), "-o", (dir / "out").string(), "--resume"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_history(hdisim::read_history(dir / "out" / "history.csv"));
  const auto s = hdisim::io::read_json(dir / "out" / "summary.json");
  EXPECT_NEAR(s["resumed_at_s"].get<double>(), 5e-5, 1e-12);
  fs::remove_all(dir);
}

// Starts `hdisim run CFG EXTRA... -o OUT` in the background, its stdout into
// OUT.stdout, and signals it once its history has `rows` rows (and, with SIGKILL, a
// periodic checkpoint could be there).
int run_and_signal(const fs::path& cfg, const fs::path& out, int sig, const std::vector<std::string>& extra = {},
                   std::size_t rows = 0) {
  const fs::path stdout_file = out.string() + ".stdout";
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<std::string> words{HDISIM_CLI, "run", cfg.string()};
    words.insert(words.end(), extra.begin(), extra.end());
    words.insert(words.end(), {"-o", out.string()});
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    std::freopen(stdout_file.c_str(), "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    execv(HDISIM_CLI, argv.data());
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  auto lines = [&] {
    std::ifstream in(out / "history.csv");
    return std::size_t(std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n'));
  };
  while (!fs::exists(out / "checkpoint.h5") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  while (rows > 0 && lines() < rows + 1 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  if (rows == 0) std::this_thread::sleep_for(std::chrono::milliseconds(150));
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

// What the interrupted run printed to continue with: the text between the backticks.
std::string continue_with(const fs::path& out) {
  const std::string printed = slurp(out.string() + ".stdout");
  const auto at = printed.find("continue with `");
  if (at == std::string::npos) return "(no hint in: " + printed + ")";
  const auto from = at + 15;
  return printed.substr(from, printed.find('`', from) - from);
}

// Ctrl-C ends the run after the current step with a checkpoint there. The hint it
// prints repeats the overrides the run needs (here the grid: the file's is 45 x 45),
// and typed as printed it continues the run as if it had never stopped. Without them
// the resume fails on the grid, and keeps the interrupted run's results.
TEST(RunCommand, CtrlCWritesACheckpointAndItsHintResumes) {
  const fs::path dir = cli_test::fresh_dir("run_test_sigint");
  fs::path cfg = write_resume_config(dir, 1e-4);
  std::string text = slurp(cfg);
  text.replace(text.find("nx = 41\nny = 41"), 15, "nx = 45\nny = 45");
  std::ofstream(cfg) << text;
  const fs::path out = dir / "out";
  const int status = run_and_signal(cfg, out, SIGINT, {"--set", "grid.nx=41", "--set", "grid.ny=41"}, 300);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const auto s = hdisim::io::read_json(out / "summary.json");
  EXPECT_TRUE(s["interrupted"].get<bool>());
  EXPECT_FALSE(s["completed"].get<bool>());
  const long steps = s["steps"].get<long>();
  EXPECT_GE(steps, 300);
  EXPECT_LT(steps, 1000);
  EXPECT_EQ(checkpoint_step(out), steps);  // at the step it stopped, not a restart point before it
  EXPECT_EQ(hdisim::read_history(out / "history.csv").rows(), std::size_t(steps + 1));
  const std::string hint = "hdisim run " + cfg.string() + " --set grid.nx=41 --set grid.ny=41 -o " + out.string() + " --resume";
  EXPECT_EQ(continue_with(out), hint);
  EXPECT_EQ(s["resume"].get<std::string>(), hint);

  const std::string summary = slurp(out / "summary.json");
  const auto failed = run({"run", cfg.string(), "-o", out.string(), "--resume"});
  EXPECT_EQ(failed.exit_code, 1);
  EXPECT_NE(failed.err.find("the checkpoint is for a 41 x 41 grid, the config builds 45 x 45"), std::string::npos)
      << failed.err;
  EXPECT_EQ(slurp(out / "summary.json"), summary);
  EXPECT_TRUE(fs::exists(out / "spectra.csv"));
  EXPECT_TRUE(fs::exists(out / "run_failure.json"));

  const int rc = std::system(("HDISIM_PLUGIN_PATH= " + cli_test::shell_quote(HDISIM_CLI) + hint.substr(6) +
                              " >/dev/null 2>&1").c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  ASSERT_EQ(WEXITSTATUS(rc), 0);
  expect_same_history(hdisim::read_history(out / "history.csv"), ResumedAt::AnyStep);
  const auto resumed = hdisim::io::read_json(out / "summary.json");
  EXPECT_NEAR(resumed["resumed_at_s"].get<double>(), double(steps) * 1e-7, 1e-12);
  EXPECT_FALSE(fs::exists(out / "run_failure.json"));
  fs::remove_all(dir);
}

TEST(RunCommand, SigtermWritesACheckpointAtTheCurrentStep) {
  const fs::path dir = cli_test::fresh_dir("run_test_sigterm");
  const fs::path cfg = write_resume_config(dir, 1e-4);
  const int status = run_and_signal(cfg, dir / "out", SIGTERM, {}, 200);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const long steps = hdisim::io::read_json(dir / "out" / "summary.json")["steps"].get<long>();
  EXPECT_GE(steps, 200);
  EXPECT_EQ(checkpoint_step(dir / "out"), steps);
  const auto r = run({"run", cfg.string(), "-o", (dir / "out").string(), "--resume"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_history(hdisim::read_history(dir / "out" / "history.csv"), ResumedAt::AnyStep);
  fs::remove_all(dir);
}

TEST(RunCommand, KilledRunResumesFromItsLastCheckpoint) {
  const fs::path dir = cli_test::fresh_dir("run_test_sigkill");
  const fs::path cfg = write_resume_config(dir, 1e-4);
  const int status = run_and_signal(cfg, dir / "out", SIGKILL);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
  const auto r = run({"run", cfg.string(), "-o", (dir / "out").string(), "--resume"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_history(hdisim::read_history(dir / "out" / "history.csv"));
  fs::remove_all(dir);
}

TEST(RunCommand, ADivergingRunStopsAndKeepsItsHistory) {
  // A tenth of the preload from the given attitude: the slider flies away.
  const fs::path dir = cli_test::fresh_dir("run_test_diverge");
  const fs::path cfg = write_resume_config(dir, 1e-3);
  std::string text = slurp(cfg);
  text.replace(text.find("preload_N = 0.0147"), 18, "preload_N = 0.0015");
  // [dynamics] is the table before [output]: its new keys go there.
  std::ofstream(cfg) << text.substr(0, text.find("[output]")) << "start = \"attitude\"\nmax_spacing_m = 40e-9\n"
                     << "[output]\nplots = false\n";
  const auto r = run({"run", cfg.string(), "-o", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("diverged: the minimum spacing"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "run_failure.json"));
  EXPECT_TRUE(fs::exists(dir / "out" / "history.csv"));
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
  EXPECT_GT(hdisim::read_history(dir / "out" / "history.csv").rows(), 2u);
  fs::remove_all(dir);
}

TEST(RunCommand, ResumeWithoutACheckpointSaysSo) {
  const fs::path dir = cli_test::fresh_dir("run_test_nocheckpoint");
  const fs::path cfg = write_resume_config(dir, 1e-4);
  const auto r = run({"run", cfg.string(), "-o", (dir / "out").string(), "--resume"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no checkpoint to resume from"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

// The seed configuration released at its steady attitude, the trailing pad in contact
// (no start offset): the film the run starts from is solved from the steady solution's
// pressure. A cold start from ambient pressure stalls there (residual 35.5 at 129^2),
// which stopped such runs before their first step.
TEST(RunCommand, StartsAtTheSteadyAttitudeInContact) {
  const fs::path dir = cli_test::fresh_dir("run_test_steadycontact");
  const auto r = run({"run", std::string(HDISIM_SOURCE_DIR) + "/configs/femto_mtp.toml", "-o", (dir / "out").string(),
                      "--set", "grid.nx=129", "--set", "grid.ny=129", "--set", "dynamics.t_end_s=2e-6", "--set",
                      "dynamics.dt_s=1e-7", "--set", "dynamics.step_error_tolerance_m=0", "--set",
                      "dynamics.start_fh_offset_m=0", "--set", "output.plots=false", "--set", "dynamics.progress=false"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = hdisim::io::read_json(dir / "out" / "summary.json");
  EXPECT_TRUE(s["completed"].get<bool>());
  // It starts where the steady solution is (0.57 nm at 129^2, in contact) and stays near it.
  const auto& fh = s["signals"]["fh_min_m"];
  EXPECT_NEAR(fh["mean"].get<double>(), 0.57e-9, 0.1e-9);
  EXPECT_GT(s["signals"]["contact_N"]["mean"].get<double>(), 0.0);
  fs::remove_all(dir);
}

// The seed configuration flying at its steady spacing in contact (0.57 nm at 129^2):
// a finished run at a step that is no restart point, continued with a later t_end_s,
// repeats the uninterrupted run. (Resuming solved a film at rest from ambient pressure
// first, which does not converge in contact: residual 29 at 129^2.)
TEST(RunCommand, ResumesPastTheEndOfAFinishedRunInContact) {
  HDISIM_RELEASE_ONLY();
  const fs::path dir = cli_test::fresh_dir("run_test_contactresume");
  const std::vector<std::string> args{"run", std::string(HDISIM_SOURCE_DIR) + "/configs/femto_mtp.toml", "--set",
                                      "grid.nx=129", "--set", "grid.ny=129", "--set", "dynamics.start_fh_offset_m=0",
                                      "--set", "dynamics.dt_s=1e-7", "--set", "output.plots=false", "--set",
                                      "dynamics.progress=false"};
  auto with = [&](const std::string& t_end, const fs::path& out, bool resume) {
    auto a = args;
    a.insert(a.end(), {"--set", "dynamics.t_end_s=" + t_end, "-o", out.string()});
    if (resume) a.push_back("--resume");
    return run(a);
  };
  auto r = with("3e-5", dir / "whole", false);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = with("1.55e-5", dir / "split", false);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(checkpoint_step(dir / "split"), 155);
  r = with("3e-5", dir / "split", true);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto whole = hdisim::read_history(dir / "whole" / "history.csv");
  const auto split = hdisim::read_history(dir / "split" / "history.csv");
  ASSERT_EQ(split.rows(), 301u);
  ASSERT_EQ(whole.rows(), 301u);
  // In contact throughout, at the flying spacing.
  const auto& contact = whole.column("contact_N");
  EXPECT_GT(*std::min_element(contact.begin(), contact.end()), 0.0);
  EXPECT_NEAR(hdisim::io::read_json(dir / "whole" / "summary.json")["signals"]["fh_min_m"]["mean"].get<double>(),
              0.57e-9, 0.1e-9);
  // The bounds of a resume from a restart point (expect_same_history); measured
  // 2.8e-16 m in z, 7.1e-13 rad in pitch, 1.1e-17 m in fh_min, 1.6e-11 N of contact.
  EXPECT_LT(worst_difference(split, whole, "z_m"), 1e-14);
  EXPECT_LT(worst_difference(split, whole, "pitch_rad"), 1e-11);
  EXPECT_LT(worst_difference(split, whole, "x_m"), 1e-13);
  EXPECT_LT(worst_difference(split, whole, "fh_min_m"), 1e-14);
  EXPECT_LT(worst_difference(split, whole, "contact_N"), 1e-8);  // of 1.0 mN
  fs::remove_all(dir);
}

}  // namespace
