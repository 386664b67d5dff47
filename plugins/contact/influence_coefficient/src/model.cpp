#include "ic_contact/model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace hdisim::ic {

namespace {

constexpr double kStateVersion = 1;
constexpr double kRoughnessReach = 5;  // roughness above the mean plane, in RMS, that a patch allows for

bool uniform_steps(std::span<const double> v) {
  const double step = (v.back() - v.front()) / double(v.size() - 1);
  for (std::size_t k = 1; k < v.size(); ++k)
    if (std::fabs(v[k] - v[k - 1] - step) > 1e-6 * step) return false;
  return true;
}

// Cells [o, o + n) of size d on the lattice from `origin` covering [lo, hi], within
// the `total` cells that fit in the domain, at most `max_cells` (coarsening d when
// needed).
void lattice_range(double origin, double domain, double lo, double hi, std::size_t max_cells, double& d,
                   long& o, std::size_t& n) {
  for (;;) {
    const long total = std::max(1L, long(std::floor(domain / d * (1 + 1e-12))));
    long first = std::clamp(long(std::floor((lo - origin) / d * (1 + 1e-12))), 0L, total - 1);
    long end = std::clamp(long(std::ceil((hi - origin) / d * (1 - 1e-12))), first + 1, total);
    const std::size_t count = std::size_t(end - first);
    if (count > max_cells) {
      d *= double(count) / double(max_cells) * (1 + 1e-9);
      continue;
    }
    o = first;
    n = count;
    return;
  }
}

}  // namespace

double combined_modulus(double e1, double nu1, double e2, double nu2) {
  return 1.0 / ((1 - nu1 * nu1) / e1 + (1 - nu2 * nu2) / e2);
}

InfluenceCoefficientContact::InfluenceCoefficientContact(const ModelOptions& o)
    : o_(o),
      rough_(o.roughness_rms_m, o.roughness_correlation_m, o.roughness_seed, o.roughness_modes),
      rough_margin_(kRoughnessReach * o.roughness_rms_m) {
  if (!(o.e_star_Pa > 0)) throw std::invalid_argument("influence_coefficient: the combined modulus must be > 0");
}

InfluenceCoefficientContact::~InfluenceCoefficientContact() = default;

void InfluenceCoefficientContact::bind(const SurfaceGrid& grid) {
  if (grid.nx < 2 || grid.ny < 2 || grid.x_m.size() != grid.nx || grid.y_m.size() != grid.ny ||
      grid.area_m2.size() != grid.size())
    throw std::invalid_argument("influence_coefficient: needs a tensor grid of at least 2 x 2 nodes with an area "
                                "per node, got " + std::to_string(grid.nx) + " x " + std::to_string(grid.ny));
  grid_ = grid;
  uniform_ = uniform_steps(grid.x_m) && uniform_steps(grid.y_m);
  layout_.reset();
  elastic_.reset();
  auto_dx_ = auto_dy_ = 0;
  node_force_.assign(grid.size(), 0.0);
  if (!uniform_) return;  // the patch is laid out where contact appears
  PatchLayout l;
  l.on_nodes = true;
  l.nx = grid.nx;
  l.ny = grid.ny;
  l.dx_m = (grid.x_m.back() - grid.x_m.front()) / double(grid.nx - 1);
  l.dy_m = (grid.y_m.back() - grid.y_m.front()) / double(grid.ny - 1);
  l.x0_m = grid.x_m.front() - 0.5 * l.dx_m;
  l.y0_m = grid.y_m.front() - 0.5 * l.dy_m;
  lay_out(l, nullptr, nullptr);
}

