#include "hdisim/geometry/grid_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace hdisim {

const ParamTable<GridSpec>& GridSpec::table() {
  static const ParamTable<GridSpec> table = [] {
    ParamTable<GridSpec> t;
    t.integer("nx", &GridSpec::nx,
              "Number of grid nodes along x (leading to trailing edge), both edges included.").min(5);
    t.integer("ny", &GridSpec::ny, "Number of grid nodes along y (across the width), both edges included.").min(5);
    t.boolean("refine_features", &GridSpec::refine_features,
              "Cluster nodes at the ABS's steps (rail edges, wall bands) and at the trailing edge.");
    t.real("feature_ratio", &GridSpec::feature_ratio, "1",
           "Uniform spacing divided by the finest spacing at a feature line.").min(1.0);
    t.real("growth_ratio", &GridSpec::growth_ratio, "1",
           "Largest ratio between neighbouring spacings of the stretched grid.")
        .min(1.0, true)
        .max(2.0);
    t.real("max_spacing_ratio", &GridSpec::max_spacing_ratio, "1",
           "Largest spacing divided by the uniform spacing: how coarse the grid may get far from features.")
        .min(1.0);
    t.reals("refine_x_m", &GridSpec::refine_x_m, "m",
            "Extra refinement bands along x (slider frame, from the leading edge): [lo1, hi1, lo2, hi2, ...].");
    t.reals("refine_x_factor", &GridSpec::refine_x_factor, "1",
            "Node density in each refine_x_m band relative to the uniform grid, one per band.")
        .min(1.0);
    t.reals("refine_y_m", &GridSpec::refine_y_m, "m",
            "Extra refinement bands along y (slider frame, from the centre line): [lo1, hi1, ...].");
    t.reals("refine_y_factor", &GridSpec::refine_y_factor, "1",
            "Node density in each refine_y_m band relative to the uniform grid, one per band.")
        .min(1.0);
    t.boolean("align_features", &GridSpec::align_features,
              "Move the nodes near each feature line (rail edges, steps) so that the line lies midway between "
              "two nodes: no control volume then straddles a step, and the contact, adhesion and shear that "
              "act per node see one depth in each (docs/geometry.md).");
    t.reals("edge_x_m", &GridSpec::edge_x_m, "m",
            "Lines x = const (slider frame, from the leading edge) where the spacing is edge_spacing_m, growing by "
            "growth_ratio away from them: a pad's trailing edge in contact, where the steady pressure falls to "
            "ambient over about 100 nm (docs/physics/modes.md, \"Where the second pitch's grid error sits\").");
    t.real("edge_spacing_m", &GridSpec::edge_spacing_m, "m",
           "The spacing at each edge_x_m line (needed when edge_x_m is given).")
        .non_negative();
    t.real("squeeze_frequency_Hz", &GridSpec::squeeze_frequency_Hz, "Hz",
           "run and modes: nodes are clustered at the slider's outer edges so that the squeeze film's edge "
           "layer at this frequency, h sqrt(p_a / (12 mu 2 pi f)) with h the edge's spacing at [attitude], gets "
           "two cells (the air-bearing modes' stiffness and damping come from it, docs/physics/modes.md). 0: no "
           "such clustering. steady and pressure have no squeeze term and ignore it.")
        .non_negative();
    return t;
  }();
  return table;
}

ParamList GridSpec::params() { return table().list(); }

namespace {
std::optional<GridSpec::Problem> band_problem(const std::vector<double>& bands, const std::vector<double>& factors,
                                              const char* axis, double lo, double hi) {
  const std::string b = std::string("refine_") + axis + "_m", f = std::string("refine_") + axis + "_factor";
  std::ostringstream os;
  if (bands.size() != 2 * factors.size()) {
    os << b << " has " << bands.size() << " entries but " << f << " has " << factors.size()
       << "; give two entries (lo, hi) per band and one factor per band";
    return GridSpec::Problem{b, os.str()};
  }
  for (std::size_t k = 0; k < factors.size(); ++k) {
    if (!(bands[2 * k] < bands[2 * k + 1])) {
      os << b << " band " << k + 1 << " is [" << bands[2 * k] << ", " << bands[2 * k + 1] << "]; expected lo < hi";
      return GridSpec::Problem{b, os.str()};
    }
    if (hi > lo && (bands[2 * k + 1] < lo || bands[2 * k] > hi)) {
      os << b << " band " << k + 1 << " [" << bands[2 * k] << ", " << bands[2 * k + 1] << "] m lies outside the slider's "
         << axis << " range [" << lo << ", " << hi << "] m";
      return GridSpec::Problem{b, os.str()};
    }
  }
  return std::nullopt;
}
}  // namespace

