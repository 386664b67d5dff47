#include "hdisim/dynamics/time_stepper.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Dense>

namespace hdisim {

TimeStepper::TimeStepper(SliderForces& forces, const DynamicsOptions& o, const StepperState& initial)
    : f_(forces), o_(o), s_(initial) {
  const SliderCase& c = f_.slider_case();
  if (o_.integrator == "generalized_alpha") {
    // Chung & Hulbert (1993), eq. 25: second order, unconditionally stable, spectral
    // radius rho_inf at infinite frequency.
    const double r = o_.spectral_radius;
    alpha_m_ = (2 * r - 1) / (r + 1);
    alpha_f_ = r / (r + 1);
    gamma_ = 0.5 - alpha_m_ + alpha_f_;
    beta_ = 0.25 * (1 - alpha_m_ + alpha_f_) * (1 - alpha_m_ + alpha_f_);
  } else if (o_.integrator == "newmark") {
    beta_ = o_.newmark_beta;
    gamma_ = o_.newmark_gamma;
  } else {
    throw std::invalid_argument("[dynamics] integrator must be generalized_alpha or newmark, not \"" + o_.integrator +
                                "\"");
  }
  mass_ = mass_diagonal(c.body);
  for (double m : mass_)
    if (!(m > 0)) throw std::invalid_argument("[slider] mass and moments of inertia must be > 0 for a dynamic run");
  // Convergence scales of the generalized forces: the preload, and preload x L for moments.
  const double F = std::max(c.suspension.object->static_load(0, 0).preload_N, 1e-6);
  const double L = c.grid().x_m.back();
  scale_ = {F, F * L, F * L, F, F, F * L};
  lever_x_ = std::max(c.body.centre_x_m, L - c.body.centre_x_m);
  lever_y_ = 0.5 * (c.grid().y_m.back() - c.grid().y_m.front()) + std::fabs(c.body.centre_y_m);

  // The suspension's stiffness and damping at the load point, by differences of its
  // dynamic force (it may be nonlinear), moved to the generalized coordinates through
  // the load point's motion: K_q = T^T K_lp T.
  const auto& T = f_.load_point_transfer();
  const SuspensionModel& susp = *c.suspension.object;
  std::array<std::array<double, 6>, 6> Klp{}, Clp{};
  const double dq = 1e-9;
  for (int k = 0; k < 6; ++k) {
    Vec6 e{};
    e[k] = dq;
    const SixForce up = susp.dynamic_force(to_dof(e), SixDof{}), vp = susp.dynamic_force(SixDof{}, to_dof(e));
    const SixForce zero = susp.dynamic_force(SixDof{}, SixDof{});
    const Vec6 a = {up.fz_N, up.m_pitch_N_m, up.m_roll_N_m, up.fx_N, up.fy_N, up.m_yaw_N_m};
    const Vec6 b = {vp.fz_N, vp.m_pitch_N_m, vp.m_roll_N_m, vp.fx_N, vp.fy_N, vp.m_yaw_N_m};
    const Vec6 z = {zero.fz_N, zero.m_pitch_N_m, zero.m_roll_N_m, zero.fx_N, zero.fy_N, zero.m_yaw_N_m};
    for (int r = 0; r < 6; ++r) {
      Klp[r][k] = -(a[r] - z[r]) / dq;
      Clp[r][k] = -(b[r] - z[r]) / dq;
    }
  }
  // T[k] is the load point's motion for a unit dq_k: column k of the 6x6 transfer.
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      double k = 0, cc = 0;
      for (int r = 0; r < 6; ++r)
        for (int s = 0; s < 6; ++s) {
          k += T[i][r] * Klp[r][s] * T[j][s];
          cc += T[i][r] * Clp[r][s] * T[j][s];
        }
      K_[i][j] = k;
      C_[i][j] = cc;
    }
}

void TimeStepper::initialise() {
  const Vec6 F = f_.evaluate(s_.t_s, o_.dt_s, s_.q, s_.v, rec_);
  for (int k = 0; k < 6; ++k) s_.a[k] = F[k] / mass_[k];
  s_.force = F;
  s_.a_previous = s_.a;
  s_.extrapolate = false;
  s_.reynolds_iterations += rec_.reynolds_iterations;
}

