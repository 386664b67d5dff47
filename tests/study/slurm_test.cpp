// The system shall run the same study as Slurm jobs (`hdisim study --slurm`, Snakemake's
// Slurm executor) and get the same results. The test starts a private single-node
// cluster (munged, slurmctld, slurmd: tests/study/slurm_cluster.sh), runs the study
// through it and stops exactly the daemons it started. Starting slurmd needs root:
// without root, or without Debian's slurm-wlm and munge, the test is reported as
// SKIPPED with the reason, never as passed.
#include <gtest/gtest.h>
#include "../support/release_only.hpp"
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <thread>

#include "study_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using study_test::count;
using study_test::fresh_dir;
using study_test::slurp;

const std::string kScript = std::string(HDISIM_SOURCE_DIR) + "/tests/study/slurm_cluster.sh";

std::string missing_tool() {
  for (const char* tool : {"munged", "slurmctld", "slurmd", "sbatch", "sinfo", "snakemake"}) {
    const std::string probe = std::string("command -v ") + tool + " >/dev/null 2>&1";
    if (std::system(probe.c_str()) != 0) return tool;
  }
  return "";
}

// Stops the cluster whatever the test's outcome.
class Cluster {
 public:
  explicit Cluster(fs::path dir) : dir_(std::move(dir)) {}
  bool start(std::string& log) {
    started_ = true;
    const int rc = std::system(("bash '" + kScript + "' start '" + dir_.string() + "' >'" + (dir_.string() + ".log") +
                                "' 2>&1")
                                   .c_str());
    log = slurp(dir_.string() + ".log");
    return rc == 0;
  }
  ~Cluster() {
    if (started_) std::system(("bash '" + kScript + "' stop '" + dir_.string() + "' >/dev/null 2>&1").c_str());
  }
  fs::path conf() const { return dir_ / "slurm.conf"; }
  fs::path dir() const { return dir_; }

 private:
  fs::path dir_;
  bool started_ = false;
};

pid_t pid_in(const fs::path& pid_file) {
  const std::string pid = slurp(pid_file);
  return pid.empty() ? 0 : pid_t(std::stoi(pid));
}

