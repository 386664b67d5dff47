#include "asperity/asperity_laws.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hdisim::asperity {

namespace {

// Above this t + c, phi(t + c) and everything beyond the critical interference are
// below the smallest double: E_n(t; c) = F_n(t).
constexpr double kNegligibleTail = 38.6;

// (s^2/2 at s = t + c) minus the scale factored out by half_moments: exp(-this) is
// phi(t + c) / (exp(log_scale)), so the edge terms of E' and E'' keep their digits.
double edge_exponent(double t, double c) { return t > 0 ? c * (t + 0.5 * c) : 0.5 * (t + c) * (t + c); }

LogQuinticTable build_table(double c) {
  const std::size_t n = std::size_t(std::lround((kTableMax - kTableMin) / kTableStep)) + 1;
  std::vector<LogQuinticTable::Node> nodes(n);
  const bool finite = std::isfinite(c);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = kTableMin + double(k) * kTableStep;
    const HalfMoments m = half_moments(t, c);
    // E' = c^(3/2) phi(t+c) - (3/2) E_{1/2};  E'' = (3/4) E_{-1/2} - (3/2) c^(1/2) phi(t+c) - c^(3/2) (t+c) phi(t+c).
    double d1 = -1.5 * m.i_12, d2 = 0.75 * m.i_m12;
    if (finite) {
      const double r = std::exp(-edge_exponent(t, c)), sc = std::sqrt(c);
      d1 += c * sc * r;
      d2 -= (1.5 * sc + c * sc * (t + c)) * r;
    }
    if (!(m.i_32 > 0) || !std::isfinite(m.i_32))
      throw std::invalid_argument("asperity table: the elastic moment vanishes at t = " + std::to_string(t) +
                                  " (critical interference " + std::to_string(c) + " sigma is too small)");
    LogQuinticTable::Node& node = nodes[k];
    node.g = std::log(m.i_32) + m.log_scale;
    node.dg = d1 / m.i_32;
    node.d2g = d2 / m.i_32 - node.dg * node.dg;
  }
  return LogQuinticTable(kTableMin, kTableStep, std::move(nodes));
}

const LogQuinticTable& f32_table() {
  static const LogQuinticTable table = build_table(kInf);
  return table;
}

}  // namespace

ValueSlope f32(double t) {
  if (t > kTableMax) return {};
  if (t < kTableMin) return f32_deep(t);
  return f32_table().eval(t);
}

ParamList surface_params(bool plastic) {
  ParamList p;
  p.real("asperity_height_std_m", 0.5e-9, "m",
         "Standard deviation sigma of the asperity summit heights (CML run file: stdasp). The separation is "
         "measured in units of it.")
      .positive();
  p.real("asperity_density_m2", 5e15, "1/m^2", "Asperities per unit area, eta (CML: dnsasp).").positive();
  p.real("asperity_radius_m", 20e-9, "m", "Radius R of the asperity summits (CML: rdsasp).").positive();
  p.real("youngs_modulus_Pa", 1.1159e11, "Pa",
         "Modulus E in Hertz's law P = (4/3) E sqrt(R) w^(3/2) (CML: eyoung, which CML uses as is, i.e. as the "
         "composite modulus of the pair; see modulus_is_composite).")
      .positive();
  p.real("poisson_ratio", 0.3, "1",
         plastic ? "Poisson's ratio (CML: pratio). Enters the hardness coefficient K H = (1.282 + 1.158 nu) Y and, "
                   "when modulus_is_composite = false, E* = E / (1 - nu^2)."
                 : "Poisson's ratio (CML: pratio, which CML's GW model does not use). Used only when "
                   "modulus_is_composite = false: E* = E / (1 - nu^2).")
      .min(0.0)
      .max(0.5, true);
  p.boolean("modulus_is_composite", true,
            "true (CML): youngs_modulus_Pa is the composite modulus E* of the slider-disk pair; false: it is "
            "Young's modulus of one elastic body against a rigid one, E* = E / (1 - nu^2).");
  p.real("asperity_mean_height_m", 0.0, "m",
         "Height of the mean summit plane above the mean plane of the surface heights; the separation of the "
         "asperity model is h minus it. CML measures from the mean surface plane (0).");
  p.real("min_separation_sigma", -3.0, "1",
         "Validity bound: a separation (in units of sigma) below this anywhere stops a run and fails a pressure or "
         "steady solve. At -3 sigma 99.9 % of the summits touch: the independent asperities the statistics assume "
         "have merged into one surface (CML's tables start at 0 sigma).")
      .max(0.0);
  return p;
}