void InfluenceCoefficientContact::lay_out(const PatchLayout& l, const ElasticPatch* prev,
                                          const PatchLayout* prev_l) {
  auto e = std::make_unique<ElasticPatch>(l.nx, l.ny, l.dx_m, l.dy_m, o_.e_star_Pa, o_.planning, o_.fft_threads);
  std::vector<double> xs(l.nx), ys(l.ny);
  for (std::size_t i = 0; i < l.nx; ++i) xs[i] = l.x0_m + (double(i) + 0.5) * l.dx_m;
  for (std::size_t j = 0; j < l.ny; ++j) ys[j] = l.y0_m + (double(j) + 0.5) * l.dy_m;
  rough_cells_.assign(l.nx * l.ny, 0.0);
  rough_.fill(xs, ys, rough_cells_);
  gap_cells_.assign(l.nx * l.ny, 0.0);
  force_cells_.assign(l.nx * l.ny, 0.0);
  if (!l.on_nodes) {
    transfer_ = Transfer2D(Transfer1D(grid_.x_m, l.x0_m, l.dx_m, l.nx), Transfer1D(grid_.y_m, l.y0_m, l.dy_m, l.ny),
                           grid_.nx, grid_.ny);
    sampler_ = GapSampler(grid_.x_m, grid_.y_m, xs, ys);
  }
  // Warm start: the previous patch's pressure on the lattice cells both share.
  if (prev && prev_l && !prev_l->on_nodes && prev_l->dx_m == l.dx_m && prev_l->dy_m == l.dy_m) {
    std::vector<double> p(l.nx * l.ny, 0.0);
    const auto pp = prev->pressure_Pa();
    bool any = false;
    for (std::size_t j = 0; j < l.ny; ++j) {
      const long jj = long(j) + l.oy - prev_l->oy;
      if (jj < 0 || jj >= long(prev_l->ny)) continue;
      for (std::size_t i = 0; i < l.nx; ++i) {
        const long ii = long(i) + l.ox - prev_l->ox;
        if (ii < 0 || ii >= long(prev_l->nx)) continue;
        p[j * l.nx + i] = pp[std::size_t(jj) * prev_l->nx + std::size_t(ii)];
        any = any || p[j * l.nx + i] > 0;
      }
    }
    if (any) e->set_pressure(p);
  }
  elastic_ = std::move(e);
  layout_ = l;
  ++builds_;
}

bool InfluenceCoefficientContact::covered(std::size_t i, std::size_t j) const {
  if (!layout_) return false;
  const PatchLayout& l = *layout_;
  if (l.on_nodes) return true;
  const double x0 = grid_.x_m[i == 0 ? 0 : i - 1], x1 = grid_.x_m[std::min(i + 1, grid_.nx - 1)];
  const double y0 = grid_.y_m[j == 0 ? 0 : j - 1], y1 = grid_.y_m[std::min(j + 1, grid_.ny - 1)];
  return x0 >= l.cover_x0 && x1 <= l.cover_x1 && y0 >= l.cover_y0 && y1 <= l.cover_y1;
}