std::optional<GridSpec::Problem> GridSpec::problem(double length_m, double width_m) const {
  if (auto p = band_problem(refine_x_m, refine_x_factor, "x", 0.0, length_m)) return p;
  if (!edge_x_m.empty() && !(edge_spacing_m > 0))
    return Problem{"edge_x_m", "edge_x_m names " + std::to_string(edge_x_m.size()) +
                                         " line(s) but edge_spacing_m is 0; give the spacing there in m (5e-9 "
                                         "resolves a pad's trailing edge at 0.5 nm)"};
  for (std::size_t k = 0; k < edge_x_m.size() && length_m > 0; ++k)
    if (!(edge_x_m[k] >= 0 && edge_x_m[k] <= length_m)) {
      std::ostringstream os;
      os << "edge_x_m entry " << k + 1 << " is " << edge_x_m[k] << " m; expected a line on the slider, in [0, "
         << length_m << "] m";
      return Problem{"edge_x_m", os.str()};
    }
  return band_problem(refine_y_m, refine_y_factor, "y", -0.5 * width_m, 0.5 * width_m);
}

GridSpec GridSpec::from(const Params& p) {
  GridSpec s = read(p);
  if (auto problem = s.problem()) throw std::invalid_argument("[grid] " + problem->message);
  return s;
}

GridSpec GridSpec::read(const Params& p) { return table().read(p); }

namespace {

struct Attractor {
  double lo, hi, h;  // target spacing h on [lo, hi]
};

// Target spacing on a sampling of [lo, hi]: the lower envelope of the attractors'
// cones h_k * scale + slope * distance, capped at `cap`.
class Spacing {
 public:
  Spacing(double lo, double hi, std::vector<Attractor> att, double slope) : att_(std::move(att)), slope_(slope) {
    double hmin = hi - lo;
    for (const auto& a : att_) hmin = std::min(hmin, a.h);
    // Sampling well below the finest spacing keeps the piecewise-linear envelope
    // accurate; the kinks between cones fall between samples but the envelope is
    // Lipschitz, so the error is second order in the sample step.
    const std::size_t m = std::clamp<std::size_t>(std::size_t((hi - lo) / (hmin / 8.0)), 2000, 400000);
    for (std::size_t k = 0; k <= m; ++k) t_.push_back(lo + (hi - lo) * double(k) / double(m));
    for (const auto& a : att_) {
      t_.push_back(a.lo);
      t_.push_back(a.hi);
    }
    std::sort(t_.begin(), t_.end());
    t_.erase(std::unique(t_.begin(), t_.end()), t_.end());
    t_.front() = lo;
    t_.back() = hi;
    // Which attractor sets the own spacing of each sample (smallest h wins).
    own_.assign(t_.size(), std::numeric_limits<double>::infinity());
    for (const auto& a : att_) {
      auto b = std::lower_bound(t_.begin(), t_.end(), a.lo);
      auto e = std::upper_bound(t_.begin(), t_.end(), a.hi);
      for (auto it = b; it != e; ++it) {
        double& o = own_[std::size_t(it - t_.begin())];
        o = std::min(o, a.h);
      }
    }
    d_.resize(t_.size());
  }

  // Fills d_ for the given scale of the attractor spacings and cap.
  void evaluate(double scale, double cap) {
    const std::size_t n = t_.size();
    for (std::size_t k = 0; k < n; ++k) d_[k] = own_[k] * scale;
    for (std::size_t k = 1; k < n; ++k) d_[k] = std::min(d_[k], d_[k - 1] + slope_ * (t_[k] - t_[k - 1]));
    for (std::size_t k = n - 1; k-- > 0;) d_[k] = std::min(d_[k], d_[k + 1] + slope_ * (t_[k + 1] - t_[k]));
    for (std::size_t k = 0; k < n; ++k) d_[k] = std::min(d_[k], cap);
  }

  // Number of cells, the integral of 1/spacing (spacing linear between samples).
  double cells() const {
    double total = 0;
    for (std::size_t k = 1; k < t_.size(); ++k) total += cell_integral(k, t_[k] - t_[k - 1]);
    return total;
  }

  // Nodes placed where the cumulative cell count crosses each integer (rescaled so
  // the last node is exactly at the end).
  std::vector<double> nodes(std::size_t n) const {
    const double total = cells();
    const double per = total / double(n - 1);
    std::vector<double> x(n);
    x.front() = t_.front();
    x.back() = t_.back();
    double acc = 0;
    std::size_t k = 1;
    for (std::size_t j = 1; j + 1 < n; ++j) {
      const double target = per * double(j);
      double step = 0;
      while (k < t_.size() && acc + (step = cell_integral(k, t_[k] - t_[k - 1])) < target) {
        acc += step;
        ++k;
      }
      k = std::min(k, t_.size() - 1);
      // Invert the integral inside sample interval k for linear spacing.
      const double d0 = d_[k - 1], g = (d_[k] - d_[k - 1]) / (t_[k] - t_[k - 1]);
      const double dn = target - acc;
      const double tau = std::abs(g) * dn > 1e-12 ? d0 * std::expm1(g * dn) / g : d0 * dn;
      x[j] = std::clamp(t_[k - 1] + tau, t_[k - 1], t_[k]);
    }
    return x;
  }

