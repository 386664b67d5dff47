#include "hdisim/loads/surface_forces.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "hdisim/core/disk_velocity.hpp"

namespace hdisim {

PlaneLoad SurfaceLoads::total() const {
  PlaneLoad t = contact;
  t += adhesion;
  t += friction;
  return t;
}

SurfaceForces::SurfaceForces(const Grid& grid, const DiskMotion& disk, SurfacePlugins plugins)
    : g_(grid), p_(plugins) {
  const std::size_t n = grid.size();
  disk_u_.resize(n);
  disk_v_.resize(n);
  disk_velocity_field(disk, grid, disk_u_, disk_v_);
  for (auto* f : {&fields_.contact_Pa, &fields_.adhesion_Pa, &fields_.friction_x_Pa, &fields_.friction_y_Pa})
    f->assign(n, 0.0);
  for (auto* f : {&dcontact_, &dadhesion_, &slide_x_, &slide_y_, &h_work_}) f->assign(n, 0.0);
  if (p_.contact) p_.contact->bind(grid.view());
}

namespace {

[[noreturn]] void non_finite(const char* what, const Grid& g, std::size_t k, double h) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "the %s plugin returned a non-finite pressure at x = %.6g m, y = %.6g m (spacing %.4g m)",
                what, g.x_m[k % g.nx()], g.y_m[k / g.nx()], h);
  throw std::runtime_error(buf);
}

void integrate_normal(const Grid& g, std::span<const double> p, PlaneLoad& out) {
  out = PlaneLoad{};
  for (std::size_t j = 0; j < g.ny(); ++j)
    for (std::size_t i = 0; i < g.nx(); ++i) {
      const std::size_t k = g.index(i, j);
      const double f = p[k] * g.area_m2[k];
      out.fz_N += f;
      out.mx_N_m += f * g.x_m[i];
      out.my_N_m += f * g.y_m[j];
    }
}

}  // namespace

void SurfaceForces::evaluate(std::span<const double> h, const InPlaneMotion& motion, SurfaceLoads& out) {
  const std::size_t n = g_.size();
  if (h.size() != n)
    throw std::invalid_argument("SurfaceForces: the spacing field has " + std::to_string(h.size()) +
                                " values, the grid has " + std::to_string(n) + " nodes");
  out = SurfaceLoads{};
  if (p_.adhesion) {
    p_.adhesion->pressure(h, fields_.adhesion_Pa, dadhesion_);
    double peak = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (!std::isfinite(fields_.adhesion_Pa[k]) || !std::isfinite(dadhesion_[k])) non_finite("adhesion", g_, k, h[k]);
      peak = std::min(peak, fields_.adhesion_Pa[k]);
    }
    integrate_normal(g_, fields_.adhesion_Pa, out.adhesion);
    for (std::size_t k = 0; k < n; ++k)
      if (peak < 0 && fields_.adhesion_Pa[k] <= 0.1 * peak) out.adhesion_area_m2 += g_.area_m2[k];
  }
  if (p_.contact) {
    out.contact_report = p_.contact->pressure(h, fields_.contact_Pa, dcontact_);
    for (std::size_t k = 0; k < n; ++k)
      if (!std::isfinite(fields_.contact_Pa[k])) non_finite("contact", g_, k, h[k]);
    integrate_normal(g_, fields_.contact_Pa, out.contact);
    out.contact_area_m2 = out.contact_report.real_area_m2;
    out.max_contact_pressure_Pa = out.contact_report.max_pressure_Pa;
  }
  if (p_.friction && p_.contact) {
    for (std::size_t j = 0; j < g_.ny(); ++j)
      for (std::size_t i = 0; i < g_.nx(); ++i) {
        const std::size_t k = g_.index(i, j);
        // Rigid in-plane motion of the slider minus the disk surface's velocity.
        slide_x_[k] = motion.vx_m_s - motion.yaw_rate_rad_s * (g_.y_m[j] - motion.centre_y_m) - disk_u_[k];
        slide_y_[k] = motion.vy_m_s + motion.yaw_rate_rad_s * (g_.x_m[i] - motion.centre_x_m) - disk_v_[k];
      }
    const FrictionInput in{fields_.contact_Pa, slide_x_, slide_y_, h};
    p_.friction->traction(in, fields_.friction_x_Pa, fields_.friction_y_Pa);
    PlaneLoad& f = out.friction;
    for (std::size_t j = 0; j < g_.ny(); ++j)
      for (std::size_t i = 0; i < g_.nx(); ++i) {
        const std::size_t k = g_.index(i, j);
        const double tx = fields_.friction_x_Pa[k], ty = fields_.friction_y_Pa[k], A = g_.area_m2[k];
        if (!std::isfinite(tx) || !std::isfinite(ty)) non_finite("friction", g_, k, h[k]);
        f.fx_N += tx * A;
        f.fy_N += ty * A;
        f.mz_N_m += (g_.x_m[i] * ty - g_.y_m[j] * tx) * A;
      }
  }
}

