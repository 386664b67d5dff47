// Damped Newton iteration for one grid level (docs/reynolds.md, "Newton").
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "discretisation.hpp"
#include "linear_solver.hpp"

namespace hdisim::reynolds {

struct NewtonOptions {
  double tolerance = 1e-8;
  int max_iterations = 100;
  bool verbose = false;
  double max_forcing = 0.1;  // loosest relative tolerance of an iterative linear solve
  // The first step's linear tolerance relative to its residual r (Eisenstat-Walker:
  // 1). Below 1, the loosest tolerance between first_forcing r and r with which the
  // step may still land within `tolerance` (newton.cpp): a time step's warm start is
  // within one Newton step's quadratic remainder of the film tolerance, and at r the
  // linear error would add as much again when r is not small.
  double first_forcing = 1.0;
  // Keep the linear solver's preconditioner from one Newton step (and one run) to the
  // next while it converges well; false rebuilds it at every step.
  bool reuse_preconditioner = true;
};

// Per-level buffers, sized once so that iterations allocate nothing.
struct NewtonWork {
  explicit NewtonWork(const Level& lv);
  Stencil5 J, J_trial;
  BigVector<double> R, R_trial, dP, rhs, scale;  // per unknown
  BigVector<double> P_trial;                     // per node
  BigVector<double> weights;                     // per unknown: the multigrid's interpolation weights
  std::vector<double> history;
  int linear_iterations = 0;  // summed over the last run
  int fallbacks = 0;          // iterative solves that failed and were redone directly
  int setups = 0;             // preconditioners built in the last run
  // Wall time of the last run (s).
  double evaluate_s = 0, setup_s = 0, solve_s = 0;
  // Carried from one run to the next.
  bool jacobian_current = false;      // J and scale are at the final P of the last run
  bool preconditioner_ready = false;  // the linear solver holds a preconditioner for this level
  bool preconditioner_stale = false;  // rebuild it at the next step
  double fresh_rate = 0;              // Krylov digits per iteration right after a rebuild
};

struct NewtonResult {
  bool converged = false;
  bool finite = true;      // false: a residual or Jacobian entry was NaN or infinite
  int iterations = 0;      // Newton steps taken
  double residual = 0;     // final scaled residual
  std::string where;       // first non-finite entry, when !finite
};

// Solves R(P) = 0 from P (node values; boundary 1), in place. On return the work's
// J holds the Jacobian at the final P if `jacobian_current`, else at an earlier
// iterate (the last step skipped it).
// `direct` is created on first use when the iterative solver fails.
NewtonResult newton(Level& lv, const SlipModel& slip, LinearSolver& linear,
                    std::unique_ptr<LinearSolver>& direct, BigVector<double>& P, NewtonWork& w,
                    const NewtonOptions& o, const char* label);

// Adds the seconds since `t0` to `acc` and restarts `t0`.
inline void lap(std::chrono::steady_clock::time_point& t0, double& acc) {
  const auto t = std::chrono::steady_clock::now();
  acc += std::chrono::duration<double>(t - t0).count();
  t0 = t;
}

// max_k |R_k| / sum_j |J_kj|: a Jacobi estimate of the pressure correction (units of p_a).
double scaled_residual(const Stencil5& J, const BigVector<double>& R, BigVector<double>& scale);

}  // namespace hdisim::reynolds
