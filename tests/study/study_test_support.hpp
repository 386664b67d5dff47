// Running the real hdisim binary from the study tests: in the background (to
// interrupt it) or to completion, always with a deadline so a stuck engine fails
// the test instead of hanging it.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../support/fresh_dir.hpp"

namespace study_test {

namespace fs = std::filesystem;

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline fs::path fresh_dir(const std::string& name) { return test_support::fresh_dir("study_test_" + name, true); }

struct Result {
  int exit_code = -1;
  std::string out;  // stdout and stderr, interleaved as written
};

// `program` with `args`, stdout and stderr into `log`, the environment plus `env`.
class Process {
 public:
  Process(const std::string& program, const std::vector<std::string>& args, const fs::path& log,
          const std::map<std::string, std::string>& env = {})
      : log_(log) {
    pid_ = ::fork();
    if (pid_ == 0) {
      for (const auto& [k, v] : env) ::setenv(k.c_str(), v.c_str(), 1);
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd < 0 || ::dup2(fd, 1) < 0 || ::dup2(fd, 2) < 0) _exit(126);
      std::vector<char*> argv{const_cast<char*>(program.c_str())};
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(program.c_str(), argv.data());
      _exit(127);
    }
  }
  ~Process() {
    if (running()) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  bool running() {
    if (done_) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) finish(status);
    return !done_;
  }
  void signal(int sig) const { ::kill(pid_, sig); }
  // The exit code, or -1 (and the process killed) after `seconds`.
  int wait(double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (running()) {
      if (std::chrono::steady_clock::now() > deadline) {
        ADD_FAILURE() << "still running after " << seconds << " s; output so far:\n" << slurp(log_);
        ::kill(pid_, SIGINT);  // let hdisim stop its engine and jobs
        std::this_thread::sleep_for(std::chrono::seconds(10));
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, nullptr, 0);
        done_ = true;
        return -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return code_;
  }
  std::string output() const { return slurp(log_); }

 private:
  void finish(int status) {
    done_ = true;
    code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  fs::path log_;
  pid_t pid_ = -1;
  bool done_ = false;
  int code_ = -1;
};

inline Result hdisim(const std::vector<std::string>& args, const fs::path& log, double seconds = 300,
                     const std::map<std::string, std::string>& env = {}) {
  Process p(HDISIM_CLI, args, log, env);
  const int code = p.wait(seconds);
  return {code, p.output()};
}

// A CSV file as rows of cells (no quoted commas in what the tests read).
inline std::vector<std::vector<std::string>> csv_rows(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(slurp(p));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string c; std::getline(l, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

// The three-case study of the end-to-end tests: the seed's Fig. 9 pad widths at
// steady state on a coarse grid (about a second per case), written into `dir`. Out
// of contact (0.8 g, no surface physics): the coarse grid does not resolve the
// trailing pad's contact, and the study machinery is what is tested.
inline fs::path three_case_study(const fs::path& dir) {
  const fs::path file = dir / "pad_width.toml";
  std::ofstream(file) << "[study]\n"
                         "base = \"" HDISIM_SOURCE_DIR "/configs/femto_mtp.toml\"\n"
                         "command = \"steady\"\n"
                         "metrics = [\"fh_min_m\", \"fh_tec_m\", \"pitch_rad\", \"air_load_N\", \"converged\"]\n"
                         "[set]\n"
                         "grid.nx = 97\n"
                         "grid.ny = 81\n"
                         "suspension.preload_N = 0.008\n"
                         "contact.model = \"none\"\n"
                         "adhesion.model = \"none\"\n"
                         "friction.model = \"none\"\n"
                         "output.plots = false\n"
                         "[[axis]]\n"
                         "key = \"slider.abs\"\n"
                         "values = [\"abs/femto_mtp_100um.toml\", \"abs/femto_mtp_80um.toml\", \"abs/femto_mtp_60um.toml\"]\n"
                         "labels = [\"pad_100um\", \"pad_80um\", \"pad_60um\"]\n"
                         "[slurm]\n"
                         "runtime_min = 10\n"
                         "mem_mb = 500\n"
                         "status_checks_per_s = 1\n";
  return file;
}

// What the three-case study must give, wherever it ran: each case balanced the 0.8 g
// preload, and a narrower trailing pad flies lower (the seed's Sec. 4.5; on this
// coarse grid about 13.6, 5.8 and 0.9 nm).
inline void expect_three_case_results(const fs::path& results_csv) {
  const auto rows = csv_rows(results_csv);
  ASSERT_EQ(rows.size(), 4u) << slurp(results_csv);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"case", "slider.abs", "status", "fh_min_m", "fh_tec_m", "pitch_rad",
                                               "air_load_N", "converged"}));
  const std::vector<std::string> ids{"pad_100um", "pad_80um", "pad_60um"};
  std::vector<double> fh;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& r = rows[k + 1];
    ASSERT_EQ(r.size(), 8u);
    EXPECT_EQ(r[0], ids[k]);
    EXPECT_EQ(r[2], "ok");
    EXPECT_NEAR(std::stod(r[6]) / 0.008, 1.0, 2e-5) << r[0];
    EXPECT_EQ(r[7], "true");
    fh.push_back(std::stod(r[3]));
  }
  EXPECT_GT(fh[0], fh[1] + 2e-9);
  EXPECT_GT(fh[1], fh[2] + 2e-9);
  EXPECT_GT(fh[2], 0.5e-9);
}

inline std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace study_test
