#include "hdisim/dynamics/dynamic_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "hdisim/dynamics/checkpoint.hpp"
#include "hdisim/dynamics/history.hpp"
#include "hdisim/io/atomic_file.hpp"

namespace hdisim {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

DynamicRunResult run_dynamics(SliderCase& c, const DynamicRunSetup& setup) {
  const auto t0 = Clock::now();
  const DynamicsOptions& o = setup.dynamics;
  const double L = c.grid().x_m.back();
  DynamicRunResult out;
  const auto history_file = setup.output_dir / "history.csv";
  const auto checkpoint_file = setup.output_dir / "checkpoint.h5";

  // Temporaries of checkpoints that a killed run was writing (the checkpoint itself is
  // replaced atomically: it is the last complete one).
  io::remove_stale_temporaries(checkpoint_file);
  // The last checkpoint on disk, for the message of a write that fails (a full disk).
  double saved_t = -1;
  long saved_step = -1;
  auto write_failed = [&](const std::exception& e) {
    char kept[200];
    if (saved_step >= 0)
      std::snprintf(kept, sizeof kept, "; the last checkpoint (step %ld, t = %.6g s) is kept: make room and continue "
                    "with --resume", saved_step, saved_t);
    else
      std::snprintf(kept, sizeof kept, "; no checkpoint was written: make room and run again");
    return std::runtime_error(e.what() + std::string(kept));
  };

  StepperState state;
  std::unique_ptr<SliderForces> forces;
  std::unique_ptr<HistoryWriter> history;
  Checkpoint restored;
  if (setup.resume) {
    restored = read_checkpoint(checkpoint_file, c, o.dt_s);
    out.reference = restored.reference;
    state = restored.state;
    out.initial_attitude = restored.initial_attitude;
    out.started_from_steady = restored.started_from_steady;
    out.steady_attitude = restored.steady_attitude;
    out.resumed_at_s = state.t_s;
    saved_t = state.t_s;
    saved_step = state.step;
    forces = std::make_unique<SliderForces>(c, o, out.reference);
    // The checkpoint's film as it is: solving for a film at rest first, from ambient
    // pressure, does not converge with the slider in contact (and would be replaced).
    forces->restore_film(restored.film);
    if (c.contact) c.contact.object->restore(restored.contact_state);
    history = std::make_unique<HistoryWriter>(history_file, restored.rows);
  } else {
    Attitude a0 = c.attitude;
    std::vector<double> steady_p;
    if (o.start == "steady") {
      const SteadyResult s = solve_steady(steady_problem(c), c.attitude, setup.steady);
      if (!s.converged) throw std::runtime_error("the steady flying attitude to start from: " + s.failure);
      a0 = s.attitude;
      out.started_from_steady = true;
      out.steady_attitude = s.attitude;
      steady_p = s.bearing.pressure_Pa;
    }
    out.reference = {z_of(a0, c.body, L), a0.pitch_rad, a0.roll_rad, 0.0, 0.0, 0.0};
    Attitude start = a0;
    start.fh_m += o.start_fh_offset_m;
    start.pitch_rad += o.start_pitch_offset_rad;
    start.roll_rad += o.start_roll_offset_rad;
    out.initial_attitude = start;
    state.q = {z_of(start, c.body, L), start.pitch_rad, start.roll_rad, 0.0, 0.0, 0.0};
    forces = std::make_unique<SliderForces>(c, o, out.reference);
    forces->settle(0.0, state.q, steady_p);  // from the steady film: a cold start may not find one in contact
    history = std::make_unique<HistoryWriter>(history_file);
  }

  if (!setup.resume && o.start_in_plane == "static") {
    const auto ip = forces->static_in_plane(0.0, state.q);
    state.q[3] = ip[0], state.q[4] = ip[1], state.q[5] = ip[2];
  }
  TimeStepper stepper(*forces, o, state);
  // Every recorded state is checked against the models' ranges: a warning is kept at
  // its worst, a state past a model's validity (or in the disk without contact) stops
  // the run as a divergence does, its history so far kept.
  RangeLog ranges;
  // The grid against the contact patch where the contact carries most: every
  // contact starts one node wide.
  double most_contact_N = 0;
  std::vector<RangeNote> resolution;
  double resolution_t = 0;
  auto valid = [&](const StepperState& s, const ForceRecord& r) {
    const std::vector<RangeNote> notes = range_notes(c, o.air_bearing ? &forces->film() : nullptr, r.surface, false);
    ranges.add(notes, s.t_s);
    if (r.surface.contact.fz_N > most_contact_N) {
      most_contact_N = r.surface.contact.fz_N;
      resolution = resolution_notes(c);
      resolution_t = s.t_s;
    }
    InvalidState bad = invalid_state(c, o, r, s.t_s, notes, out.started_from_steady);
    if (bad.message.empty()) return true;
    out.failure = std::move(bad.message);
    out.failure_cause = "physically_invalid";
    out.invalid = std::move(bad);
    return false;
  };
  // A resumed run has its acceleration and iteration matrix from the checkpoint;
  // re-evaluating the forces at the restored state would not repeat the original run.
  bool start_valid = true;
  auto append = [&](const std::vector<double>& row) {
    try {
      history->append(row);
    } catch (const std::exception& e) {
      throw write_failed(e);
    }
  };
  if (!setup.resume) {
    stepper.initialise();
    append(history_row(stepper.state(), stepper.record(), c, 0, 0.0));
    start_valid = valid(stepper.state(), stepper.record());
  }

  auto save = [&] {
    Checkpoint cp;
    cp.state = stepper.state();
    cp.reference = out.reference;
    cp.initial_attitude = out.initial_attitude;
    cp.started_from_steady = out.started_from_steady;
    cp.steady_attitude = out.steady_attitude;
    cp.rows = history->rows();
    cp.film = forces->film_state();
    if (c.contact) cp.contact_state = c.contact.object->state();
    try {
      write_checkpoint(checkpoint_file, cp, c, o.dt_s);
    } catch (const std::exception& e) {
      throw write_failed(e);
    }
    saved_t = cp.state.t_s;
    saved_step = cp.state.step;
  };

  const long n_steps = std::lround(o.t_end_s / o.dt_s);
  // Restart points: every kRestartStride steps the air-bearing solver drops its warm
  // state (kept preconditioners, sensitivity guesses), and checkpoints are written
  // only there (the first one due after checkpoint_every_s of wall time), so that a
  // run resumed from any checkpoint repeats the uninterrupted run bit for bit. The
  // cost is one preconditioner rebuild per stride.
  constexpr long kRestartStride = 100;
  auto restart_point = [&] {
    if (c.solver) c.solver->forget_warm_state();
    forces->forget_history();
  };
  if (!setup.resume) save();  // a checkpoint from the start: an early interrupt resumes too
  restart_point();
  bool checkpoint_due = false;
  auto last_checkpoint = Clock::now();
  const long snapshot_every =
      o.snapshot_every_s > 0 ? std::max(1L, std::lround(o.snapshot_every_s / o.dt_s)) : 0;
  while (start_valid && stepper.state().step < n_steps) {
    if (setup.interrupt && setup.interrupt->load()) {
      out.interrupted = true;
      break;
    }
    if (!stepper.advance()) {
      // A state past the models' validity ahead (a disk bump rising into the slider)
      // is what made the step fail: say so rather than "diverged".
      InvalidState bad = invalid_after_failed_step(c, o, stepper.record(), stepper.state().t_s,
                                                   out.started_from_steady);
      if (!bad.message.empty()) {
        std::string why = stepper.failure();  // without the solver's residual history
        if (const auto at = why.find(" (history:"); at != std::string::npos) why = why.substr(0, at) + ")";
        out.failure = bad.message + " (" + why + ")";
        out.failure_cause = "physically_invalid";
        out.invalid = std::move(bad);
        break;
      }
      out.failure = stepper.failure();
      out.failure_cause = "diverged";
      break;
    }
    const StepperState& s = stepper.state();
    const ForceRecord& r = stepper.record();
    if (s.step % o.output_every == 0) append(history_row(s, r, c, stepper.last_iterations(), stepper.last_substep_s()));
    if (snapshot_every && s.step % snapshot_every == 0)
      write_snapshot(setup.output_dir / "snapshots", s.step, s.t_s, forces->film(), c);
    if (setup.on_step) setup.on_step(s, r);
    if (!std::isfinite(r.fh_min_m)) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "the minimum spacing is not finite at t = %.6g s", s.t_s);
      out.failure = buf;
      out.failure_cause = "diverged";
      break;
    }
    if (!valid(s, r)) break;
    if (r.fh_min_m > o.max_spacing_m) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "diverged: the minimum spacing %.4g m exceeds [dynamics] max_spacing_m = %.4g m at t = %.6g s "
                    "(the slider flies away)",
                    r.fh_min_m, o.max_spacing_m, s.t_s);
      out.failure = buf;
      out.failure_cause = "diverged";
      break;
    }
    if (o.checkpoint_every_s > 0 && seconds_since(last_checkpoint) >= o.checkpoint_every_s) checkpoint_due = true;
    if (s.step % kRestartStride == 0) {
      if (checkpoint_due) {
        save();
        last_checkpoint = Clock::now();
        checkpoint_due = false;
      }
      restart_point();
    }
  }
  // The last state is a checkpoint when the run is complete or interrupted (Ctrl-C,
  // SIGTERM): a resume from it continues within the solve tolerance of the
  // uninterrupted run (bit for bit from a restart point). A failed run keeps its last
  // restart-point checkpoint, and its history beyond it is written again on resume.
  const long last = stepper.state().step;
  if (last % kRestartStride == 0 || out.failure.empty()) save();
  out.final = stepper.state();
  out.completed = out.failure.empty() && !out.interrupted && out.final.step >= n_steps;
  out.rows = history->rows();
  out.warnings = ranges.lines();
  for (const RangeNote& n : resolution) {
    char at[80];
    std::snprintf(at, sizeof at, " (at the largest contact force, t = %.6g s)", resolution_t);
    out.warnings.push_back(n.line() + at);
  }
  out.wall_s = seconds_since(t0);
  return out;
}

}  // namespace hdisim
