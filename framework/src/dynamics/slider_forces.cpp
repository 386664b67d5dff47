#include "hdisim/dynamics/slider_forces.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "hdisim/steady/steady_solver.hpp"

#include <Eigen/Dense>

namespace hdisim {

namespace {

// Bilinear interpolation of a nodal field at (x, y).
double interpolate(const Grid& g, std::span<const double> f, double x, double y) {
  auto bracket = [](const std::vector<double>& c, double v, double& w) {
    std::size_t i = std::size_t(std::upper_bound(c.begin(), c.end(), v) - c.begin());
    i = std::clamp<std::size_t>(i, 1, c.size() - 1) - 1;
    w = std::clamp((v - c[i]) / (c[i + 1] - c[i]), 0.0, 1.0);
    return i;
  };
  double wx, wy;
  const std::size_t i = bracket(g.x_m, x, wx), j = bracket(g.y_m, y, wy);
  const double f00 = f[g.index(i, j)], f10 = f[g.index(i + 1, j)];
  const double f01 = f[g.index(i, j + 1)], f11 = f[g.index(i + 1, j + 1)];
  return (1 - wy) * ((1 - wx) * f00 + wx * f10) + wy * ((1 - wx) * f01 + wx * f11);
}

}  // namespace

SliderForces::SliderForces(SliderCase& c, const DynamicsOptions& o, const Vec6& reference)
    : c_(c), o_(o), reference_(reference), mass_(mass_diagonal(c.body)), L_(c.grid().x_m.back()) {
  if (!c.suspension) throw std::runtime_error("the dynamic solver needs a [suspension] model");
  centre_ = {c.body.centre_x_m, c.body.centre_y_m, c.body.centre_z_m};
  const StaticLoad s = c.suspension.object->static_load(0.0, 0.0);
  const Point3 lp = load_point(s, L_, c.slider.thickness_m);
  r_lp_ = {lp.x_m - centre_.x_m, lp.y_m - centre_.y_m, lp.z_m - centre_.z_m};
  for (int k = 0; k < 6; ++k) {
    Vec6 e{};
    e[k] = 1.0;
    transfer_[k] = to_vec(point_motion(e, r_lp_));
  }
  const Grid& g = c.grid();
  z_disk_.assign(g.size(), 0.0);
  spacing_.assign(g.size(), 0.0);
  // The node nearest the trailing-edge centre (L, 0).
  std::size_t jc = 0;
  for (std::size_t j = 1; j < g.ny(); ++j)
    if (std::fabs(g.y_m[j]) < std::fabs(g.y_m[jc])) jc = j;
  tec_node_ = g.index(g.nx() - 1, jc);
}

void SliderForces::settle(double t_s, const Vec6& q, std::span<const double> guess) {
  if (c_.disk_profile) c_.disk_profile.object->height(t_s, z_disk_);
  if (!o_.air_bearing) {
    have_film_ = true;
    return;
  }
  const Attitude a = attitude_of(q, c_.body, L_);
  const std::span<const double> z = c_.disk_profile ? std::span<const double>(z_disk_) : std::span<const double>();
  std::span<const double> start = guess;
  if (start.empty() && have_film_) start = film_.pressure_Pa;  // solve_into reads it before writing film_
  c_.solver->solve_into(film_, a, start, z, nullptr);
  have_film_ = true;
  have_previous_ = have_previous2_ = false;
  film_spacing_unknown_ = false;
  have_history_ = false;  // a film at rest: its first step is backward Euler
  // Sized here: the films rotate through them by swaps, and a time step allocates nothing.
  for (auto* v : {&previous_p_, &previous2_p_, &start_p_, &previous_h_, &previous2_h_, &new_h_})
    v->reserve(film_.pressure_Pa.size());
}

FilmState SliderForces::film_state() const {
  FilmState f;
  save_film(f);
  return f;
}

void SliderForces::save_film(FilmState& f) const {
  f.pressure_Pa.assign(film_.pressure_Pa.begin(), film_.pressure_Pa.end());
  f.ph_Pa_m.assign(film_.ph_Pa_m.begin(), film_.ph_Pa_m.end());
  f.spacing_m.clear();
  if (!film_spacing_unknown_) f.spacing_m.assign(film_.spacing_m.begin(), film_.spacing_m.end());
  f.previous_ph_Pa_m.clear();
  f.dt_s = 0;
  f.has_previous = have_history_;
  if (have_history_) {
    f.previous_ph_Pa_m.assign(previous_ph_.begin(), previous_ph_.end());
    f.dt_s = film_dt_s_;
  }
}

void SliderForces::restore_film(const FilmState& f) {
  film_.pressure_Pa.assign(f.pressure_Pa.begin(), f.pressure_Pa.end());
  film_.ph_Pa_m.assign(f.ph_Pa_m.begin(), f.ph_Pa_m.end());
  have_film_ = true;
  have_previous_ = have_previous2_ = false;
  film_spacing_unknown_ = f.spacing_m.size() != f.pressure_Pa.size();
  if (!film_spacing_unknown_) film_.spacing_m.assign(f.spacing_m.begin(), f.spacing_m.end());
  have_history_ = f.has_previous;
  if (f.has_previous) {
    previous_ph_.assign(f.previous_ph_Pa_m.begin(), f.previous_ph_Pa_m.end());
    film_dt_s_ = f.dt_s;
  }
}

Vec6 SliderForces::evaluate(double t, double dt, const Vec6& q, const Vec6& v, ForceRecord& rec) {
  if (!have_film_) throw std::logic_error("SliderForces::evaluate before settle()");
  const Grid& g = c_.grid();
  const Attitude a = attitude_of(q, c_.body, L_);
  rec.attitude = a;
  if (c_.disk_profile) c_.disk_profile.object->height(t, z_disk_);
  const std::span<const double> z = c_.disk_profile ? std::span<const double>(z_disk_) : std::span<const double>();

  std::span<const double> h;
  rec.air = PlaneLoad{};
  rec.reynolds_iterations = 0;
  air_solved_ = false;
  if (o_.air_bearing) {
    // Warm start: the last evaluation of this step when there is one, else the film's
    // p h extrapolated through the last three accepted films (quadratically: a
    // residual of O(dt^3); through two while there are only two, O(dt^2)) and divided
    // by the spacing at this attitude, kept at least half the last pressure. With the
    // air-bearing modes at omega dt ~ 0.06 the linear extrapolation of p left ~4e-3
    // and most steps took two Newton steps to the film tolerance; approaching an
    // impact, where p grows steeply as the pad's spacing closes, p itself extrapolated
    // 20-30 times worse than p h does (docs/performance.md, "Time steps").
    const bool warm_trial = trial_.pressure_Pa.size() == g.size() && trial_.converged;
    // The squeeze term d(ph)/dt over the step: BDF2 on the last two accepted films
    // (variable step, w = dt / dt_(n-1)), written as a backward-Euler step of length
    // dt (1 + w) / (1 + 2w) from the combination ph* of the two, so that the solver
    // needs no second history; backward Euler on the first step from a film at rest,
    // and with film_scheme = "backward_euler" (docs/physics/dynamics.md).
    Transient tr{dt, film_.ph_Pa_m, o_.film_tolerance};
    if (o_.film_scheme == "bdf2" && have_history_) {
      const double w = dt / film_dt_s_, c1 = (1 + w) * (1 + w) / (1 + 2 * w), c2 = w * w / (1 + 2 * w);
      bdf_ph_.resize(film_.ph_Pa_m.size());
      for (std::size_t k = 0; k < bdf_ph_.size(); ++k) bdf_ph_[k] = c1 * film_.ph_Pa_m[k] - c2 * previous_ph_[k];
      tr = Transient{dt * (1 + w) / (1 + 2 * w), bdf_ph_, o_.film_tolerance};
    }
    trial_dt_s_ = dt;
    // Both starts below divide a p h by the spacing at this attitude, floored as the film
    // sees it (a positive floor of 1 pm without one: a film solve at h <= 0 fails anyway).
    const double f = std::max(c_.solver->options().spacing_floor_m, 1e-12);
    if (warm_trial || have_previous_) rigid_spacing_field(c_, a, z, new_h_);
    if (warm_trial) {
      // The last trial's film with its p h kept and divided by the spacing at this
      // attitude, as the first trial does: the squeeze term dominates the film over a
      // step, and p h is what it holds. On the main job's impacts the second trial then
      // starts at a residual 100-1000 times smaller than from the last trial's p (a
      // fifth of them within the film tolerance already), and 14 % fewer Newton steps
      // (docs/performance.md, "Time steps").
      const std::vector<double>& p = trial_.pressure_Pa;
      const std::vector<double>& h1 = trial_.spacing_m;
      start_p_.resize(p.size());
      for (std::size_t k = 0; k < p.size(); ++k)
        start_p_[k] = std::max(p[k] * std::max(h1[k], f) / std::max(new_h_[k], f), 0.5 * p[k]);
      c_.solver->solve_into(trial_, a, start_p_, z, &tr);
    } else if (have_previous_) {
      // Lagrange through (0, ph), (-h1, ph1), (-h1 - h2, ph2) at dt, or the line
      // through the first two.
      double c0 = 1 + dt / film_dt_s_, c1 = -dt / film_dt_s_, c2 = 0;
      if (have_previous2_) {
        const double t1 = -film_dt_s_, t2 = -film_dt_s_ - previous2_dt_s_;
        c0 = (dt - t1) * (dt - t2) / (t1 * t2);
        c1 = dt * (dt - t2) / (t1 * (t1 - t2));
        c2 = dt * (dt - t1) / (t2 * (t2 - t1));
      }
      const std::vector<double>& p = film_.pressure_Pa;
      const std::vector<double>& h0 = film_.spacing_m;
      start_p_.resize(p.size());
      for (std::size_t k = 0; k < p.size(); ++k) {
        double ph = c0 * p[k] * std::max(h0[k], f) + c1 * previous_p_[k] * std::max(previous_h_[k], f);
        if (have_previous2_) ph += c2 * previous2_p_[k] * std::max(previous2_h_[k], f);
        start_p_[k] = std::max(ph / std::max(new_h_[k], f), 0.5 * p[k]);
      }
      c_.solver->solve_into(trial_, a, start_p_, z, &tr);
    } else {
      c_.solver->solve_into(trial_, a, film_.pressure_Pa, z, &tr);
    }
    air_solved_ = true;
    const BearingLoads& b = trial_.loads;
    rec.air = PlaneLoad{b.shear_fx_N, b.shear_fy_N, b.load_N, b.mx_N_m, b.my_N_m, b.shear_mz_N_m};
    rec.reynolds_iterations = trial_.iterations;
    h = trial_.spacing_m;
  } else {
    rigid_spacing_field(c_, a, z, spacing_);
    h = spacing_;
  }
  // The minimum spacing and where it is (the first node of the least), for the
  // history and for the run's stop when the slider enters the disk.
  rec.fh_min_node = std::size_t(std::min_element(h.begin(), h.end()) - h.begin());
  rec.fh_min_m = h[rec.fh_min_node];
  rec.z_disk_at_min_m = z.empty() ? 0.0 : z[rec.fh_min_node];
  rec.z_disk_tec_m = z.empty() ? 0.0 : z[tec_node_];
  rec.fh_transducer_m = transducer_spacing_m(c_, a);
  if (std::isfinite(rec.fh_transducer_m) && !z.empty())
    rec.fh_transducer_m -= interpolate(g, z, c_.slider.transducer_m[0], c_.slider.transducer_m[1]);

  InPlaneMotion motion{v[3], v[4], v[5], centre_.x_m, centre_.y_m};
  c_.surface->evaluate(h, motion, rec.surface);

  // Air and surface loads act on the ABS plane: about G directly.
  Wrench total = wrench_about(rec.air, centre_);
  total += wrench_about(rec.surface.total(), centre_);

  // The suspension at its load point: the static load (preload toward the disk and
  // the torques) plus the springs and dampers for the load point's motion from the
  // reference state, moved to G.
  Vec6 dq;
  for (int k = 0; k < 6; ++k) dq[k] = q[k] - reference_[k];
  const SixDof lp_disp = point_motion(dq, r_lp_), lp_vel = point_motion(v, r_lp_);
  const StaticLoad s = c_.suspension.object->static_load(a.pitch_rad, a.roll_rad);
  const SixForce d = c_.suspension.object->dynamic_force(lp_disp, lp_vel);
  Wrench at_lp{-s.preload_N + d.fz_N, s.pitch_torque_N_m + d.m_pitch_N_m, s.roll_torque_N_m + d.m_roll_N_m,
               d.fx_N, d.fy_N, d.m_yaw_N_m};
  rec.suspension = shift_to_centre(at_lp, r_lp_);
  total += rec.suspension;

  Vec6 f = to_vec(total);
  // The rotating arm (suspension length r, angular velocity w, acceleration a):
  // centrifugal m w^2 r along the arm (x), Coriolis -2 m w x v, and the Euler force m a r.
  const double m = mass_[0], w = o_.arm_angular_velocity_rad_s, acc = o_.arm_angular_acceleration_rad_s2;
  f[3] += m * w * w * o_.arm_length_m + 2 * m * w * v[4];
  f[4] += m * acc * o_.arm_length_m - 2 * m * w * v[3];
  const Vec6 gyro = gyroscopic(v, c_.body);
  for (int k = 0; k < 6; ++k) f[k] += gyro[k];
  if (external) {
    const Vec6 e = external(t);
    for (int k = 0; k < 6; ++k) f[k] += e[k];
  }
  for (int k = 0; k < 6; ++k)
    if (!std::isfinite(f[k])) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "non-finite generalized force (degree of freedom %d) at t = %.6g s", k, t);
      throw std::runtime_error(buf);
    }
  return f;
}

