#include "hdisim/core/dynamics_options.hpp"

#include <cstdio>
#include <stdexcept>

namespace hdisim {

ParamList DynamicsOptions::params() {
  ParamList p;
  p.real("t_end_s", 1e-3, "s", "Simulated time of `hdisim run`.").positive();
  p.real("dt_s", 1e-7, "s",
         "Nominal time step, and the sampling interval of history.csv (a struggling step is cut into "
         "halves and grown back, but rows stay on this grid).")
      .positive();
  p.string("integrator", "generalized_alpha",
           "Time integration of the equations of motion: generalized_alpha (Chung & Hulbert 1993: second "
           "order, unconditionally stable, damps only the frequencies the step does not resolve, by "
           "spectral_radius) or newmark (newmark_beta, newmark_gamma: CML's dynamic simulator's method; "
           "gamma > 1/2 damps but is first order).")
      .choices({"generalized_alpha", "newmark"});
  p.real("spectral_radius", 0.9, "1",
         "Generalized-alpha's spectral radius at infinite frequency rho_inf: 1 is average acceleration (no "
         "numerical damping), smaller values damp the unresolved frequencies (omega dt >> 1) more, while the "
         "resolved ones keep an error of O((omega dt)^3) per cycle.")
      .range(0.0, 1.0);
  p.real("newmark_beta", 0.25, "1", "Newmark beta, with integrator = \"newmark\" (0.25 with gamma 0.5: average "
                                    "acceleration, unconditionally stable and second order).")
      .range(0.0, 0.5);
  p.real("newmark_gamma", 0.5, "1", "Newmark gamma, with integrator = \"newmark\" (0.5: no numerical damping; "
                                     "> 0.5 damps high frequencies, first order).")
      .range(0.5, 1.0);
  p.string("film_scheme", "bdf2",
           "Time discretisation of the squeeze term d(ph)/dt of the Reynolds equation: bdf2 (second order, "
           "variable step; the first step from a film at rest is backward Euler) or backward_euler (first "
           "order: it damps the air-bearing modes by about omega dt / 2 per radian).")
      .choices({"bdf2", "backward_euler"});
  p.real("step_error_tolerance_m", 0.0, "m",
         "Adaptive sub-steps: > 0 redoes a nominal step in halves when the local error estimate of its "
         "displacement, as a spacing change at the slider's corners (or an in-plane displacement), exceeds "
         "this, and doubles back when it is below a tenth of it; 0 keeps dt_s unless the coupling struggles. "
         "Impacts of an intermittent contact are then resolved rather than stepped over.")
      .non_negative();
  p.real("force_tolerance", 1e-4, "1",
         "The iteration between the equations of motion and the forces within a step stops when every "
         "generalized force changes by less than this times the preload (moments: preload x slider length).")
      .positive()
      .max(1e-1);
  p.real("film_tolerance", 3e-6, "1",
         "Newton tolerance of the time-dependent Reynolds solves within a step (the scaled residual "
         "of [solver] tolerance, which the steady solves keep at 1e-8). At 3e-6 the film's load error is "
         "at most about 3e-6 of p_a times the slider area, 5 % of force_tolerance x preload for the "
         "femto sliders, measured 7e-9 N: the force iteration cannot see it (docs/physics/dynamics.md).")
      .positive()
      .max(1e-3);
  p.integer("max_coupling_iterations", 8, "Coupling iterations per step; more cut the step.").min(2);
  p.integer("max_step_cuts", 6, "Halvings of a struggling step before the run stops as diverging.").min(0).max(20);
  p.integer("grow_after_steps", 8, "Easy sub-steps after which a cut step is doubled back.").min(1);
  p.string("start", "steady",
           "Initial state: steady (the steady flying attitude of the config) or attitude (the [attitude] "
           "values); the offsets below are added, in-plane displacements and yaw start at zero, at rest.")
      .choices({"steady", "attitude"});
  p.real("start_fh_offset_m", 0.0, "m", "Added to the initial flying height (the seed's Fig. 3: 2e-9).");
  p.real("start_pitch_offset_rad", 0.0, "rad", "Added to the initial pitch.");
  p.real("start_roll_offset_rad", 0.0, "rad", "Added to the initial roll.");
  p.string("start_in_plane", "rest",
           "Initial in-plane state: rest (zero down-track, off-track displacement and yaw, as the seed's "
           "Fig. 3 starts) or static (the suspension's static deflection under the initial in-plane air "
           "shear and friction, so that a steady start stays at rest).")
      .choices({"rest", "static"});
  p.boolean("air_bearing", true, "Solve the air bearing; false leaves the suspension and surface physics (checks).");
  p.real("arm_length_m", 0.0, "m", "Suspension (arm) length r of the rotating-arm terms m w^2 r, m a r.")
      .non_negative();
  p.real("arm_angular_velocity_rad_s", 0.0, "rad/s", "Arm angular velocity w (0: track following).");
  p.real("arm_angular_acceleration_rad_s2", 0.0, "rad/s^2", "Arm angular acceleration a (0: track following).");
  p.real("max_spacing_m", 1e-6, "m", "A minimum spacing above this stops the run as diverging (slider flies away).")
      .positive();
  p.integer("output_every", 1, "Write a history row every this many nominal steps.").min(1);
  p.real("checkpoint_every_s", 30.0, "s", "Wall-clock time between checkpoints (0: only at the end).")
      .non_negative();
  p.real("snapshot_every_s", 0.0, "s",
         "Simulated time between pressure and spacing snapshots stored in the checkpoint file (0: none).")
      .non_negative();
  p.boolean("progress", true, "Show progress on stderr (a bar on a terminal, plain lines otherwise).");
  return p;
}

DynamicsOptions DynamicsOptions::from(const Params& p) {
  DynamicsOptions o;
  o.t_end_s = p.real("t_end_s");
  o.dt_s = p.real("dt_s");
  o.integrator = p.string("integrator");
  o.spectral_radius = p.real("spectral_radius");
  o.beta = p.real("newmark_beta");
  o.gamma = p.real("newmark_gamma");
  o.film_scheme = p.string("film_scheme");
  o.step_error_tolerance_m = p.real("step_error_tolerance_m");
  o.force_tolerance = p.real("force_tolerance");
  o.film_tolerance = p.real("film_tolerance");
  o.max_coupling_iterations = int(p.integer("max_coupling_iterations"));
  o.max_step_cuts = int(p.integer("max_step_cuts"));
  o.grow_after_steps = int(p.integer("grow_after_steps"));
  o.start = p.string("start");
  o.start_fh_offset_m = p.real("start_fh_offset_m");
  o.start_pitch_offset_rad = p.real("start_pitch_offset_rad");
  o.start_roll_offset_rad = p.real("start_roll_offset_rad");
  o.start_in_plane = p.string("start_in_plane");
  o.air_bearing = p.boolean("air_bearing");
  o.arm_length_m = p.real("arm_length_m");
  o.arm_angular_velocity_rad_s = p.real("arm_angular_velocity_rad_s");
  o.arm_angular_acceleration_rad_s2 = p.real("arm_angular_acceleration_rad_s2");
  o.max_spacing_m = p.real("max_spacing_m");
  o.output_every = int(p.integer("output_every"));
  o.checkpoint_every_s = p.real("checkpoint_every_s");
  o.snapshot_every_s = p.real("snapshot_every_s");
  o.progress = p.boolean("progress");
  if (o.dt_s > o.t_end_s) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "[dynamics] dt_s: expected at most t_end_s (%.4g s), got %.4g s", o.t_end_s,
                  o.dt_s);
    throw std::invalid_argument(buf);
  }
  return o;
}

}  // namespace hdisim
