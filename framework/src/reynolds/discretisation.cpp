#include "discretisation.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "bernoulli.hpp"
#include "cml_face_line.hpp"
#include "parallel.hpp"
#include "hdisim/core/disk_velocity.hpp"
#include "hdisim/reynolds/bearing.hpp"

namespace hdisim::reynolds {

Scales Scales::make(double length_m, const AirProperties& air) {
  Scales s;
  s.length_m = length_m;
  // h_ref = lambda_a makes D = (sqrt(pi)/2) P H; any scale gives the same answer.
  s.h_ref_m = air.mean_free_path_m;
  s.p_a = air.pressure_Pa;
  s.D0 = 0.5 * std::sqrt(M_PI) * s.h_ref_m / air.mean_free_path_m;
  const double ph2 = air.pressure_Pa * s.h_ref_m * s.h_ref_m;
  s.lambda_per_speed = 6.0 * air.viscosity_Pa_s * length_m / ph2;
  s.sigma_s = 12.0 * air.viscosity_Pa_s * length_m * length_m / ph2;
  return s;
}

namespace {

std::vector<double> doubled(const std::vector<double>& c) {
  std::vector<double> d(2 * c.size() - 1);
  for (std::size_t k = 0; k < c.size(); ++k) {
    d[2 * k] = c[k];
    if (k + 1 < c.size()) d[2 * k + 1] = 0.5 * (c[k] + c[k + 1]);
  }
  return d;
}

// Distance of the middle sample from the line through the outer two.
double kink(double t0, double t1, double t2, double v0, double v1, double v2) {
  return std::fabs(v1 - (v0 + (v2 - v0) * (t1 - t0) / (t2 - t0)));
}

void check_grid(const std::vector<double>& c, const char* name) {
  if (c.size() < 3) throw std::invalid_argument(std::string("Reynolds grid: ") + name + " needs at least 3 nodes");
  for (std::size_t k = 1; k < c.size(); ++k)
    if (!(c[k] > c[k - 1]))
      throw std::invalid_argument(std::string("Reynolds grid: ") + name + " must be strictly increasing");
}

}  // namespace

Level::Level(std::vector<double> x_m, std::vector<double> y_m, const RecessMap& geometry,
             const DiskMotion& disk, const Scales& scales, const SamplingOptions& sampling)
    : scales_(scales), x_m_(std::move(x_m)), y_m_(std::move(y_m)) {
  check_grid(x_m_, "x");
  check_grid(y_m_, "y");
  length_m_ = x_m_.back();
  x2_m_ = doubled(x_m_);
  y2_m_ = doubled(y_m_);
  const std::size_t n2x = x2_m_.size(), n2y = y2_m_.size();
  // RecessMap::depth_m may be slow (polygon tests): sample once, on nodes and midpoints.
  d2_.resize(n2x * n2y);
  for (std::size_t J = 0; J < n2y; ++J)
    for (std::size_t I = 0; I < n2x; ++I) d2_[J * n2x + I] = geometry.depth_m(x2_m_[I], y2_m_[J]);
  node_d_m_.resize(nodes());
  for (std::size_t j = 0; j < ny(); ++j)
    for (std::size_t i = 0; i < nx(); ++i) node_d_m_[node(i, j)] = depth2(2 * i, 2 * j);

  const double L = scales_.length_m, tol = sampling.step_tolerance_m;
  const std::size_t nu = unknowns();
  unknown_node_.resize(nu);
  area_.resize(nu);
  cv_d_m_.resize(nu);
  cv_xc_m_.resize(nu);
  cv_yc_m_.resize(nu);
  for (std::size_t j = 1; j + 1 < ny(); ++j)
    for (std::size_t i = 1; i + 1 < nx(); ++i) {
      const std::size_t k = (j - 1) * (nx() - 2) + (i - 1);
      unknown_node_[k] = static_cast<std::int32_t>(node(i, j));
      const double xw = x2_m_[2 * i - 1], xe = x2_m_[2 * i + 1];
      const double ys = y2_m_[2 * j - 1], yn = y2_m_[2 * j + 1];
      area_[k] = (xe - xw) * (yn - ys) / (L * L);
      cv_xc_m_[k] = 0.5 * (xw + xe);
      cv_yc_m_[k] = 0.5 * (ys + yn);
      // Mean depth over the control volume: the trapezoid rule on the 3 x 3 samples
      // is exact for bilinear depth; a step inside needs a finer midpoint rule.
      bool step = false;
      for (int r = -1; r <= 1 && !step; ++r) {
        const std::size_t I = 2 * i + r, Jr = 2 * j + r;
        step = kink(ys, y_m_[j], yn, depth2(I, 2 * j - 1), depth2(I, 2 * j), depth2(I, 2 * j + 1)) > tol ||
               kink(xw, x_m_[i], xe, depth2(2 * i - 1, Jr), depth2(2 * i, Jr), depth2(2 * i + 1, Jr)) > tol;
      }
      double mean = 0;
      if (!step) {
        const double wx[3] = {0.5 * (x_m_[i] - xw), 0.5 * (xe - xw), 0.5 * (xe - x_m_[i])};
        const double wy[3] = {0.5 * (y_m_[j] - ys), 0.5 * (yn - ys), 0.5 * (yn - y_m_[j])};
        for (int b = 0; b < 3; ++b)
          for (int a = 0; a < 3; ++a) mean += wx[a] * wy[b] * depth2(2 * i - 1 + a, 2 * j - 1 + b);
        mean /= (xe - xw) * (yn - ys);
      } else {
        const int m = std::max(1, sampling.volume_samples);
        for (int b = 0; b < m; ++b)
          for (int a = 0; a < m; ++a)
            mean += geometry.depth_m(xw + (a + 0.5) * (xe - xw) / m, ys + (b + 0.5) * (yn - ys) / m);
        mean /= m * m;
      }
      cv_d_m_[k] = mean;
    }

  for (bool x_faces : {true, false}) {
    FaceSet all;
    build_faces(all, x_faces, geometry, disk, sampling);
    compact(all, x_faces ? fx_ : fy_, x_faces);
  }
  set_team(nullptr);
  node_h_m_.assign(nodes(), 0.0);
  cv_h_m_.assign(nu, 0.0);
  cv_H_.assign(nu, 0.0);
  ph0_.assign(nu, 0.0);
}

void Level::build_faces(FaceSet& fs, bool x_faces, const RecessMap& geometry,
                        const DiskMotion& disk, const SamplingOptions& sampling) {
  const double L = scales_.length_m, tol = sampling.step_tolerance_m;
  const int ms = std::max(1, sampling.series_samples), mt = std::max(1, sampling.parallel_samples);
  // x faces join (i, j)-(i+1, j) for interior rows j; y faces join (i, j)-(i, j+1) for
  // interior columns i. "s" runs along the face normal (a to b), "t" along the face.
  const std::size_t n_s = x_faces ? nx() - 1 : ny() - 1;  // faces along a line
  const std::size_t n_t = x_faces ? ny() - 2 : nx() - 2;  // lines
  const std::vector<double>& cs = x_faces ? x_m_ : y_m_;
  const std::vector<double>& ct = x_faces ? y_m_ : x_m_;
  const std::vector<double>& c2t = x_faces ? y2_m_ : x2_m_;
  auto d2 = [&](std::size_t S, std::size_t T) { return x_faces ? depth2(S, T) : depth2(T, S); };
  auto point = [&](double s, double t, double& x, double& y) {
    x = x_faces ? s : t;
    y = x_faces ? t : s;
  };

  // Most faces are one strip of one segment; reserve for that and a margin of steps.
  const std::size_t nf = n_s * n_t;
  for (auto* v : {&fs.node_a, &fs.node_b, &fs.unk_a, &fs.unk_b}) v->reserve(nf);
  for (auto* v : {&fs.len, &fs.dist, &fs.lambda}) v->reserve(nf);
  fs.strip_begin.reserve(nf + 1);
  fs.strip_w.reserve(nf + nf / 16);
  fs.seg_begin.reserve(nf + nf / 16 + 1);
  for (auto* v : {&fs.seg_w, &fs.seg_s, &fs.seg_x_m, &fs.seg_y_m, &fs.seg_d_m}) v->reserve(nf + nf / 8);
  fs.strip_begin.push_back(0);
  fs.seg_begin.push_back(0);
  std::vector<double> sd(ms), ss(ms), sb(ms + 1);
  auto body = [&](std::size_t ls, std::size_t lt) {
      const std::size_t a = x_faces ? node(ls, lt) : node(lt, ls);
      const std::size_t b = x_faces ? node(ls + 1, lt) : node(lt, ls + 1);
      fs.node_a.push_back(static_cast<std::int32_t>(a));
      fs.node_b.push_back(static_cast<std::int32_t>(b));
      auto unk = [&](std::size_t i, std::size_t j) -> std::int32_t {
        if (i == 0 || j == 0 || i + 1 == nx() || j + 1 == ny()) return -1;
        return static_cast<std::int32_t>((j - 1) * (nx() - 2) + (i - 1));
      };
      fs.unk_a.push_back(x_faces ? unk(ls, lt) : unk(lt, ls));
      fs.unk_b.push_back(x_faces ? unk(ls + 1, lt) : unk(lt, ls + 1));
      const double s0 = cs[ls], s1 = cs[ls + 1];
      const double t0 = c2t[2 * lt - 1], t1 = c2t[2 * lt + 1], tn = ct[lt];
      fs.len.push_back((t1 - t0) / L);
      fs.dist.push_back((s1 - s0) / L);
      double xm, ym;
      point(0.5 * (s0 + s1), tn, xm, ym);
      const Velocity2 v = disk_velocity(disk, length_m_, xm, ym);
      fs.lambda.push_back(scales_.lambda_per_speed * (x_faces ? v.u_m_s : v.v_m_s));

      auto add_segment = [&](double w, double s, double x, double y, double d) {
        fs.seg_w.push_back(w);
        fs.seg_s.push_back(s);
        fs.seg_x_m.push_back(x);
        fs.seg_y_m.push_back(y);
        fs.seg_d_m.push_back(d);
      };
      if (sampling.cml_face_line) {
        // The face line at the midpoint between the nodes, across the control volume.
        double x0, y0, x1, y1;
        point(0.5 * (s0 + s1), t0, x0, y0);
        point(0.5 * (s0 + s1), t1, x1, y1);
        const FaceLineDepths fl =
            cml_face_line(geometry, x0, y0, x1, y1, x_faces ? kCmlXFaceSamples : kCmlYFaceSamples);
        const double c = fl.deep_fraction();
        if (fl.level()) {
          fs.strip_w.push_back(1.0);
          add_segment(1.0, 0.5, xm, ym, fl.mean_m);
          fs.seg_begin.push_back(static_cast<std::uint32_t>(fs.seg_w.size()));
        } else {
          ++fs.step_faces;
          for (const auto& [w, d] : {std::pair{c, fl.max_m}, std::pair{1 - c, fl.min_m}}) {
            fs.strip_w.push_back(w);
            add_segment(1.0, 0.5, xm, ym, d);
            fs.seg_begin.push_back(static_cast<std::uint32_t>(fs.seg_w.size()));
          }
        }
        fs.strip_begin.push_back(static_cast<std::uint32_t>(fs.strip_w.size()));
        return;
      }
      bool step = false;
      for (int r = 0; r < 3 && !step; ++r) {
        const std::size_t S = 2 * ls + r, T = 2 * lt - 1 + r;
        step = kink(s0, 0.5 * (s0 + s1), s1, d2(2 * ls, T), d2(2 * ls + 1, T), d2(2 * ls + 2, T)) > tol ||
               kink(t0, tn, t1, d2(S, 2 * lt - 1), d2(S, 2 * lt), d2(S, 2 * lt + 1)) > tol;
      }
      if (!step) {
        fs.strip_w.push_back(1.0);
        add_segment(1.0, 0.5, xm, ym, d2(2 * ls + 1, 2 * lt));
        fs.seg_begin.push_back(static_cast<std::uint32_t>(fs.seg_w.size()));
      } else {
        ++fs.step_faces;
        const std::size_t first_strip = fs.strip_w.size();
        for (int it = 0; it < mt; ++it) {
          const double t = t0 + (it + 0.5) * (t1 - t0) / mt;
          auto depth_at = [&](double sf) {
            double x, y;
            point(s0 + sf * (s1 - s0), t, x, y);
            return geometry.depth_m(x, y);
          };
          for (int is = 0; is < ms; ++is) {
            ss[is] = (is + 0.5) / ms;
            sd[is] = depth_at(ss[is]);
            sb[is] = double(is) / ms;
          }
          sb[ms] = 1.0;
          // A sharp step between two samples is located by bisection, so the covered
          // fractions are right to 1/(16 ms) of the face distance; a ramp (a wall
          // profile: intermediate depths) keeps the midpoint.
          for (int q = 0; q + 1 < ms; ++q) {
            if (sampling.same_level(sd[q], sd[q + 1])) continue;
            double lo = ss[q], hi = ss[q + 1];
            bool sharp = true;
            for (int b = 0; b < 4 && sharp; ++b) {
              const double mid = 0.5 * (lo + hi), dm = depth_at(mid);
              if (sampling.same_level(dm, sd[q])) lo = mid;
              else if (sampling.same_level(dm, sd[q + 1])) hi = mid;
              else sharp = false;
            }
            if (sharp) sb[q + 1] = 0.5 * (lo + hi);
          }
          // Merge runs of equal depth: the series sum only needs distinct levels.
          const std::size_t seg0 = fs.seg_w.size();
          for (int is = 0; is < ms;) {
            int ie = is + 1;
            while (ie < ms && sampling.same_level(sd[ie], sd[is])) ++ie;
            double dm = 0;
            for (int q = is; q < ie; ++q) dm += sd[q] * (sb[q + 1] - sb[q]);
            const double w = sb[ie] - sb[is], sm = 0.5 * (sb[is] + sb[ie]);
            double x, y;
            point(s0 + sm * (s1 - s0), t, x, y);
            add_segment(w, sm, x, y, dm / w);
            is = ie;
          }
          // Merge with the previous strip of this face when the two are the same chain.
          const std::size_t prev = fs.strip_w.size();
          bool merged = false;
          if (prev > first_strip) {
            const std::size_t p0 = fs.seg_begin[prev - 1], p1 = fs.seg_begin[prev];
            if (p1 - p0 == fs.seg_w.size() - seg0) {
              bool same = true;
              for (std::size_t q = 0; q < p1 - p0 && same; ++q)
                same = std::fabs(fs.seg_w[p0 + q] - fs.seg_w[seg0 + q]) < 1e-12 &&
                       sampling.same_level(fs.seg_d_m[p0 + q], fs.seg_d_m[seg0 + q]);
              if (same) {
                const double wp = fs.strip_w.back(), wn = 1.0 / mt, f = wn / (wp + wn);
                for (std::size_t q = 0; q < p1 - p0; ++q) {
                  fs.seg_x_m[p0 + q] += f * (fs.seg_x_m[seg0 + q] - fs.seg_x_m[p0 + q]);
                  fs.seg_y_m[p0 + q] += f * (fs.seg_y_m[seg0 + q] - fs.seg_y_m[p0 + q]);
                  fs.seg_d_m[p0 + q] += f * (fs.seg_d_m[seg0 + q] - fs.seg_d_m[p0 + q]);
                }
                fs.strip_w.back() += wn;
                for (auto* v : {&fs.seg_w, &fs.seg_s, &fs.seg_x_m, &fs.seg_y_m, &fs.seg_d_m}) v->resize(seg0);
                merged = true;
              }
            }
          }
          if (!merged) {
            fs.strip_w.push_back(1.0 / mt);
            fs.seg_begin.push_back(static_cast<std::uint32_t>(fs.seg_w.size()));
          }
        }
      }
      fs.strip_begin.push_back(static_cast<std::uint32_t>(fs.strip_w.size()));
  };
  // Row by row (j outer) in both families, so the accumulation walks memory in order.
  if (x_faces) {
    for (std::size_t lt = 1; lt <= n_t; ++lt)
      for (std::size_t ls = 0; ls < n_s; ++ls) body(ls, lt);
  } else {
    for (std::size_t ls = 0; ls < n_s; ++ls)
      for (std::size_t lt = 1; lt <= n_t; ++lt) body(ls, lt);
  }
  const std::size_t nseg = fs.seg_w.size();
  for (auto* v : {&fs.seg_h_m, &fs.seg_H, &fs.seg_D, &fs.seg_Q, &fs.seg_dQ}) v->assign(nseg, 0.0);
}

namespace {
[[noreturn]] void throw_contact(double x, double y, double h) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "Reynolds: the spacing is not positive at x = %.6g m, y = %.6g m (h = %.4g m): "
                "the film has closed; raise the flying height, or set [solver] spacing_floor_m "
                "to solve with a floored spacing",
                x, y, h);
  throw ConvergenceError(buf, {});
}
}  // namespace

