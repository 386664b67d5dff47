#include "hdisim/modes/modal_analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace hdisim {

using cd = std::complex<double>;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;

namespace {

struct Dofs {
  std::vector<int> idx;  // SixDof indices kept
  int n() const { return int(idx.size()); }
};

// The kept DOFs' block of a 6 x 6 matrix.
template <class Scalar>
Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> restrict(const Eigen::Matrix<Scalar, 6, 6>& A, const Dofs& d) {
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> r(d.n(), d.n());
  for (int i = 0; i < d.n(); ++i)
    for (int j = 0; j < d.n(); ++j) r(i, j) = A(d.idx[std::size_t(i)], d.idx[std::size_t(j)]);
  return r;
}

// M^-1/2 on the kept DOFs.
Eigen::VectorXd inverse_sqrt_mass(const LinearSliderModel& m, const Dofs& d) {
  Eigen::VectorXd sq(d.n());
  for (int i = 0; i < d.n(); ++i) sq[i] = 1.0 / std::sqrt(m.mass[std::size_t(d.idx[std::size_t(i)])]);
  return sq;
}

// The roots of the first-order system [q, v, x]: q' = v, M v' = -K q - C v + F_film,
// Dr x' = -Jr x - Br a - Gr a' with a = film_in q and F_film = film_out (Cr x + Fa a).
// `skip`: a term left out (the "without" analysis), or null.
Eigen::VectorXcd roots(const LinearSliderModel& m, const Dofs& d, const LinearTerm* skip) {
  const int nd = d.n();
  Matrix6d K = Matrix6d::Zero(), C = Matrix6d::Zero();
  for (const auto& t : m.terms)
    if (&t != skip) {
      K += t.K;
      C += t.C;
    }
  const int r = m.has_film ? int(m.film.basis_size()) : 0;
  MatrixXd A = MatrixXd::Zero(2 * nd + r, 2 * nd + r);
  A.block(0, nd, nd, nd) = MatrixXd::Identity(nd, nd);
  MatrixXd Kd = restrict(K, d), Cd = restrict(C, d);
  if (m.has_film) {
    const auto& ss = m.film.state_space();
    MatrixXd Fo(nd, 6), Fi(3, nd);
    for (int i = 0; i < nd; ++i) Fo.row(i) = m.film_out.row(d.idx[std::size_t(i)]);
    for (int j = 0; j < nd; ++j) Fi.col(j) = m.film_in.col(d.idx[std::size_t(j)]);
    Kd -= Fo * ss.Fa * Fi;
    A.block(nd, 2 * nd, nd, r) = Fo * ss.Cr;
    const Eigen::LLT<MatrixXd> Dr(ss.Dr);
    A.block(2 * nd, 0, r, nd) = -Dr.solve(ss.Br * Fi);
    A.block(2 * nd, nd, r, nd) = -Dr.solve(ss.Gr * Fi);
    A.block(2 * nd, 2 * nd, r, r) = -Dr.solve(ss.Jr);
  }
  for (int i = 0; i < nd; ++i) {
    const double mi = m.mass[std::size_t(d.idx[std::size_t(i)])];
    A.row(nd + i).head(nd) = -Kd.row(i) / mi;
    A.row(nd + i).segment(nd, nd) = -Cd.row(i) / mi;
    if (m.has_film) A.row(nd + i).tail(r) /= mi;
  }
  // Diagonal similarity by powers of 2 until every row and its column have comparable
  // norms (LAPACK's balancing): the state mixes metres, radians, their rates and the
  // film's reduced pressures, and the unbalanced matrix loses the roots' digits.
  const Eigen::Index n = A.rows();
  for (bool changed = true; changed;) {
    changed = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double col = A.col(i).cwiseAbs().sum() - std::fabs(A(i, i));
      const double row = A.row(i).cwiseAbs().sum() - std::fabs(A(i, i));
      if (!(col > 0) || !(row > 0)) continue;
      double f = 1, cc = col;
      while (cc < row / 2) {
        f *= 2;
        cc *= 4;
      }
      while (cc >= 2 * row) {
        f /= 2;
        cc /= 4;
      }
      if ((col * f + row / f) < 0.95 * (col + row)) {
        A.row(i) /= f;
        A.col(i) *= f;
        changed = true;
      }
    }
  }
  return Eigen::EigenSolver<MatrixXd>(A, false).eigenvalues();
}

// T~(s) = M^-1/2 T(s) M^-1/2 on the kept DOFs (units 1/s^2 for every DOF), without
// the term `skip` when given.
MatrixXcd scaled_T(const LinearSliderModel& m, const Dofs& d, const LinearTerm* skip, cd s) {
  Matrix6cd t = m.dynamic_matrix(s);
  if (skip) t -= LinearSliderModel::impedance(*skip, s);
  const Eigen::VectorXd sq = inverse_sqrt_mass(m, d);
  return sq.asDiagonal() * restrict(t, d) * sq.asDiagonal();
}