void TimeStepper::refresh_iteration_matrix(double h) {
  // The vertical block of the stiffness from the current evaluation (air bearing with
  // the squeeze term of this step, and the surface physics), on top of the suspension.
  auto K = K_;
  const auto Kv = f_.vertical_stiffness();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) K[r][c] += Kv[r][c];
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) s_.iteration_stiffness[6 * r + c] = K[r][c];
  Eigen::Matrix<double, 6, 6> S;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c)
      S(r, c) = (r == c ? (1 - alpha_m_) * mass_[r] : 0.0) +
                (1 - alpha_f_) * (gamma_ * h * C_[r][c] + beta_ * h * h * K[r][c]);
  const Eigen::Matrix<double, 6, 6> Si = S.fullPivLu().inverse();
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) s_.iteration_matrix[6 * r + c] = Si(r, c);
  s_.iteration_h_s = h;
  s_.refresh = false;
}

Vec6 TimeStepper::predict(double h) const {
  // The first trial of a sub-step: one chord step of the equations of motion linearised
  // about the current state with the iteration matrix's stiffness and the suspension's
  // damping, F(a) ~ F_n - K (q(a) - q_n) - C (v(a) - v_n) in the step's equation
  // M ((1 - a_m) a + a_m a_n) = (1 - a_f) F(a) + a_f F_n:
  //   S (a - a_n) = F_n - M a_n - (1 - a_f) (K (h v_n + h^2 a_n / 2) + C h a_n).
  // The extrapolation 2 a_n - a_(n-1) missed the fast air-bearing modes (omega h ~ 0.3),
  // and without R_n a step accepted near the tolerance hands its imbalance on, so that
  // every second step needed a second force evaluation (docs/physics/dynamics.md,
  // "Prediction"). Without a matrix for this h, the extrapolation.
  Vec6 a = s_.a;
  if (s_.iteration_h_s == h) {
    Vec6 rhs{};
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c)
        rhs[r] -= (1 - alpha_f_) * (s_.iteration_stiffness[6 * r + c] * (h * s_.v[c] + 0.5 * h * h * s_.a[c]) +
                                    C_[r][c] * h * s_.a[c]);
    for (int r = 0; r < 6; ++r) rhs[r] += s_.force[r] - mass_[r] * s_.a[r];
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) a[r] += s_.iteration_matrix[6 * r + c] * rhs[c];
  } else if (s_.extrapolate) {
    for (int k = 0; k < 6; ++k) a[k] = 2 * s_.a[k] - s_.a_previous[k];
  }
  return a;
}

double TimeStepper::error_estimate(const Vec6& a0, const Vec6& a1, double h) const {
  // The local truncation error of the Newmark family's displacement, h^2 (beta - 1/6)
  // (a_(n+1) - a_n) (Zienkiewicz & Xie 1991), as the spacing change at the ABS's
  // farthest corner and the in-plane displacement there.
  const double c = h * h * std::fabs(beta_ - 1.0 / 6.0);
  const double out = c * (std::fabs(a1[0] - a0[0]) + lever_x_ * std::fabs(a1[1] - a0[1]) +
                          lever_y_ * std::fabs(a1[2] - a0[2]));
  const double in = c * (std::max(std::fabs(a1[3] - a0[3]), std::fabs(a1[4] - a0[4])) +
                         std::max(lever_x_, lever_y_) * std::fabs(a1[5] - a0[5]));
  return std::max(out, in);
}

