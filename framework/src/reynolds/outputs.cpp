#include "outputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hdisim/core/disk_velocity.hpp"
#include "big_vector.hpp"

namespace hdisim::reynolds {

namespace {

using Weights = DerivativeWeights;

// dp/dc at node k of a line with spacing c: second-order central difference on the
// non-uniform grid, one-sided at the ends.
Weights derivative_weights(const std::vector<double>& c, std::size_t k) {
  const std::size_t n = c.size();
  if (k == 0) {
    const double d = 1.0 / (c[1] - c[0]);
    return {0.0, -d, d};
  }
  if (k + 1 == n) {
    const double d = 1.0 / (c[n - 1] - c[n - 2]);
    return {-d, d, 0.0};
  }
  const double a = c[k] - c[k - 1], b = c[k + 1] - c[k], den = 1.0 / (a * b * (a + b));
  return {-b * b * den, (b * b - a * a) * den, a * a * den};
}

inline double derivative(const Weights& w, double pm, double p0, double pp) { return w.m * pm + w.o * p0 + w.p * pp; }

std::vector<Weights> line_weights(const std::vector<double>& c) {
  std::vector<Weights> w(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) w[k] = derivative_weights(c, k);
  return w;
}

// The slip model's shear factors per node for the pressure P (in w.couette, w.poiseuille):
// at the local D = D0 P H, or the ambient D0 H (CML Air's), with the floored spacing.
void node_shear_factors(const Level& lv, const SlipModel& slip, std::span<const double> P, double floor_m,
                        const ShearOptions& shear, OutputWork& w) {
  const auto& h = lv.node_h_m();
  const double D0 = lv.scales().D0, inv_href = 1.0 / lv.scales().h_ref_m;
  const bool ambient = shear.mean_free_path == ShearOptions::MeanFreePath::Ambient;
  for (std::size_t k = 0; k < P.size(); ++k) w.D[k] = D0 * (ambient ? 1.0 : P[k]) * std::max(h[k], floor_m) * inv_href;
  slip.shear_factors(w.D, w.couette, w.poiseuille);
}

// The shear stress at node (i, j) for nodal pressures p (Pa), from the factors in w.
struct Stress {
  double tx, ty;
};
inline Stress stress_at(const Grid& grid, const Level& lv, const OutputWork& w, const double* p, double mu,
                        double floor_m, std::size_t i, std::size_t j) {
  const std::size_t nx = grid.nx(), ny = grid.ny(), k = grid.index(i, j);
  const double dpdx = derivative(w.dx[i], i > 0 ? p[k - 1] : 0.0, p[k], i + 1 < nx ? p[k + 1] : 0.0);
  const double dpdy = derivative(w.dy[j], j > 0 ? p[k - nx] : 0.0, p[k], j + 1 < ny ? p[k + nx] : 0.0);
  const double hk = std::max(lv.node_h_m()[k], floor_m);
  return {-w.poiseuille[k] * 0.5 * hk * dpdx + w.couette[k] * mu * w.u_m_s[k] / hk,
          -w.poiseuille[k] * 0.5 * hk * dpdy + w.couette[k] * mu * w.v_m_s[k] / hk};
}

}  // namespace

OutputWork::OutputWork(const Grid& grid, const DiskMotion& disk)
    : dx(line_weights(grid.x_m)), dy(line_weights(grid.y_m)) {
  const std::size_t n = grid.size();
  u_m_s.resize(n);
  v_m_s.resize(n);
  disk_velocity_field(disk, grid, u_m_s, v_m_s);
  for (auto* v : {&D, &couette, &poiseuille}) v->assign(n, 0.0);
}

void fill_outputs(const Level& lv, const Grid& grid, const AirProperties& air, const SlipModel& slip,
                  std::span<const double> P, double spacing_floor_m, const ShearOptions& shear,
                  OutputWork& w, BearingSolution& out) {
  const std::size_t n = grid.size(), nx = grid.nx(), ny = grid.ny();
  const double pa = air.pressure_Pa, mu = air.viscosity_Pa_s;
  fit(out.pressure_Pa, n);
  fit(out.spacing_m, n);
  fit(out.shear_x_Pa, n);
  fit(out.shear_y_Pa, n);
  fit(out.ph_Pa_m, n);
  const auto& h = lv.node_h_m();
  // A floored spacing keeps the shear finite where the caller allowed contact.
  const double hmin_pos = spacing_floor_m > 0 ? spacing_floor_m : 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    out.pressure_Pa[k] = pa * P[k];
    out.spacing_m[k] = h[k];
    out.ph_Pa_m[k] = out.pressure_Pa[k] * h[k];
  }
  // The squeeze term stores p times the control-volume mean spacing: hand it back so
  // that the next time step sees the same mass.
  const auto& cvh = lv.cv_h_m();
  const auto& unode = lv.unknown_node();
  for (std::size_t q = 0; q < unode.size(); ++q) out.ph_Pa_m[unode[q]] = out.pressure_Pa[unode[q]] * cvh[q];

