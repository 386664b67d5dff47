#include <cmath>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>

#include "features.hpp"
#include "hdisim/core/text_file.hpp"
#include "hdisim/geometry/abs_geometry.hpp"
#include "hdisim/geometry/geometry_error.hpp"
#include "polygon.hpp"

namespace hdisim {

using geometry_detail::Plane;
using geometry_detail::Polygon;
using geometry_detail::Pt;

namespace {

int line_of(const toml::node& n) { return int(n.source().begin.line); }

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date/time";
  }
}

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(int line, const std::string& key, const std::string& msg) const {
    throw GeometryError(source_, line, key, msg);
  }

  double number(const toml::node& n, const std::string& key, const std::string& expected) const {
    if (auto v = n.value<double>(); v && n.is_number()) {
      if (!std::isfinite(*v)) fail(line_of(n), key, "expected " + expected + ", got a non-finite number");
      return *v;
    }
    fail(line_of(n), key, "expected " + expected + ", got " + type_name(n));
  }

  double non_negative(const toml::node& n, const std::string& key, const std::string& what) const {
    const double v = number(n, key, what + " (a number >= 0)");
    if (v < 0) {
      std::ostringstream os;
      os << "expected " << what << " (a number >= 0), got " << v;
      fail(line_of(n), key, os.str());
    }
    return v;
  }

  // A recess deeper than the slider is long is no slider (and would overflow h^3).
  double depth(const toml::node& n, const std::string& key, const std::string& what, double slider_length_m) const {
    const double v = non_negative(n, key, what);
    if (v > slider_length_m) {
      std::ostringstream os;
      os << "expected " << what << " below the slider length " << slider_length_m << " m, got " << v;
      fail(line_of(n), key, os.str());
    }
    return v;
  }

  // Crown, camber and twist of either sign, smaller than the slider.
  double height(const toml::node& n, const std::string& key, const std::string& what, double slider_length_m) const {
    const double v = number(n, key, what);
    if (std::abs(v) > slider_length_m) {
      std::ostringstream os;
      os << "expected " << what << " smaller than the slider length " << slider_length_m << " m, got " << v;
      fail(line_of(n), key, os.str());
    }
    return v;
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

void check_known(const Reader& r, const toml::table& t, const std::string& prefix,
                 const std::vector<std::string>& known) {
  for (const auto& [k, v] : t) {
    const std::string key(k.str());
    bool ok = false;
    for (const auto& name : known) ok = ok || name == key;
    if (!ok) {
      std::string list;
      for (const auto& name : known) list += (list.empty() ? "" : ", ") + name;
      r.fail(line_of(v), prefix + key, "unknown key (expected one of: " + list + ")");
    }
  }
}

void check_dimension(const Reader& r, const toml::node& n, const std::string& key, double slider) {
  const double v = r.number(n, key, "the slider dimension in m");
  if (!(v > 0)) r.fail(line_of(n), key, "expected a positive length in m");
  if (std::abs(v - slider) > 1e-9 * std::max(std::abs(v), std::abs(slider))) {
    std::ostringstream os;
    os.precision(10);
    os << "the ABS file says " << v << " m but the config's [slider] " << key << " is " << slider
       << " m; they must agree";
    r.fail(line_of(n), key, os.str());
  }
}

AbsRegion read_region(const Reader& r, const toml::node& node, std::size_t index, double slider_length_m) {
  const std::string prefix = "region[" + std::to_string(index + 1) + "].";
  const toml::table* t = node.as_table();
  if (!t) r.fail(line_of(node), "region[" + std::to_string(index + 1) + "]", "expected a [[region]] table");
  check_known(r, *t, prefix, {"name", "depth_m", "polygon_m"});
  AbsRegion reg;
  if (auto* n = t->get("name")) {
    if (!n->is_string()) r.fail(line_of(*n), prefix + "name", "expected a string, got " + type_name(*n));
    reg.name = *n->value<std::string>();
  }
  const toml::node* poly = t->get("polygon_m");
  if (!poly) r.fail(line_of(node), prefix + "polygon_m", "missing: every region needs polygon_m = [[x, y], ...]");
  const toml::array* pa = poly->as_array();
  if (!pa)
    r.fail(line_of(*poly), prefix + "polygon_m", "expected an array of [x, y] vertices, got " + type_name(*poly));
  if (pa->size() < 3)
    r.fail(line_of(*poly), prefix + "polygon_m",
           "expected at least 3 [x, y] vertices, got " + std::to_string(pa->size()));
  for (std::size_t k = 0; k < pa->size(); ++k) {
    const toml::node& vn = *pa->get(k);
    const std::string vkey = prefix + "polygon_m[" + std::to_string(k + 1) + "]";
    const toml::array* va = vn.as_array();
    if (!va || va->size() != 2)
      r.fail(line_of(vn), vkey,
             "expected a vertex [x, y] of two numbers in m, got " +
                 (va ? "an array of " + std::to_string(va->size()) : type_name(vn)));
    const double x = r.number(*va->get(0), vkey, "x in m (a number)");
    const double y = r.number(*va->get(1), vkey, "y in m (a number)");
    // A vertex metres away is a typo (and 1e300 would overflow every area and distance).
    if (!(std::abs(x) < 1 && std::abs(y) < 1)) {
      std::ostringstream os;
      os << "expected a vertex [x, y] in m, each below 1 in size, got [" << x << ", " << y << "]";
      r.fail(line_of(vn), vkey, os.str());
    }
    reg.polygon_m.push_back({x, y});
  }
  const toml::node* d = t->get("depth_m");
  if (!d) r.fail(line_of(node), prefix + "depth_m", "missing: every region needs depth_m (m, 0 = ABS)");
  if (const toml::array* da = d->as_array()) {
    if (da->size() != 3)
      r.fail(line_of(*d), prefix + "depth_m",
             "expected one depth or 3 depths (planar top through the first three vertices), got " +
                 std::to_string(da->size()));
    for (std::size_t k = 0; k < 3; ++k)
      reg.depth_m[k] = r.depth(*da->get(k), prefix + "depth_m", "a depth in m", slider_length_m);
    reg.planar = true;
  } else {
    const double v = r.depth(*d, prefix + "depth_m", "a depth in m", slider_length_m);
    reg.depth_m = {v, v, v};
  }
  return reg;
}

std::string point_text(const Pt& p) {
  std::ostringstream os;
  os << "(" << p.x << ", " << p.y << ") m";
  return os.str();
}

// A region's outline must be one that the point-in-polygon test reads as the user
// meant: no repeated vertices, no crossing edges, an area, and a part on the slider.
template <class Fail>
void check_outline(const std::vector<Pt>& v, double tol, const geometry_detail::Box& slider, Fail fail) {
  const std::size_t n = v.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Pt &a = v[k], &b = v[(k + 1) % n];
    if (std::hypot(b.x - a.x, b.y - a.y) <= tol)
      fail("vertices " + std::to_string(k + 1) + " and " + std::to_string((k + 1) % n + 1) +
           " are the same point " + point_text(a) + "; remove one");
  }
  // A bow tie has (nearly) no signed area, and a degenerate outline folds back on
  // itself: each is reported by what its author would recognise.
  const auto crossing = geometry_detail::first_self_crossing(v);
  const auto crossed = [&] {
    const auto edge = [n](std::size_t e) {
      return "edge " + std::to_string(e + 1) + " (vertices " + std::to_string(e + 1) + "-" +
             std::to_string((e + 1) % n + 1) + ")";
    };
    fail("the polygon crosses itself: " + edge(crossing->a) + " and " + edge(crossing->b) + " meet at " +
         point_text(crossing->at) + "; list the vertices in order around the outline");
  };
  if (crossing && crossing->proper) crossed();
  const Polygon poly(v, tol);
  const auto& box = poly.box();
  const double w = box.x1 - box.x0, h = box.y1 - box.y0, area = std::abs(poly.signed_area());
  // Relative to the outline's own extent (a sliver of rounding), and to the slider
  // (a region below a nanometre across is no feature any grid resolves).
  const double slider_area = (slider.x1 - slider.x0) * (slider.y1 - slider.y0);
  if (!(area > 1e-9 * (w * w + h * h)) || !(area > 1e-12 * slider_area)) {
    std::ostringstream os;
    os << "the polygon has (nearly) zero area: " << area << " m^2 within its " << w << " x " << h
       << " m bounding box; expected a region with an area (are its vertices on one line?)";
    fail(os.str());
  }
  if (crossing) crossed();
  if (box.x1 <= slider.x0 || box.x0 >= slider.x1 || box.y1 <= slider.y0 || box.y0 >= slider.y1) {
    std::ostringstream os;
    os << "the polygon (x " << box.x0 << " to " << box.x1 << " m, y " << box.y0 << " to " << box.y1
       << " m) lies entirely outside the slider (x " << slider.x0 << " to " << slider.x1 << " m from the leading edge, y "
       << slider.y0 << " to " << slider.y1 << " m from the centre line)";
    fail(os.str());
  }
}