void Level::compact(FaceSet& all, Faces& out, bool x_faces) {
  const std::size_t nf = all.faces();
  out.rows = x_faces ? ny() - 2 : ny() - 1;
  out.per_row = x_faces ? nx() - 1 : nx() - 2;
  for (auto* v : {&out.len, &out.inv_dist, &out.lambda, &out.x_m, &out.y_m, &out.d_m, &out.s}) v->resize(nf);
  FaceSet& st = out.steps;
  st.strip_begin.assign(1, 0);
  st.seg_begin.assign(1, 0);
  for (std::size_t f = 0; f < nf; ++f) {
    out.len[f] = all.len[f];
    out.inv_dist[f] = 1.0 / all.dist[f];
    out.lambda[f] = all.lambda[f];
    const std::uint32_t s0 = all.strip_begin[f], s1 = all.strip_begin[f + 1];
    const std::uint32_t k0 = all.seg_begin[s0];
    out.x_m[f] = all.seg_x_m[k0];
    out.y_m[f] = all.seg_y_m[k0];
    out.d_m[f] = all.seg_d_m[k0];
    out.s[f] = all.seg_s[k0];
    const bool simple = s1 == s0 + 1 && all.seg_begin[s0 + 1] == k0 + 1 && all.strip_w[s0] == 1.0 &&
                        all.seg_w[k0] == 1.0;
    if (simple) continue;
    out.step_face.push_back(static_cast<std::uint32_t>(f));
    st.node_a.push_back(all.node_a[f]);
    st.node_b.push_back(all.node_b[f]);
    st.len.push_back(all.len[f]);
    st.dist.push_back(all.dist[f]);
    st.lambda.push_back(all.lambda[f]);
    for (std::uint32_t q = s0; q < s1; ++q) {
      st.strip_w.push_back(all.strip_w[q]);
      for (std::uint32_t k = all.seg_begin[q]; k < all.seg_begin[q + 1]; ++k) {
        st.seg_w.push_back(all.seg_w[k]);
        st.seg_s.push_back(all.seg_s[k]);
        st.seg_x_m.push_back(all.seg_x_m[k]);
        st.seg_y_m.push_back(all.seg_y_m[k]);
        st.seg_d_m.push_back(all.seg_d_m[k]);
      }
      st.seg_begin.push_back(static_cast<std::uint32_t>(st.seg_w.size()));
    }
    st.strip_begin.push_back(static_cast<std::uint32_t>(st.strip_w.size()));
  }
  st.step_faces = out.step_face.size();
  for (auto* v : {&out.h_m, &out.H}) v->assign(nf, 0.0);
  for (auto* v : {&st.seg_h_m, &st.seg_H, &st.seg_D, &st.seg_Q, &st.seg_dQ}) v->assign(st.segments(), 0.0);
  for (auto* v : {&out.step_flux, &out.step_dfa, &out.step_dfb}) v->assign(st.step_faces, 0.0);
}

