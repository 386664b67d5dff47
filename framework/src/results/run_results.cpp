// `hdisim run`'s body: the dynamic run into its result folder (docs/physics/dynamics.md).
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "hdisim/dynamics/dynamic_run.hpp"
#include "hdisim/dynamics/history.hpp"
#include "hdisim/io/plot.hpp"
#include "hdisim/results/case_results.hpp"
#include "hdisim/results/case_solutions.hpp"
#include "hdisim/results/run_statistics.hpp"

namespace hdisim {
namespace {

std::atomic<bool> g_interrupt{false};
extern "C" void on_interrupt(int) { g_interrupt.store(true); }

// Ctrl-C (SIGINT) and SIGTERM (a batch system's stop) end the run after the current
// step, with a checkpoint there. The handler is one-shot (SA_RESETHAND): a second
// signal stops at once, which the atomic checkpoint writes also survive.
class InterruptHandlers {
 public:
  InterruptHandlers() {
    g_interrupt.store(false);
    struct sigaction a {};
    a.sa_handler = on_interrupt;
    sigemptyset(&a.sa_mask);
    a.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &a, &previous_int_);
    sigaction(SIGTERM, &a, &previous_term_);
  }
  ~InterruptHandlers() {
    sigaction(SIGINT, &previous_int_, nullptr);
    sigaction(SIGTERM, &previous_term_, nullptr);
  }
  InterruptHandlers(const InterruptHandlers&) = delete;
  InterruptHandlers& operator=(const InterruptHandlers&) = delete;

 private:
  struct sigaction previous_int_ {}, previous_term_ {};
};

// One line of progress: a bar on a terminal, plain lines (every 10 %) otherwise.
class Progress {
 public:
  Progress(double t_end, bool enabled) : t_end_(t_end), enabled_(enabled), tty_(isatty(STDERR_FILENO)) {}
  void update(const StepperState& s, const ForceRecord& r) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    const double wall = std::chrono::duration<double>(now - start_).count();
    const double frac = std::min(1.0, s.t_s / t_end_);
    if (tty_) {
      if (std::chrono::duration<double>(now - last_).count() < 0.25 && frac < 1.0) return;
    } else if (frac < next_line_ && frac < 1.0) {
      return;
    }
    last_ = now;
    const long steps = s.step - first_step_;
    const double rate = wall > 0 ? steps / wall : 0.0;
    const double left = rate > 0 ? (t_end_ - s.t_s) / t_end_ * (steps / frac_done(frac)) / rate : 0.0;
    char line[256];
    std::snprintf(line, sizeof line, "t %.4g/%.4g ms  %.0f steps/s  left %s  fh_min %.3f nm  contact %.3g mN",
                  s.t_s * 1e3, t_end_ * 1e3, rate, clock(left).c_str(), r.fh_min_m * 1e9,
                  r.surface.contact.fz_N * 1e3);
    if (tty_) {
      const int width = 24, fill = int(frac * width);
      std::fprintf(stderr, "\r[%.*s%*s] %s\x1b[K", fill, "########################", width - fill, "", line);
      if (frac >= 1.0) std::fprintf(stderr, "\n");
    } else {
      std::fprintf(stderr, "run: %3.0f%%  %s\n", frac * 100, line);
      next_line_ = std::floor(frac * 10 + 1) / 10;
    }
    std::fflush(stderr);
  }
  void start_at(long step, double t) {
    first_step_ = step;
    t0_ = t;
  }
  void finish() {
    if (enabled_ && tty_) std::fprintf(stderr, "\n");
  }

 private:
  double frac_done(double frac) const { return std::max(frac - t0_ / t_end_, 1e-12); }
  static std::string clock(double s) {
    char b[32];
    const long t = long(s + 0.5);
    std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
    return b;
  }
  double t_end_;
  bool enabled_, tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
  double next_line_ = 0.1, t0_ = 0;
  long first_step_ = 0;
};

// The run itself, with the progress line and, when asked, the signal handlers.
DynamicRunResult advance(DynamicRun& run, bool stop_on_signals) {
  Progress progress(run.setup.dynamics.t_end_s, run.setup.dynamics.progress);
  run.setup.on_step = [&](const StepperState& s, const ForceRecord& r) { progress.update(s, r); };
  DynamicRunResult r;
  try {
    std::optional<InterruptHandlers> handlers;
    if (stop_on_signals) {
      handlers.emplace();
      run.setup.interrupt = &g_interrupt;
    }
    r = run_dynamics(run.c, run.setup);
  } catch (...) {
    progress.finish();
    throw;
  }
  progress.finish();
  return r;
}

}  // namespace