void InfluenceCoefficientContact::build_patch(std::span<const double> h) {
  const auto& x = grid_.x_m;
  const auto& y = grid_.y_m;
  const std::size_t nx = grid_.nx, ny = grid_.ny;
  // Neighbourhoods (one node each way) of the nodes near touching.
  double bx0 = INFINITY, bx1 = -INFINITY, by0 = INFINITY, by1 = -INFINITY, hx = INFINITY, hy = INFINITY;
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      if (!(h[j * nx + i] - o_.offset_m - rough_margin_ < o_.patch_gap_m)) continue;
      const std::size_t im = i == 0 ? 0 : i - 1, ip = std::min(i + 1, nx - 1);
      const std::size_t jm = j == 0 ? 0 : j - 1, jp = std::min(j + 1, ny - 1);
      bx0 = std::min(bx0, x[im]);
      bx1 = std::max(bx1, x[ip]);
      by0 = std::min(by0, y[jm]);
      by1 = std::max(by1, y[jp]);
      hx = std::min({hx, x[ip] - x[i] > 0 ? x[ip] - x[i] : INFINITY, x[i] - x[im] > 0 ? x[i] - x[im] : INFINITY});
      hy = std::min({hy, y[jp] - y[j] > 0 ? y[jp] - y[j] : INFINITY, y[j] - y[jm] > 0 ? y[j] - y[jm] : INFINITY});
    }
  if (!(bx0 <= bx1)) return;  // nothing near touching
  if (auto_dx_ == 0) {
    // The finest air-bearing spacing near the contact; coarsened below if the patch would be too large.
    auto_dx_ = o_.cell_m > 0 ? o_.cell_m : hx;
    auto_dy_ = o_.cell_m > 0 ? o_.cell_m : hy;
  }
  if (auto_dx_ > x.back() - x.front() || auto_dy_ > y.back() - y.front())
    throw std::invalid_argument("influence_coefficient: cell_m = " + std::to_string(o_.cell_m) +
                                " m is larger than the grid (" + std::to_string(x.back() - x.front()) + " x " +
                                std::to_string(y.back() - y.front()) + " m)");
  PatchLayout l;
  const double mx = o_.patch_margin * (bx1 - bx0) + 2 * auto_dx_, my = o_.patch_margin * (by1 - by0) + 2 * auto_dy_;
  l.cover_x0 = std::max(x.front(), bx0 - mx);
  l.cover_x1 = std::min(x.back(), bx1 + mx);
  l.cover_y0 = std::max(y.front(), by0 - my);
  l.cover_y1 = std::min(y.back(), by1 + my);
  double dx = auto_dx_, dy = auto_dy_;
  lattice_range(x.front(), x.back() - x.front(), l.cover_x0, l.cover_x1, o_.patch_max_cells, dx, l.ox, l.nx);
  lattice_range(y.front(), y.back() - y.front(), l.cover_y0, l.cover_y1, o_.patch_max_cells, dy, l.oy, l.ny);
  // A coarsened cell stays coarse: later patches then share this one's lattice.
  auto_dx_ = dx;
  auto_dy_ = dy;
  l.dx_m = dx;
  l.dy_m = dy;
  l.x0_m = x.front() + double(l.ox) * dx;
  l.y0_m = y.front() + double(l.oy) * dy;
  const std::unique_ptr<ElasticPatch> prev = std::move(elastic_);
  const std::optional<PatchLayout> prev_l = layout_;
  lay_out(l, prev.get(), prev_l ? &*prev_l : nullptr);
}

void InfluenceCoefficientContact::clear_fields(std::span<double> out) {
  std::fill(out.begin(), out.end(), 0.0);
  std::fill(node_force_.begin(), node_force_.end(), 0.0);
  if (elastic_ && elastic_->max_pressure_Pa() > 0) {
    std::fill(force_cells_.begin(), force_cells_.end(), 0.0);
    elastic_->set_pressure(force_cells_);
  }
}

ContactReport InfluenceCoefficientContact::pressure(std::span<const double> h, std::span<double> out,
                                                    std::span<double> dp) {
  const std::size_t n = grid_.size();
  if (n == 0) throw std::logic_error("influence_coefficient: pressure() before bind()");
  if (h.size() != n || out.size() != n || (!dp.empty() && dp.size() != n))
    throw std::invalid_argument("influence_coefficient: fields of " + std::to_string(h.size()) + " values for " +
                                std::to_string(n) + " nodes");
  std::fill(dp.begin(), dp.end(), 0.0);  // non-local: the caller differentiates by re-solving

  if (!uniform_) {
    bool possible = false, outside = false;
    for (std::size_t j = 0; j < grid_.ny; ++j)
      for (std::size_t i = 0; i < grid_.nx; ++i)
        if (h[j * grid_.nx + i] - o_.offset_m - rough_margin_ < 0) {
          possible = true;
          if (!covered(i, j)) outside = true;
        }
    if (!possible) {
      clear_fields(out);
      return {};
    }
    if (outside) build_patch(h);
    sampler_.sample(h, gap_cells_);
  } else {
    std::copy(h.begin(), h.end(), gap_cells_.begin());
  }
  for (std::size_t k = 0; k < gap_cells_.size(); ++k) gap_cells_[k] -= o_.offset_m + rough_cells_[k];

  const SolveReport s = elastic_->solve(gap_cells_, o_.solve);
  const PatchLayout& l = *layout_;
  const double cell_area = l.dx_m * l.dy_m;
  const auto p = elastic_->pressure_Pa();
  for (std::size_t k = 0; k < p.size(); ++k) force_cells_[k] = p[k] * cell_area;
  if (l.on_nodes)
    std::copy(force_cells_.begin(), force_cells_.end(), node_force_.begin());
  else
    transfer_.spread(force_cells_, node_force_);
  for (std::size_t k = 0; k < n; ++k) out[k] = node_force_[k] / grid_.area_m2[k];

  ContactReport r;
  r.real_area_m2 = elastic_->contact_area_m2();
  r.max_pressure_Pa = elastic_->max_pressure_Pa();
  r.iterations = s.iterations;
  r.residual = s.residual;
  r.converged = s.converged;
  check_range(r);
  return r;
}