void Level::set_team(Team* team) {
  team_ = team;
  const std::size_t parts = team ? std::size_t(team->parts()) : 1;
  row_buf_.assign(parts * kRowBufRows * nx(), 0.0);
  if (team) team->reserve_blocks(nodes());
}

namespace {

// Runs fn(begin, end) over [0, n) on the team, or on this thread.
template <class F>
void parallel(Team* team, std::size_t n, const F& fn) {
  if (team && team->size() > 1)
    team->for_each(n, fn);
  else if (n > 0)
    fn(std::size_t(0), n);
}

}  // namespace

void Level::spacing_of(Faces& fs, const Attitude& a, std::span<const double> z, double floor_m) {
  const double L = length_m_, inv_h = 1.0 / scales_.h_ref_m;
  const std::size_t nf = fs.faces();
  const std::size_t nx_ = nx();
  const bool x_faces = &fs == &fx_;
  // Per face: its node a (x faces (i, j)-(i+1, j), y faces (i, j)-(i, j+1)).
  auto node_a = [&](std::size_t f) {
    const std::size_t r = f / fs.per_row, c = f % fs.per_row;
    return x_faces ? (r + 1) * nx_ + c : r * nx_ + c + 1;
  };
  const std::size_t db = x_faces ? 1 : nx_;  // node b - node a
  std::atomic<bool> bad{false};
  parallel(team_, nf, [&](std::size_t f0, std::size_t f1) {
    bool any = false;
    for (std::size_t f = f0; f < f1; ++f) {
      double zd = 0;
      if (!z.empty()) {
        const std::size_t na = node_a(f);
        zd = z[na] + fs.s[f] * (z[na + db] - z[na]);
      }
      const double h = a.plane_spacing_m(L, fs.x_m[f], fs.y_m[f]) + fs.d_m[f] - zd;
      any = any || !(h > floor_m);
      fs.h_m[f] = h;
      fs.H[f] = h * inv_h;
    }
    if (any) bad.store(true);
  });
  // Stepped faces' segments: on this thread (the smallest spacing kept in a local, not
  // stored through the member at every segment).
  FaceSet& st = fs.steps;
  double seg_min = min_seg_h_m_;
  for (std::size_t q = 0; q < st.step_faces; ++q) {
    const double za = z.empty() ? 0.0 : z[st.node_a[q]], zb = z.empty() ? 0.0 : z[st.node_b[q]];
    for (std::uint32_t r = st.strip_begin[q]; r < st.strip_begin[q + 1]; ++r)
      for (std::uint32_t k = st.seg_begin[r]; k < st.seg_begin[r + 1]; ++k) {
        double h = a.plane_spacing_m(L, st.seg_x_m[k], st.seg_y_m[k]) + st.seg_d_m[k] - (za + st.seg_s[k] * (zb - za));
        if (!(h > floor_m)) {
          if (floor_m > 0 && std::isfinite(h)) h = floor_m;
          else throw_contact(st.seg_x_m[k], st.seg_y_m[k], h);
        }
        seg_min = std::min(seg_min, h);
        st.seg_h_m[k] = h;
        st.seg_H[k] = h * inv_h;
      }
  }
  min_seg_h_m_ = seg_min;
  if (bad.load()) {
    // Raise to the floor, or say where the film closed (first such face).
    for (std::size_t f = 0; f < nf; ++f) {
      double h = fs.h_m[f];
      if (h > floor_m) continue;
      if (floor_m > 0 && std::isfinite(h)) h = floor_m;
      else throw_contact(fs.x_m[f], fs.y_m[f], h);
      fs.h_m[f] = h;
      fs.H[f] = h * inv_h;
    }
  }
  double m = min_seg_h_m_;
  for (std::size_t f = 0; f < nf; ++f) m = std::min(m, fs.h_m[f]);
  min_seg_h_m_ = m;
}

