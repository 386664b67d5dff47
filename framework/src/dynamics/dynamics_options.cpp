#include "hdisim/dynamics/dynamics_options.hpp"

#include <cstdio>
#include <stdexcept>

namespace hdisim {

const ParamTable<DynamicsOptions>& DynamicsOptions::table() {
  static const ParamTable<DynamicsOptions> table = [] {
    ParamTable<DynamicsOptions> t;
    t.real("t_end_s", &DynamicsOptions::t_end_s, "s", "Simulated time of `hdisim run`.").positive();
    t.real("dt_s", &DynamicsOptions::dt_s, "s",
           "Nominal time step, and the sampling interval of history.csv (a struggling step is cut into "
           "halves and grown back, but rows stay on this grid).")
        .positive();
    t.string("integrator", &DynamicsOptions::integrator,
             "Time integration of the equations of motion: generalized_alpha (Chung & Hulbert 1993: second "
             "order, unconditionally stable, damps only the frequencies the step does not resolve, by "
             "spectral_radius) or newmark (newmark_beta, newmark_gamma: CML's dynamic simulator's method; "
             "gamma > 1/2 damps but is first order).")
        .choices({"generalized_alpha", "newmark"});
    t.real("spectral_radius", &DynamicsOptions::spectral_radius, "1",
           "Generalized-alpha's spectral radius at infinite frequency rho_inf: 1 is average acceleration (no "
           "numerical damping), smaller values damp the unresolved frequencies (omega dt >> 1) more, while the "
           "resolved ones keep an error of O((omega dt)^3) per cycle.")
        .range(0.0, 1.0);
    t.real("newmark_beta", &DynamicsOptions::newmark_beta, "1",
           "Newmark beta, with integrator = \"newmark\" (0.25 with gamma 0.5: average acceleration, "
           "unconditionally stable and second order).")
        .range(0.0, 0.5);
    t.real("newmark_gamma", &DynamicsOptions::newmark_gamma, "1",
           "Newmark gamma, with integrator = \"newmark\" (0.5: no numerical damping; > 0.5 damps high "
           "frequencies, first order).")
        .range(0.5, 1.0);
    t.string("film_scheme", &DynamicsOptions::film_scheme,
             "Time discretisation of the squeeze term d(ph)/dt of the Reynolds equation: bdf2 (second order, "
             "variable step; the first step from a film at rest is backward Euler) or backward_euler (first "
             "order: it damps the air-bearing modes by about omega dt / 2 per radian).")
        .choices({"bdf2", "backward_euler"});
    t.real("step_error_tolerance_m", &DynamicsOptions::step_error_tolerance_m, "m",
           "Adaptive sub-steps: > 0 redoes a nominal step in halves when the local error estimate of its "
           "displacement, as a spacing change at the slider's corners (or an in-plane displacement), exceeds "
           "this, and doubles back when it is below a tenth of it; 0 keeps dt_s unless the coupling struggles. "
           "Impacts of an intermittent contact are then resolved rather than stepped over.")
        .non_negative();
    t.real("force_tolerance", &DynamicsOptions::force_tolerance, "1",
           "The iteration between the equations of motion and the forces within a step stops when every "
           "generalized force changes by less than this times the preload (moments: preload x slider length).")
        .positive()
        .max(1e-1);
    t.real("film_tolerance", &DynamicsOptions::film_tolerance, "1",
           "Newton tolerance of the time-dependent Reynolds solves within a step (the scaled residual "
           "of [solver] tolerance, which the steady solves keep at 1e-8). At 3e-6 the film's load error is "
           "at most about 3e-6 of p_a times the slider area, 5 % of force_tolerance x preload for the "
           "femto sliders, measured 7e-9 N: the force iteration cannot see it (docs/physics/dynamics.md).")
        .positive()
        .max(1e-3);
    t.integer("max_coupling_iterations", &DynamicsOptions::max_coupling_iterations,
              "Coupling iterations per step; more cut the step.").min(2);
    t.integer("max_step_cuts", &DynamicsOptions::max_step_cuts,
              "Halvings of a struggling step before the run stops as diverging.").min(0).max(20);
    t.integer("grow_after_steps", &DynamicsOptions::grow_after_steps,
              "Easy sub-steps after which a cut step is doubled back.").min(1);
    t.string("start", &DynamicsOptions::start,
             "Initial state: steady (the steady flying attitude of the config) or attitude (the [attitude] "
             "values); the offsets below are added, in-plane displacements and yaw start at zero, at rest.")
        .choices({"steady", "attitude"});
    t.real("start_fh_offset_m", &DynamicsOptions::start_fh_offset_m,
           "m", "Added to the initial flying height (the seed's Fig. 3: 2e-9).");
    t.real("start_pitch_offset_rad", &DynamicsOptions::start_pitch_offset_rad, "rad", "Added to the initial pitch.");
    t.real("start_roll_offset_rad", &DynamicsOptions::start_roll_offset_rad, "rad", "Added to the initial roll.");
    t.string("start_in_plane", &DynamicsOptions::start_in_plane,
             "Initial in-plane state: rest (zero down-track, off-track displacement and yaw, as the seed's "
             "Fig. 3 starts) or static (the suspension's static deflection under the initial in-plane air "
             "shear and friction, so that a steady start stays at rest).")
        .choices({"rest", "static"});
    t.boolean("air_bearing", &DynamicsOptions::air_bearing,
              "Solve the air bearing; false leaves the suspension and surface physics (checks).");
    t.real("arm_length_m", &DynamicsOptions::arm_length_m,
           "m", "Suspension (arm) length r of the rotating-arm terms m w^2 r, m a r.")
        .non_negative();
    t.real("arm_angular_velocity_rad_s", &DynamicsOptions::arm_angular_velocity_rad_s,
           "rad/s", "Arm angular velocity w (0: track following).");
    t.real("arm_angular_acceleration_rad_s2", &DynamicsOptions::arm_angular_acceleration_rad_s2,
           "rad/s^2", "Arm angular acceleration a (0: track following).");
    t.real("max_spacing_m", &DynamicsOptions::max_spacing_m,
           "m", "A minimum spacing above this stops the run as diverging (slider flies away).")
        .positive();
    t.integer("output_every", &DynamicsOptions::output_every,
              "Write a history row every this many nominal steps.").min(1);
    t.real("checkpoint_every_s", &DynamicsOptions::checkpoint_every_s,
           "s", "Wall-clock time between checkpoints (0: only at the end).")
        .non_negative();
    t.real("snapshot_every_s", &DynamicsOptions::snapshot_every_s, "s",
           "Simulated time between pressure and spacing snapshots stored in the checkpoint file (0: none).")
        .non_negative();
    t.boolean("progress", &DynamicsOptions::progress,
              "Show progress on stderr (a bar on a terminal, plain lines otherwise).");
    return t;
  }();
  return table;
}

ParamList DynamicsOptions::params() { return table().list(); }

DynamicsOptions DynamicsOptions::from(const Params& p) {
  const DynamicsOptions o = table().read(p);
  if (o.dt_s > o.t_end_s) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "[dynamics] dt_s: expected at most t_end_s (%.4g s), got %.4g s", o.t_end_s,
                  o.dt_s);
    throw std::invalid_argument(buf);
  }
  return o;
}

}  // namespace hdisim