RunFailure run_failure(const DynamicRunResult& r, const std::filesystem::path& history_file) {
  io::Json d;
  d.set("t_s", r.final.t_s).set("step", r.final.step).set("history", "history.csv");
  if (r.failure_cause == "physically_invalid")
    d.set("x_m", r.invalid.x_m).set("y_m", r.invalid.y_m).set("fh_min_m", r.invalid.spacing_m);
  d.set("warnings", r.warnings);
  return RunFailure(r.failure_cause.empty() ? "diverged" : r.failure_cause,
                    "run: " + r.failure + "; the history so far is in " + history_file.string(), d);
}

namespace {

// summary.json's `settings`: the options and the case the run was made with.
io::Json settings_of(const DynamicsOptions& o, const SliderCase& c) {
  io::Json settings;
  auto put = [&](std::initializer_list<const char*> keys) {  // [dynamics] keys, as the config spells them
    for (const char* key : keys) settings.set(key, io::param_json(DynamicsOptions::table().value(o, key)));
  };
  put({"t_end_s", "dt_s", "integrator"});
  if (o.integrator == "newmark")
    put({"newmark_beta", "newmark_gamma"});
  else
    put({"spectral_radius"});
  put({"film_scheme", "step_error_tolerance_m", "force_tolerance", "start", "start_in_plane", "start_fh_offset_m",
       "output_every"});
  settings.set("slip_model", c.slip.name).set("contact_model", c.contact ? c.contact.name : "none")
      .set("adhesion_model", c.adhesion ? c.adhesion.name : "none")
      .set("friction_law", c.friction ? c.friction.name : "none")
      .set("disk_profile", c.disk_profile ? c.disk_profile.name : "flat")
      .set("grid", std::vector<double>{double(c.grid().nx()), double(c.grid().ny())})
      .set("rpm", c.disk.rpm).set("radius_m", c.disk.radius_m).set("skew_deg", c.disk.skew_rad * 180 / M_PI)
      .set("mass_kg", c.body.mass_kg);
  return settings;
}

io::Json attitude_json(const Attitude& a) {
  return io::Json().set("fh_m", a.fh_m).set("pitch_rad", a.pitch_rad).set("roll_rad", a.roll_rad);
}

// Steps taken in this process (a resumed run counts from where it resumed).
long steps_here(const DynamicRunResult& r, const DynamicsOptions& o) {
  return r.final.step - (r.resumed_at_s >= 0 ? std::lround(r.resumed_at_s / o.dt_s) : 0);
}

io::Json summary_of(const DynamicRun& run, const DynamicRunResult& r, const io::Json& signals,
                    const std::string& resume_command) {
  const StepperState& s = r.final;
  const long steps = steps_here(r, run.setup.dynamics);
  io::Json j;
  j.set("completed", r.completed).set("interrupted", r.interrupted);
  if (r.interrupted) j.set("resume", resume_command);
  j.set("t_s", s.t_s).set("settings", settings_of(run.setup.dynamics, run.c))
      .set("initial_attitude", attitude_json(r.initial_attitude));
  if (r.started_from_steady) j.set("steady_attitude", attitude_json(r.steady_attitude));
  j.set("steps", s.step).set("steps_cut", s.steps_cut).set("steps_refined", s.steps_refined).set("substeps", s.substeps)
      .set("coupling_iterations", s.coupling_iterations).set("reynolds_iterations", s.reynolds_iterations)
      .set("wall_s", r.wall_s).set("wall_per_step_s", steps > 0 ? r.wall_s / double(steps) : 0.0)
      .set("history", "history.csv").set("spectra", "spectra.csv").set("signals", signals)
      .set("warnings", r.warnings);
  if (r.resumed_at_s >= 0) j.set("resumed_at_s", r.resumed_at_s);
  return j;
}

}  // namespace

io::Json run_summary(const DynamicRun& run, const DynamicRunResult& r, const HistoryTable& history,
                     const std::filesystem::path& spectra_csv, const std::string& resume_command) {
  const double dt = run.setup.dynamics.dt_s * run.setup.dynamics.output_every;
  return summary_of(run, r, history_statistics(history, dt, spectra_csv), resume_command);
}