void Level::set_spacing(const Attitude& a, std::span<const double> z, double floor_m) {
  if (!z.empty() && z.size() != nodes())
    throw std::invalid_argument("Reynolds: z_disk_m has " + std::to_string(z.size()) +
                                " values, the grid has " + std::to_string(nodes()) + " nodes");
  const double L = length_m_;
  min_seg_h_m_ = INFINITY;
  spacing_of(fx_, a, z, floor_m);
  spacing_of(fy_, a, z, floor_m);
  for (std::size_t j = 0; j < ny(); ++j)
    for (std::size_t i = 0; i < nx(); ++i) {
      const std::size_t n = node(i, j);
      node_h_m_[n] = a.plane_spacing_m(L, x_m_[i], y_m_[j]) + node_d_m_[n] - (z.empty() ? 0.0 : z[n]);
      if (!std::isfinite(node_h_m_[n])) throw_contact(x_m_[i], y_m_[j], node_h_m_[n]);
    }
  for (std::size_t k = 0; k < unknowns(); ++k) {
    const std::size_t n = unknown_node_[k];
    double h = a.plane_spacing_m(L, cv_xc_m_[k], cv_yc_m_[k]) + cv_d_m_[k] - (z.empty() ? 0.0 : z[n]);
    if (!(h > floor_m)) {
      if (floor_m > 0 && std::isfinite(h)) h = floor_m;
      else throw_contact(cv_xc_m_[k], cv_yc_m_[k], h);
    }
    cv_h_m_[k] = h;
    cv_H_[k] = h / scales_.h_ref_m;
  }
}