// A planar top is extrapolated over the whole polygon from its first three vertices;
// it must not rise above the air-bearing surface (depth < 0) on the slider.
template <class Fail>
void check_planar_top(const std::vector<Pt>& v, const Plane& top, const geometry_detail::Box& slider, Fail fail) {
  const std::vector<Pt> on_slider = geometry_detail::clip_to_box(v, slider);
  double deepest = 0;
  for (const Pt& p : on_slider) deepest = std::max(deepest, std::abs(top(p.x, p.y)));
  for (const Pt& p : on_slider)
    if (top(p.x, p.y) < -1e-9 * deepest - 1e-15) {
      std::ostringstream os;
      os << "the planar top through the first three vertices rises above the air-bearing surface: depth "
         << top(p.x, p.y) << " m at " << point_text(p) << " on the slider; expected depths >= 0 across the region "
         << "(give the depths at three vertices that span it, or split the region)";
      fail(os.str());
    }
}

}  // namespace

AbsShape parse_abs_toml(std::string_view text, const std::string& source_name, double slider_length_m,
                        double slider_width_m) {
  Reader r(source_name);
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    r.fail(int(e.source().begin.line), "", "not valid TOML: " + std::string(e.description()));
  }
  check_known(r, root, "",
              {"length_m", "width_m", "base_depth_m", "crown_m", "camber_m", "twist_m", "taper_length_m",
               "taper_angle_rad", "region"});
  AbsShape s;
  s.length_m = slider_length_m;
  s.width_m = slider_width_m;
  if (auto* n = root.get("length_m")) check_dimension(r, *n, "length_m", slider_length_m);
  if (auto* n = root.get("width_m")) check_dimension(r, *n, "width_m", slider_width_m);
  const toml::node* base = root.get("base_depth_m");
  if (!base) r.fail(1, "base_depth_m", "missing: the recess depth (m) wherever no region covers");
  s.base_depth_m = r.depth(*base, "base_depth_m", "the base recess depth in m", slider_length_m);
  const double L = slider_length_m;
  if (auto* n = root.get("crown_m")) s.crown_m = r.height(*n, "crown_m", "a crown height in m", L);
  if (auto* n = root.get("camber_m")) s.camber_m = r.height(*n, "camber_m", "a camber height in m", L);
  if (auto* n = root.get("twist_m")) s.twist_m = r.height(*n, "twist_m", "a twist height in m", L);
  if (auto* n = root.get("taper_length_m")) s.taper_length_m = r.depth(*n, "taper_length_m", "a length in m", L);
  if (auto* n = root.get("taper_angle_rad")) {
    s.taper_angle_rad = r.non_negative(*n, "taper_angle_rad", "an angle in rad");
    if (!(s.taper_angle_rad < 1.0)) {
      std::ostringstream os;
      os << "expected a taper angle in rad below 1, got " << s.taper_angle_rad;
      r.fail(line_of(*n), "taper_angle_rad", os.str());
    }
  }
  if (auto* n = root.get("region")) {
    const toml::array* a = n->as_array();
    if (!a) r.fail(line_of(*n), "region", "expected [[region]] tables, got " + type_name(*n));
    for (std::size_t k = 0; k < a->size(); ++k) s.regions.push_back(read_region(r, *a->get(k), k, slider_length_m));
  }
  // Geometric consistency (collinear ramp vertices, zero-area polygons) is checked
  // by AbsGeometry; report it here with the region's line.
  for (std::size_t k = 0; k < s.regions.size(); ++k) {
    try {
      AbsShape one;
      one.length_m = s.length_m;
      one.width_m = s.width_m;
      one.regions = {s.regions[k]};
      AbsGeometry check(std::move(one));
    } catch (const GeometryError& e) {
      const toml::node* rn = root["region"].as_array()->get(k);
      r.fail(line_of(*rn), "region[" + std::to_string(k + 1) + "]", e.reason());
    }
  }
  return s;
}

