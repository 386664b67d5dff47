#include "hdisim/dynamics/dynamic_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "hdisim/dynamics/checkpoint.hpp"
#include "hdisim/dynamics/history.hpp"
#include "hdisim/io/atomic_file.hpp"

namespace hdisim {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Restart points: every kRestartStride steps the air-bearing solver drops its warm
// state (kept preconditioners, sensitivity guesses), and checkpoints are written only
// there (the first one due after checkpoint_every_s of wall time), so that a run
// resumed from any checkpoint repeats the uninterrupted run bit for bit. The cost is
// one preconditioner rebuild per stride.
constexpr long kRestartStride = 100;

// One run_dynamics(): the start (fresh or from the checkpoint), the time loop with its
// checks, history rows, snapshots and checkpoints, and the result.
class DynamicRunner {
 public:
  DynamicRunner(SliderCase& c, const DynamicRunSetup& setup)
      : c_(c), setup_(setup), o_(setup.dynamics), L_(c.grid().x_m.back()),
        history_file_(setup.output_dir / "history.csv"), checkpoint_file_(setup.output_dir / "checkpoint.h5") {}

  DynamicRunResult run() {
    const auto t0 = Clock::now();
    // Temporaries of checkpoints that a killed run was writing (the checkpoint itself is
    // replaced atomically: it is the last complete one).
    io::remove_stale_temporaries(checkpoint_file_);
    StepperState state;
    if (setup_.resume)
      resume(state);
    else
      start(state);
    stepper_.emplace(*forces_, o_, state);
    // A resumed run has its acceleration and iteration matrix from the checkpoint;
    // re-evaluating the forces at the restored state would not repeat the original run.
    bool start_valid = true;
    if (!setup_.resume) {
      stepper_->initialise();
      append(history_row(stepper_->state(), stepper_->record(), c_, 0, 0.0));
      start_valid = valid(stepper_->state(), stepper_->record());
    }
    const long n_steps = std::lround(o_.t_end_s / o_.dt_s);
    if (!setup_.resume) save();  // a checkpoint from the start: an early interrupt resumes too
    restart_point();
    if (start_valid) advance_to(n_steps);
    finish(n_steps);
    out_.wall_s = seconds_since(t0);
    return std::move(out_);
  }

 private:
  // The error of a history or checkpoint write that failed (a full disk), naming the
  // last checkpoint on disk.
  std::runtime_error write_failed(const std::exception& e) const {
    char kept[200];
    if (saved_step_ >= 0)
      std::snprintf(kept, sizeof kept, "; the last checkpoint (step %ld, t = %.6g s) is kept: make room and continue "
                    "with --resume", saved_step_, saved_t_);
    else
      std::snprintf(kept, sizeof kept, "; no checkpoint was written: make room and run again");
    return std::runtime_error(e.what() + std::string(kept));
  }

  // The state, film, contact and history of the checkpoint.
  void resume(StepperState& state) {
    Checkpoint restored = read_checkpoint(checkpoint_file_, c_, o_);
    out_.reference = restored.reference;
    state = restored.state;
    out_.initial_attitude = restored.initial_attitude;
    out_.started_from_steady = restored.started_from_steady;
    out_.steady_attitude = restored.steady_attitude;
    out_.resumed_at_s = state.t_s;
    saved_t_ = state.t_s;
    saved_step_ = state.step;
    forces_ = std::make_unique<SliderForces>(c_, o_, out_.reference);
    // The checkpoint's film as it is: solving for a film at rest first, from ambient
    // pressure, does not converge with the slider in contact (and would be replaced).
    forces_->restore_film(restored.film);
    if (c_.contact) c_.contact.object->restore(restored.contact_state);
    history_ = std::make_unique<HistoryWriter>(history_file_, restored.rows);
  }