// The smallest singular value of T~(s) over |s|^2: ~0 at a root.
double singular(const LinearSliderModel& m, const Dofs& d, const LinearTerm* skip, cd s) {
  const Eigen::JacobiSVD<MatrixXcd> svd(scaled_T(m, d, skip, s));
  return svd.singularValues()[d.n() - 1] / std::norm(s);
}

struct Root {
  cd s;
  Eigen::VectorXcd q;  // null vector of T(s), nd entries
  double residue = 0;
};

// The null vector of T(s) and the normalised residue 2|s| |M^1/2 q| |M^1/2 w| / |w^H T'(s) q|,
// in the mass-scaled T~ = M^-1/2 T M^-1/2 (units 1/s^2, the same for every DOF, so
// that the smallest singular direction is not that of the smallest inertia).
Root examine(const LinearSliderModel& m, const Dofs& d, const LinearTerm* skip, cd s) {
  Root r;
  r.s = s;
  auto scaled = [&](cd z) { return scaled_T(m, d, skip, z); };
  const Eigen::JacobiSVD<MatrixXcd> svd(scaled(s), Eigen::ComputeFullU | Eigen::ComputeFullV);
  const int last = d.n() - 1;
  const Eigen::VectorXcd v = svd.matrixV().col(last), u = svd.matrixU().col(last);
  r.q = inverse_sqrt_mass(m, d).asDiagonal() * v;  // back to SixDof units
  const double eps = 1e-6;
  const MatrixXcd dT = (scaled(s * (1 + eps)) - scaled(s * (1 - eps))) / (2 * eps * s);
  const double den = std::abs(u.dot(dT * v));  // dot conjugates u; |v| = |u| = 1
  r.residue = den > 0 ? 2 * std::abs(s) / den : 0.0;
  return r;
}

// Newton's method on the smallest singular value of T~(s) along its singular vectors
// (s -= u^H T~ v / u^H T~' v), from a root of the first-order system: the eigenvalue
// solver's roots carry its rounding, this one the model's. Unlike Newton on det T it
// converges at the double roots of symmetric sliders (x and y on equal springs).
// Returns false when it does not converge.
bool polish(const LinearSliderModel& m, const Dofs& d, const LinearTerm* skip, cd& s) {
  for (int it = 0; it < 40; ++it) {
    const MatrixXcd t = scaled_T(m, d, skip, s);
    const Eigen::JacobiSVD<MatrixXcd> svd(t, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const int last = d.n() - 1;
    if (svd.singularValues()[last] <= 1e-14 * std::norm(s)) return true;
    const Eigen::VectorXcd u = svd.matrixU().col(last), v = svd.matrixV().col(last);
    const double eps = 1e-7;
    const MatrixXcd dt = (scaled_T(m, d, skip, s * (1 + eps)) - scaled_T(m, d, skip, s * (1 - eps))) / (2 * eps * s);
    const cd den = u.dot(dt * v);
    if (std::abs(den) == 0 || !std::isfinite(std::abs(den))) return false;
    cd step = u.dot(t * v) / den;
    if (std::abs(step) > 0.1 * std::abs(s)) return false;  // heading for another root: not this one's
    s -= step;
    if (std::abs(step) < 1e-11 * std::abs(s)) return true;
  }
  return false;
}

std::vector<Root> slider_roots(const LinearSliderModel& m, const Dofs& d, const ModesOptions& o,
                               const LinearTerm* skip = nullptr) {
  std::vector<Root> out;
  const Eigen::VectorXcd ev = roots(m, d, skip);
  for (Eigen::Index k = 0; k < ev.size(); ++k) {
    cd s = ev[k];
    if (!(s.imag() > 1e-9 * std::abs(s))) continue;
    const double f_raw = s.imag() / (2 * M_PI);
    if (f_raw < 0.5 * o.f_min_Hz || f_raw > 2 * o.f_max_Hz) continue;
    // Film roots, far from any of T's: not polished.
    if (singular(m, d, skip, s) > 0.2 || !polish(m, d, skip, s)) continue;
    const double f = s.imag() / (2 * M_PI);
    bool seen = false;
    for (const Root& r : out) seen = seen || std::abs(r.s - s) < 1e-8 * std::abs(s);
    if (seen) continue;
    if (!(s.imag() > 1e-9 * std::abs(s)) || f < o.f_min_Hz || f > o.f_max_Hz) continue;
    if (-s.real() / std::abs(s) > o.max_damping_ratio) continue;
    if (!(singular(m, d, skip, s) < 1e-6)) continue;
    Root r = examine(m, d, skip, s);
    if (r.residue >= o.min_participation) out.push_back(std::move(r));
  }
  std::sort(out.begin(), out.end(), [](const Root& a, const Root& b) { return a.s.imag() < b.s.imag(); });
  return out;
}

std::string ordinal(int k) {
  static const char* w[] = {"first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth"};
  return k < 8 ? w[k] : std::to_string(k + 1) + "th";
}

}  // namespace