void InfluenceCoefficientContact::check_range(ContactReport& r) const {
  const PatchLayout& l = *layout_;
  const auto p = elastic_->pressure_Pa();
  std::size_t peak = 0, deepest = 0;
  for (std::size_t k = 1; k < p.size(); ++k) {
    if (p[k] > p[peak]) peak = k;
    if (gap_cells_[k] < gap_cells_[deepest]) deepest = k;
  }
  auto centre = [&](std::size_t k, double& x, double& y) {
    x = l.x0_m + (double(k % l.nx) + 0.5) * l.dx_m;
    y = l.y0_m + (double(k / l.nx) + 0.5) * l.dy_m;
  };
  const double h = o_.hardness_Pa, limit = o_.max_pressure_over_hardness * h;
  if (p[peak] > h) {
    OutOfRange e{"elastic contact pressure", "Pa", p[peak], h, "the hardness (hardness_Pa): the surfaces would yield",
                 0, 0, false};
    if (p[peak] > limit) {
      e.bound = limit;
      e.bound_is = "max_pressure_over_hardness x hardness_Pa, past which the elastic answer has no meaning";
      e.invalid = true;
    }
    centre(peak, e.x_m, e.y_m);
    r.out_of_range.push_back(std::move(e));
  }
  // The rigid interference of the deepest cell against the size of the contact, the
  // square root of its real area: their ratio is the strain's scale (a Hertzian
  // contact's approach over its radius is its radius over the sphere's, about the
  // mean strain). The computational patch's size would say nothing: it grows with
  // wherever contact is possible.
  const double approach = -gap_cells_[deepest], size = std::sqrt(r.real_area_m2);
  if (approach > 0 && size > 0 && approach > o_.max_approach_over_contact_size * size) {
    char size_text[32];
    std::snprintf(size_text, sizeof size_text, "%.4g", size);
    OutOfRange e{"elastic approach (interference of the undeformed surfaces)", "m", approach,
                 o_.max_approach_over_contact_size * size,
                 std::string("max_approach_over_contact_size x the contact patch's size, the square root of its real area (") +
                     size_text + " m): strains beyond linear elasticity",
                 0, 0, true};
    centre(deepest, e.x_m, e.y_m);
    r.out_of_range.push_back(std::move(e));
  }
}

void InfluenceCoefficientContact::deformation(std::span<double> u) const {
  std::fill(u.begin(), u.end(), 0.0);
  if (!elastic_ || u.size() != grid_.size()) return;
  const PatchLayout& l = *layout_;
  const auto d = elastic_->deflection_m();
  if (l.on_nodes) {
    std::copy(d.begin(), d.end(), u.begin());
    return;
  }
  // Inside the patch: bilinear between cell centres. Outside: the far field of the
  // total force at its centroid, F / (pi E* r) (Boussinesq; error of order (s/r)^2
  // for a contact of size s at distance r).
  const auto p = elastic_->pressure_Pa();
  double F = 0, fx = 0, fy = 0;
  for (std::size_t j = 0; j < l.ny; ++j)
    for (std::size_t i = 0; i < l.nx; ++i) {
      const double f = p[j * l.nx + i];
      F += f;
      fx += f * (l.x0_m + (double(i) + 0.5) * l.dx_m);
      fy += f * (l.y0_m + (double(j) + 0.5) * l.dy_m);
    }
  if (F == 0) return;
  fx /= F;
  fy /= F;
  F *= l.dx_m * l.dy_m;
  const double x1 = l.x0_m + double(l.nx) * l.dx_m, y1 = l.y0_m + double(l.ny) * l.dy_m;
  for (std::size_t j = 0; j < grid_.ny; ++j)
    for (std::size_t i = 0; i < grid_.nx; ++i) {
      const double x = grid_.x_m[i], y = grid_.y_m[j];
      double& out = u[j * grid_.nx + i];
      if (x < l.x0_m || x > x1 || y < l.y0_m || y > y1) {
        out = F / (M_PI * o_.e_star_Pa * std::max(std::hypot(x - fx, y - fy), 0.5 * (l.dx_m + l.dy_m)));
        continue;
      }
      const double sx = std::clamp((x - l.x0_m) / l.dx_m - 0.5, 0.0, double(l.nx - 1));
      const double sy = std::clamp((y - l.y0_m) / l.dy_m - 0.5, 0.0, double(l.ny - 1));
      const std::size_t ci = std::min(std::size_t(sx), l.nx > 1 ? l.nx - 2 : 0);
      const std::size_t cj = std::min(std::size_t(sy), l.ny > 1 ? l.ny - 2 : 0);
      const double ax = l.nx > 1 ? sx - double(ci) : 0, ay = l.ny > 1 ? sy - double(cj) : 0;
      const std::size_t ci1 = std::min(ci + 1, l.nx - 1), cj1 = std::min(cj + 1, l.ny - 1);
      out = (1 - ay) * ((1 - ax) * d[cj * l.nx + ci] + ax * d[cj * l.nx + ci1]) +
            ay * ((1 - ax) * d[cj1 * l.nx + ci] + ax * d[cj1 * l.nx + ci1]);
    }
}