  node_shear_factors(lv, slip, P, hmin_pos, shear, w);

  BearingLoads& L = out.loads;
  L = BearingLoads{};
  double hmin = INFINITY;
  std::size_t kmin = 0;
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const std::size_t k = grid.index(i, j);
      const double x = grid.x_m[i], y = grid.y_m[j], A = grid.area_m2[k];
      const double p = out.pressure_Pa[k];
      const auto [tx, ty] = stress_at(grid, lv, w, out.pressure_Pa.data(), mu, hmin_pos, i, j);
      if (!std::isfinite(tx) || !std::isfinite(ty)) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "Reynolds: non-finite air shear at x = %.6g m, y = %.6g m (spacing %.4g m, "
                      "shear factors %g, %g)",
                      x, y, h[k], w.couette[k], w.poiseuille[k]);
        throw ConvergenceError(buf, out.residual_history);
      }
      out.shear_x_Pa[k] = tx;
      out.shear_y_Pa[k] = ty;
      const double g = (p - pa) * A;
      L.load_N += g;
      L.mx_N_m += g * x;
      L.my_N_m += g * y;
      L.shear_fx_N += tx * A;
      L.shear_fy_N += ty * A;
      L.shear_mz_N_m += (x * ty - y * tx) * A;
      if (h[k] < hmin) {
        hmin = h[k];
        kmin = k;
      }
    }
  if (L.load_N != 0.0) L.center_of_pressure_m = {L.mx_N_m / L.load_N, L.my_N_m / L.load_N};
  out.fh_min_m = hmin;
  out.fh_min_location_m = {grid.x_m[kmin % nx], grid.y_m[kmin / nx]};
}

std::array<double, 3> shear_loads(const Level& lv, const Grid& grid, const AirProperties& air, const SlipModel& slip,
                                  std::span<const double> P, double spacing_floor_m, const ShearOptions& shear,
                                  OutputWork& w) {
  const std::size_t nx = grid.nx(), ny = grid.ny();
  const double floor_m = spacing_floor_m > 0 ? spacing_floor_m : 0.0;
  fit(w.p_Pa, P.size());
  for (std::size_t k = 0; k < P.size(); ++k) w.p_Pa[k] = air.pressure_Pa * P[k];
  node_shear_factors(lv, slip, P, floor_m, shear, w);
  std::array<double, 3> F{0, 0, 0};
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const std::size_t k = grid.index(i, j);
      const auto [tx, ty] = stress_at(grid, lv, w, w.p_Pa.data(), air.viscosity_Pa_s, floor_m, i, j);
      const double A = grid.area_m2[k];
      F[0] += tx * A;
      F[1] += ty * A;
      F[2] += (grid.x_m[i] * ty - grid.y_m[j] * tx) * A;
    }
  return F;
}

