#include "newton.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hdisim::reynolds {

NewtonWork::NewtonWork(const Level& lv) {
  const std::size_t nu = lv.unknowns();
  J.resize(lv.nx() - 2, lv.ny() - 2);
  J_trial.resize(lv.nx() - 2, lv.ny() - 2);
  for (auto* v : {&R, &R_trial, &dP, &rhs, &scale, &weights}) v->assign(nu, 0.0);
  P_trial.assign(lv.nodes(), 1.0);
  history.reserve(1024);
}

double scaled_residual(const Stencil5& J, const BigVector<double>& R, BigVector<double>& scale) {
  double r = 0;
  for (std::size_t k = 0; k < R.size(); ++k) {
    const double s = std::fabs(J.C[k]) + std::fabs(J.W[k]) + std::fabs(J.E[k]) + std::fabs(J.S[k]) +
                     std::fabs(J.N[k]);
    scale[k] = 1.0 / s;
    const double v = std::fabs(R[k]) * scale[k];
    // NaN compares false: propagate it explicitly.
    if (!(v <= r)) r = std::isnan(v) ? v : std::max(r, v);
    if (std::isnan(r)) return r;
  }
  return r;
}

namespace {

double merit(const BigVector<double>& R, const BigVector<double>& scale) {
  double s = 0;
  for (std::size_t k = 0; k < R.size(); ++k) {
    const double v = R[k] * scale[k];
    s += v * v;
  }
  return s;
}

// Where the first non-finite residual or Jacobian entry sits, for the error message.
std::string first_non_finite(const Level& lv, const BigVector<double>& R, const Stencil5* J) {
  for (std::size_t k = 0; k < R.size(); ++k) {
    bool bad = !std::isfinite(R[k]);
    if (J)
      bad = bad || !std::isfinite(J->C[k]) || !std::isfinite(J->W[k]) || !std::isfinite(J->E[k]) ||
            !std::isfinite(J->S[k]) || !std::isfinite(J->N[k]) || J->C[k] == 0.0;
    if (bad) {
      const std::size_t n = lv.unknown_node()[k];
      char buf[160];
      std::snprintf(buf, sizeof buf, "node (%zu, %zu) at x = %.6g m, y = %.6g m, spacing %.4g m", n % lv.nx(),
                    n / lv.nx(), lv.x_m()[n % lv.nx()], lv.y_m()[n / lv.nx()], lv.node_h_m()[n]);
      return buf;
    }
  }
  return "unknown node";
}

// max_k |R_k| scale_k with scales kept from an earlier Jacobian.
double frozen_scaled_residual(const BigVector<double>& R, const BigVector<double>& scale) {
  double r = 0;
  for (std::size_t k = 0; k < R.size(); ++k) {
    const double v = std::fabs(R[k]) * scale[k];
    if (!(v <= r)) r = std::isnan(v) ? v : std::max(r, v);
    if (std::isnan(r)) return r;
  }
  return r;
}

// One call of newton(): the iterate and the level's work, step by step.
class NewtonRun {
 public:
  NewtonRun(Level& lv, const SlipModel& slip, LinearSolver& linear, std::unique_ptr<LinearSolver>& direct,
            BigVector<double>& P, NewtonWork& w, const NewtonOptions& o)
      : lv_(lv), slip_(slip), linear_(linear), direct_(direct), P_(P), w_(w), o_(o), unode_(lv.unknown_node()),
        nu_(lv.unknowns()), lagged_(o.reuse_preconditioner && linear.keeps_preconditioner()) {
    w.history.clear();
    w.linear_iterations = 0;
    w.fallbacks = 0;
    w.setups = 0;
    w.evaluate_s = w.setup_s = w.solve_s = 0;
    w.jacobian_current = false;
    clock_ = std::chrono::steady_clock::now();
  }