TEST(StudySlurm, TheThreeCaseStudyRunsAsJobsOfASingleNodeCluster) {
  HDISIM_RELEASE_ONLY();
  if (::geteuid() != 0)
    GTEST_SKIP() << "NOT RUN: starting slurmd and munged needs root; run the suite as root (CI does) to test "
                    "`hdisim study --slurm`";
  if (const std::string tool = missing_tool(); !tool.empty())
    GTEST_SKIP() << "NOT RUN: " << tool << " is not installed (tools/bootstrap.sh installs slurm-wlm, munge and snakemake)";

  const fs::path dir = fresh_dir("slurm");
  std::vector<pid_t> daemons;
  {
    Cluster cluster(dir / "cluster");
    std::string log;
    ASSERT_TRUE(cluster.start(log)) << "the single-node cluster did not start:\n" << log;
    for (const char* f : {"slurmctld.pid", "slurmd.pid", "munge-socket/munged.pid"}) {
      daemons.push_back(pid_in(cluster.dir() / f));
      EXPECT_GT(daemons.back(), 0) << f;
      EXPECT_EQ(::kill(daemons.back(), 0), 0) << f << " names no running process";
    }

    const fs::path study = study_test::three_case_study(dir), out = dir / "out";
    const auto r = study_test::hdisim({"study", study.string(), "-o", out.string(), "--slurm"}, dir / "study.log", 420,
                                      {{"SLURM_CONF", cluster.conf().string()}});
    ASSERT_EQ(r.exit_code, 0) << r.out << "\nsnakemake.log:\n" << slurp(out / "snakemake.log");
    EXPECT_NE(r.out.find("3 steady cases in " + out.string() + ", as Slurm jobs"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("3 of 3 cases done, 0 running, 0 failed"), std::string::npos) << r.out;
    // Each case was a Slurm job: submitted through sbatch, with the job's own log.
    const std::string engine_log = slurp(out / "snakemake.log");
    EXPECT_EQ(count(engine_log, "has been submitted with SLURM jobid"), 3u) << engine_log;
    std::size_t job_logs = 0;
    for (const auto& e : fs::directory_iterator(out / ".snakemake/slurm_logs/rule_case")) job_logs += e.path().extension() == ".log";
    EXPECT_EQ(job_logs, 3u);
    study_test::expect_three_case_results(out / "results.csv");
  }
  // The daemons the test started are gone (a pid is not reused this fast).
  for (pid_t pid : daemons) {
    if (pid > 0) {
      EXPECT_NE(::kill(pid, 0), 0) << "daemon " << pid << " still running";
    }
  }
  fs::remove_all(dir);
}

// A case whose Slurm job is cancelled while it runs (scancel, as an administrator or a
// time limit would) is reported and the other cases still run; the same command again
// runs that case only and completes the study, the finished cases untouched.
TEST(StudySlurm, ACaseCancelledMidRunIsRedoneByTheRerun) {
  HDISIM_RELEASE_ONLY();
  if (::geteuid() != 0)
    GTEST_SKIP() << "NOT RUN: starting slurmd and munged needs root; run the suite as root (CI does) to test "
                    "a cancelled Slurm job";
  if (const std::string tool = missing_tool(); !tool.empty())
    GTEST_SKIP() << "NOT RUN: " << tool << " is not installed (tools/bootstrap.sh installs slurm-wlm, munge and snakemake)";

  const fs::path dir = fresh_dir("slurm_cancel");
  std::vector<pid_t> daemons;
  // The cluster stops when this block ends, before its folder (and pid files) go.
  {
    Cluster cluster(dir / "cluster");
    std::string log;
    ASSERT_TRUE(cluster.start(log)) << "the single-node cluster did not start:\n" << log;
    for (const char* f : {"slurmctld.pid", "slurmd.pid", "munge-socket/munged.pid"})
      daemons.push_back(pid_in(cluster.dir() / f));
    const std::map<std::string, std::string> env{{"SLURM_CONF", cluster.conf().string()}};
    const fs::path study = study_test::three_case_study(dir), out = dir / "out";
    const std::vector<std::string> args{"study", study.string(), "-o", out.string(), "--slurm"};
    const std::vector<std::string> ids{"pad_100um", "pad_80um", "pad_60um"};

    std::string cancelled;
    {
      study_test::Process first(HDISIM_CLI, args, dir / "first.log", env);
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
      while (cancelled.empty() && first.running() && std::chrono::steady_clock::now() < deadline) {
        for (const auto& id : ids)
          if (slurp(out / "cases" / id / "status").rfind("running", 0) == 0) {
            // The job of this case: its name is Snakemake's, so cancel by the case's
            // running state: every job running now (one case per job).
            const std::string cmd = "SLURM_CONF='" + cluster.conf().string() +
                                    "' scancel --state=RUNNING --user=\"$(id -un)\" >/dev/null 2>&1";
            if (std::system(cmd.c_str()) == 0) cancelled = id;
            break;
          }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      ASSERT_FALSE(cancelled.empty()) << "never saw a case running:\n" << first.output();
      EXPECT_EQ(first.wait(300), 1);
      const std::string first_out = first.output();
      EXPECT_NE(first_out.find("hdisim study: error: "), std::string::npos) << first_out;
      EXPECT_FALSE(fs::exists(out / "cases" / cancelled / "steady.json")) << first_out;
    }
    std::map<std::string, std::string> kept;
    for (const auto& id : ids)
      if (fs::exists(out / "cases" / id / "steady.json")) kept[id] = slurp(out / "cases" / id / "steady.json");

    // The same command again does what is missing, the cancelled case among it.
    const auto second = study_test::hdisim(args, dir / "second.log", 300, env);
    ASSERT_EQ(second.exit_code, 0) << second.out << "\nsnakemake.log:\n" << slurp(out / "snakemake.log");
    EXPECT_NE(second.out.find("3 of 3 cases done, 0 running, 0 failed"), std::string::npos) << second.out;
    const std::string engine_log = slurp(out / "snakemake.log");
    EXPECT_NE(engine_log.find("case=" + cancelled), std::string::npos) << engine_log;
    for (const auto& [id, json] : kept) {
      EXPECT_EQ(engine_log.find("case=" + id), std::string::npos) << id << " was run again";
      EXPECT_EQ(slurp(out / "cases" / id / "steady.json"), json) << id;
    }
    study_test::expect_three_case_results(out / "results.csv");
  }
  for (pid_t pid : daemons) {
    if (pid > 0) {
      EXPECT_NE(::kill(pid, 0), 0) << "daemon " << pid << " still running";
    }
  }
  fs::remove_all(dir);
}

}  // namespace
