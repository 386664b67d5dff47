// The [dynamics] section: time integration, step control, the initial state, the
// rotating arm, output and checkpoints of `hdisim run` (docs/physics/dynamics.md).
#pragma once

#include <string>

#include "hdisim/param_table.hpp"
#include "hdisim/params.hpp"

namespace hdisim {

struct DynamicsOptions {
  double t_end_s = 1e-3;
  double dt_s = 1e-7;           // nominal step and the sampling interval of the history
  // "generalized_alpha" (Chung & Hulbert 1993: second order, high-frequency damping set
  // by spectral_radius; 1 is average acceleration) or "newmark" (beta, gamma: CML's).
  std::string integrator = "generalized_alpha";
  double spectral_radius = 0.9;     // rho_inf of generalized-alpha, in [0, 1]
  double newmark_beta = 0.25, newmark_gamma = 0.5;  // Newmark (average acceleration: unconditionally stable, 2nd order)
  std::string film_scheme = "bdf2";  // squeeze term: "bdf2" (second order) or "backward_euler"
  double step_error_tolerance_m = 0; // > 0: sub-steps chosen from the local error estimate (m of spacing)
  double force_tolerance = 1e-4;    // coupling iterations stop when every force changes by less than
                                    // this times the preload (moments: preload x L)
  double film_tolerance = 3e-6;     // Reynolds Newton tolerance of the film solves within a step
  int max_coupling_iterations = 8;  // more than this: the step is cut
  int max_step_cuts = 6;            // a step is halved at most this many times (dt_s / 2^6)
  int grow_after_steps = 8;         // a cut step is doubled back after this many easy sub-steps
  std::string start = "steady";     // "steady": from the steady flying attitude; "attitude": [attitude]
  double start_fh_offset_m = 0;     // added to the initial fh (the seed's Fig. 3 loads from +2 nm)
  double start_pitch_offset_rad = 0, start_roll_offset_rad = 0;
  std::string start_in_plane = "rest";  // "rest": zero in-plane displacement and yaw (the seed's);
                                        // "static": the suspension's static deflection under the in-plane loads
  bool air_bearing = true;          // false: suspension and surface physics alone (checks)
  double arm_length_m = 0;          // suspension length r of the rotating-arm terms
  double arm_angular_velocity_rad_s = 0;      // omega (track following: 0)
  double arm_angular_acceleration_rad_s2 = 0;  // a
  double max_spacing_m = 1e-6;      // a minimum spacing above this stops the run as diverging
  int output_every = 1;             // history row every this many nominal steps
  double checkpoint_every_s = 30;   // wall-clock seconds between checkpoints (0: only at the end)
  double snapshot_every_s = 0;      // simulated time between field snapshots in the checkpoint file (0: none)
  bool progress = true;             // progress display on stderr

  // The [dynamics] keys, one declaration each (key, member, unit, range, doc; the
  // default is the member's initializer above): params() documents them, from()
  // reads them, table().value() writes them back (summary.json).
  static const ParamTable<DynamicsOptions>& table();
  static ParamList params();
  static DynamicsOptions from(const Params& p);
};

}  // namespace hdisim
