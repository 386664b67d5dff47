#include "hdisim/modes/linear_model.hpp"

#include <algorithm>
#include <cmath>

#include "hdisim/core/disk_velocity.hpp"
#include "hdisim/dynamics/slider_forces.hpp"

namespace hdisim {

using cd = std::complex<double>;

Matrix6cd LinearSliderModel::impedance(const LinearTerm& t, cd s) {
  return t.K.cast<cd>() + s * t.C.cast<cd>();
}

namespace {

// -film_out[:, rows] L[rows, :] film_in: the generalized forces are +film_out L a.
Matrix6cd film_part(const LinearSliderModel& m, cd s, int first_row) {
  if (!m.has_film) return Matrix6cd::Zero();
  const FilmLoads L = m.film.loads(s);
  const Eigen::Matrix<cd, 6, 3> out = m.film_out.middleCols(first_row, 3).cast<cd>() * L.middleRows(first_row, 3);
  return -(out * m.film_in.cast<cd>());
}

}  // namespace

Matrix6cd LinearSliderModel::film_pressure(cd s) const { return film_part(*this, s, 0); }
Matrix6cd LinearSliderModel::film_shear(cd s) const { return film_part(*this, s, 3); }

Matrix6cd LinearSliderModel::dynamic_matrix(cd s) const {
  Matrix6cd T = Matrix6cd::Zero();
  for (int k = 0; k < 6; ++k) T(k, k) = s * s * mass[std::size_t(k)];
  for (const auto& t : terms) T += impedance(t, s);
  return T + film_pressure(s) + film_shear(s);
}

LinearSliderModel linearise(SliderCase& c, const DynamicsOptions& dynamics, const Attitude& a,
                            std::span<const double> guess, const FilmResponseOptions& fo) {
  LinearSliderModel m;
  m.mass = mass_diagonal(c.body);
  m.attitude = a;
  const Grid& g = c.grid();
  const double L = g.x_m.back(), B = g.y_m.back() - g.y_m.front();
  const Point3 G{c.body.centre_x_m, c.body.centre_y_m, c.body.centre_z_m};
  const Vec6 q0 = {z_of(a, c.body, L), a.pitch_rad, a.roll_rad, 0.0, 0.0, 0.0};
  for (int k = 0; k < 6; ++k) {
    Vec6 e{};
    e[std::size_t(k)] = 1.0;
    const Attitude d = attitude_of(e, c.body, L);  // linear in q
    m.film_in(0, k) = d.fh_m;
    m.film_in(1, k) = d.pitch_rad;
    m.film_in(2, k) = d.roll_rad;
  }
  // Film load rows (BearingLoads order: load, mx, my, shear fx, fy, mz) as plane loads
  // about G, the moments of the in-plane ones included (as the time stepper has them).
  for (int r = 0; r < 6; ++r) {
    PlaneLoad u;
    double* f[6] = {&u.fz_N, &u.mx_N_m, &u.my_N_m, &u.fx_N, &u.fy_N, &u.mz_N_m};
    *f[r] = 1.0;
    const Vec6 w = to_vec(wrench_about(u, G));
    for (int k = 0; k < 6; ++k) m.film_out(k, r) = w[std::size_t(k)];
  }

  // The non-film generalized forces by central differences of the stepper's own
  // evaluation with the air bearing off (same spacing field, plugins, suspension).
  DynamicsOptions od = dynamics;
  od.air_bearing = false;
  SliderForces f(c, od, q0);
  f.external = nullptr;
  ContactModel* contact = c.contact.get();
  const std::vector<double> warm = contact ? contact->state() : std::vector<double>{};
  f.settle(0.0, q0);
  ForceRecord rec;
  f.evaluate(0.0, dynamics.dt_s, q0, Vec6{}, rec);
  m.fh_min_m = rec.fh_min_m;
  // Parts: suspension, contact, adhesion, friction. (The gyroscopic terms are
  // quadratic in the rates: nothing at rest.)
  auto parts = [&](const ForceRecord& r) {
    return std::array<Vec6, 4>{to_vec(r.suspension), to_vec(wrench_about(r.surface.contact, G)),
                               to_vec(wrench_about(r.surface.adhesion, G)),
                               to_vec(wrench_about(r.surface.friction, G))};
  };
  const double dh = 1e-3 * std::max(std::fabs(rec.fh_min_m), 0.1e-9);
  const double dq[6] = {dh, dh / L, dh / (0.5 * B), dh, dh, dh / L};
  const Velocity2 u = disk_velocity(c.disk, L, 0.5 * L, 0.0);
  const double speed = std::max(std::hypot(u.u_m_s, u.v_m_s), 1.0);
  const double dv_lin = 1e-6 * speed;
  const double dv[6] = {dv_lin, dv_lin / L, dv_lin / (0.5 * B), dv_lin, dv_lin, dv_lin / L};
  const char* names[4] = {"suspension", "contact", "adhesion", "friction"};
  std::array<LinearTerm, 4> t;
  for (int k = 0; k < 4; ++k) t[std::size_t(k)].name = names[k];
  for (int col = 0; col < 6; ++col)
    for (int which = 0; which < 2; ++which) {  // 0: displacement, 1: velocity
      Vec6 qp = q0, qm = q0, vp{}, vm{};
      const double step = which == 0 ? dq[col] : dv[col];
      (which == 0 ? qp : vp)[std::size_t(col)] += step;
      (which == 0 ? qm : vm)[std::size_t(col)] -= step;
      ForceRecord rp, rm;
      f.evaluate(0.0, dynamics.dt_s, qp, vp, rp);
      const auto pp = parts(rp);
      f.evaluate(0.0, dynamics.dt_s, qm, vm, rm);
      const auto pm = parts(rm);
      for (int k = 0; k < 4; ++k)
        for (int row = 0; row < 6; ++row) {
          const double d = -(pp[std::size_t(k)][std::size_t(row)] - pm[std::size_t(k)][std::size_t(row)]) / (2 * step);
          (which == 0 ? t[std::size_t(k)].K : t[std::size_t(k)].C)(row, col) = d;
        }
    }
  if (contact) contact->restore(warm);
  for (auto& term : t)
    if (!term.K.isZero(0.0) || !term.C.isZero(0.0)) m.terms.push_back(std::move(term));
  // The rotating arm's Coriolis force (2 m w v_y along x, -2 m w v_x along y): a
  // gyroscopic, energy-neutral damping matrix.
  if (dynamics.arm_angular_velocity_rad_s != 0) {
    LinearTerm arm;
    arm.name = "rotating arm";
    const double c2 = 2 * m.mass[0] * dynamics.arm_angular_velocity_rad_s;
    arm.C(3, 4) = -c2;
    arm.C(4, 3) = c2;
    m.terms.push_back(arm);
  }

  if (dynamics.air_bearing) {
    c.solver->solve(a, guess);
    m.film = c.solver->film_response(fo);
    m.has_film = true;
  }
  return m;
}

}  // namespace hdisim