  NewtonResult run(const char* label) {
    NewtonResult res;
    for (int it = 0;; ++it) {
      const double r = measure(it);
      res.iterations = it;
      res.residual = r;
      w_.history.push_back(r);
      if (!std::isfinite(r)) {
        res.finite = false;
        res.where = first_non_finite(lv_, w_.R, have_jacobian_ ? &w_.J : nullptr);
        return res;
      }
      if (r <= o_.tolerance) {
        res.converged = true;
        w_.jacobian_current = have_jacobian_;
        return res;
      }
      if (it >= o_.max_iterations) {
        w_.jacobian_current = have_jacobian_;
        return res;
      }
      have_jacobian_ = have_residual_ = false;

      bool at_floor = false, fresh = false;
      const double eta = forcing(r, it, at_floor);
      const int li = solve_linear(eta, fresh);
      if (li < 0) {
        res.finite = false;
        res.where = "the linear solve failed (singular Jacobian)";
        return res;
      }
      w_.linear_iterations += li;

      const Search search = line_search(r, at_floor);
      if (o_.verbose)
        std::fprintf(stderr, "reynolds %s: iteration %d residual %.3e step %.3g%s linear %d%s\n", label, it, r,
                     search.alpha, search.accepted ? "" : " (no descent)", li, fresh ? " (new preconditioner)" : "");
      if (!search.accepted) {
        if (!search.any_finite) {
          // Even a step of 1e-4 of Newton's gives NaN or infinity: a model breaks down
          // next to this iterate (typically the slip model); say where.
          res.finite = false;
          res.iterations = it + 1;
          res.where = "every line-search step gave a non-finite residual, e.g. at " +
                      first_non_finite(lv_, w_.R_trial, nullptr);
          return res;
        }
        // Keep the smallest finite step: a long stall is reported as non-convergence.
        if (!std::isfinite(search.phi) || ++failed_searches_ > 3) {
          res.iterations = it + 1;
          return res;
        }
        // The smallest step was taken below: its residual is R_trial.
        have_residual_ = true;
      } else {
        failed_searches_ = 0;
      }
      // Steps cut to under a tenth twice in a row: the Krylov direction, accurate to
      // the forcing term in its own norm, points off where the max-norm residual sits
      // (seen on a 65^2 sequencing level: steps 0.23, 0.095, 0.011, ... for 100
      // iterations, where LU's steps are whole). The rest of this solve takes LU steps.
      small_steps_ = search.alpha < 0.1 ? small_steps_ + 1 : 0;
      if (small_steps_ >= 2 && linear_.keeps_preconditioner()) exact_ = true;
      std::swap(P_, w_.P_trial);
      std::swap(w_.R, w_.R_trial);
      if (have_jacobian_) std::swap(w_.J, w_.J_trial);
    }
  }

 private:
  // The scaled residual at P: R (and J) evaluated unless the accepted line-search
  // trial left them, J added when a step expected to converge did not.
  double measure(int it) {
    lap(clock_, other_);
    if (!have_jacobian_ && !have_residual_) {
      lv_.evaluate(P_, w_.R, &w_.J, slip_);
      have_jacobian_ = true;
    }
    lap(clock_, w_.evaluate_s);
    double r = have_jacobian_ ? scaled_residual(w_.J, w_.R, w_.scale) : frozen_scaled_residual(w_.R, w_.scale);
    if (std::isfinite(r) && r > o_.tolerance && it < o_.max_iterations && !have_jacobian_) {
      // The step was expected to converge and did not: the next one needs J here.
      lap(clock_, other_);
      lv_.evaluate(P_, w_.R, &w_.J, slip_);
      lap(clock_, w_.evaluate_s);
      have_jacobian_ = true;
      r = scaled_residual(w_.J, w_.R, w_.scale);
    }
    return r;
  }

