#include "hdisim/results/result_dir.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <new>
#include <vector>

#include "hdisim/config/loader.hpp"
#include "hdisim/core/slider.hpp"
#include "hdisim/core/usage_error.hpp"
#include "hdisim/geometry/geometry_error.hpp"
#include "hdisim/plugin/registry.hpp"
#include "hdisim/io/output_folder.hpp"
#include "hdisim/io/output_spec.hpp"
#include "hdisim/reynolds/bearing.hpp"

namespace hdisim {

namespace fs = std::filesystem;

namespace {

std::string manifest_name(const std::string& command) { return ".hdisim_" + command + "_files"; }
// A process's staging folder is this followed by its id.
std::string staging_prefix(const std::string& command) { return ".hdisim_" + command + "_staging_"; }

// A name from the manifest is only ever a plain file name inside the folder.
bool plain_name(const std::string& s) {
  return !s.empty() && s != "." && s != ".." && s.find('/') == std::string::npos;
}

std::set<std::string> list_folder(const fs::path& dir) {
  std::set<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    names.insert(it->path().filename().string());
  return names;
}

// JSON has no NaN, and a diverged history often ends in one: write those as text.
io::Json history_json(const std::vector<double>& h) {
  std::vector<io::Json> items;
  for (double v : h) items.push_back(std::isfinite(v) ? io::Json(v) : io::Json(std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf"));
  return io::Json::array(std::move(items));
}

struct Cause {
  std::string cause;
  io::Json diagnostics;
};

Cause classify(const std::exception* e) {
  if (!e) return {"unknown", io::Json()};
  if (auto* f = dynamic_cast<const RunFailure*>(e)) return {f->cause(), f->diagnostics()};
  if (auto* c = dynamic_cast<const ConvergenceError*>(e))
    return {"reynolds_not_converged", io::Json().set("residual_history", history_json(c->history()))};
  if (dynamic_cast<const ConfigError*>(e)) return {"config", io::Json()};
  if (dynamic_cast<const GeometryError*>(e)) return {"geometry", io::Json()};
  if (dynamic_cast<const PluginError*>(e)) return {"plugin", io::Json()};
  if (dynamic_cast<const UsageError*>(e)) return {"usage", io::Json()};
  if (dynamic_cast<const std::bad_alloc*>(e)) return {"out_of_memory", io::Json()};
  return {"error", io::Json()};
}

}  // namespace

fs::path output_dir(const RunConfig& config, const std::string& command) {
  const std::string given = OutputSpec::from(config.section("output")).dir;
  if (!given.empty()) return given;
  std::string name = config.path.empty() ? fs::path(config.source).stem().string() : config.path.stem().string();
  if (name.empty()) name = "hdisim";
  const fs::path base = fs::path("out") / name;
  return command.empty() ? base : base / command;
}

fs::path output_dir_of_unloaded(const fs::path& config_file, const std::vector<std::string>& overrides,
                                const std::optional<std::string>& dash_o, const std::string& command) {
  if (dash_o) return *dash_o;
  const auto given = unchecked_string(config_file, overrides, "output.dir");
  if (given && !given->empty()) return *given;
  std::string name = config_file.stem().string();
  if (name.empty()) name = "hdisim";
  return fs::path("out") / name / command;
}

ResultDir::ResultDir(const RunConfig& config, std::string command)
    : ResultDir(output_dir(config, command), command, config.origin("output.dir")) {
  config_ = config.path.string();
}

namespace {
[[noreturn]] void refuse(const ValueOrigin& origin, const std::string& why) {
  throw ConfigError(origin.text + ": error: [output] dir: " + why, "", origin.line, origin.column, "output.dir");
}

// Staging folders of `command` left in `dir` by runs that were killed: those whose
// process no longer exists (the name ends in its id), and this process id's own.
void remove_stale_staging(const fs::path& dir, const std::string& command) {
  const std::string prefix = staging_prefix(command);
  std::error_code ec;
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string id = name.substr(prefix.size());
    if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos || id.size() > 9) continue;
    const pid_t pid = pid_t(std::stol(id));
    if (pid == ::getpid() || (::kill(pid, 0) != 0 && errno == ESRCH)) stale.push_back(it->path());
  }
  for (const auto& p : stale) fs::remove_all(p, ec);
}

void refuse_non_folder(const fs::path& dir, const ValueOrigin& origin) {
  if (const std::string problem = io::not_a_folder_problem(dir); !problem.empty()) refuse(origin, problem);
}
}  // namespace

void ResultDir::check_folder(const RunConfig& config) {
  refuse_non_folder(output_dir(config, ""), config.origin("output.dir"));
}

ResultDir::ResultDir(fs::path dir, std::string command, const ValueOrigin& origin)
    : dir_(dir.empty() ? fs::path(".") : std::move(dir)), origin_(origin), command_(std::move(command)) {
  const auto refuse = [&](const std::string& why) { hdisim::refuse(origin, why); };
  if (const std::string problem = io::create_output_folder(dir_); !problem.empty()) refuse(problem);
  std::error_code ec;
  // One staging folder per process: two runs into the same folder do not take each
  // other's (the later commit's files win).
  remove_stale_staging(dir_, command_);
  fs::remove_all(dir_ / (".hdisim_" + command_ + "_staging"), ec);  // the unnumbered name of earlier versions
  staging_ = dir_ / (staging_prefix(command_) + std::to_string(::getpid()));
  if (!fs::create_directory(staging_, ec) || ec)
    refuse("cannot write in the output folder '" + dir_.string() + "': " + ec.message());
}

ResultDir::~ResultDir() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void ResultDir::lock() {
  const fs::path file = dir_ / (".hdisim_" + command_ + ".lock");
  lock_fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0)
    refuse(origin_, "cannot write in the output folder '" + dir_.string() + "': " + std::strerror(errno));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char holder[32] = {};
    const ssize_t n = ::pread(lock_fd_, holder, sizeof holder - 1, 0);
    std::string pid = n > 0 ? std::string(holder, std::size_t(n)) : "";
    pid = pid.substr(0, pid.find_first_not_of("0123456789"));
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (err != EWOULDBLOCK)
      refuse(origin_, "cannot lock the output folder '" + dir_.string() + "': " + std::strerror(err));
    refuse(origin_, "'" + dir_.string() + "' is in use by another `hdisim " + command_ + "`" +
                             (pid.empty() ? "" : " (process " + pid + ")") +
                             ", which writes its files there as it goes; wait for it to end, or give another "
                             "folder (-o)");
  }
  // Who holds it, for the message of the one refused.
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(lock_fd_, 0) != 0 || ::pwrite(lock_fd_, pid.data(), pid.size(), 0) != ssize_t(pid.size()))
    return;  // the lock holds all the same; only the refusal's message loses the process id
}