// [version, has layout, layout (10 numbers), auto dx, auto dy, cell pressures...]
std::vector<double> InfluenceCoefficientContact::state() const {
  std::vector<double> s;
  save_state(s);
  return s;
}

void InfluenceCoefficientContact::save_state(std::vector<double>& s) const {
  s.clear();
  s.push_back(kStateVersion);
  s.push_back(layout_ ? 1.0 : 0.0);
  if (layout_) {
    const PatchLayout& l = *layout_;
    s.insert(s.end(), {double(l.ox), double(l.oy), double(l.nx), double(l.ny), l.dx_m, l.dy_m, l.cover_x0,
                       l.cover_x1, l.cover_y0, l.cover_y1, auto_dx_, auto_dy_});
    const auto p = elastic_->pressure_Pa();
    s.insert(s.end(), p.begin(), p.end());
  }
}

void InfluenceCoefficientContact::restore(std::span<const double> s) {
  if (s.empty()) {
    // A fresh start: no warm start (and, in patch mode, no patch yet).
    if (uniform_) {
      std::vector<double> zero(elastic_->size(), 0.0);
      elastic_->set_pressure(zero);
    } else {
      elastic_.reset();
      layout_.reset();
      auto_dx_ = auto_dy_ = 0;
    }
    return;
  }
  if (s.size() < 2 || s[0] != kStateVersion)
    throw std::invalid_argument("influence_coefficient: not a state saved by this model version");
  if (s[1] == 0) {
    restore({});
    return;
  }
  if (s.size() < 14) throw std::invalid_argument("influence_coefficient: truncated state");
  PatchLayout l;
  l.ox = long(s[2]);
  l.oy = long(s[3]);
  l.nx = std::size_t(s[4]);
  l.ny = std::size_t(s[5]);
  l.dx_m = s[6];
  l.dy_m = s[7];
  l.cover_x0 = s[8];
  l.cover_x1 = s[9];
  l.cover_y0 = s[10];
  l.cover_y1 = s[11];
  if (s.size() != 14 + l.nx * l.ny) throw std::invalid_argument("influence_coefficient: state size does not match its patch");
  l.on_nodes = uniform_;
  if (uniform_) {
    l.x0_m = grid_.x_m.front() - 0.5 * l.dx_m;
    l.y0_m = grid_.y_m.front() - 0.5 * l.dy_m;
  } else {
    l.x0_m = grid_.x_m.front() + double(l.ox) * l.dx_m;
    l.y0_m = grid_.y_m.front() + double(l.oy) * l.dy_m;
  }
  if (!layout_ || !(*layout_ == l)) {
    if (uniform_) throw std::invalid_argument("influence_coefficient: the state was saved on another grid");
    lay_out(l, nullptr, nullptr);
  }
  auto_dx_ = s[12];
  auto_dy_ = s[13];
  elastic_->set_pressure(s.subspan(14));
}

}  // namespace hdisim::ic