namespace {

void print_summary(const DynamicRun& run, const DynamicRunResult& r, const io::Json& signals, std::size_t rows,
                   const ResultDir& results, std::ostream& out) {
  const StepperState& s = r.final;
  const DynamicsOptions& o = run.setup.dynamics;
  const long steps = steps_here(r, o);
  auto sig = [&](const char* name, const char* key) -> double {
    const auto& v = signals.value();
    return v.contains(name) ? v[name][key].get<double>() : NAN;
  };
  char line[1024];
  std::snprintf(line, sizeof line,
                "run %s at t = %.4g ms (%ld steps of %.3g s, %ld cut, %ld refined, %ld sub-steps, %.1f s, %.3g ms/step)\n",
                r.completed ? "completed" : (r.interrupted ? "INTERRUPTED" : "stopped"), s.t_s * 1e3, s.step, o.dt_s,
                s.steps_cut, s.steps_refined, s.substeps, r.wall_s, steps > 0 ? 1e3 * r.wall_s / double(steps) : 0.0);
  out << line;
  // Statistics need 8 rows of history (a run stopped sooner has none to print).
  if (signals.value().contains("fh_min_m")) {
    std::snprintf(line, sizeof line,
                  "  minimum spacing: mean %.3f nm, peak-to-peak %.3f nm\n"
                  "  contact force: mean %.4g mN, peak-to-peak %.4g mN\n"
                  "  down-track: peak-to-peak %.4g nm, off-track: peak-to-peak %.4g nm\n",
                  sig("fh_min_m", "mean") * 1e9, sig("fh_min_m", "peak_to_peak") * 1e9, sig("contact_N", "mean") * 1e3,
                  sig("contact_N", "peak_to_peak") * 1e3, sig("down_track_m", "peak_to_peak") * 1e9,
                  sig("off_track_m", "peak_to_peak") * 1e9);
    out << line;
  } else {
    out << "  " << rows << " history rows: too few for statistics (8 needed)\n";
  }
  const auto& pk = signals.value();
  if (pk.contains("x_m") && !pk["x_m"]["peaks"].empty()) {
    std::snprintf(line, sizeof line, "  dominant in-plane frequency %.4g kHz", pk["x_m"]["peaks"][0]["f_Hz"].get<double>() * 1e-3);
    out << line;
    if (!pk["fh_min_m"]["peaks"].empty()) {
      std::snprintf(line, sizeof line, ", vertical %.4g kHz", pk["fh_min_m"]["peaks"][0]["f_Hz"].get<double>() * 1e-3);
      out << line;
    }
    out << "\n";
  }
  out << "  wrote " << results.final_path("history.csv").string() << ", spectra.csv, summary.json"
      << (run.c.output.plots ? ", dynamics.png, dynamics_in_plane.png" : "") << "\n";
}

}  // namespace

int run_results(const RunConfig& config, const PluginRegistry& registry, ResultDir& results, const RunRequest& request,
                std::ostream& out) {
  DynamicRun run = make_run(config, registry, results.dir(), request.resume);
  results.live("history.csv");
  results.live("checkpoint.h5");
  results.live("snapshots");
  results.live("snapshots.xmf");
  const DynamicRunResult r = advance(run, request.stop_on_signals);
  for (const auto& w : r.warnings) std::cerr << "warning: " << w << "\n";
  if (!r.failure.empty()) throw run_failure(r, results.final_path("history.csv"));

  // Spectra and statistics of every signal over the history written so far.
  const HistoryTable h = read_history(results.final_path("history.csv"));
  const auto dir = results.staging();
  const io::Json summary = run_summary(run, r, h, dir / "spectra.csv", request.resume_command);
  summary.write(dir / "summary.json");
  const io::Json signals(summary.value()["signals"]);
  if (run.c.output.plots && h.rows() >= 8) {
    io::plot_dynamics(results.final_path("history.csv"), dir / "spectra.csv", dir / "dynamics.png",
                      "Slider response (" + run.c.slip.name + " slip)");
    io::plot_inplane(results.final_path("history.csv"), dir / "spectra.csv", dir / "dynamics_in_plane.png",
                     "In-plane response");
  }
  print_summary(run, r, signals, h.rows(), results, out);
  if (r.interrupted) {
    out << "  interrupted at t = " << r.final.t_s << " s (checkpoint written): continue with `"
        << request.resume_command << "`\n";
    return 130;
  }
  return 0;
}

}  // namespace hdisim