void Level::set_transient(double dt_s, std::span<const double> ph_previous) {
  if (dt_s <= 0) {
    mass_per_area_ = 0;
    return;
  }
  if (ph_previous.size() != nodes())
    throw std::invalid_argument("Reynolds: Transient::ph_previous has " + std::to_string(ph_previous.size()) +
                                " values, the grid has " + std::to_string(nodes()) + " nodes");
  mass_per_area_ = scales_.sigma_s / dt_s;
  const double s = 1.0 / (scales_.p_a * scales_.h_ref_m);
  for (std::size_t k = 0; k < unknowns(); ++k) ph0_[k] = ph_previous[unknown_node_[k]] * s;
}

template <bool kJacobian>
void Level::step_fluxes(Faces& fs, const double* P, std::size_t begin, std::size_t end) const {
  const FaceSet& st = fs.steps;
  const double* H = st.seg_H.data();
  const double* Q = st.seg_Q.data();
  const double* dQ = st.seg_dQ.data();
  const double* Dn = st.seg_D.data();
  for (std::size_t f = begin; f < end; ++f) {
    const double Pa = P[st.node_a[f]], Pb = P[st.node_b[f]], Pf = 0.5 * (Pa + Pb);
    const double lam = st.lambda[f], inv_dist = 1.0 / st.dist[f];
    double flux = 0, dfa = 0, dfb = 0;
    for (std::uint32_t s = st.strip_begin[f]; s < st.strip_begin[f + 1]; ++s) {
      const std::uint32_t k0 = st.seg_begin[s], k1 = st.seg_begin[s + 1];
      double G0, dG0 = 0, Hs, dHs = 0;
      if (k1 == k0 + 1) {
        const double h = H[k0], h3 = h * h * h;
        G0 = Q[k0] * Pf * h3;
        if constexpr (kJacobian) dG0 = h3 * (Q[k0] + Dn[k0] * dQ[k0]);
        Hs = h;
      } else {
        // Segments in series: resistances add; the Couette term of the chain is the
        // resistance-weighted mean spacing (constant mass flux through the chain).
        double S1 = 0, S2 = 0, dS1 = 0, dS2 = 0;
        for (std::uint32_t k = k0; k < k1; ++k) {
          const double h = H[k], h3 = h * h * h;
          const double iG = 1.0 / (Q[k] * Pf * h3);
          const double t = st.seg_w[k] * iG;
          S1 += t;
          S2 += t * h;
          if constexpr (kJacobian) {
            const double u = t * iG * h3 * (Q[k] + Dn[k] * dQ[k]);
            dS1 -= u;
            dS2 -= u * h;
          }
        }
        G0 = 1.0 / S1;
        Hs = S2 * G0;
        if constexpr (kJacobian) {
          dG0 = -dS1 * G0 * G0;
          dHs = (dS2 - Hs * dS1) * G0;
        }
      }
      const double G = G0 * inv_dist, F = lam * Hs;
      const double Pe = F / G;
      const double w = st.strip_w[s];
      if constexpr (kJacobian) {
        const BernoulliValue b = bernoulli(Pe);
        const double GB = G * b.B;
        flux += w * (F * Pa + GB * (Pa - Pb));
        const double dG = dG0 * inv_dist, dF = lam * dHs;
        const double dGB = dG * (b.B - Pe * b.dB) + b.dB * dF;
        const double dPf = dF * Pa + dGB * (Pa - Pb);
        dfa += w * (F + GB + 0.5 * dPf);
        dfb += w * (-GB + 0.5 * dPf);
      } else {
        flux += w * (F * Pa + G * bernoulli_value(Pe) * (Pa - Pb));
      }
    }
    fs.step_flux[f] = flux;
    if constexpr (kJacobian) {
      fs.step_dfa[f] = dfa;
      fs.step_dfb[f] = dfb;
    }
  }
}

