// Case.run: the dynamic run as `hdisim run` makes it (make_run, run_dynamics), with a
// Python callback every N steps that may stop it, and Ctrl-C (KeyboardInterrupt)
// stopping it after the current step with a checkpoint there, as SIGINT does for the
// CLI. The GIL is released while the run steps and taken back only for the callback
// and the signal check.
#include "bindings.hpp"

#include <atomic>
#include <chrono>
#include <optional>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "hdisim/dynamics/dynamic_run.hpp"
#include "hdisim/dynamics/history.hpp"
#include "hdisim/results/case_solutions.hpp"
#include "hdisim/io/output_folder.hpp"

namespace hdisim::python {

namespace {

using Clock = std::chrono::steady_clock;

// Python's signal handlers run on the main thread only: a run there checks for them
// every 50 ms of wall time (each check waits for the GIL).
constexpr double kSignalCheck_s = 0.05;

bool on_main_thread() {
  const py::module_ threading = py::module_::import("threading");
  return threading.attr("current_thread")().is(threading.attr("main_thread")());
}

// The state a callback sees after a step.
py::dict step_info(const StepperState& s, const ForceRecord& r) {
  py::dict d;
  d["step"] = s.step;
  d["t_s"] = s.t_s;
  d["fh_min_m"] = r.fh_min_m;
  d["fh_tec_m"] = r.attitude.fh_m;
  d["pitch_rad"] = r.attitude.pitch_rad;
  d["roll_rad"] = r.attitude.roll_rad;
  d["air_load_N"] = r.air.fz_N;
  d["contact_N"] = r.surface.contact.fz_N;
  return d;
}

// What stops a run from Python: the callback's False, its exception, or a signal's
// (KeyboardInterrupt); the run ends after the step with its checkpoint.
class Stopper {
 public:
  Stopper(py::object callback, long every) : callback_(std::move(callback)), every_(every), main_(on_main_thread()) {}

  // Called by the run (GIL released) after every nominal step.
  void on_step(const StepperState& s, const ForceRecord& r) {
    if (stop_.load()) return;
    const bool call = !callback_.is_none() && (++steps_ % every_ == 0);
    const auto now = Clock::now();
    const bool check = main_ && std::chrono::duration<double>(now - last_check_).count() >= kSignalCheck_s;
    if (!call && !check) return;
    py::gil_scoped_acquire gil;
    if (check || call) {
      last_check_ = now;
      if (main_ && PyErr_CheckSignals() != 0) {
        error_.emplace();  // fetches KeyboardInterrupt (or what a handler raised)
        stop_.store(true);
        return;
      }
    }
    if (!call) return;
    try {
      const py::object answer = callback_(step_info(s, r));
      if (answer.is(py::bool_(false))) {
        stopped_by_callback_ = true;
        stop_.store(true);
      }
    } catch (py::error_already_set& e) {
      error_.emplace(std::move(e));
      stop_.store(true);
    }
  }

  const std::atomic<bool>* flag() const { return &stop_; }
  bool stopped_by_callback() const { return stopped_by_callback_; }
  // Re-raises the callback's or the signal's exception, if any (GIL held).
  void rethrow() {
    if (error_) {
      py::error_already_set e = std::move(*error_);
      error_.reset();
      throw e;
    }
  }

 private:
  py::object callback_;
  long every_;
  bool main_;
  long steps_ = 0;
  Clock::time_point last_check_ = Clock::now();
  std::atomic<bool> stop_{false};
  bool stopped_by_callback_ = false;
  std::optional<py::error_already_set> error_;
};

}  // namespace

void bind_run(py::class_<Case>& c) {
  c.def(
      "run",
      [](const Case& self, const py::dict& set, const std::filesystem::path& output_dir, bool resume,
         py::object callback, long every, const std::string& resume_hint) {
        if (every < 1) throw py::value_error("every must be >= 1, got " + std::to_string(every));
        const std::vector<std::string> extra = overrides_of(set);
        Stopper stopper(std::move(callback), every);
        io::Json summary;
        HistoryTable history;
        std::optional<RunFailure> failure;
        {
          py::gil_scoped_release release;
          const RunConfig config = self.config(extra);
          // The CLI's check and words for a folder that cannot hold results.
          if (const std::string problem = io::create_output_folder(output_dir); !problem.empty())
            throw py::value_error("output_dir: " + problem);
          DynamicRun run = self.make_run(config, output_dir, resume);
          run.setup.interrupt = stopper.flag();
          run.setup.on_step = [&](const StepperState& s, const ForceRecord& r) { stopper.on_step(s, r); };
          const DynamicRunResult r = run_dynamics(run.c, run.setup);
          if (!r.failure.empty()) {
            failure.emplace(run_failure(r, output_dir / "history.csv"));
          } else {
            history = read_history(output_dir / "history.csv");
            summary = run_summary(run, r, history, output_dir / "spectra.csv", resume_hint);
          }
        }
        stopper.rethrow();  // KeyboardInterrupt or the callback's error, after the checkpoint
        if (failure) throw *failure;
        py::dict columns;
        for (std::size_t k = 0; k < history.names.size(); ++k)
          columns[py::str(history.names[k])] = owning_array(std::move(history.columns[k]));
        return py::make_tuple(to_python(summary.value()), columns, stopper.stopped_by_callback());
      },
      py::arg("set"), py::arg("output_dir"), py::arg("resume"), py::arg("callback"), py::arg("every"),
      py::arg("resume_hint"),
      "summary.json's fields, history.csv's columns (dict of arrays) and whether the callback stopped the run.");
}

}  // namespace hdisim::python
