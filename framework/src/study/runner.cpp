#include "hdisim/study/runner.hpp"

#include <pwd.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "hdisim/io/json.hpp"
#include "hdisim/io/plot.hpp"
#include "hdisim/plugin/suggest.hpp"
#include "hdisim/io/process.hpp"
#include "hdisim/io/output_folder.hpp"

namespace hdisim::study {

namespace fs = std::filesystem;
using io::Child;

namespace {

// Debian's Python packages (matplotlib) serve /usr/bin/python3 only; a python3 earlier
// on PATH may not see them (as for io/plot.cpp).
constexpr const char* kPython = "/usr/bin/python3";

io::Json strings(const std::vector<std::string>& items) {
  std::vector<io::Json> out(items.begin(), items.end());
  return io::Json::array(std::move(out));
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path study_dir(const Study& study) { return fs::absolute(study.output_dir).lexically_normal(); }
fs::path case_dir(const Study& study, const Case& c) { return study_dir(study) / "cases" / c.id; }
fs::path tool(const std::string& name) { return io::tools_dir() / "study" / name; }

std::vector<std::string> case_argv(const Study& study, const Case& c, const RunOptions& options) {
  std::vector<std::string> argv{fs::absolute(options.hdisim).string(), study.command, study.base.string()};
  for (const Setting& s : c.settings) argv.insert(argv.end(), {"--set", s.text()});
  for (const auto& p : options.plugin_paths) argv.insert(argv.end(), {"--plugin-path", fs::absolute(p).string()});
  // Relative to the study folder, where Snakemake runs: the folder can move.
  argv.insert(argv.end(), {"-o", "cases/" + c.id});
  return argv;
}

std::string last_lines(const fs::path& file, std::size_t n) {
  std::istringstream in(slurp(file));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  std::string out;
  for (std::size_t k = lines.size() > n ? lines.size() - n : 0; k < lines.size(); ++k) out += "    " + lines[k] + "\n";
  return out;
}

// The case job writes "running", then "ok" or "failed CODE" into its folder's
// `status` (tools/study/Snakefile); a pending Slurm job has none yet.
enum class State { waiting, running, done, failed };

State state_of(const Study& study, const Case& c) {
  const fs::path dir = case_dir(study, c);
  std::string status = slurp(dir / "status");
  status = status.substr(0, status.find_first_of(" \n"));
  if (status == "running") return State::running;
  if (status == "failed") return State::failed;
  if (fs::exists(dir / result_file(study.command))) return State::done;
  return State::waiting;
}

struct Counts {
  std::size_t waiting = 0, running = 0, done = 0, failed = 0;
  bool operator==(const Counts&) const = default;
};

Counts count(const Study& study) {
  Counts n;
  for (const Case& c : study.cases) {
    switch (state_of(study, c)) {
      case State::waiting: ++n.waiting; break;
      case State::running: ++n.running; break;
      case State::done: ++n.done; break;
      case State::failed: ++n.failed; break;
    }
  }
  return n;
}

std::string clock_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  localtime_r(&t, &tm);
  std::ostringstream os;
  os << std::put_time(&tm, "%H:%M:%S");
  return os.str();
}

void print_progress(std::ostream& out, const Study& study, const Counts& n) {
  out << "[" << clock_now() << "] " << n.done << " of " << study.cases.size() << " cases done, " << n.running
      << " running, " << n.failed << " failed";
  if (n.waiting) out << ", " << n.waiting << " waiting";
  out << std::endl;
}

volatile std::sig_atomic_t g_signals = 0;
extern "C" void on_signal(int) { g_signals = g_signals + 1; }

// Ctrl-C or a TERM asks Snakemake to stop its jobs (it marks them incomplete, so
// the next run redoes them); asking again insists.
class SignalGuard {
 public:
  SignalGuard() {
    g_signals = 0;
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~SignalGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

void ensure_user_variable() {
  // Snakemake's Slurm executor reads $USER to guess the account; a daemon's or a
  // container's environment may not set it.
  if (std::getenv("USER")) return;
  if (const passwd* pw = ::getpwuid(::getuid())) ::setenv("USER", pw->pw_name, 1);
}

std::vector<std::string> snakemake_argv(const Study& study, const RunOptions& options) {
  const fs::path dir = study_dir(study);
  std::vector<std::string> argv{"snakemake",    "--snakefile",   tool("Snakefile").string(),
                                "--directory",  dir.string(),    "--configfile",
                                (dir / "cases.json").string(),   "--keep-going",
                                "--rerun-incomplete",            "--printshellcmds",
                                // The cases are independent and alike: no need for the ILP job selector
                                // (a CBC solve at every scheduling round).
                                "--scheduler",                   "greedy"};
  if (!options.profile.empty()) argv.insert(argv.end(), {"--profile", options.profile});
  if (options.slurm) {
    const long jobs = options.jobs > 0 ? options.jobs : long(study.cases.size());
    char rate[32];
    std::snprintf(rate, sizeof rate, "%g", study.slurm.status_checks_per_s);
    // Snakemake's --slurm replaces any rate above 1/s by one check in 33 s.
    argv.insert(argv.end(), {"--slurm", "--jobs", std::to_string(jobs), "--max-status-checks-per-second", rate,
                             "--default-resources",
                             "runtime=" + std::to_string(study.slurm.runtime_min),
                             "mem_mb=" + std::to_string(study.slurm.mem_mb)});
    // Snakemake evaluates resource values as Python: strings go in quotes.
    auto quoted = [](const std::string& s) {
      std::string q = "'";
      for (char c : s) q += c == '\'' || c == '\\' ? std::string("\\") + c : std::string(1, c);
      return q + "'";
    };
    if (!study.slurm.partition.empty()) argv.push_back("slurm_partition=" + quoted(study.slurm.partition));
    if (!study.slurm.account.empty()) argv.push_back("slurm_account=" + quoted(study.slurm.account));
    if (!study.slurm.extra.empty()) argv.push_back("slurm_extra=" + quoted(study.slurm.extra));
  } else {
    argv.insert(argv.end(), {"--cores", options.cores > 0 ? std::to_string(options.cores) : "all"});
  }
  return argv;
}

std::vector<std::string> collect_argv(const std::vector<std::string>& args) {
  std::vector<std::string> argv{kPython, tool("collect.py").string()};
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

int run_collect(const std::vector<std::string>& args, std::ostream& out) {
  out.flush();
  Child child(collect_argv(args));
  return child.wait();
}

[[noreturn]] void locked(const fs::path& dir) {
  throw std::runtime_error("another hdisim study is running in " + dir.string() +
                           " (Snakemake's lock), or one was killed without cleaning up: if none is running, remove " +
                           (dir / ".snakemake/locks").string() + " and run again");
}

}  // namespace

void write_manifest(const Study& study, const RunOptions& options) {
  const fs::path dir = study_dir(study);
  std::vector<io::Json> axis_items;
  for (const Axis& a : study.axes)
    axis_items.push_back(io::Json()
                             .set("column", a.column())
                             .set("keys", strings(a.keys))
                             .set("values", strings(a.shown))
                             .set("labels", strings(a.labels)));
  std::vector<io::Json> case_items;
  for (const Case& c : study.cases) {
    std::vector<std::string> values, labels, settings;
    for (std::size_t a = 0; a < study.axes.size(); ++a) {
      values.push_back(study.axes[a].shown[c.value[a]]);
      labels.push_back(study.axes[a].labels[c.value[a]]);
    }
    for (const Setting& s : c.settings) settings.push_back(s.text());
    case_items.push_back(io::Json()
                             .set("id", c.id)
                             .set("values", strings(values))
                             .set("labels", strings(labels))
                             .set("settings", strings(settings))
                             .set("argv", strings(case_argv(study, c, options))));
  }
  io::Json j;
  j.set("study", fs::absolute(study.file).lexically_normal().string())
      .set("base", study.base.string())
      .set("command", study.command)
      .set("result", result_file(study.command))
      .set("threads", double(study.threads))
      .set("threads_key", study.threads_key)
      .set("metrics", strings(study.metrics))
      .set("plot_signals", strings(study.plot_signals))
      .set("axes", io::Json::array(std::move(axis_items)))
      .set("cases", io::Json::array(std::move(case_items)));
  if (const std::string problem = io::create_output_folder(dir); !problem.empty()) throw std::runtime_error(problem);
  // Rewritten only when it changes: an unchanged study leaves every file as it was.
  const std::string text = j.dump() + "\n";
  if (slurp(dir / "cases.json") != text) {
    std::ofstream f(dir / "cases.json", std::ios::binary);
    f << text;
    if (!f) throw std::runtime_error("cannot write " + (dir / "cases.json").string());
  }
}

Outcome run_study(const Study& study, const RunOptions& options, std::ostream& out) {
  const fs::path dir = study_dir(study);
  // Checked before touching anything: the other run's statuses and log stay as they are.
  std::error_code ec;
  if (fs::exists(dir / ".snakemake/locks") && !fs::is_empty(dir / ".snakemake/locks", ec)) locked(dir);
  write_manifest(study, options);
  if (io::find_on_path("snakemake").empty())
    throw std::runtime_error("hdisim study runs its cases with Snakemake, which is not on PATH "
                             "(Debian: apt-get install snakemake)");
  // A job killed with its engine leaves "running" behind; Snakemake redoes it.
  for (const Case& c : study.cases)
    if (state_of(study, c) == State::running) fs::remove(case_dir(study, c) / "status");
  if (options.slurm) ensure_user_variable();

  const Counts before = count(study);
  out << "study " << study.file.string() << ": " << study.cases.size() << " " << study.command << " cases in "
      << dir.string() << (before.done ? " (" + std::to_string(before.done) + " already done)" : "") << ", "
      << (options.slurm ? "as Slurm jobs"
                      : options.cores > 0 ? "on " + std::to_string(options.cores) + (options.cores == 1 ? " core" : " cores")
                                          : std::string("on all cores"))
      << "; engine log: " << (dir / "snakemake.log").string() << std::endl;

  int engine_exit = 0;
  int forwarded = 0;
  Counts shown{study.cases.size() + 1, 0, 0, 0};
  // The collecting script starts now and imports its plotting library (0.8 s, while
  // Snakemake starts up on one core), then waits on its stdin for the engine to end.
  // Its own process group: a terminal's Ctrl-C must not stop it, the partial results
  // are collected after an interrupt too.
  Child collector(collect_argv({"study", "--wait-for-go", (dir / "cases.json").string()}), {}, true, true);
  {
    SignalGuard guard;
    Child engine(snakemake_argv(study, options), dir / "snakemake.log", true);
    for (;;) {
      const auto exit = engine.poll();
      if (g_signals > forwarded) {
        ++forwarded;
        engine.signal(forwarded == 1 ? SIGINT : forwarded == 2 ? SIGTERM : SIGKILL);
        if (forwarded == 1) out << "interrupted: stopping the running cases (press Ctrl-C again to insist)" << std::endl;
      }
      if (exit) {
        engine_exit = *exit;
        break;
      }
      if (const Counts n = count(study); !(n == shown)) {
        print_progress(out, study, n);
        shown = n;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the engine's end is noticed within 50 ms
    }
  }
  const Counts n = count(study);
  if (!(n == shown)) print_progress(out, study, n);
  Outcome result;
  result.done = n.done;
  result.failed = n.failed;
  result.not_run = n.waiting + n.running;
  result.interrupted = forwarded > 0;

  for (const Case& c : study.cases)
    if (state_of(study, c) == State::failed) {
      const fs::path log = case_dir(study, c) / "hdisim.log";
      std::istringstream status(slurp(case_dir(study, c) / "status"));
      std::string word, code;
      status >> word >> code;
      out << "case " << c.id << " failed (exit code " << code << "); " << log.string() << " ends:\n"
          << last_lines(log, 3);
    }
  if (engine_exit != 0 && !result.interrupted && result.not_run) {
    if (slurp(dir / "snakemake.log").find("Directory cannot be locked") != std::string::npos) locked(dir);
    out << "Snakemake stopped (exit " << engine_exit << ") with " << result.not_run << " cases not run; "
        << (dir / "snakemake.log").string() << " ends:\n"
        << last_lines(dir / "snakemake.log", 12);
  }
  if (result.interrupted)
    out << "interrupted with " << n.done << " of " << study.cases.size()
        << " cases done: run the same command again to do the rest" << std::endl;
  out.flush();
  collector.release("go\n");
  result.collected = collector.wait() == 0;
  return result;
}

std::string run_kind(const fs::path& run_dir) {
  if (!fs::is_directory(run_dir)) throw std::runtime_error(run_dir.string() + ": no such folder");
  std::vector<std::string> found, files;
  for (const auto& command : study_commands())
    if (fs::exists(run_dir / result_file(command))) {
      found.push_back(command);
      files.push_back(result_file(command));
    }
  if (found.size() > 1)
    throw std::runtime_error(run_dir.string() + " holds the results of several commands (" + join(files) +
                             "): give one command's folders (without -o each command writes into its own, "
                             "out/<config name>/<command>)");
  if (found.size() == 1) return found.front();
  for (const auto& command : study_commands()) files.push_back(result_file(command));
  throw std::runtime_error(run_dir.string() + " holds no result file (" + files[0] + ", " + files[1] + " or " +
                           files[2] + ")");
}

int compare_runs(const std::vector<fs::path>& runs, const std::vector<std::string>& labels,
                 std::vector<std::string> metrics, std::vector<std::string> signals, const fs::path& out_dir,
                 std::ostream& out) {
  if (runs.empty()) throw std::runtime_error("nothing to compare");
  if (!labels.empty() && labels.size() != runs.size())
    throw std::runtime_error("got " + std::to_string(labels.size()) + " labels for " + std::to_string(runs.size()) +
                             " runs: give one --label per run, or none");
  const std::string kind = run_kind(runs.front());
  for (const auto& r : runs)
    if (run_kind(r) != kind)
      throw std::runtime_error(r.string() + " is a `" + run_kind(r) + "` result and " + runs.front().string() +
                               " a `" + kind + "` one: compare runs of one command");
  for (const auto& m : metrics)
    if (auto problem = metric_path_problem(m); !problem.empty()) throw std::runtime_error("--metric " + problem);
  if (metrics.empty()) metrics = default_metrics(kind);
  if (signals.empty()) signals = default_plot_signals();
  std::vector<std::string> args{"compare", "--out", fs::absolute(out_dir).string(), "--result", result_file(kind)};
  for (const auto& m : metrics) args.insert(args.end(), {"--metric", m});
  for (const auto& s : signals) args.insert(args.end(), {"--signal", s});
  for (const auto& l : labels) args.insert(args.end(), {"--label", l});
  args.push_back("--");
  for (const auto& r : runs) args.push_back(fs::absolute(r).string());
  if (const std::string problem = io::create_output_folder(out_dir); !problem.empty()) throw std::runtime_error(problem);
  return run_collect(args, out);
}

}  // namespace hdisim::study
