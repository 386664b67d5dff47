// `hdisim run CONFIG`: the six-DOF dynamic simulation (docs/physics/dynamics.md).
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/cli/cli.hpp"
#include "hdisim/cli/command.hpp"
#include "hdisim/cli/result_dir.hpp"
#include "hdisim/cli/run_options.hpp"
#include "hdisim/dynamics/dynamic_run.hpp"
#include "hdisim/dynamics/history.hpp"
#include "hdisim/io/json.hpp"
#include "hdisim/io/plot.hpp"
#include "hdisim/signal/spectrum.hpp"

namespace hdisim::cli {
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

CommandSpec spec() {
  CommandSpec s{"run", "Simulate the slider's six-DOF motion over time (air bearing, contact, suspension).",
                "Starts from the steady flying attitude (or [attitude]) plus the [dynamics] offsets and "
                "integrates the equations of motion to [dynamics] t_end_s. Writes OUTPUT/history.csv (a row "
                "per output step) and OUTPUT/checkpoint.h5 as it goes, then OUTPUT/spectra.csv, "
                "OUTPUT/summary.json and PNG figures. Ctrl-C or SIGTERM stops after the current step and writes "
                "a checkpoint there (continue with --resume, as the message says); a run killed in any other way "
                "resumes from its last checkpoint. --resume with a later [dynamics] t_end_s continues a finished "
                "run. A failed resume keeps the results of the run it continued."};
  add_run_options(s);
  s.options.push_back({"resume", 0, "", "continue from OUTPUT/checkpoint.h5 (same config and overrides)"});
  return s;
}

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

io::Json stats_of(const std::vector<double>& x, double dt) {
  double mean = 0, lo = INFINITY, hi = -INFINITY;
  for (double v : x) {
    mean += v;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  mean /= double(x.size());
  double var = 0;
  for (double v : x) var += (v - mean) * (v - mean);
  const double rms = std::sqrt(var / double(x.size()));
  std::vector<io::Json> peaks;
  if (x.size() >= 8 && hi > lo)
    for (const auto& p : signal::dominant_peaks(x, dt))
      peaks.push_back(io::Json().set("f_Hz", p.f_Hz).set("amplitude", p.amplitude));
  // Peak-to-peak over the first and the last tenth of the run: the decay (or not) of
  // a vibration (the seed's comparison with and without suspension damping).
  auto pp = [&](std::size_t from, std::size_t to) {
    double a = INFINITY, b = -INFINITY;
    for (std::size_t k = from; k < to; ++k) a = std::min(a, x[k]), b = std::max(b, x[k]);
    return to > from ? b - a : 0.0;
  };
  const std::size_t tenth = std::max<std::size_t>(1, x.size() / 10);
  return io::Json()
      .set("mean", mean)
      .set("rms", rms)
      .set("peak_to_peak", hi - lo)
      .set("first_tenth_peak_to_peak", pp(0, tenth))
      .set("last_tenth_peak_to_peak", pp(x.size() - tenth, x.size()))
      .set("min", lo)
      .set("max", hi)
      .set("peaks", io::Json::array(std::move(peaks)));
}

// `resume_command`: the command line that continues this run.
int run_body(const RunConfig& config, const PluginRegistry& registry, ResultDir& results, bool resume,
             const std::string& resume_command, std::ostream& out) {
  SliderCase c = make_case(config, registry, CaseUse::dynamic);
  if (!resume) check_dynamic_start(config, c);
  DynamicRunSetup setup;
  setup.dynamics = DynamicsOptions::from(config.section("dynamics"));
  setup.steady = SteadyOptions::from(config.section("steady"));
  setup.output_dir = results.dir();
  setup.resume = resume;
  setup.interrupt = &g_interrupt;
  results.live("history.csv");
  results.live("checkpoint.h5");
  results.live("snapshots");
  Progress progress(setup.dynamics.t_end_s, setup.dynamics.progress);
  setup.on_step = [&](const StepperState& s, const ForceRecord& r) { progress.update(s, r); };

  DynamicRunResult r;
  try {
    const InterruptHandlers handlers;
    r = run_dynamics(c, setup);
  } catch (...) {
    progress.finish();
    throw;
  }
  progress.finish();
  for (const auto& w : r.warnings) std::cerr << "warning: " << w << "\n";
  if (!r.failure.empty()) {
    io::Json d;
    d.set("t_s", r.final.t_s).set("step", r.final.step).set("history", "history.csv");
    if (r.failure_cause == "physically_invalid")
      d.set("x_m", r.invalid.x_m).set("y_m", r.invalid.y_m).set("fh_min_m", r.invalid.spacing_m);
    d.set("warnings", r.warnings);
    throw RunFailure(r.failure_cause.empty() ? "diverged" : r.failure_cause,
                     "run: " + r.failure + "; the history so far is in " + results.final_path("history.csv").string(),
                     d);
  }

  // Spectra and statistics of every signal over the history written so far.
  const HistoryTable h = read_history(results.final_path("history.csv"));
  const double dt = setup.dynamics.dt_s * setup.dynamics.output_every;
  const auto dir = results.staging();
  std::vector<io::Column> cols;
  // A signal that is not defined for this case (no transducer) stays out of the spectra.
  for (const auto& name : history_signals()) {
    const auto& v = h.column(name);
    if (std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); })) cols.push_back({name, v});
  }
  io::Json signals;
  if (h.rows() >= 8) {
    signal::write_spectra_csv(dir / "spectra.csv", dt, cols);
    for (const auto& col : cols) signals.set(col.name, stats_of(std::vector<double>(col.values.begin(), col.values.end()), dt));
  }
  const DynamicsOptions& o = setup.dynamics;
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
  const StepperState& s = r.final;
  const long steps_here = s.step - (r.resumed_at_s >= 0 ? std::lround(r.resumed_at_s / o.dt_s) : 0);
  io::Json j;
  j.set("completed", r.completed).set("interrupted", r.interrupted);
  if (r.interrupted) j.set("resume", resume_command);
  j.set("t_s", s.t_s).set("settings", settings)
      .set("initial_attitude", io::Json().set("fh_m", r.initial_attitude.fh_m).set("pitch_rad", r.initial_attitude.pitch_rad)
                                   .set("roll_rad", r.initial_attitude.roll_rad));
  if (r.started_from_steady)
    j.set("steady_attitude", io::Json().set("fh_m", r.steady_attitude.fh_m).set("pitch_rad", r.steady_attitude.pitch_rad)
                                 .set("roll_rad", r.steady_attitude.roll_rad));
  j.set("steps", s.step).set("steps_cut", s.steps_cut).set("steps_refined", s.steps_refined).set("substeps", s.substeps)
      .set("coupling_iterations", s.coupling_iterations).set("reynolds_iterations", s.reynolds_iterations)
      .set("wall_s", r.wall_s).set("wall_per_step_s", steps_here > 0 ? r.wall_s / double(steps_here) : 0.0)
      .set("history", "history.csv").set("spectra", "spectra.csv").set("signals", signals)
      .set("warnings", r.warnings);
  if (r.resumed_at_s >= 0) j.set("resumed_at_s", r.resumed_at_s);
  j.write(dir / "summary.json");
  if (c.output.plots && h.rows() >= 8) {
    io::plot_dynamics(results.final_path("history.csv"), dir / "spectra.csv", dir / "dynamics.png",
                      "Slider response (" + c.slip.name + " slip)");
    io::plot_inplane(results.final_path("history.csv"), dir / "spectra.csv", dir / "dynamics_in_plane.png",
                               "In-plane response");
  }

  auto sig = [&](const char* name, const char* key) -> double {
    const auto& v = signals.value();
    return v.contains(name) ? v[name][key].get<double>() : NAN;
  };
  char line[1024];
  std::snprintf(line, sizeof line,
                "run %s at t = %.4g ms (%ld steps of %.3g s, %ld cut, %ld refined, %ld sub-steps, %.1f s, %.3g ms/step)\n",
                r.completed ? "completed" : (r.interrupted ? "INTERRUPTED" : "stopped"), s.t_s * 1e3, s.step, o.dt_s,
                s.steps_cut, s.steps_refined, s.substeps, r.wall_s, steps_here > 0 ? 1e3 * r.wall_s / double(steps_here) : 0.0);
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
    out << "  " << h.rows() << " history rows: too few for statistics (8 needed)\n";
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
      << (c.output.plots ? ", dynamics.png, dynamics_in_plane.png" : "") << "\n";
  if (r.interrupted) {
    out << "  interrupted at t = " << s.t_s << " s (checkpoint written): continue with `" << resume_command << "`\n";
    return 130;
  }
  return kExitOk;
}

int run(const ParsedArgs& args, std::ostream& out) {
  auto registry = make_registry(args);
  const RunConfig config = load_command_config(args, registry, "run");
  ResultDir results(config, "run");
  results.lock();  // history.csv and checkpoint.h5 are written in place: one run per folder
  const bool resume = args.flag("resume");
  if (resume) results.keep_earlier_results();
  const std::string resume_command = repeat_command("run", args, results.dir(), "--resume");
  return results.run([&] { return run_body(config, registry, results, resume, resume_command, out); });
}

}  // namespace

Command run_command() { return {spec, run}; }

}  // namespace hdisim::cli