bool TimeStepper::substep(double h, std::string& why) {
  const double b = beta_, g = gamma_;
  const double t1 = s_.t_s + h;
  const Vec6 a0 = predict(h);
  Vec6 a = a0;
  Vec6 q, v, F;
  for (int it = 0; it < o_.max_coupling_iterations; ++it) {
    for (int k = 0; k < 6; ++k) {
      q[k] = s_.q[k] + h * s_.v[k] + h * h * ((0.5 - b) * s_.a[k] + b * a[k]);
      v[k] = s_.v[k] + h * ((1 - g) * s_.a[k] + g * a[k]);
    }
    F = f_.evaluate(t1, h, q, v, trial_rec_);
    s_.reynolds_iterations += trial_rec_.reynolds_iterations;
    ++s_.coupling_iterations;
    if (!trial_rec_.surface.contact_report.converged) {
      why = "the contact solver did not converge";
      return false;
    }
    // The step's equation: inertia at t_(n+1-a_m), forces at t_(n+1-a_f).
    Vec6 R;
    double worst = 0;
    for (int k = 0; k < 6; ++k) {
      R[k] = mass_[k] * ((1 - alpha_m_) * a[k] + alpha_m_ * s_.a[k]) - (1 - alpha_f_) * F[k] - alpha_f_ * s_.force[k];
      worst = std::max(worst, std::fabs(R[k]) / scale_[k]);
    }
    if (worst <= o_.force_tolerance) {
      step_error_m_ = std::max(step_error_m_, error_estimate(s_.a, a, h));
      s_.force = F;
      s_.a_previous = s_.a;
      s_.q = q;
      s_.v = v;
      s_.a = a;
      s_.t_s = t1;
      s_.extrapolate = true;
      ++s_.substeps;
      last_iterations_ = it + 1;
      last_h_ = h;
      rec_ = trial_rec_;
      f_.accept();
      return true;
    }
    if (s_.refresh || s_.iteration_h_s != h || it >= 2) refresh_iteration_matrix(h);
    for (int r = 0; r < 6; ++r) {
      double d = 0;
      for (int c = 0; c < 6; ++c) d += s_.iteration_matrix[6 * r + c] * R[c];
      a[r] -= d;
    }
  }
  why = "the forces did not converge in " + std::to_string(o_.max_coupling_iterations) + " coupling iterations";
  return false;
}

bool TimeStepper::advance() {
  const StepperState start = s_;
  f_.save_film(film_backup_);
  ContactModel* contact = f_.slider_case().contact.get();
  if (contact) contact->save_state(contact_state_);
  const ForceRecord start_rec = rec_;
  for (;;) {
    const int n = 1 << s_.cut_level;
    const double h = o_.dt_s / n;
    std::string why;
    bool ok = true, hard = false;
    step_error_m_ = 0;
    for (int k = 0; k < n && ok; ++k) {
      try {
        ok = substep(h, why);
      } catch (const std::exception& e) {
        why = e.what();
        ok = false;
      }
      hard = hard || last_iterations_ > 2;
    }
    // The local error estimate asks for finer sub-steps: redo the step as a cut does
    // (counted apart), unless the smallest allowed already serve.
    const double tol = o_.step_error_tolerance_m;
    const bool refine = ok && tol > 0 && step_error_m_ > tol && s_.cut_level < o_.max_step_cuts;
    if (ok && !refine) {
      last_error_m_ = step_error_m_;
      s_.step = start.step + 1;
      s_.t_s = start.t_s + o_.dt_s;  // no drift of the nominal grid
      // Easy: few coupling iterations and, with error control, an error estimate that
      // a doubled sub-step (error ~ h^3) would keep below the tolerance.
      const bool large_error = tol > 0 && step_error_m_ > 0.1 * tol;
      if (s_.cut_level > 0) {
        s_.easy_steps = hard || large_error ? 0 : s_.easy_steps + 1;
        if (s_.easy_steps >= o_.grow_after_steps) {
          --s_.cut_level;
          s_.easy_steps = 0;
        }
      }
      if (hard) s_.refresh = true;
      return true;
    }
    // Cut: back to the start of the nominal step, halve the sub-steps.
    const int level = s_.cut_level + 1;
    const bool first_redo = s_.cut_level == start.cut_level;
    const long cuts = s_.steps_cut + (first_redo && !refine ? 1 : 0);
    const long refined = s_.steps_refined + (first_redo && refine ? 1 : 0);
    const long coupling = s_.coupling_iterations, reynolds = s_.reynolds_iterations;
    s_ = start;
    s_.cut_level = level;
    s_.easy_steps = 0;
    s_.steps_cut = cuts;
    s_.steps_refined = refined;
    s_.coupling_iterations = coupling;
    s_.reynolds_iterations = reynolds;
    s_.extrapolate = false;
    f_.restore_film(film_backup_);
    if (contact) contact->restore(contact_state_);
    rec_ = start_rec;
    s_.refresh = true;
    if (level > o_.max_step_cuts) {
      // %g: std::to_string's fixed six decimals print a microsecond as 0.000001.
      char at[96];
      std::snprintf(at, sizeof at, "the step at t = %.6g s failed even at dt = %.4g s (", start.t_s,
                    o_.dt_s / (1 << o_.max_step_cuts));
      failure_ = at + why + ")";
      s_.cut_level = o_.max_step_cuts;
      return false;
    }
  }
}

}  // namespace hdisim