  // The steady flying attitude (or [attitude]) plus the [dynamics] offsets, the film
  // settled there, a new history.
  void start(StepperState& state) {
    Attitude a0 = c_.attitude;
    std::vector<double> steady_p;
    if (o_.start == "steady") {
      const SteadyResult s = solve_steady(steady_problem(c_), c_.attitude, setup_.steady);
      if (!s.converged) throw std::runtime_error("the steady flying attitude to start from: " + s.failure);
      a0 = s.attitude;
      out_.started_from_steady = true;
      out_.steady_attitude = s.attitude;
      steady_p = s.bearing.pressure_Pa;
    }
    out_.reference = {z_of(a0, c_.body, L_), a0.pitch_rad, a0.roll_rad, 0.0, 0.0, 0.0};
    Attitude start = a0;
    start.fh_m += o_.start_fh_offset_m;
    start.pitch_rad += o_.start_pitch_offset_rad;
    start.roll_rad += o_.start_roll_offset_rad;
    out_.initial_attitude = start;
    state.q = {z_of(start, c_.body, L_), start.pitch_rad, start.roll_rad, 0.0, 0.0, 0.0};
    forces_ = std::make_unique<SliderForces>(c_, o_, out_.reference);
    forces_->settle(0.0, state.q, steady_p);  // from the steady film: a cold start may not find one in contact
    history_ = std::make_unique<HistoryWriter>(history_file_);
    if (o_.start_in_plane == "static") {
      const auto ip = forces_->static_in_plane(0.0, state.q);
      state.q[3] = ip[0], state.q[4] = ip[1], state.q[5] = ip[2];
    }
  }

  // Every recorded state is checked against the models' ranges: a warning is kept at
  // its worst, a state past a model's validity (or in the disk without contact) stops
  // the run as a divergence does, its history so far kept. The grid is checked
  // against the contact patch where the contact carries most: every contact starts
  // one node wide.
  bool valid(const StepperState& s, const ForceRecord& r) {
    const std::vector<RangeNote> notes = range_notes(c_, o_.air_bearing ? &forces_->film() : nullptr, r.surface, false);
    ranges_.add(notes, s.t_s);
    if (r.surface.contact.fz_N > most_contact_N_) {
      most_contact_N_ = r.surface.contact.fz_N;
      resolution_ = resolution_notes(c_);
      resolution_t_ = s.t_s;
    }
    InvalidState bad = invalid_state(c_, o_, r, s.t_s, notes, out_.started_from_steady);
    if (bad.message.empty()) return true;
    fail(std::move(bad.message), "physically_invalid");
    out_.invalid = std::move(bad);
    return false;
  }

  void fail(std::string message, const char* cause) {
    out_.failure = std::move(message);
    out_.failure_cause = cause;
  }

  void append(const std::vector<double>& row) {
    try {
      history_->append(row);
    } catch (const std::exception& e) {
      throw write_failed(e);
    }
  }

  void save() {
    Checkpoint cp;
    cp.state = stepper_->state();
    cp.reference = out_.reference;
    cp.initial_attitude = out_.initial_attitude;
    cp.started_from_steady = out_.started_from_steady;
    cp.steady_attitude = out_.steady_attitude;
    cp.rows = history_->rows();
    cp.film = forces_->film_state();
    if (c_.contact) cp.contact_state = c_.contact.object->state();
    try {
      write_checkpoint(checkpoint_file_, cp, c_, o_);
    } catch (const std::exception& e) {
      throw write_failed(e);
    }
    saved_t_ = cp.state.t_s;
    saved_step_ = cp.state.step;
  }

  void restart_point() {
    if (c_.solver) c_.solver->forget_warm_state();
    forces_->forget_history();
  }

  // Why the step failed: a state past the models' validity ahead (a disk bump rising
  // into the slider) rather than "diverged" when that is what made it fail.
  void step_failed() {
    InvalidState bad = invalid_after_failed_step(c_, o_, stepper_->record(), stepper_->state().t_s,
                                                 out_.started_from_steady);
    if (!bad.message.empty()) {
      std::string why = stepper_->failure();  // without the solver's residual history
      if (const auto at = why.find(" (history:"); at != std::string::npos) why = why.substr(0, at) + ")";
      fail(bad.message + " (" + why + ")", "physically_invalid");
      out_.invalid = std::move(bad);
      return;
    }
    fail(stepper_->failure(), "diverged");
  }