namespace {

// Flux through n faces of one segment (a row of the grid), and with kJacobian its
// derivatives by the pressures of the two nodes, per unit face length. Branch-free,
// so that it vectorises; an AVX2 clone is picked at load time where the processor has
// it (4 lanes instead of SSE2's 2; no FMA, so both give the same bits).
template <bool kJacobian>
__attribute__((target_clones("avx2", "default"))) void face_row(std::size_t n, const double* __restrict Pa, const double* __restrict Pb, const double* __restrict H,
              const double* __restrict Q, const double* __restrict dQ, const double* __restrict D,
              const double* __restrict lam, const double* __restrict inv_dist, double* __restrict flux,
              double* __restrict dfa, double* __restrict dfb) {
  for (std::size_t i = 0; i < n; ++i) {
    const double pa = Pa[i], pb = Pb[i], pf = 0.5 * (pa + pb);
    const double h = H[i], h3 = h * h * h;
    const double G = Q[i] * pf * h3 * inv_dist[i], F = lam[i] * h;
    const double Pe = F / G;
    if constexpr (kJacobian) {
      double B, dB;
      bernoulli_fast(Pe, B, dB);
      const double GB = G * B;
      flux[i] = F * pa + GB * (pa - pb);
      const double dG = h3 * (Q[i] + D[i] * dQ[i]) * inv_dist[i];
      const double dPf = dG * (B - Pe * dB) * (pa - pb);
      dfa[i] = F + GB + 0.5 * dPf;
      dfb[i] = -GB + 0.5 * dPf;
    } else {
      flux[i] = F * pa + G * bernoulli_fast_value(Pe) * (pa - pb);
    }
  }
}

// The stepped faces of [f0, f0 + n) replace the per-face values just computed.
template <bool kJacobian>
void patch_steps(const Faces& fs, std::size_t f0, std::size_t n, double* flux, double* dfa, double* dfb) {
  const auto& sf = fs.step_face;
  auto it = std::lower_bound(sf.begin(), sf.end(), static_cast<std::uint32_t>(f0));
  for (; it != sf.end() && *it < f0 + n; ++it) {
    const std::size_t q = std::size_t(it - sf.begin()), i = *it - f0;
    flux[i] = fs.step_flux[q];
    if constexpr (kJacobian) {
      dfa[i] = fs.step_dfa[q];
      dfb[i] = fs.step_dfb[q];
    }
  }
}

}  // namespace