void shear_gradient(const Level& lv, const Grid& grid, const AirProperties& air, const SlipModel& slip,
                    std::span<const double> P, double spacing_floor_m, const ShearOptions& shear, OutputWork& w,
                    std::array<std::vector<double>, 3>& g) {
  const std::size_t n = grid.size(), nx = grid.nx(), ny = grid.ny();
  const double pa = air.pressure_Pa, mu = air.viscosity_Pa_s;
  const double floor_m = spacing_floor_m > 0 ? spacing_floor_m : 0.0;
  for (auto& v : g) v.assign(n, 0.0);
  fit(w.p_Pa, n);
  for (std::size_t k = 0; k < n; ++k) w.p_Pa[k] = pa * P[k];
  // The factors' slope in D (the local mean free path makes them depend on P).
  const bool ambient = shear.mean_free_path == ShearOptions::MeanFreePath::Ambient;
  std::vector<double> dcouette(n, 0.0), dpoiseuille(n, 0.0), D1(n);
  node_shear_factors(lv, slip, P, floor_m, shear, w);
  const auto& h = lv.node_h_m();
  const double D0 = lv.scales().D0, inv_href = 1.0 / lv.scales().h_ref_m;
  if (!ambient) {
    constexpr double eps = 1e-6;
    std::vector<double> c1(n), p1(n);
    for (std::size_t k = 0; k < n; ++k) D1[k] = w.D[k] * (1 + eps);
    slip.shear_factors(D1, c1, p1);
    for (std::size_t k = 0; k < n; ++k) {
      // dF/dP = dF/dD * D0 H (D = D0 P H).
      const double dDdP = D0 * std::max(h[k], floor_m) * inv_href;
      dcouette[k] = (c1[k] - w.couette[k]) / (eps * w.D[k]) * dDdP;
      dpoiseuille[k] = (p1[k] - w.poiseuille[k]) / (eps * w.D[k]) * dDdP;
    }
  }
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const std::size_t k = grid.index(i, j);
      const double A = grid.area_m2[k], x = grid.x_m[i], y = grid.y_m[j];
      const double hk = std::max(h[k], floor_m);
      // tau_x = -F_p (h/2) dp/dx + F_c mu u / h: the pressure-gradient part through the
      // difference weights, the factors' part at the node itself.
      const Weights wx = w.dx[i], wy = w.dy[j];
      const double cx = -w.poiseuille[k] * 0.5 * hk * A * pa, cy = cx;
      auto spread = [&](double c, const Weights& wt, std::size_t stride, bool lo, bool hi, double fx, double fy,
                        double fz) {
        // contribution c * wt to the loads (fx, fy, fz) weights of nodes k - stride, k, k + stride
        const double v[3] = {wt.m, wt.o, wt.p};
        for (int d = 0; d < 3; ++d) {
          if ((d == 0 && !lo) || (d == 2 && !hi) || v[d] == 0.0) continue;
          const std::size_t m = d == 0 ? k - stride : d == 1 ? k : k + stride;
          g[0][m] += fx * c * v[d];
          g[1][m] += fy * c * v[d];
          g[2][m] += fz * c * v[d];
        }
      };
      spread(cx, wx, 1, i > 0, i + 1 < nx, 1.0, 0.0, -y);
      spread(cy, wy, nx, j > 0, j + 1 < ny, 0.0, 1.0, x);
      if (!ambient) {
        const double dpdx = derivative(wx, i > 0 ? w.p_Pa[k - 1] : 0.0, w.p_Pa[k], i + 1 < nx ? w.p_Pa[k + 1] : 0.0);
        const double dpdy = derivative(wy, j > 0 ? w.p_Pa[k - nx] : 0.0, w.p_Pa[k], j + 1 < ny ? w.p_Pa[k + nx] : 0.0);
        const double dtx = -dpoiseuille[k] * 0.5 * hk * dpdx + dcouette[k] * mu * w.u_m_s[k] / hk;
        const double dty = -dpoiseuille[k] * 0.5 * hk * dpdy + dcouette[k] * mu * w.v_m_s[k] / hk;
        g[0][k] += dtx * A;
        g[1][k] += dty * A;
        g[2][k] += (x * dty - y * dtx) * A;
      }
    }
}

}  // namespace hdisim::reynolds