AbsShape read_abs_toml(const std::filesystem::path& file, double slider_length_m, double slider_width_m) {
  const TextFile t = read_text_file(file);
  if (!t.ok()) throw GeometryError(file.string(), 0, "", "cannot read the ABS geometry file: " + t.error);
  return parse_abs_toml(t.text, file.string(), slider_length_m, slider_width_m);
}

// ---------------------------------------------------------------------------------

struct AbsGeometry::Impl {
  std::vector<Polygon> polys;
  std::vector<Plane> tops;  // planar tops; flat ones have zero slopes

  // The last painted region containing (x, y), or -1.
  long top_region(double x, double y) const {
    for (std::size_t k = polys.size(); k-- > 0;)
      if (polys[k].contains(x, y)) return long(k);
    return -1;
  }
};

AbsGeometry::AbsGeometry(AbsShape shape, std::string source) : shape_(std::move(shape)), impl_(new Impl) {
  const auto fail = [&](std::size_t k, const std::string& msg) {
    const auto& reg = shape_.regions[k];
    throw GeometryError(source, 0, "region[" + std::to_string(k + 1) + "]",
                        (reg.name.empty() ? std::string() : "\"" + reg.name + "\": ") + msg);
  };
  if (!(shape_.length_m > 0) || !(shape_.width_m > 0))
    throw GeometryError(source, 0, "", "the slider length and width must be positive");
  const double tol = 1e-12 * shape_.length_m;
  const geometry_detail::Box slider{0.0, -0.5 * shape_.width_m, shape_.length_m, 0.5 * shape_.width_m};
  for (std::size_t k = 0; k < shape_.regions.size(); ++k) {
    const auto& reg = shape_.regions[k];
    if (reg.polygon_m.size() < 3) fail(k, "a polygon needs at least 3 vertices");
    std::vector<Pt> v;
    for (const auto& p : reg.polygon_m) v.push_back({p[0], p[1]});
    check_outline(v, tol, slider, [&](const std::string& msg) { fail(k, msg); });
    Polygon poly(std::move(v), tol);
    Plane top{reg.polygon_m[0][0], reg.polygon_m[0][1], reg.depth_m[0], 0.0, 0.0};
    if (reg.planar &&
        !geometry_detail::plane_through({poly.vertices()[0], poly.vertices()[1], poly.vertices()[2]}, reg.depth_m, top))
      fail(k, "a planar top (3 depths) needs its first three vertices not on one line");
    if (reg.planar) check_planar_top(poly.vertices(), top, slider, [&](const std::string& msg) { fail(k, msg); });
    impl_->polys.push_back(std::move(poly));
    impl_->tops.push_back(top);
  }
}