std::array<std::array<double, 3>, 3> SurfaceForces::attitude_sensitivity(std::span<const double> h,
                                                                        const InPlaneMotion& motion,
                                                                        const Point3& about, bool in_plane_moments) {
  std::array<std::array<double, 3>, 3> S{};
  const std::size_t n = g_.size(), nx = g_.nx();
  const double L = g_.x_m.back();
  // dh/d(fh, pitch, roll) at node (i, j): 1, L - x, -y.
  auto lever = [&](int c, std::size_t k) {
    return c == 0 ? 1.0 : c == 1 ? L - g_.x_m[k % nx] : -g_.y_m[k / nx];
  };
  auto add_local = [&](std::span<const double> dp) {
    for (std::size_t k = 0; k < n; ++k) {
      if (dp[k] == 0.0) continue;
      const double x = g_.x_m[k % nx], y = g_.y_m[k / nx], A = g_.area_m2[k];
      for (int c = 0; c < 3; ++c) {
        const double df = dp[k] * lever(c, k) * A;
        S[0][c] += df;
        S[1][c] += (about.x_m - x) * df;
        S[2][c] += (about.y_m - y) * df;
      }
    }
  };
  // evaluate() was called at this spacing: its dp/dh fields are current.
  if (p_.adhesion) add_local(dadhesion_);
  const bool local_contact = !p_.contact || p_.contact->local();
  if (local_contact && p_.contact) add_local(dcontact_);
  if (!p_.contact || (local_contact && !p_.friction)) return S;

  // Central differences of the contact (when non-local) and friction wrench.
  const std::vector<double> saved = p_.contact->state();
  auto wrench_of = [&](std::span<const double> hh) {
    SurfaceLoads l;
    evaluate(hh, motion, l);
    PlaneLoad f = l.friction;
    if (!local_contact) f += l.contact;
    return wrench_about(f, about, in_plane_moments);
  };
  double hmin = INFINITY;
  for (double v : h) hmin = std::min(hmin, std::fabs(v));
  const double dh = 1e-3 * std::max(hmin, 0.1e-9);
  const double half_b = 0.5 * (g_.y_m.back() - g_.y_m.front());
  const double step[3] = {dh, dh / L, dh / half_b};
  for (int c = 0; c < 3; ++c) {
    for (std::size_t k = 0; k < n; ++k) h_work_[k] = h[k] + step[c] * lever(c, k);
    const Wrench wp = wrench_of(h_work_);
    for (std::size_t k = 0; k < n; ++k) h_work_[k] = h[k] - step[c] * lever(c, k);
    const Wrench wm = wrench_of(h_work_);
    S[0][c] += (wp.fz_N - wm.fz_N) / (2 * step[c]);
    S[1][c] += (wp.m_pitch_N_m - wm.m_pitch_N_m) / (2 * step[c]);
    S[2][c] += (wp.m_roll_N_m - wm.m_roll_N_m) / (2 * step[c]);
  }
  // Back to the state at h (fields and warm start as the caller left them).
  p_.contact->restore(saved);
  SurfaceLoads l;
  evaluate(h, motion, l);
  return S;
}

}  // namespace hdisim