  // The right-hand side, row-scaled, and the linear tolerance of this step;
  // `at_floor`: the tolerance is the one the target needs.
  double forcing(double r, int it, bool& at_floor) {
    // The Krylov residual is measured row-scaled, like the nonlinear test (raw rows
    // differ by orders of magnitude between rails and recesses).
    double rhs2 = 0;
    for (std::size_t k = 0; k < nu_; ++k) {
      w_.rhs[k] = -w_.R[k] * w_.scale[k];
      rhs2 += w_.rhs[k] * w_.rhs[k];
    }
    // Inexact Newton: the linear tolerance follows the nonlinear convergence
    // (Eisenstat-Walker, choice 2; at the first step, eta = r, the forcing that keeps
    // Newton quadratic, so that a warm start close to the solution converges in one
    // step), but never tighter than the target needs: a linear residual of tolerance / 2
    // in the 2-norm bounds the next scaled residual (an infinity norm) by tolerance / 2
    // plus the quadratic Newton remainder. With first_forcing < 1 the first step's
    // linear solve goes as far as a step that lands within the tolerance needs: the
    // linear part of the next residual is ~eta r (measured on the time steps), so
    // tolerance / (2 r), kept between first_forcing r and r.
    const double first =
        o_.first_forcing < 1 ? std::clamp(0.5 * o_.tolerance / r, o_.first_forcing * r, r) : o_.first_forcing * r;
    double eta = it > 0 ? std::min(o_.max_forcing, 0.9 * (r / prev_) * (r / prev_)) : std::min(o_.max_forcing, first);
    const double floor = std::min(o_.max_forcing, 0.5 * o_.tolerance / std::sqrt(rhs2));
    at_floor = eta <= floor;
    eta = std::max(std::max(eta, floor), 1e-12);
    prev_ = r;
    return eta;
  }

  void rebuild(bool& fresh) {
    // The multigrid interpolates corrections in proportion to the pressure: near the
    // compressed film's high-pressure pads the Jacobian nearly annihilates dP ~ P
    // (the mass flux of a film at high bearing number is ~ P H), not a constant
    // (measured: FGMRES to 1e-8 on the CML femto's converged Jacobian at 257^2,
    // 36 -> 22 iterations).
    for (std::size_t k = 0; k < nu_; ++k) w_.weights[k] = P_[unode_[k]];
    linear_.set_interpolation_weights(w_.weights);
    linear_.setup(w_.J, w_.scale, true);
    fresh = true;
    ++w_.setups;
    lap(clock_, w_.setup_s);
  }

  // The linear solve into dP: under the preconditioner of an earlier Jacobian while it
  // still converges about as fast as when it was built (a nearby attitude, the next
  // time step, the next Newton step), rebuilt when it slows down or fails; the direct
  // LU when the iterative solver stalls, or when Newton stalls on its directions
  // (exact_). Returns the iterations, < 0 when even that failed. `fresh`: the
  // preconditioner was built for this step.
  int solve_linear(double eta, bool& fresh) {
    lap(clock_, other_);
    if (!exact_) {
      if (!lagged_ || !w_.preconditioner_ready || w_.preconditioner_stale) {
        rebuild(fresh);
        w_.preconditioner_stale = false;
        w_.preconditioner_ready = true;
      } else {
        linear_.set_operator(w_.J, w_.scale);
        lap(clock_, w_.setup_s);
      }
    }
    // A lagged preconditioner gets a budget of three times the iterations it needed
    // per digit when it was built; beyond it, rebuild and start again (going on from
    // where it stopped was measured slower: what it leaves is what is hard for the new
    // preconditioner too, 100 iterations instead of 12).
    const int budget = fresh || !(w_.fresh_rate > 0)
                           ? 0
                           : std::max(10, int(std::ceil(3 * -std::log10(eta) / w_.fresh_rate)));
    int li = exact_ ? -1 : linear_.solve(w_.rhs, w_.dP, eta, false, budget);
    lap(clock_, w_.solve_s);
    int spent = li < 0 ? budget : 0, last = li;
    if (li < 0 && lagged_ && !fresh && !exact_) {
      // New aggregates too: the old ones may come from a far-away iterate (the first
      // of a cold start).
      rebuild(fresh);
      last = li = linear_.solve(w_.rhs, w_.dP, eta);
      lap(clock_, w_.solve_s);
      if (li >= 0) li += spent;
    }
    if (li < 0) {
      // The iterative solver stalled on this Jacobian: fall back to the direct LU.
      if (!direct_) direct_ = make_direct_solver(w_.J.n1, w_.J.n2);
      if (direct_.get() != &linear_) {
        ++w_.fallbacks;
        direct_->setup(w_.J, w_.scale);
        lap(clock_, w_.setup_s);
        li = direct_->solve(w_.rhs, w_.dP, eta);
        w_.preconditioner_stale = true;
      }
      lap(clock_, w_.solve_s);
    } else if (lagged_ && last > 0) {
      // Digits of reduction per Krylov iteration: a lagged preconditioner that gives
      // less than half of what it gave when built is rebuilt for the next step.
      const double rate = -std::log10(eta) / last;
      if (fresh)
        w_.fresh_rate = rate;
      else if (last > 3 && rate < 0.5 * w_.fresh_rate)
        w_.preconditioner_stale = true;
    }
    return li;
  }

