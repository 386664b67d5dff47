// Runs the real hdisim binary and captures its exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/fresh_dir.hpp"
#include "hdisim/io/hdf5_file.hpp"

namespace cli_test {

inline const std::filesystem::path kFixturePlugins = std::filesystem::path(HDISIM_TEST_PLUGIN_DIR) / "good";

// The shipped main-job config.
inline const std::string kFemtoConfig = std::string(HDISIM_SOURCE_DIR) + "/configs/femto_mtp.toml";

using test_support::fresh_dir;

struct Result {
  int exit_code = -1;
  std::string out, err;
};

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The run tests' case: the micro-trailing-pad slider on 41^2 out of contact, steps of
// 0.1 us from 1 nm above its steady attitude, with a little numerical damping (Newmark
// gamma = 0.6: on 41^2 the film's heave damping is negative at its first air-bearing
// mode, so with average acceleration that mode grows and the run's statistics depend on
// round-off; docs/physics/dynamics.md, "Stability"). Written as dir/run.toml.
inline std::filesystem::path write_run_config(const std::filesystem::path& dir, double t_end_s = 1e-4,
                                              double checkpoint_every_s = 0.2, const std::string& extra = "") {
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "run.toml";
  std::ofstream(file) << "[slider]\nabs = \"" << HDISIM_SOURCE_DIR << "/configs/abs/femto_mtp_100um.toml\"\n"
                      << "[grid]\nnx = 41\nny = 41\n[solver]\nspacing_floor_m = 0.05e-9\n"
                      << "[attitude]\nfh_m = 15e-9\npitch_rad = 1.8e-4\n"
                      << "[slip]\nmodel = \"fk_wu_bogy\"\n"
                      << "[suspension]\nmodel = \"linear\"\npreload_N = 0.0147\nyaw_stiffness_N_m_rad = 5e-4\n"
                      << "damping_x_N_s_m = 2e-3\ndamping_y_N_s_m = 2e-3\n"
                      << "[dynamics]\ndt_s = 1e-7\nt_end_s = " << t_end_s << "\nstart_fh_offset_m = 1e-9\n"
                      << "integrator = \"newmark\"\nnewmark_gamma = 0.6\nnewmark_beta = 0.3025\n"
                      << "checkpoint_every_s = " << checkpoint_every_s << "\nprogress = false\n"
                      << "[output]\nplots = false\n"
                      << extra;
  return file;
}

// `env` is prepended to the command ("HDISIM_PLUGIN_PATH=/x"); the default clears
// $HDISIM_PLUGIN_PATH so the caller's environment cannot change the results.
inline Result run(const std::vector<std::string>& args, const std::string& env = "HDISIM_PLUGIN_PATH=") {
  const auto dir = std::filesystem::temp_directory_path();
  const auto tag = std::to_string(::getpid());
  const auto out = dir / ("hdisim_cli_test_" + tag + ".out"), err = dir / ("hdisim_cli_test_" + tag + ".err");
  std::string cmd = env + " " + shell_quote(HDISIM_CLI);
  for (const auto& a : args) cmd += " " + shell_quote(a);
  cmd += " >" + shell_quote(out.string()) + " 2>" + shell_quote(err.string());
  const int status = std::system(cmd.c_str());
  Result r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

// The step a run's checkpoint holds.
inline long checkpoint_step(const std::filesystem::path& out) {
  return long(hdisim::io::Hdf5Reader(out / "checkpoint.h5").integer_attribute("/", "step"));
}

}  // namespace cli_test