  // The checks of a recorded state; false stops the run (out_.failure says why).
  bool acceptable(const StepperState& s, const ForceRecord& r) {
    if (!std::isfinite(r.fh_min_m)) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "the minimum spacing is not finite at t = %.6g s", s.t_s);
      fail(buf, "diverged");
      return false;
    }
    if (!valid(s, r)) return false;
    if (r.fh_min_m > o_.max_spacing_m) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "diverged: the minimum spacing %.4g m exceeds [dynamics] max_spacing_m = %.4g m at t = %.6g s "
                    "(the slider flies away)",
                    r.fh_min_m, o_.max_spacing_m, s.t_s);
      fail(buf, "diverged");
      return false;
    }
    return true;
  }

  // The time loop to step n_steps, or until interrupted or a failure.
  void advance_to(long n_steps) {
    bool checkpoint_due = false;
    auto last_checkpoint = Clock::now();
    const long snapshot_every =
        o_.snapshot_every_s > 0 ? std::max(1L, std::lround(o_.snapshot_every_s / o_.dt_s)) : 0;
    while (stepper_->state().step < n_steps) {
      if (setup_.interrupt && setup_.interrupt->load()) {
        out_.interrupted = true;
        break;
      }
      if (!stepper_->advance()) {
        step_failed();
        break;
      }
      const StepperState& s = stepper_->state();
      const ForceRecord& r = stepper_->record();
      if (s.step % o_.output_every == 0)
        append(history_row(s, r, c_, stepper_->last_iterations(), stepper_->last_substep_s()));
      if (snapshot_every && s.step % snapshot_every == 0)
        write_snapshot(setup_.output_dir / "snapshots", s.step, s.t_s, forces_->film(), c_);
      if (setup_.on_step) setup_.on_step(s, r);
      if (!acceptable(s, r)) break;
      if (o_.checkpoint_every_s > 0 && seconds_since(last_checkpoint) >= o_.checkpoint_every_s) checkpoint_due = true;
      if (s.step % kRestartStride == 0) {
        if (checkpoint_due) {
          save();
          last_checkpoint = Clock::now();
          checkpoint_due = false;
        }
        restart_point();
      }
    }
  }

  // The last state is a checkpoint when the run is complete or interrupted (Ctrl-C,
  // SIGTERM): a resume from it continues within the solve tolerance of the
  // uninterrupted run (bit for bit from a restart point). A failed run keeps its last
  // restart-point checkpoint, and its history beyond it is written again on resume.
  void finish(long n_steps) {
    const long last = stepper_->state().step;
    if (last % kRestartStride == 0 || out_.failure.empty()) save();
    if (o_.snapshot_every_s > 0)
      write_snapshot_xdmf(setup_.output_dir / "snapshots", setup_.output_dir / "snapshots.xmf", c_);
    out_.final = stepper_->state();
    out_.completed = out_.failure.empty() && !out_.interrupted && out_.final.step >= n_steps;
    out_.rows = history_->rows();
    out_.warnings = ranges_.lines();
    for (const RangeNote& n : resolution_) {
      char at[80];
      std::snprintf(at, sizeof at, " (at the largest contact force, t = %.6g s)", resolution_t_);
      out_.warnings.push_back(n.line() + at);
    }
  }

  SliderCase& c_;
  const DynamicRunSetup& setup_;
  const DynamicsOptions& o_;
  const double L_;
  const std::filesystem::path history_file_, checkpoint_file_;
  DynamicRunResult out_;
  // The last checkpoint on disk, for the message of a write that fails (a full disk).
  double saved_t_ = -1;
  long saved_step_ = -1;
  std::unique_ptr<SliderForces> forces_;
  std::unique_ptr<HistoryWriter> history_;
  std::optional<TimeStepper> stepper_;
  RangeLog ranges_;
  double most_contact_N_ = 0;
  std::vector<RangeNote> resolution_;
  double resolution_t_ = 0;
};

}  // namespace

DynamicRunResult run_dynamics(SliderCase& c, const DynamicRunSetup& setup) { return DynamicRunner(c, setup).run(); }

}  // namespace hdisim