 private:
  double cell_integral(std::size_t k, double dt) const {
    const double a = d_[k - 1], b = d_[k];
    const double r = b / a;
    return std::abs(r - 1.0) > 1e-9 ? dt * std::log(r) / (b - a) : dt * 2.0 / (a + b);
  }
  std::vector<Attractor> att_;
  double slope_;
  std::vector<double> t_, own_, d_;
};

}  // namespace

namespace {

std::vector<double> stretched(double lo, double hi, std::size_t n, const std::vector<double>& features,
                              double feature_ratio, const std::vector<double>& bands, const std::vector<double>& factors,
                              double growth_ratio, double max_spacing_ratio, double lo_spacing, double hi_spacing);

}  // namespace

std::vector<double> stretched_nodes(double lo, double hi, std::size_t n, const std::vector<double>& features,
                                    double feature_ratio, const std::vector<double>& bands,
                                    const std::vector<double>& factors, double growth_ratio,
                                    double max_spacing_ratio) {
  return stretched(lo, hi, n, features, feature_ratio, bands, factors, growth_ratio, max_spacing_ratio, 0, 0);
}

namespace {

std::vector<double> stretched(double lo, double hi, std::size_t n, const std::vector<double>& features,
                              double feature_ratio, const std::vector<double>& bands, const std::vector<double>& factors,
                              double growth_ratio, double max_spacing_ratio, double lo_spacing, double hi_spacing) {
  if (n < 2 || !(hi > lo)) throw std::invalid_argument("stretched_nodes: need n >= 2 and hi > lo");
  const double hu = (hi - lo) / double(n - 1);
  std::vector<Attractor> att;
  if (lo_spacing > 0 && lo_spacing < hu) att.push_back({lo, lo, lo_spacing});
  if (hi_spacing > 0 && hi_spacing < hu) att.push_back({hi, hi, hi_spacing});
  for (double f : features)
    if (f >= lo && f <= hi) att.push_back({f, f, hu / feature_ratio});
  for (std::size_t k = 0; k < factors.size(); ++k) {
    const double a = std::max(lo, bands[2 * k]), b = std::min(hi, bands[2 * k + 1]);
    if (a <= b) att.push_back({a, b, hu / factors[k]});
  }
  std::vector<double> x(n);
  if (att.empty()) {
    for (std::size_t j = 0; j < n; ++j) x[j] = lo + (hi - lo) * double(j) / double(n - 1);
    x.back() = hi;
    return x;
  }
  // Growth by growth_ratio per cell when the spacing grows linearly with slope
  // ln(growth_ratio): the equidistributed cells then grow by exp(slope) each.
  Spacing sp(lo, hi, std::move(att), std::log(growth_ratio));
  const double want = double(n - 1);
  const double cap_max = std::max(1.0, max_spacing_ratio) * hu;
  sp.evaluate(1.0, cap_max);
  if (sp.cells() > want) {
    // The features need more nodes than there are: coarsen them all alike.
    double a = 1.0, b = 2.0;
    for (sp.evaluate(b, cap_max); sp.cells() > want; sp.evaluate(b, cap_max)) {
      a = b;
      b *= 2.0;
    }
    for (int it = 0; it < 100 && b - a > 1e-12 * b; ++it) {
      const double c = 0.5 * (a + b);
      sp.evaluate(c, cap_max);
      (sp.cells() > want ? a : b) = c;
    }
    sp.evaluate(b, cap_max);
  } else {
    // Cap the spacing far from the features so that the count comes out right.
    double a = hu * 1e-6, b = cap_max;  // cells(a) > want >= cells(b)
    for (int it = 0; it < 200 && b - a > 1e-13 * b; ++it) {
      const double c = std::sqrt(a * b);
      sp.evaluate(1.0, c);
      (sp.cells() > want ? a : b) = c;
    }
    sp.evaluate(1.0, b);
  }
  return sp.nodes(n);
}

}  // namespace