int ResultDir::run(const std::function<int()>& body) {
  try {
    const int code = body();
    commit();
    return code;
  } catch (const UsageError& e) {
    throw UsageError(e.what() + fail(&e));
  } catch (const ConfigError& e) {
    throw ConfigError(e.what() + fail(&e), e.file(), e.line(), e.column(), e.key());
  } catch (const std::exception& e) {
    throw std::runtime_error(e.what() + fail(&e));
  } catch (...) {
    fail(nullptr);
    throw;
  }
}

std::set<std::string> ResultDir::previous_files() const {
  std::set<std::string> names;
  std::ifstream in(dir_ / manifest_name(command_));
  for (std::string line; std::getline(in, line);)
    if (plain_name(line)) names.insert(line);
  return names;
}

// Moves `names` from staging into the folder, removes whatever the previous run of
// the command left that is not rewritten now (unless `keep_previous`: then they stay
// listed), and lists the new set.
void ResultDir::publish(const std::set<std::string>& names, const std::set<std::string>& also_listed,
                        bool keep_previous) {
  std::set<std::string> listed = names;
  listed.insert(also_listed.begin(), also_listed.end());
  for (const auto& name : previous_files())
    if (keep_previous) {
      if (fs::exists(dir_ / name)) listed.insert(name);
    } else if (!listed.count(name)) {
      std::error_code ec;
      fs::remove_all(dir_ / name, ec);
    }
  for (const auto& name : names) fs::rename(staging_ / name, dir_ / name);
  std::ofstream manifest(dir_ / manifest_name(command_));
  for (const auto& name : listed) manifest << name << "\n";
  if (!manifest) throw std::runtime_error("cannot write " + (dir_ / manifest_name(command_)).string());
}

void ResultDir::commit() {
  std::error_code ec;
  fs::remove(failure_report(), ec);
  publish(list_folder(staging_), live_);
  fs::remove_all(staging_, ec);
}

namespace {

void write_report(const fs::path& file, const std::string& command, const std::string& config, const Cause& c,
                  const std::string& message, std::vector<io::Json> files) {
  io::Json j;
  j.set("command", command).set("failed", true).set("cause", c.cause).set("message", message);
  if (!config.empty()) j.set("config", config);
  j.set("diagnostics", c.diagnostics).set("files", io::Json::array(std::move(files)));
  try {
    j.write(file);
  } catch (const std::exception&) {  // diagnostics a plugin filled with a NaN
    j.set("diagnostics", io::Json()).write(file);
  }
}

}  // namespace

std::string ResultDir::report_config_failure(const fs::path& dir, const std::string& command,
                                             const std::string& config_file, const std::exception& e) {
  try {
    if (fs::exists(dir) && !fs::is_directory(dir)) return "";  // the error itself says so
    fs::create_directories(dir);
    const fs::path report = dir / (command + "_failure.json");
    write_report(report, command, config_file, classify(&e), e.what(), {});
    return "\n  failure report: " + report.string();
  } catch (const std::exception& w) {
    return "\n  (no failure report: " + std::string(w.what()) + ")";
  }
}

std::string ResultDir::fail(const std::exception* e) {
  try {
    const std::set<std::string> staged = list_folder(staging_);
    std::set<std::string> kept;
    for (const auto& name : staged)
      if (diagnostics_.count(name)) kept.insert(name);
    // A failure during commit may have published some results already.
    if (!keep_earlier_)
      for (const auto& name : staged) {
        std::error_code ec;
        if (!kept.count(name)) fs::remove_all(dir_ / name, ec);
      }
    const std::string report = failure_report().filename().string();
    std::set<std::string> also = live_;
    also.insert(report);
    publish(kept, also, keep_earlier_);

    std::vector<io::Json> files;
    for (const auto& name : kept) files.emplace_back(name);
    for (const auto& name : live_)
      if (fs::exists(dir_ / name)) files.emplace_back(name);
    write_report(failure_report(), command_, config_, classify(e), e ? std::string(e->what()) : "unknown error",
                 std::move(files));
    std::error_code ec;
    fs::remove_all(staging_, ec);
    return "\n  failure report: " + failure_report().string();
  } catch (const std::exception& w) {
    return "\n  (no failure report: " + std::string(w.what()) + ")";
  }
}

}  // namespace hdisim