AbsGeometry::~AbsGeometry() = default;
AbsGeometry::AbsGeometry(AbsGeometry&&) noexcept = default;

double AbsGeometry::depth_m(double x, double y) const {
  const long top = impl_->top_region(x, y);
  double d = top < 0 ? shape_.base_depth_m : impl_->tops[std::size_t(top)](x, y);
  const double L = shape_.length_m, B = shape_.width_m;
  if (shape_.taper_length_m > 0 && x < shape_.taper_length_m)
    d = std::max(d, shape_.taper_length_m * shape_.taper_angle_rad * (1.0 - x / shape_.taper_length_m));
  const double xh = x / L, yb = y / B;
  d -= 4.0 * shape_.crown_m * xh * (1.0 - xh);
  d -= shape_.camber_m * (1.0 - 4.0 * yb * yb);
  d -= 4.0 * shape_.twist_m * (xh - 0.5) * yb;
  return d;
}

std::string AbsGeometry::region_at(double x, double y) const {
  const long k = impl_->top_region(x, y);
  if (k < 0) return "base recess";
  const std::string& name = shape_.regions[std::size_t(k)].name;
  return name.empty() ? "region " + std::to_string(k + 1) : name;
}

std::vector<double> AbsGeometry::feature_x_m() const {
  geometry_detail::FeatureLines f(shape_.length_m, shape_.width_m);
  for (const auto& p : impl_->polys) f.add_polygon(p, 0.0);
  if (shape_.taper_length_m > 0) f.add_x(shape_.taper_length_m);
  return f.x();
}

std::vector<double> AbsGeometry::feature_y_m() const {
  geometry_detail::FeatureLines f(shape_.length_m, shape_.width_m);
  for (const auto& p : impl_->polys) f.add_polygon(p, 0.0);
  return f.y();
}

}  // namespace hdisim