Surface surface_from(const Params& p) {
  Surface s;
  s.sigma_m = p.real("asperity_height_std_m");
  s.density_m2 = p.real("asperity_density_m2");
  s.radius_m = p.real("asperity_radius_m");
  s.poisson = p.real("poisson_ratio");
  const double E = p.real("youngs_modulus_Pa");
  s.modulus_Pa = p.boolean("modulus_is_composite") ? E : E / (1.0 - s.poisson * s.poisson);
  s.mean_height_m = p.real("asperity_mean_height_m");
  return s;
}

GreenwoodWilliamsonLaw::GreenwoodWilliamsonLaw(const Surface& s)
    : s_(s),
      scale_(4.0 / 3.0 * s.density_m2 * s.modulus_Pa * std::sqrt(s.radius_m) * std::pow(s.sigma_m, 1.5)),
      area_scale_(M_PI * s.density_m2 * s.radius_m * s.sigma_m) {
  f32_table();  // build the shared table now, not inside the first evaluation
}

NodeContact GreenwoodWilliamsonLaw::at(double h_m) const {
  const double t = separation(h_m);
  if (t > kTableMax) return {};
  const ValueSlope f = f32(t);
  return {scale_ * f.value, scale_ * f.slope / s_.sigma_m, area_scale_ * moment1(t)};
}

ChangEtsionBogyLaw::ChangEtsionBogyLaw(const Surface& s, double yield_strength_Pa, double cutoff_sigma)
    : s_(s),
      kh_((1.282 + 1.158 * s.poisson) * yield_strength_Pa),
      c_(s.radius_m * std::pow(M_PI * kh_ / (2.0 * s.modulus_Pa), 2) / s.sigma_m),
      cutoff_(cutoff_sigma),
      elastic_scale_(4.0 / 3.0 * s.density_m2 * s.modulus_Pa * std::sqrt(s.radius_m) * std::pow(s.sigma_m, 1.5)),
      plastic_scale_(M_PI * s.density_m2 * s.radius_m * s.sigma_m * kh_),
      area_scale_(M_PI * s.density_m2 * s.radius_m * s.sigma_m),
      table_(build_table(c_)) {}

ValueSlope ChangEtsionBogyLaw::elastic_moment(double t) const {
  if (t > kTableMax) return {};
  if (t >= kTableMin) return table_.eval(t);
  if (t + c_ > kNegligibleTail) return f32_deep(t);
  // Deeper than the table with the critical interference inside the Gaussian: direct.
  const HalfMoments m = half_moments(t, c_);
  const double scale = std::exp(m.log_scale), r = std::exp(-edge_exponent(t, c_));
  return {scale * m.i_32, scale * (c_ * std::sqrt(c_) * r - 1.5 * m.i_12)};
}

NodeContact ChangEtsionBogyLaw::at(double h_m) const {
  const double t = separation(h_m);
  if (t >= cutoff_) return {};
  const ValueSlope el = elastic_moment(t);
  const double tc = t + c_, q = normal_tail(tc), f1c = moment1(tc);
  const double p = elastic_scale_ * el.value + plastic_scale_ * (2.0 * f1c + c_ * q);
  const double dpdt = elastic_scale_ * el.slope - plastic_scale_ * (2.0 * q + c_ * normal_pdf(tc));
  return {p, dpdt / s_.sigma_m, area_scale_ * (moment1(t) + f1c)};
}

AsperityLoad ceb_asperity(double w_m, double radius_m, double modulus_Pa, double hardness_Pa) {
  if (!(w_m > 0)) return {};
  const double wc = radius_m * std::pow(M_PI * hardness_Pa / (2.0 * modulus_Pa), 2);
  if (w_m <= wc) return {4.0 / 3.0 * modulus_Pa * std::sqrt(radius_m) * std::pow(w_m, 1.5), M_PI * radius_m * w_m};
  const double area = M_PI * radius_m * (2.0 * w_m - wc);
  return {area * hardness_Pa, area};
}

}  // namespace hdisim::asperity