// Node rows [j0, j1) (1 <= j < ny - 1): their residuals and Jacobian rows, from the
// x faces of the row and the y faces below and above it. `buf` holds kRowBufRows nx doubles.
template <bool kJacobian>
void Level::rows(const double* P, double* R, Stencil5* J, std::size_t j0, std::size_t j1, double* buf,
                 const SlipModel& slip) const {
  const std::size_t nx_ = nx(), ny_ = ny(), n1 = nx_ - 2;
  double* xf = buf;                 // x faces of the row: flux, dfa, dfb (nx - 1 each)
  double* xa = buf + nx_;
  double* xb = buf + 2 * nx_;
  double* yf[2] = {buf + 3 * nx_, buf + 6 * nx_};  // y faces below / above: flux, dfa, dfb (nx - 2 each)
  double* D = buf + 9 * nx_;  // one row of faces: D, Qbar, dQbar/dD
  double* Q = buf + 10 * nx_;
  double* dQ = buf + 11 * nx_;
  const double D0 = scales_.D0;
  // The faces [f0, f0 + n) between nodes pa[i] and pb[i]: D and the slip model's flow
  // factor row by row, so that they stay in cache for the fluxes (one call per row:
  // plugins vectorise over the span), then the fluxes.
  auto face_fluxes = [&](const Faces& fs, std::size_t f0, std::size_t n, const double* pa, const double* pb,
                         double* out) {
    const double* H = fs.H.data() + f0;
    for (std::size_t i = 0; i < n; ++i) D[i] = D0 * 0.5 * (pa[i] + pb[i]) * H[i];
    slip.flow_factor(std::span<const double>(D, n), std::span<const double>(fs.h_m.data() + f0, n),
                     std::span<double>(Q, n), kJacobian ? std::span<double>(dQ, n) : std::span<double>());
    face_row<kJacobian>(n, pa, pb, H, Q, dQ, D, fs.lambda.data() + f0, fs.inv_dist.data() + f0, out, out + nx_,
                        out + 2 * nx_);
    patch_steps<kJacobian>(fs, f0, n, out, out + nx_, out + 2 * nx_);
  };
  auto y_row = [&](std::size_t jf, double* out) {
    face_fluxes(fy_, jf * n1, n1, P + jf * nx_ + 1, P + (jf + 1) * nx_ + 1, out);
  };
  int below = 0;
  y_row(j0 - 1, yf[below]);
  const double m0 = mass_per_area_;
  for (std::size_t j = j0; j < j1; ++j) {
    // x faces of node row j: face i joins nodes i and i + 1.
    face_fluxes(fx_, (j - 1) * (nx_ - 1), nx_ - 1, P + j * nx_, P + j * nx_ + 1, xf);
    const int above = 1 - below;
    y_row(j, yf[above]);
    const double* lx = fx_.len.data() + (j - 1) * (nx_ - 1);
    const double* ls = fy_.len.data() + (j - 1) * n1;  // faces below row j
    const double* ln = fy_.len.data() + j * n1;        // faces above
    const double *sf = yf[below], *sa = yf[below] + nx_, *sb = yf[below] + 2 * nx_;
    const double *nf = yf[above], *na = yf[above] + nx_, *nb = yf[above] + 2 * nx_;
    const std::size_t kr = (j - 1) * n1;
    const bool south = j > 1, north = j + 2 < ny_;
    for (std::size_t q = 0; q < n1; ++q) {
      // Node i = q + 1: x face q to its west, q + 1 to its east.
      const std::size_t k = kr + q;
      R[k] = (lx[q + 1] * xf[q + 1] - lx[q] * xf[q]) + (ln[q] * nf[q] - ls[q] * sf[q]);
      if constexpr (kJacobian) {
        J->C[k] = (lx[q + 1] * xa[q + 1] - lx[q] * xb[q]) + (ln[q] * na[q] - ls[q] * sb[q]);
        J->E[k] = q + 1 < n1 ? lx[q + 1] * xb[q + 1] : 0.0;
        J->W[k] = q > 0 ? -lx[q] * xa[q] : 0.0;
        J->N[k] = north ? ln[q] * nb[q] : 0.0;
        J->S[k] = south ? -ls[q] * sa[q] : 0.0;
      }
    }
    if (m0 > 0) {
      const double* area = area_.data() + kr;
      const double* H = cv_H_.data() + kr;
      const double* ph0 = ph0_.data() + kr;
      const double* Pr = P + j * nx_ + 1;
      for (std::size_t q = 0; q < n1; ++q) {
        const double m = m0 * area[q];
        R[kr + q] += m * (Pr[q] * H[q] - ph0[q]);
        if constexpr (kJacobian) J->C[kr + q] += m * H[q];
      }
    }
    if (!source_.empty())
      for (std::size_t q = 0; q < n1; ++q) R[kr + q] -= source_[kr + q];
    below = above;
  }
}