std::array<double, 3> SliderForces::static_in_plane(double t, const Vec6& q) {
  ForceRecord rec;
  Vec6 qz = q;
  qz[3] = qz[4] = qz[5] = 0.0;
  const auto saved = external;
  external = nullptr;
  evaluate(t, 1.0, qz, Vec6{}, rec);  // dt irrelevant at rest: the film was settled at this attitude
  external = saved;
  trial_.converged = false;
  // In-plane loads of the air and the surface physics about the load point.
  PlaneLoad ip = rec.air;
  ip += rec.surface.total();
  const Point3 lp{centre_.x_m + r_lp_.x_m, centre_.y_m + r_lp_.y_m, centre_.z_m + r_lp_.z_m};
  const Wrench w = wrench_about(ip, lp);
  // The suspension's in-plane stiffness at the load point, by differences.
  const SuspensionModel& s = *c_.suspension.object;
  const double d = 1e-9;
  auto f = [&](double x, double y, double yaw) {
    SixDof disp;
    disp.x_m = x;
    disp.y_m = y;
    disp.yaw_rad = yaw;
    const SixForce r = s.dynamic_force(disp, SixDof{});
    return std::array<double, 3>{r.fx_N, r.fy_N, r.m_yaw_N_m};
  };
  const auto f0 = f(0, 0, 0), fx = f(d, 0, 0), fy = f(0, d, 0), fb = f(0, 0, d);
  Eigen::Matrix3d K;
  for (int r = 0; r < 3; ++r) {
    K(r, 0) = -(fx[r] - f0[r]) / d;
    K(r, 1) = -(fy[r] - f0[r]) / d;
    K(r, 2) = -(fb[r] - f0[r]) / d;
  }
  const Eigen::Vector3d load(w.fx_N, w.fy_N, w.m_yaw_N_m);
  const char* names[3] = {"stiffness_x_N_m", "stiffness_y_N_m", "yaw_stiffness_N_m_rad"};
  for (int k = 0; k < 3; ++k)
    if (!(K(k, k) > 0) && std::fabs(load[k]) > 0)
      throw std::runtime_error(std::string("[dynamics] start_in_plane = \"static\" needs an in-plane suspension "
                                           "stiffness; the suspension's ") + names[k] + " is 0");
  const Eigen::Vector3d lp_disp = K.fullPivLu().solve(load);
  // Load-point displacement (x - r_y yaw, y + r_x yaw, yaw) back to the mass centre's.
  const double yaw = lp_disp[2];
  return {lp_disp[0] + r_lp_.y_m * yaw, lp_disp[1] - r_lp_.x_m * yaw, yaw};
}

