// Steady flying attitude: the (fh, pitch, roll) at which the air bearing, the air
// shear and the surface physics (contact, adhesion, friction) balance the
// suspension's static load and torques about the load point. Newton's method on the
// three balance equations with the Reynolds solver's exact load sensitivities, the
// surface physics' sensitivities (analytic for local laws, central differences for
// non-local contact and friction), a Broyden correction for the shear moments, and a
// backtracking line search (docs/physics/loads.md, docs/reynolds.md).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "hdisim/core/attitude.hpp"
#include "hdisim/loads/surface_forces.hpp"
#include "hdisim/loads/wrench.hpp"
#include "hdisim/param_table.hpp"
#include "hdisim/params.hpp"
#include "hdisim/reynolds/bearing.hpp"
#include "hdisim/suspension_model.hpp"

namespace hdisim {

struct SteadyOptions {
  double tolerance = 1e-5;   // force balance relative to the preload; moments relative to preload x L
  int max_iterations = 40;
  bool verbose = false;      // one line per iteration on stderr
  // Include the pitch and roll moments of the in-plane forces (air shear, friction),
  // which act on the ABS, a slider thickness below the load point (CML Air does).
  bool in_plane_moments = true;
  int stuck_iterations = 30;  // no progress for this many iterations: no equilibrium

  // [steady]: one declaration per key (ParamTable; defaults are the initializers above).
  static const ParamTable<SteadyOptions>& table();
  static ParamList params();  // the [steady] section
  static SteadyOptions from(const Params& p);
};

// What is balanced: the air bearing (with shear), optional surface physics, against
// the suspension. References; they outlive the solve.
struct SteadyProblem {
  BearingSolver& bearing;
  const SuspensionModel& suspension;
  SurfaceForces* surface = nullptr;  // null or empty: air bearing only
  double load_point_height_m = 0;    // height of the load point above the ABS (slider thickness)
};

struct SteadyIteration {
  Attitude attitude;
  double force_error = 0, pitch_error = 0, roll_error = 0;  // scaled residuals
  int reynolds_iterations = 0;
  double step_fraction = 1;  // of the Newton step taken to reach the next iterate
};

// The loads at one attitude, as the balance sees them.
struct SteadyLoads {
  PlaneLoad air;        // pressure and shear: fz = load, fx, fy = shear
  SurfaceLoads surface; // contact, adhesion, friction
  Wrench total;         // everything about the load point (N, N m)
};

struct SteadyResult {
  Attitude attitude;
  BearingSolution bearing;      // fields and loads at the final attitude
  SteadyLoads loads;            // at the final attitude
  StaticLoad load;              // the suspension's static load there
  bool converged = false;
  std::string failure;          // why not, in one line (empty when converged)
  int iterations = 0;           // attitude (outer) iterations
  int reynolds_iterations = 0;  // Newton iterations of all Reynolds solves
  std::vector<SteadyIteration> history;
  double wall_s = 0;
  // Air-bearing stiffness about the load point: K = -d(F_z, M_pitch, M_roll)/d(fh, pitch, roll),
  // rows in N, N m, N m; columns per m, per rad, per rad.
  std::array<std::array<double, 3>, 3> stiffness{};
  // The same for the surface physics (contact and adhesion, friction's moments).
  std::array<std::array<double, 3>, 3> surface_stiffness{};
};

// Balance residuals: [F_z - preload, M_pitch + pitch torque, M_roll + roll torque] of
// a wrench about the load point.
std::array<double, 3> balance_residual(const Wrench& about_load_point, const StaticLoad& load);
// The air bearing's pressure alone (no shear, no surface physics), for tests.
std::array<double, 3> balance_residual(const BearingLoads& air, const StaticLoad& load, double length_m);

// The load point in the slider frame: the suspension's offsets from the slider centre,
// on the slider's back.
Point3 load_point(const StaticLoad& s, double length_m, double height_m);

SteadyResult solve_steady(const SteadyProblem& problem, const Attitude& initial, const SteadyOptions& options = {});

// The scaled imbalance [force / preload, moments / (preload L)] at one attitude, as
// solve_steady measures it (one Reynolds solve): for a failure's hint, which inputs
// change it most. `pressure_Pa` (optional): the Reynolds solve starts from it when it
// is not empty, and gets the solution (a sweep of nearby attitudes warm-starts each).
std::array<double, 3> scaled_imbalance(const SteadyProblem& problem, const Attitude& attitude,
                                       const SteadyOptions& options = {}, std::vector<double>* pressure_Pa = nullptr);
// Air bearing only, no in-plane moments (the balance of CML's pressure-only solve).
SteadyResult solve_steady(BearingSolver& solver, const SuspensionModel& suspension, const Attitude& initial,
                          const SteadyOptions& options = {});

}  // namespace hdisim
