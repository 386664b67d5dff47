// The system shall lose nothing to the faults a long run meets (docs/reliability.md,
// "Faults while a run writes"): a full disk while it writes its history or a
// checkpoint, SIGTERM or SIGINT while a checkpoint is being written (and a second
// signal then, which kills it there), and a second `hdisim run` into the same
// folder. After each the last good checkpoint reads, and a rerun (--resume) completes
// the run as the uninterrupted one.
//
// The full disk is the file-size limit (RLIMIT_FSIZE) of the run's process with
// SIGXFSZ ignored: a write past it fails with EFBIG, as one past a full disk fails
// with ENOSPC, through the same error paths, and it needs neither root nor a mount.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/inotify.h>
#include <sys/select.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "cli_test_support.hpp"
#include "hdisim/dynamics/history.hpp"
#include "hdisim/io/hdf5_file.hpp"
#include "hdisim/io/json.hpp"

namespace {

namespace fs = std::filesystem;
using cli_test::run;
using cli_test::slurp;
using cli_test::checkpoint_step;

// cli_test::write_run_config's case (1000 steps of 0.1 us) with a checkpoint at every
// restart point (every 100 steps).
fs::path write_fault_config(const fs::path& dir) { return cli_test::write_run_config(dir, 1e-4, 1e-6); }

struct FaultReference {
  fs::path dir = cli_test::fresh_dir("fault_test_reference");
  hdisim::HistoryTable history;
  FaultReference() {
    const auto r = run({"run", write_fault_config(dir).string(), "-o", (dir / "out").string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    history = hdisim::read_history(dir / "out" / "history.csv");
  }
  ~FaultReference() { fs::remove_all(dir); }
};

const FaultReference& fault_reference() {
  static const FaultReference ref;
  return ref;
}

// A resumed run repeats the uninterrupted one: from a restart point within the
// solve tolerance, from any other step within the coupling tolerance
// (run_command_test.cpp, expect_same_history, has the measured figures).
void expect_completed_as_reference(const fs::path& out, bool restart_point) {
  const auto s = hdisim::io::read_json(out / "summary.json");
  EXPECT_TRUE(s["completed"].get<bool>());
  const auto h = hdisim::read_history(out / "history.csv");
  const auto& ref = fault_reference().history;
  ASSERT_EQ(h.rows(), ref.rows());
  const double k = restart_point ? 1.0 : 10.0;
  for (const auto& [col, bound] : std::vector<std::pair<std::string, double>>{
           {"z_m", 1e-14}, {"pitch_rad", 1e-11}, {"x_m", 1e-13}, {"fh_min_m", 1e-14}}) {
    double worst = 0;
    for (std::size_t i = 0; i < h.rows(); ++i) worst = std::max(worst, std::abs(h.column(col)[i] - ref.column(col)[i]));
    EXPECT_LT(worst, k * bound) << col;
  }
}

std::vector<std::string> temporaries(const fs::path& out) {
  std::vector<std::string> t;
  for (const auto& e : fs::directory_iterator(out))
    if (e.path().filename().string().rfind(".checkpoint.h5.tmp.", 0) == 0) t.push_back(e.path().filename());
  return t;
}

// `hdisim run ARGS` as a child: stdout and stderr into OUT.stdout and OUT.stderr,
// with a file-size limit when `fsize_limit` > 0 (SIGXFSZ ignored, which exec keeps).
pid_t start(const std::vector<std::string>& args, const fs::path& out, rlim_t fsize_limit = 0) {
  fs::create_directories(out.parent_path());
  const std::string so = out.string() + ".stdout", se = out.string() + ".stderr";
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<std::string> words{HDISIM_CLI};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    std::freopen(so.c_str(), "w", stdout);
    std::freopen(se.c_str(), "w", stderr);
    ::unsetenv("HDISIM_PLUGIN_PATH");
    if (fsize_limit > 0) {
      ::signal(SIGXFSZ, SIG_IGN);
      const rlimit lim{fsize_limit, fsize_limit};
      if (::setrlimit(RLIMIT_FSIZE, &lim) != 0) _exit(126);
    }
    execv(HDISIM_CLI, argv.data());
    _exit(127);
  }
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

// Waits for the next checkpoint temporary to be created in `out` (a checkpoint write
// has begun), by inotify: polling could miss a write of a few milliseconds.
class CheckpointWatch {
 public:
  explicit CheckpointWatch(const fs::path& out) {
    fs::create_directories(out);
    fd_ = inotify_init1(IN_CLOEXEC);
    wd_ = inotify_add_watch(fd_, out.c_str(), IN_CREATE);
  }
  ~CheckpointWatch() { ::close(fd_); }
  // True when a temporary appeared within `seconds`.
  bool next(double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    alignas(inotify_event) char buf[4096];
    while (std::chrono::steady_clock::now() < deadline) {
      fd_set set;
      FD_ZERO(&set);
      FD_SET(fd_, &set);
      timeval tv{0, 100000};
      if (::select(fd_ + 1, &set, nullptr, nullptr, &tv) <= 0) continue;
      const ssize_t n = ::read(fd_, buf, sizeof buf);
      for (ssize_t at = 0; at < n;) {
        const auto* e = reinterpret_cast<const inotify_event*>(buf + at);
        if (e->len > 0 && std::string(e->name).rfind(".checkpoint.h5.tmp.", 0) == 0) return true;
        at += ssize_t(sizeof(inotify_event) + e->len);
      }
    }
    return false;
  }

 private:
  int fd_ = -1, wd_ = -1;
};

TEST(Faults, ADiskFullWhileWritingTheHistoryKeepsTheLastCheckpoint) {
  const fs::path dir = cli_test::fresh_dir("fault_test_history_full"), cfg = write_fault_config(dir), out = dir / "out";
  // About half the history (267 kB, about 266 bytes a row; the checkpoint of 41^2,
  // 59 kB, fits): the write of row 489 fails, the checkpoint is step 400's.
  const rlim_t limit = 130'000;
  const int status = wait_for(start({"run", cfg.string(), "-o", out.string()}, out, limit));
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string err = slurp(out.string() + ".stderr");
  EXPECT_NE(err.find("history.csv: write failed (File too large); the last checkpoint (step 400, t = 4e-05 s) is kept: "
                     "make room and continue with --resume"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("failure report: " + (out / "run_failure.json").string()), std::string::npos) << err;
  EXPECT_LE(fs::file_size(out / "history.csv"), limit);
  // The last good checkpoint reads, and is one of the restart points.
  const long step = checkpoint_step(out);
  EXPECT_EQ(step, 400);
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(temporaries(out).empty());
  // With room again the run continues from it to the end, as the uninterrupted run.
  const auto r = run({"run", cfg.string(), "-o", out.string(), "--resume"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_completed_as_reference(out, true);
  EXPECT_FALSE(fs::exists(out / "run_failure.json"));
  fs::remove_all(dir);
}

TEST(Faults, ADiskFullWhileWritingACheckpointKeepsTheOneBefore) {
  const fs::path dir = cli_test::fresh_dir("fault_test_checkpoint_full"), cfg = write_fault_config(dir), out = dir / "out";
  // A history row every 100 steps: the history stays a few kB, below a limit the
  // checkpoint (59 kB on 41^2) is above. Half the run, then its continuation with
  // room for the history but not a checkpoint: the first checkpoint it writes fails.
  const std::vector<std::string> sparse{"--set", "dynamics.output_every=100"};
  auto args = [&](std::vector<std::string> a) {
    a.insert(a.begin() + 2, sparse.begin(), sparse.end());
    return a;
  };
  ASSERT_EQ(run(args({"run", cfg.string(), "-o", out.string(), "--set", "dynamics.t_end_s=5e-5"})).exit_code, 0);
  ASSERT_EQ(checkpoint_step(out), 500);
  const auto size = fs::file_size(out / "checkpoint.h5");
  ASSERT_GT(size, 4 * fs::file_size(out / "history.csv"));
  const int status = wait_for(start(args({"run", cfg.string(), "-o", out.string(), "--resume"}), out, size / 2));
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string err = slurp(out.string() + ".stderr");
  EXPECT_NE(err.find("checkpoint.h5"), std::string::npos) << err;
  EXPECT_NE(err.find("the last checkpoint (step 500, t = 5e-05 s) is kept: make room and continue with --resume"),
            std::string::npos)
      << err;
  EXPECT_EQ(checkpoint_step(out), 500);
  EXPECT_TRUE(temporaries(out).empty());  // the failed write's temporary is removed
  const auto r = run(args({"run", cfg.string(), "-o", out.string(), "--resume"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Every 100th row of the uninterrupted run, as that run has them.
  const auto h = hdisim::read_history(out / "history.csv");
  const auto& ref = fault_reference().history;
  ASSERT_EQ(h.rows(), 11u);
  for (std::size_t i = 0; i < h.rows(); ++i) {
    EXPECT_LT(std::abs(h.column("z_m")[i] - ref.column("z_m")[100 * i]), 1e-14) << i;
    EXPECT_LT(std::abs(h.column("pitch_rad")[i] - ref.column("pitch_rad")[100 * i]), 1e-11) << i;
  }
  fs::remove_all(dir);
}

// SIGTERM (a batch system's stop) and SIGINT (Ctrl-C) that arrive while a periodic
// checkpoint is being written: the write completes, the run stops after that step with
// a checkpoint there, and a resume completes the run.
TEST(Faults, ASignalDuringACheckpointWriteLetsItFinish) {
  for (const int sig : {SIGTERM, SIGINT}) {
    const fs::path dir = cli_test::fresh_dir("fault_test_signal_" + std::to_string(sig)), cfg = write_fault_config(dir), out = dir / "out";
    CheckpointWatch watch(out);
    const pid_t pid = start({"run", cfg.string(), "-o", out.string()}, out);
    ASSERT_TRUE(watch.next(60));  // the checkpoint at the start
    ASSERT_TRUE(watch.next(60));  // the one at step 100, being written now
    ::kill(pid, sig);
    const int status = wait_for(pid);
    ASSERT_TRUE(WIFEXITED(status)) << sig;
    EXPECT_EQ(WEXITSTATUS(status), 130) << sig;
    const auto s = hdisim::io::read_json(out / "summary.json");
    EXPECT_TRUE(s["interrupted"].get<bool>());
    const long steps = s["steps"].get<long>();
    EXPECT_GE(steps, 100);
    EXPECT_EQ(checkpoint_step(out), steps);
    EXPECT_TRUE(temporaries(out).empty());
    const auto r = run({"run", cfg.string(), "-o", out.string(), "--resume"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    expect_completed_as_reference(out, steps % 100 == 0);
    fs::remove_all(dir);
  }
}

// A second signal while the stopping run writes its last checkpoint kills it there
// (the handler is one-shot, so that a stuck run can still be stopped): the checkpoint
// before stays the file's, the dead writer's temporary is removed by the next run,
// and the resume completes the run.
TEST(Faults, ASecondSignalDuringTheLastCheckpointWriteLosesNothing) {
  for (const int sig : {SIGTERM, SIGINT}) {
    const fs::path dir = cli_test::fresh_dir("fault_test_signal2_" + std::to_string(sig)), cfg = write_fault_config(dir), out = dir / "out";
    CheckpointWatch watch(out);
    const pid_t pid = start({"run", cfg.string(), "-o", out.string()}, out);
    ASSERT_TRUE(watch.next(60));  // the checkpoint at the start
    ASSERT_TRUE(watch.next(60));  // step 100's
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const long before = checkpoint_step(out);
    ::kill(pid, sig);
    ASSERT_TRUE(watch.next(60));  // the stopping run's last checkpoint, being written
    ::kill(pid, sig);
    const int status = wait_for(pid);
    // Killed by the signal, unless the write was done before it came (then exit 130).
    ASSERT_TRUE(WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) == 130)) << status;
    const long step = checkpoint_step(out);  // reads: the one before, or the new one if complete
    if (WIFSIGNALED(status)) {
      EXPECT_EQ(WTERMSIG(status), sig);
      EXPECT_GE(step, before);
    }
    const auto r = run({"run", cfg.string(), "-o", out.string(), "--resume"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(temporaries(out).empty());
    expect_completed_as_reference(out, step % 100 == 0);
    fs::remove_all(dir);
  }
}

// history.csv and checkpoint.h5 are written in place as a run goes: a second run into
// the folder is refused while the first holds it, and the first completes untouched.
TEST(Faults, TwoRunsIntoOneFolderAtOnce) {
  const fs::path dir = cli_test::fresh_dir("fault_test_two_runs"), cfg = write_fault_config(dir), out = dir / "out";
  CheckpointWatch watch(out);
  const pid_t first = start({"run", cfg.string(), "-o", out.string()}, out);
  ASSERT_TRUE(watch.next(60));
  const auto second = run({"run", cfg.string(), "-o", out.string()});
  EXPECT_EQ(second.exit_code, 1);
  EXPECT_EQ(second.err, "-o " + out.string() + ": error: [output] dir: '" + out.string() +
                            "' is in use by another `hdisim run` (process " + std::to_string(first) +
                            "), which writes its files there as it goes; wait for it to end, or give another folder "
                            "(-o)\n");
  const auto resumed = run({"run", cfg.string(), "-o", out.string(), "--resume"});
  EXPECT_EQ(resumed.exit_code, 1);
  EXPECT_NE(resumed.err.find("is in use by another `hdisim run`"), std::string::npos) << resumed.err;
  const int status = wait_for(first);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0) << slurp(out.string() + ".stderr");
  EXPECT_FALSE(fs::exists(out / "run_failure.json"));
  expect_completed_as_reference(out, true);
  // Once it is done the folder is free again.
  const auto again = run({"run", cfg.string(), "-o", out.string()});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  expect_completed_as_reference(out, true);
  fs::remove_all(dir);
}

}  // namespace