  struct Search {
    bool accepted = false, any_finite = false;
    double alpha = 0, phi = INFINITY;  // the last step tried and its merit
  };

  // Backtracking along dP from P into P_trial, R_trial (and J_trial) on the scaled
  // residual, scales frozen at this iterate.
  Search line_search(double r, bool at_floor) {
    // Keep P positive: a step may remove at most 90% of any nodal pressure.
    double amax = 1.0;
    for (std::size_t k = 0; k < nu_; ++k) {
      const double p = P_[unode_[k]], d = w_.dP[k];
      if (d < 0 && -d * amax > 0.9 * p) amax = 0.9 * p / -d;
    }
    // A step from close to the solution with a linear solve to the tolerance floor
    // is expected to converge (quadratic remainder ~2 r^2, measured ~0.5 on the
    // femto sliders): its trial needs no Jacobian.
    const bool expect_convergence = at_floor && amax == 1.0 && 2 * r * r <= 0.4 * o_.tolerance;
    const double phi0 = merit(w_.R, w_.scale);
    Search s;
    s.alpha = amax;
    for (int bt = 0; bt < 12; ++bt) {
      std::copy(P_.begin(), P_.end(), w_.P_trial.begin());
      for (std::size_t k = 0; k < nu_; ++k) w_.P_trial[unode_[k]] += s.alpha * w_.dP[k];
      // The first trial is usually accepted: evaluate its Jacobian too, which the
      // next iteration then reuses (the residual costs about as much as both).
      const bool with_j = bt == 0 && !expect_convergence;
      lap(clock_, other_);
      lv_.evaluate(w_.P_trial, w_.R_trial, with_j ? &w_.J_trial : nullptr, slip_);
      lap(clock_, w_.evaluate_s);
      s.phi = merit(w_.R_trial, w_.scale);
      s.any_finite = s.any_finite || std::isfinite(s.phi);
      if (std::isfinite(s.phi) && s.phi <= (1.0 - 2e-4 * s.alpha) * phi0) {
        s.accepted = true;
        have_jacobian_ = with_j;
        have_residual_ = !with_j;
        break;
      }
      // Minimiser of the quadratic through phi(0), phi'(0) = -2 phi0 and phi(alpha).
      double next = 0.5 * s.alpha;
      if (std::isfinite(s.phi)) {
        const double q = s.phi - phi0 + 2.0 * phi0 * s.alpha;
        if (q > 0) next = phi0 * s.alpha * s.alpha / q;
      }
      s.alpha = std::clamp(next, 0.1 * s.alpha, 0.5 * s.alpha);
    }
    return s;
  }

  Level& lv_;
  const SlipModel& slip_;
  LinearSolver& linear_;
  std::unique_ptr<LinearSolver>& direct_;
  BigVector<double>& P_;
  NewtonWork& w_;
  const NewtonOptions& o_;
  const BigVector<std::int32_t>& unode_;
  const std::size_t nu_;
  const bool lagged_;
  std::chrono::steady_clock::time_point clock_;
  double other_ = 0;  // time outside the evaluations and solves
  double prev_ = 0;   // the last iteration's scaled residual
  int failed_searches_ = 0;
  int small_steps_ = 0;  // consecutive accepted steps under 0.1 of Newton's
  bool exact_ = false;   // the direct LU for the rest of this solve
  // What is known at P: R and J together (the accepted first line-search trial
  // evaluated both), or R alone (a trial expected to converge skipped J; the scales
  // of the convergence test are then the last Jacobian's).
  bool have_jacobian_ = false, have_residual_ = false;
};

}  // namespace

NewtonResult newton(Level& lv, const SlipModel& slip, LinearSolver& linear,
                    std::unique_ptr<LinearSolver>& direct, BigVector<double>& P, NewtonWork& w,
                    const NewtonOptions& o, const char* label) {
  return NewtonRun(lv, slip, linear, direct, P, w, o).run(label);
}

}  // namespace hdisim::reynolds