void Level::evaluate(std::span<const double> P, std::span<double> R, Stencil5* J,
                     const SlipModel& slip) {
  const double D0 = scales_.D0;
  const double* p = P.data();
  const std::size_t nx_ = nx();
  // The stepped faces first, per segment (their fluxes replace the per-face ones in
  // rows(), which evaluates the slip model on the other faces row by row), split over
  // the team by faces: a run of faces owns a contiguous run of segments (the CML femto
  // at 257^2 has 10,000 such faces with 84,000 segments, ~10 % of a time step).
  for (Faces* fs : {&fx_, &fy_}) {
    FaceSet& st = fs->steps;
    if (st.step_faces == 0) continue;
    parallel(team_, st.step_faces, [&](std::size_t q0, std::size_t q1) {
      for (std::size_t q = q0; q < q1; ++q) {
        const double Pf = 0.5 * (p[st.node_a[q]] + p[st.node_b[q]]);
        for (std::uint32_t s = st.strip_begin[q]; s < st.strip_begin[q + 1]; ++s)
          for (std::uint32_t k = st.seg_begin[s]; k < st.seg_begin[s + 1]; ++k) st.seg_D[k] = D0 * Pf * st.seg_H[k];
      }
      const std::size_t k0 = st.seg_begin[st.strip_begin[q0]], n = st.seg_begin[st.strip_begin[q1]] - k0;
      slip.flow_factor(std::span<const double>(st.seg_D.data() + k0, n), std::span<const double>(st.seg_h_m.data() + k0, n),
                       std::span<double>(st.seg_Q.data() + k0, n),
                       J ? std::span<double>(st.seg_dQ.data() + k0, n) : std::span<double>());
      if (J)
        step_fluxes<true>(*fs, p, q0, q1);
      else
        step_fluxes<false>(*fs, p, q0, q1);
    });
  }
  const std::size_t rows_ = ny() - 2;
  const std::size_t parts = team_ ? std::size_t(team_->parts()) : 1;
  auto body = [&](int t) {
    const auto [b, e] = Team::part(rows_, t, int(parts));
    if (b == e) return;
    double* buf = row_buf_.data() + std::size_t(t) * kRowBufRows * nx_;
    if (J)
      this->rows<true>(p, R.data(), J, b + 1, e + 1, buf, slip);
    else
      this->rows<false>(p, R.data(), J, b + 1, e + 1, buf, slip);
  };
  if (parts > 1)
    team_->run(body);
  else
    body(0);
}

}  // namespace hdisim::reynolds