void SliderForces::accept() {
  if (air_solved_) {
    have_previous2_ = have_previous_;
    if (have_previous_) {
      std::swap(previous2_p_, previous_p_);
      std::swap(previous2_h_, previous_h_);
      previous2_dt_s_ = film_dt_s_;
    }
    previous_h_.assign(film_.spacing_m.begin(), film_.spacing_m.end());
    previous_p_.assign(film_.pressure_Pa.begin(), film_.pressure_Pa.end());
    previous_ph_.assign(film_.ph_Pa_m.begin(), film_.ph_Pa_m.end());
    film_dt_s_ = trial_dt_s_;
    have_previous_ = !film_spacing_unknown_;
    if (film_spacing_unknown_) have_previous2_ = false;
    film_spacing_unknown_ = false;
    have_history_ = true;
    std::swap(film_, trial_);
  }
  trial_.converged = false;  // the next step warm-starts from the film
}

std::array<std::array<double, 3>, 3> SliderForces::vertical_stiffness() {
  std::array<std::array<double, 3>, 3> K{};
  // Columns d/d(fh, pitch, roll) of (F_z, M_pitch, M_roll about G), then to q = (z, pitch, roll):
  // fh = z + pitch (x_G - L) + roll y_G.
  std::array<std::array<double, 3>, 3> S{};
  if (o_.air_bearing && air_solved_) {
    const auto A = c_.solver->load_sensitivity();  // d(load, mx, my)/d(fh, pitch, roll)
    for (int col = 0; col < 3; ++col) {
      S[0][col] = A[0][col];
      S[1][col] = centre_.x_m * A[0][col] - A[1][col];
      S[2][col] = centre_.y_m * A[0][col] - A[2][col];
    }
  }
  if (c_.surface->any()) {
    const auto& h = o_.air_bearing ? trial_.spacing_m : spacing_;
    if (h.size() == c_.grid().size()) {
      const auto B = c_.surface->attitude_sensitivity(h, InPlaneMotion{}, centre_, true);
      for (int r = 0; r < 3; ++r)
        for (int col = 0; col < 3; ++col) S[r][col] += B[r][col];
    }
  }
  const double dfh[3] = {1.0, centre_.x_m - L_, centre_.y_m};
  for (int r = 0; r < 3; ++r) {
    K[r][0] = -S[r][0];
    K[r][1] = -(S[r][1] + dfh[1] * S[r][0]);
    K[r][2] = -(S[r][2] + dfh[2] * S[r][0]);
  }
  return K;
}

}  // namespace hdisim
