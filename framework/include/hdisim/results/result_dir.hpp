// Results that appear only when a command succeeds. Every command that writes
// result files (pressure, steady, geometry, inspect ... -o, run) writes them into a
// staging folder inside the output folder; they are moved into place when the
// command's body returns, and thrown away when it throws. A failed command leaves
// instead OUTPUT/<command>_failure.json (cause, message, diagnostics) and the files
// it marked as diagnostics (histories), and removes the files an earlier run of the
// same command left in that folder, so nothing there reads as this run's result.
//
//   ResultDir results(config, "steady");       // refuses an output path that is a file
//   return results.run([&] {                   // the CLI: run_into_results (cli/run_options.hpp)
//     const std::filesystem::path dir = results.staging();   // write everything here
//     results.keep_on_failure("steady_history.csv");          // a diagnostic, kept either way
//     ...; if (bad) throw RunFailure("no_equilibrium", "steady: ...", io::Json().set("iterations", n));
//     out << "wrote " << results.final_path("steady.json").string() << "\n";
//     return 0;
//   });
// (results/case_results.hpp: the commands' bodies, each run this way.)
//
// The files of each command's last run are listed in OUTPUT/.hdisim_<command>_files
// (one name per line): only those are ever removed, never a file hdisim did not write.
// Two failures keep the earlier results: a config that does not load (nothing ran;
// report_config_failure) and a failed `run --resume` (keep_earlier_results()).
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "hdisim/config/run_config.hpp"
#include "hdisim/io/json.hpp"

namespace hdisim {

// A failure a command diagnosed itself (no equilibrium, an iteration cap): `cause`
// is a short word for the failure report ("steady_not_converged"), `diagnostics` the
// figures that explain it.
class RunFailure : public std::runtime_error {
 public:
  RunFailure(std::string cause, const std::string& message, io::Json diagnostics = io::Json())
      : std::runtime_error(message), cause_(std::move(cause)), diagnostics_(std::move(diagnostics)) {}
  const std::string& cause() const { return cause_; }
  const io::Json& diagnostics() const { return diagnostics_; }

 private:
  std::string cause_;
  io::Json diagnostics_;
};

// The folder `command` writes into: [output] dir (or -o) when given, else
// out/<config file name>/<command>, so that the commands of one config keep apart
// (`hdisim compare` takes one command's folders). An empty command: out/<config name>.
std::filesystem::path output_dir(const RunConfig& config, const std::string& command);
// The same when the config did not load: -o, else [output] dir as the file and the
// --set overrides give it (config/loader.hpp, unchecked_string), else the default above.
std::filesystem::path output_dir_of_unloaded(const std::filesystem::path& config_file,
                                             const std::vector<std::string>& overrides,
                                             const std::optional<std::string>& dash_o, const std::string& command);

class ResultDir {
 public:
  // The folder of [output] dir (or -o). Throws ConfigError naming where the folder
  // was given when it is a file or cannot be created.
  ResultDir(const RunConfig& config, std::string command);
  // `origin` says where `dir` came from, for messages ("-o out/x").
  ResultDir(std::filesystem::path dir, std::string command, std::string origin)
      : ResultDir(std::move(dir), std::move(command), ValueOrigin{std::move(origin), 0, 0}) {}
  ResultDir(std::filesystem::path dir, std::string command, const ValueOrigin& origin);
  ~ResultDir();
  // The same refusal as the constructor's for a path that exists and is no folder,
  // without creating anything (for `hdisim check`).
  static void check_folder(const RunConfig& config);
  ResultDir(const ResultDir&) = delete;
  ResultDir& operator=(const ResultDir&) = delete;

  // Runs the command's body; on success moves the staged files into place and
  // returns the body's exit code; on an exception writes the failure report, keeps
  // the diagnostics, and rethrows the error with the report's path appended.
  int run(const std::function<int()>& body);

  // The folder to write into while the body runs.
  const std::filesystem::path& staging() const { return staging_; }
  // A failure leaves the results of the command's earlier run in place (a resume
  // that fails must not cost the run it was continuing).
  void keep_earlier_results() { keep_earlier_ = true; }
  // For a command that writes files in place (live()): holds the folder's lock,
  // OUTPUT/.hdisim_<command>.lock (flock, released when the process ends however it
  // ends), so that a second such command into the folder is refused before it touches
  // anything: ConfigError naming the folder and the process that has it.
  void lock();
  // For a config that did not load: writes DIR/<command>_failure.json (cause
  // "config") and removes nothing. Returns the note for the message, as run() adds.
  static std::string report_config_failure(const std::filesystem::path& dir, const std::string& command,
                                           const std::string& config_file, const std::exception& e);
  // Marks staged file `name` as a diagnostic: kept on failure as well.
  void keep_on_failure(const std::string& name) { diagnostics_.insert(name); }
  // A file the command writes in place while it runs (a run's history and
  // checkpoint): never staged, kept on failure and interruption, and not removed as
  // an earlier run's leftover, so that a later run can resume from it.
  std::filesystem::path live(const std::string& name) {
    live_.insert(name);
    return dir_ / name;
  }
  // Where staged file `name` ends up (for the messages a command prints).
  std::filesystem::path final_path(const std::string& name) const { return dir_ / name; }
  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path failure_report() const { return dir_ / (command_ + "_failure.json"); }

 private:
  void commit();
  std::string fail(const std::exception* e);  // returns the note to append to the message
  std::set<std::string> previous_files() const;
  void publish(const std::set<std::string>& names, const std::set<std::string>& also_listed,
               bool keep_previous = false);

  std::filesystem::path dir_, staging_;
  ValueOrigin origin_;
  int lock_fd_ = -1;
  std::string command_, config_;
  std::set<std::string> diagnostics_, live_;
  bool keep_earlier_ = false;
};

}  // namespace hdisim