ModalAnalysis analyse_modes(LinearSliderModel& m, const ModesOptions& o, const SliderSpec& slider) {
  const auto t0 = std::chrono::steady_clock::now();
  ModalAnalysis out;
  out.attitude = m.attitude;
  out.fh_min_m = m.fh_min_m;
  Dofs d;
  for (int k = 0; k < 6; ++k)
    if (o.dofs[std::size_t(k)]) d.idx.push_back(k);

  // Refine the film's reduced model at every slider root until it holds there, then
  // once more for the roots moved by the refinement.
  std::vector<Root> found = slider_roots(m, d, o);
  for (int pass = 0; m.has_film && pass < 6; ++pass) {
    bool refined = false;
    for (const Root& r : found) refined = m.film.refine_at(r.s) || refined;
    if (!refined) break;
    found = slider_roots(m, d, o);
  }

  const double L = slider.length_m, B = slider.width_m;
  int pitch_count = 0, roll_count = 0;
  std::array<int, 3> in_plane_count{};
  for (const Root& r : found) {
    Mode md;
    md.s = r.s;
    md.frequency_Hz = r.s.imag() / (2 * M_PI);
    md.growth_rate_1_s = r.s.real();
    md.damping_ratio = -r.s.real() / std::abs(r.s);
    md.residue = r.residue;
    md.film_residual = m.has_film ? m.film.residual(r.s) : 0.0;
    // Shape on all six DOFs (the fixed ones zero), scaled by the ABS displacement each
    // DOF makes: rotations times half the slider's length (pitch, yaw) or width (roll).
    std::array<cd, 6> q{};
    for (int i = 0; i < d.n(); ++i) q[std::size_t(d.idx[std::size_t(i)])] = r.q[i];
    const double arm[6] = {1.0, 0.5 * L, 0.5 * B, 1.0, 1.0, 0.5 * L};
    double total = 0;
    int big = 0;
    for (int k = 0; k < 6; ++k) {
      const double a = std::norm(q[std::size_t(k)]) * arm[k] * arm[k];
      md.participation[std::size_t(k)] = a;
      total += a;
      if (a > md.participation[std::size_t(big)]) big = k;
    }
    for (auto& p : md.participation) p /= total;
    const cd norm = q[std::size_t(big)] * arm[big];
    for (int k = 0; k < 6; ++k) md.shape[std::size_t(k)] = q[std::size_t(k)] / norm;
    // Node line of the centre line's motion z + pitch (x_G - x) = 0 (the mass centre's
    // x is where the model's z sits).
    const double xg = m.film_in(0, 1) + L;  // d fh / d pitch = x_G - L
    const cd zq = q[0], pq = q[1];
    md.node_x_m = std::numeric_limits<double>::quiet_NaN();
    const auto& p = md.participation;
    const double in_plane = p[3] + p[4] + p[5];
    if (in_plane > 0.5) {
      const int k = p[3] >= p[4] && p[3] >= p[5] ? 0 : p[4] >= p[5] ? 1 : 2;
      static const char* base[3] = {"down-track (x)", "off-track (y)", "yaw"};
      md.name = (in_plane_count[std::size_t(k)]++ ? ordinal(in_plane_count[std::size_t(k)] - 1) + " " : "") + base[k];
    } else if (p[2] > p[0] && p[2] > p[1]) {
      md.name = (roll_count++ ? ordinal(roll_count - 1) + " " : "") + "roll";
    } else {
      md.name = ordinal(pitch_count++) + " pitch";
      md.node_x_m = xg + (zq * std::conj(pq)).real() / std::norm(pq);
    }
    // Every physics' part of Re(s): q^H T(s) q = 0 gives Im(s^2) q^H M q = -sum Im(q^H Z_k q).
    Eigen::VectorXcd qv = r.q;
    double mstar = 0;
    for (int i = 0; i < d.n(); ++i) mstar += m.mass[std::size_t(d.idx[std::size_t(i)])] * std::norm(qv[i]);
    const double w = r.s.imag();
    auto share = [&](const std::string& name, const Matrix6cd& Z) {
      const cd z = qv.dot(restrict(Z, d) * qv);
      md.shares.push_back({name, -z.imag() / (2 * w * mstar)});
    };
    if (m.has_film) {
      share("film pressure", m.film_pressure(r.s));
      share("air shear", m.film_shear(r.s));
      // The same share node by node: q^H Z q = -sum_r conj(w_r) (L a)_r with
      // w = film_out^T q over the pressure rows and a = film_in q.
      const Eigen::Map<const Eigen::Matrix<cd, 6, 1>> q6(q.data());  // the shape on all six DOFs, above
      const Eigen::Vector3cd wr = m.film_out.leftCols(3).transpose().cast<cd>() * q6;
      const Eigen::Vector3cd att = m.film_in.cast<cd>() * q6;
      const std::vector<cd> by_node = m.film.pressure_load_by_node(r.s, att, wr.conjugate());
      md.film_pressure_work_1_s.resize(by_node.size());
      for (std::size_t k = 0; k < by_node.size(); ++k) md.film_pressure_work_1_s[k] = by_node[k].imag() / (2 * w * mstar);
    }
    for (const auto& t : m.terms) share(t.name, LinearSliderModel::impedance(t, r.s));
    if (md.unstable()) {
      // The same mode with each physics but the film removed: the nearest root.
      for (const auto& t : m.terms) {
        const auto rs = slider_roots(m, d, o, &t);
        double best = INFINITY, g = std::numeric_limits<double>::quiet_NaN();
        for (const Root& x : rs) {
          const double dist = std::abs(std::log(x.s.imag() / r.s.imag()));
          if (dist < best) {
            best = dist;
            g = x.s.real();
          }
        }
        md.without.push_back({t.name, g});
      }
    }
    out.modes.push_back(std::move(md));
  }

  // Film coefficients over the band, in the generalized coordinates about G.
  if (m.has_film)
    for (int k = 0; k < o.points; ++k) {
      const double f = o.f_min_Hz * std::pow(o.f_max_Hz / o.f_min_Hz, double(k) / double(o.points - 1));
      const double w = 2 * M_PI * f;
      const Matrix6cd Z = m.film_pressure(cd(0, w)) + m.film_shear(cd(0, w));
      FilmCoefficients c;
      c.f_Hz = f;
      c.K = Z.topLeftCorner<3, 3>().real();
      c.C = Z.topLeftCorner<3, 3>().imag() / w;
      out.film.push_back(c);
    }

  // Verdict: unstable modes with what drives them, else the least damped; neutral
  // modes (no damping at all) are named apart.
  char line[512];
  const Mode* least = nullptr;
  std::string neutral;
  for (const Mode& md : out.modes) {
    if (md.unstable()) out.stable = false;
    if (md.neutral()) neutral += (neutral.empty() ? "" : ", ") + md.name;
    else if (md.stable() && (!least || md.damping_ratio < least->damping_ratio)) least = &md;
  }
  if (out.modes.empty()) {
    std::snprintf(line, sizeof line, "no slider mode between %.3g and %.3g Hz", o.f_min_Hz, o.f_max_Hz);
    out.verdict = line;
  } else if (out.stable) {
    if (least)
      std::snprintf(line, sizeof line, "stable: every mode between %.3g and %.3g Hz is damped (least: %s, %.4g kHz, zeta %.3g)",
                    o.f_min_Hz, o.f_max_Hz, least->name.c_str(), least->frequency_Hz * 1e-3, least->damping_ratio);
    else
      std::snprintf(line, sizeof line, "no mode between %.3g and %.3g Hz grows", o.f_min_Hz, o.f_max_Hz);
    out.verdict = line;
  } else {
    out.verdict = "UNSTABLE:";
    for (const Mode& md : out.modes) {
      if (!md.unstable()) continue;
      double pos = 0;
      for (const auto& sh : md.shares) pos += std::max(sh.growth_rate_1_s, 0.0);
      std::snprintf(line, sizeof line, " %s (%.4g kHz) grows at %.3g 1/s, driven by", md.name.c_str(),
                    md.frequency_Hz * 1e-3, md.growth_rate_1_s);
      out.verdict += line;
      bool first = true;
      for (const auto& sh : md.shares)
        if (sh.growth_rate_1_s > 0.01 * pos) {
          std::snprintf(line, sizeof line, "%s %s %.0f %%", first ? "" : ",", sh.physics.c_str(),
                        100 * sh.growth_rate_1_s / pos);
          out.verdict += line;
          first = false;
        }
      out.verdict += ";";
    }
    out.verdict.pop_back();
  }
  if (!neutral.empty()) out.verdict += "; undamped (no damping acts on them): " + neutral;
  if (m.has_film) {
    out.film_shifts = int(m.film.shifts().size());
    out.film_basis = m.film.basis_size();
    out.film_build_s = m.film.build_wall_s();
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace hdisim