std::vector<double> align_to_features(std::vector<double> x, const std::vector<double>& features) {
  const std::size_t n = x.size();
  if (n < 4) return x;
  // Anchors: both nodes of the cell a feature falls in move by the same delta, which
  // puts the feature at their midpoint; a cell sharing a node with one already
  // anchored keeps its nodes (two features a cell apart cannot both be centred).
  std::vector<double> delta(n, 0.0);
  std::vector<bool> anchored(n, false);
  anchored[0] = anchored[n - 1] = true;  // the ends stay
  std::vector<double> f(features.begin(), features.end());
  std::sort(f.begin(), f.end());
  for (double v : f) {
    const auto it = std::upper_bound(x.begin(), x.end(), v);
    if (it == x.begin() || it == x.end()) continue;
    const std::size_t i = std::size_t(it - x.begin()) - 1;
    if (i == 0 || i + 1 >= n - 1 || anchored[i] || anchored[i + 1]) continue;
    delta[i] = delta[i + 1] = v - 0.5 * (x[i] + x[i + 1]);
    anchored[i] = anchored[i + 1] = true;
  }
  // Between anchors the shift varies linearly with the node index.
  std::vector<double> out = x;
  std::size_t a = 0;
  for (std::size_t b = 1; b < n; ++b) {
    if (!anchored[b]) continue;
    for (std::size_t k = a + 1; k < b; ++k) out[k] = x[k] + delta[a] + (delta[b] - delta[a]) * double(k - a) / double(b - a);
    out[b] = x[b] + delta[b];
    a = b;
  }
  // A shift can only squeeze a cell by the half cells it moves: refuse any alignment
  // that would shrink a cell below a third of its size (it never happens with cells
  // of comparable size either side of a feature, as the stretching gives).
  for (std::size_t k = 1; k < n; ++k)
    if (!(out[k] - out[k - 1] > (x[k] - x[k - 1]) / 3)) return x;
  return out;
}

EdgeLayers squeeze_edge_layers(const RecessMap& geometry, const AirProperties& air, const Attitude& a, double f_Hz) {
  EdgeLayers e;
  if (!(f_Hz > 0)) return e;
  const double L = geometry.length_m(), B = geometry.width_m();
  const double factor = std::sqrt(air.pressure_Pa / (12 * air.viscosity_Pa_s * 2 * M_PI * f_Hz));
  // The smallest spacing along an edge, sampled finely (floored at 1 nm: a touching
  // edge is not resolved by any grid).
  auto smallest = [&](bool along_x, double fixed) {
    constexpr int kSamples = 2001;
    double h = INFINITY;
    for (int k = 0; k < kSamples; ++k) {
      const double t = double(k) / (kSamples - 1);
      const double x = along_x ? t * L : fixed, y = along_x ? fixed : (t - 0.5) * B;
      h = std::min(h, a.plane_spacing_m(L, x, y) + geometry.depth_m(x, y));
    }
    return std::max(h, 1e-9);
  };
  e.leading_m = 0.5 * factor * smallest(false, 0.0);
  e.trailing_m = 0.5 * factor * smallest(false, L);
  e.inner_m = 0.5 * factor * smallest(true, -0.5 * B);
  e.outer_m = 0.5 * factor * smallest(true, 0.5 * B);
  return e;
}

Grid build_grid(const RecessMap& geometry, const GridSpec& spec, const EdgeLayers& edges) {
  if (spec.nx < 5 || spec.ny < 5) throw std::invalid_argument("[grid] nx and ny must be at least 5");
  const double L = geometry.length_m(), B = geometry.width_m();
  if (auto problem = spec.problem(L, B)) throw std::invalid_argument("[grid] " + problem->message);
  std::vector<double> fx, fy;
  if (spec.refine_features) {
    fx = geometry.feature_x_m();
    fy = geometry.feature_y_m();
    // The pressure falls to ambient in a thin layer at the trailing edge.
    fx.push_back(L);
  }
  // An edge line is a band of zero width whose factor gives it edge_spacing_m.
  std::vector<double> bx = spec.refine_x_m, fxk = spec.refine_x_factor;
  const double hu_x = L / double(spec.nx - 1);
  for (double e : spec.edge_x_m) {
    bx.insert(bx.end(), {e, e});
    fxk.push_back(std::max(1.0, hu_x / spec.edge_spacing_m));
  }
  Grid g;
  g.x_m = stretched(0.0, L, spec.nx, fx, spec.feature_ratio, bx, fxk,
                    spec.growth_ratio, spec.max_spacing_ratio, edges.leading_m, edges.trailing_m);
  g.y_m = stretched(-0.5 * B, 0.5 * B, spec.ny, fy, spec.feature_ratio, spec.refine_y_m, spec.refine_y_factor,
                    spec.growth_ratio, spec.max_spacing_ratio, edges.inner_m, edges.outer_m);
  if (spec.align_features) {
    g.x_m = align_to_features(std::move(g.x_m), fx);
    g.y_m = align_to_features(std::move(g.y_m), fy);
  }
  g.compute_areas();
  return g;
}

}  // namespace hdisim
