#include "hdisim/geometry/cml_rail.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>

#include "features.hpp"
#include "hdisim/geometry/geometry_error.hpp"
#include "polygon.hpp"
#include "records.hpp"

namespace hdisim {

using geometry_detail::Box;
using geometry_detail::Plane;
using geometry_detail::Polygon;
using geometry_detail::Pt;
using geometry_detail::Records;

namespace {
std::string fmt(double v) { return geometry_detail::number_text(v); }
}  // namespace

CmlRailFile parse_cml_rail(std::string_view text, const std::string& source_name) {
  const auto lines = geometry_detail::split_lines(text);
  Records in(lines, 0, lines.size(), source_name);
  CmlRailFile f;
  f.source = source_name;
  constexpr long kMany = std::numeric_limits<long>::max();
  // A count read from the file is checked against what the file can still hold before
  // it is used: a huge or corrupt count then fails at its own line, not at the end.
  const auto check_count = [&](double n, std::size_t room, int line, const std::string& what,
                               const std::string& unit) {
    if (n > double(room))
      in.fail(line, what,
              "expected at most " + std::to_string(room) + " " + unit + " (what the rest of the file holds), got " +
                  fmt(n));
  };
  const auto depth = [&](double d, const std::string& what) {
    if (!(d >= 0))
      in.fail(in.last_line(), what,
              "expected a recess depth >= 0 in m (0 = the air-bearing surface, positive = away from the disk), got " +
                  fmt(d));
    return d;
  };
  // Every other number of a rail file is a length in m (or the taper angle in rad):
  // fuzzing found a vertex at x = 6e300 m, whose wall distances came out inf - inf.
  const auto lengths = [&in](std::size_t n, const std::string& what) {
    auto v = in.numbers(n, what);
    for (double x : v)
      if (!(std::abs(x) < 1)) in.fail(in.last_line(), what, "expected lengths in m below 1 in size, got " + fmt(x));
    return v;
  };
  if (!in.skip_line() || !in.skip_line()) in.fail(1, "header", "expected two header lines; the file is too short");
  {
    const auto v = in.numbers(3, "slider dimensions (L W T)");
    f.length_m = v[0];
    f.width_m = v[1];
    f.thickness_m = v[2];
    // Bounded too: fuzzing found a width of 7e-204 m, whose camber term is 0/0.
    if (!(v[0] > 1e-6 && v[1] > 1e-6 && v[2] > 1e-6 && v[0] < 1 && v[1] < 1 && v[2] < 1))
      in.fail(in.last_line(), "slider dimensions (L W T)",
              "expected three positive lengths in m, each between 1e-06 and 1, got " + fmt(v[0]) + ", " + fmt(v[1]) +
                  ", " + fmt(v[2]));
  }
  const auto counts_rw = in.integers(2, "rail and wall counts (nRails nWalls)", 0, kMany);
  const long n_rails = counts_rw[0], n_walls = counts_rw[1];
  check_count(double(n_rails), in.lines_left(), in.last_line(), "rail and wall counts (nRails nWalls)", "rails");
  check_count(double(n_walls), in.lines_left(), in.last_line(), "rail and wall counts (nRails nWalls)",
              "wall profiles");
  for (long r = 0; r < n_rails; ++r) {
    const std::string what = "rail " + std::to_string(r + 1);
    CmlRail rail;
    const auto head = in.numbers(2, what + " (npts style)");
    rail.line = in.last_line();
    if (head[0] != std::floor(head[0]) || head[0] < 3)
      in.fail(rail.line, what + " (npts style)", "expected at least 3 vertices, got " + fmt(head[0]));
    check_count(head[0], in.lines_left(), rail.line, what + " (npts style)", "vertices");
    if (head[1] != 0 && head[1] != 1)
      in.fail(rail.line, what + " (npts style)", "expected style 1 (step) or 0 (ramp), got " + fmt(head[1]));
    rail.ramp = head[1] == 0;
    if (!(head[0] < 1e9))  // fuzzing found long(1e300): undefined
      in.fail(rail.line, what + " (npts style)", "expected fewer than 1e9 vertices, got " + fmt(head[0]));
    const long npts = long(head[0]);
    for (long k = 0; k < npts; ++k) {
      const std::string vwhat = what + " vertex " + std::to_string(k + 1) + " (x y iwall)";
      const auto v = in.numbers(3, vwhat);
      if (!(std::abs(v[0]) < 1 && std::abs(v[1]) < 1))
        in.fail(in.last_line(), vwhat, "expected x and y in m below 1 in size, got " + fmt(v[0]) + " " + fmt(v[1]));
      if (v[2] != std::floor(v[2]) || v[2] < 0 || v[2] > double(n_walls))
        in.fail(in.last_line(), vwhat,
                "expected a wall profile number in [0, " + std::to_string(n_walls) + "], got " + fmt(v[2]));
      rail.x_m.push_back(v[0]);
      rail.y_m.push_back(v[1]);
      rail.wall.push_back(int(v[2]));
    }
    if (rail.ramp) {
      const std::string dwhat = what + " ramp depths (d1 d2 d3)";
      const auto d = lengths(3, dwhat);
      rail.depth_m = {depth(d[0], dwhat), depth(d[1], dwhat), depth(d[2], dwhat)};
    } else {
      const double d = depth(in.number(what + " depth"), what + " depth");
      if (!(d < 1)) in.fail(in.last_line(), what + " depth", "expected a length in m below 1, got " + fmt(d));
      rail.depth_m = {d, d, d};
    }
    f.rails.push_back(std::move(rail));
  }
  if (n_walls > 0) {
    const std::string cwhat = "points per wall profile (n_1 ... n_nWalls)";
    const auto counts = in.integers(std::size_t(n_walls), cwhat, 2, kMany);
    const int counts_line = in.last_line();
    for (long w = 0; w < n_walls; ++w) {
      const std::string what = "wall profile " + std::to_string(w + 1);
      check_count(double(counts[w]), in.numbers_left() / 2, counts_line, cwhat + ", " + what, "points");
      CmlWall wall;
      wall.s_m = lengths(std::size_t(counts[w]), what + " distances");
      for (std::size_t k = 1; k < wall.s_m.size(); ++k)
        if (!(wall.s_m[k] > wall.s_m[k - 1]))
          in.fail(in.last_line(), what + " distances",
                  "expected strictly increasing distances, got " + fmt(wall.s_m[k - 1]) + " then " + fmt(wall.s_m[k]));
      wall.r_m = lengths(std::size_t(counts[w]), what + " depths");
      for (double r : wall.r_m) depth(r, what + " depths");
      f.walls.push_back(std::move(wall));
    }
  }
  {
    const std::string what = "taper and base recess (Lt alpha d_base)";
    const auto v = lengths(3, what);
    f.taper_length_m = v[0];
    f.taper_angle_rad = v[1];
    f.base_depth_m = v[2];
    if (v[0] < 0 || v[1] < 0 || v[2] < 0)
      in.fail(in.last_line(), what,
              "expected a taper length >= 0 (m), a taper angle >= 0 (rad) and a base recess >= 0 (m), got " +
                  fmt(v[0]) + ", " + fmt(v[1]) + ", " + fmt(v[2]));
  }
  {
    const auto v = lengths(3, "crown camber twist");
    f.crown_m = v[0];
    f.camber_m = v[1];
    f.twist_m = v[2];
  }
  f.poi_x_m = in.line_numbers("points of interest (x line)");
  if (!f.poi_x_m.empty()) {
    f.poi_y_m = in.numbers(f.poi_x_m.size(), "points of interest (y line, one per x)");
  }
  return f;
}

CmlRailFile read_cml_rail(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw GeometryError(file.string(), 0, "", "cannot open the CML rail file");
  std::ostringstream os;
  os << in.rdbuf();
  return parse_cml_rail(os.str(), file.string());
}

// ---------------------------------------------------------------------------------

// Named, not anonymous: the geometry's Impl (external linkage) holds them.
namespace cml_rail_detail {
// A rail edge carrying a wall profile, with the box of its band.
struct WallEdge {
  std::size_t rail, edge, wall;
  Polygon band;  // where the profile may apply (see the constructor)
  Pt a, b;       // the edge
  Pt normal;     // its outward unit normal
  Box reach;     // the edge's box grown by the profile's extent: a cheap first test
};
}  // namespace cml_rail_detail
using cml_rail_detail::WallEdge;

namespace {

// Where the offset lines n_a.p = c_a and n_b.p = c_b meet; `fallback` when they are
// (nearly) parallel.
Pt meet(Pt na, double ca, Pt nb, double cb, Pt fallback) {
  const double det = na.x * nb.y - na.y * nb.x;
  if (std::abs(det) < 1e-12) return fallback;
  return {(ca * nb.y - cb * na.y) / det, (na.x * cb - nb.x * ca) / det};
}

double interpolate(const CmlWall& w, double s) {
  const auto& S = w.s_m;
  s = std::clamp(s, S.front(), S.back());
  std::size_t k = std::size_t(std::upper_bound(S.begin(), S.end(), s) - S.begin());
  k = std::clamp<std::size_t>(k, 1, S.size() - 1);
  const double t = (s - S[k - 1]) / (S[k] - S[k - 1]);
  return w.r_m[k - 1] + t * (w.r_m[k] - w.r_m[k - 1]);
}
}  // namespace

// Which rails and wall edges can reach each cell of a uniform grid over the slider:
// the Reynolds solver samples the depth ~1e6 times, and most points are far from all
// but a few of the rails and wall bands. Candidates are those whose boxes (grown as
// their own tests grow them) touch the cell or its neighbours, so the lookup gives the
// same answer as testing every rail and edge.
struct CandidateBins {
  Box range{0, 0, 0, 0};
  int nx = 0, ny = 0;
  double ix = 0, iy = 0;  // cells per metre
  std::vector<std::uint32_t> poly_start, polys;  // per cell: rails, last first (the order of the test)
  std::vector<std::uint32_t> wall_start, walls;  // per cell: wall edges, in order

  // The cell of a point, or -1 when the point is outside every candidate box.
  long cell(double x, double y) const {
    if (nx == 0 || !range.contains(x, y)) return -1;
    const int i = std::clamp(int((x - range.x0) * ix), 0, nx - 1), j = std::clamp(int((y - range.y0) * iy), 0, ny - 1);
    return long(j) * nx + i;
  }
  void build(const std::vector<Box>& poly_boxes, const std::vector<Box>& wall_boxes) {
    bool any = false;
    for (const auto* boxes : {&poly_boxes, &wall_boxes})
      for (const Box& b : *boxes) {
        range = any ? Box{std::min(range.x0, b.x0), std::min(range.y0, b.y0), std::max(range.x1, b.x1),
                          std::max(range.y1, b.y1)}
                    : b;
        any = true;
      }
    nx = ny = any ? 64 : 0;
    if (!any) return;
    const double w = range.x1 - range.x0, h = range.y1 - range.y0;
    ix = w > 0 ? nx / w : 0.0;
    iy = h > 0 ? ny / h : 0.0;
    // A box covers its cells and one more on each side, so rounding in cell() can
    // never miss a candidate.
    auto fill = [&](const std::vector<Box>& boxes, bool reverse, std::vector<std::uint32_t>& start,
                    std::vector<std::uint32_t>& list) {
      std::vector<std::vector<std::uint32_t>> per(std::size_t(nx) * ny);
      for (std::size_t q = 0; q < boxes.size(); ++q) {
        const std::size_t k = reverse ? boxes.size() - 1 - q : q;
        const Box& b = boxes[k];
        const int i0 = std::clamp(int((b.x0 - range.x0) * ix) - 1, 0, nx - 1);
        const int i1 = std::clamp(int((b.x1 - range.x0) * ix) + 1, 0, nx - 1);
        const int j0 = std::clamp(int((b.y0 - range.y0) * iy) - 1, 0, ny - 1);
        const int j1 = std::clamp(int((b.y1 - range.y0) * iy) + 1, 0, ny - 1);
        for (int j = j0; j <= j1; ++j)
          for (int i = i0; i <= i1; ++i) per[std::size_t(j) * nx + i].push_back(std::uint32_t(k));
      }
      start.assign(1, 0);
      for (const auto& c : per) {
        list.insert(list.end(), c.begin(), c.end());
        start.push_back(std::uint32_t(list.size()));
      }
    };
    fill(poly_boxes, true, poly_start, polys);
    fill(wall_boxes, false, wall_start, walls);
  }
};

struct CmlRailGeometry::Impl {
  std::vector<Polygon> polys;
  std::vector<Plane> tops;
  std::vector<WallEdge> wall_edges;
  CandidateBins bins;
  double tol = 0;

  // The rail on top at (x, y) (CML frame) among those of bin `cell`, or -1.
  long top_rail(long cell, double x, double y) const {
    if (cell < 0) return -1;
    for (std::uint32_t q = bins.poly_start[cell]; q < bins.poly_start[cell + 1]; ++q)
      if (polys[bins.polys[q]].contains(x, y)) return long(bins.polys[q]);
    return -1;
  }
};

CmlRailGeometry::CmlRailGeometry(CmlRailFile file) : f_(std::move(file)), impl_(new Impl) {
  impl_->tol = 1e-12 * f_.length_m;
  // parse_cml_rail checks all this; a file assembled in code gets the same checks.
  if (!(f_.length_m > 0 && f_.width_m > 0))
    throw GeometryError(f_.source, 0, "L W T", "slider length and width must be positive");
  for (std::size_t w = 0; w < f_.walls.size(); ++w)
    if (f_.walls[w].s_m.size() < 2 || f_.walls[w].s_m.size() != f_.walls[w].r_m.size())
      throw GeometryError(f_.source, 0, "wall profile " + std::to_string(w + 1),
                          "needs at least 2 points and as many depths as distances");
  for (std::size_t r = 0; r < f_.rails.size(); ++r) {
    const auto& rail = f_.rails[r];
    bool ok = rail.x_m.size() >= 3 && rail.y_m.size() == rail.x_m.size() && rail.wall.size() == rail.x_m.size();
    for (int w : rail.wall) ok = ok && w >= 0 && std::size_t(w) <= f_.walls.size();
    if (!ok)
      throw GeometryError(f_.source, rail.line, "rail " + std::to_string(r + 1),
                          "needs at least 3 vertices, each with a wall profile number in [0, number of profiles]");
  }
  for (const auto& rail : f_.rails) {
    std::vector<Pt> v;
    for (std::size_t k = 0; k < rail.x_m.size(); ++k) v.push_back({rail.x_m[k], rail.y_m[k]});
    Polygon poly(std::move(v), impl_->tol);
    Plane top{rail.x_m[0], rail.y_m[0], rail.depth_m[0], 0.0, 0.0};
    if (rail.ramp &&
        !geometry_detail::plane_through({poly.vertices()[0], poly.vertices()[1], poly.vertices()[2]}, rail.depth_m,
                                        top))
      throw GeometryError(f_.source, rail.line, "rail " + std::to_string(impl_->polys.size() + 1),
                          "a ramp's first three vertices must not lie on one line (its top is the plane through them)");
    impl_->polys.push_back(std::move(poly));
    impl_->tops.push_back(top);
  }
  // The band of a wall edge, as CML Air draws it: the quadrilateral between the edge
  // offset outward by the profile's first and last distances, cut at each end by the
  // neighbouring edge offset by *its own* profile's distance (by zero when it has no
  // wall). Where neighbours differ, that quadrilateral is skewed or even crossed
  // (and tested by crossing number as it is). A point in it takes the profile at its
  // distance from the edge segment, if that distance is within the profile. This is
  // what CML's own evaluation of its sample shows (tests/geometry, docs/geometry.md):
  // no plain strip, no rounded corners where a neighbour has no wall.
  for (std::size_t r = 0; r < f_.rails.size(); ++r) {
    const auto& rail = f_.rails[r];
    // CML applies wall profiles on step rails above the base recess only.
    if (rail.ramp || !(rail.depth_m[0] < f_.base_depth_m)) continue;
    const Polygon& poly = impl_->polys[r];
    const auto& v = poly.vertices();
    const std::size_t n = v.size();
    const double orient = poly.signed_area() > 0 ? 1.0 : -1.0;
    std::vector<Pt> normal(n);
    for (std::size_t k = 0; k < n; ++k) {
      const Pt a = v[k], b = v[(k + 1) % n];
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      normal[k] = len > 0 ? Pt{orient * (b.y - a.y) / len, -orient * (b.x - a.x) / len} : Pt{0.0, 0.0};
    }
    const auto offset = [&](std::size_t k, bool outer) {
      if (rail.wall[k] == 0) return 0.0;
      const CmlWall& w = f_.walls[std::size_t(rail.wall[k] - 1)];
      return outer ? w.s_m.back() : w.s_m.front();
    };
    const auto line_c = [&](std::size_t k, double off) {
      return normal[k].x * v[k].x + normal[k].y * v[k].y + off;
    };
    for (std::size_t k = 0; k < n; ++k) {
      if (rail.wall[k] == 0) continue;
      const std::size_t prev = (k + n - 1) % n, next = (k + 1) % n;
      const Pt a = v[k], b = v[next], nk = normal[k];
      std::vector<Pt> band;
      for (bool outer : {false, true}) {
        const double ok = offset(k, outer);
        const Pt ca = meet(normal[prev], line_c(prev, offset(prev, outer)), nk, line_c(k, ok),
                           {a.x + ok * nk.x, a.y + ok * nk.y});
        const Pt cb = meet(nk, line_c(k, ok), normal[next], line_c(next, offset(next, outer)),
                           {b.x + ok * nk.x, b.y + ok * nk.y});
        if (!outer) {
          band.push_back(ca);
          band.push_back(cb);
        } else {
          band.push_back(cb);
          band.push_back(ca);
        }
      }
      const CmlWall& w = f_.walls[std::size_t(rail.wall[k] - 1)];
      const double ext = std::max(std::abs(w.s_m.front()), std::abs(w.s_m.back())) + impl_->tol;
      const Box reach{std::min(a.x, b.x) - ext, std::min(a.y, b.y) - ext, std::max(a.x, b.x) + ext,
                      std::max(a.y, b.y) + ext};
      impl_->wall_edges.push_back(
          {r, k, std::size_t(rail.wall[k] - 1), Polygon(std::move(band), impl_->tol), a, b, nk, reach});
    }
  }
  // Boxes as depth_cml_m tests them: a rail's grown by the on-edge tolerance, a wall
  // edge's reach cut to its band's grown box.
  std::vector<Box> poly_boxes, wall_boxes;
  const double t = impl_->tol;
  for (const Polygon& p : impl_->polys) {
    const Box& b = p.box();
    poly_boxes.push_back({b.x0 - t, b.y0 - t, b.x1 + t, b.y1 + t});
  }
  for (const WallEdge& e : impl_->wall_edges) {
    const Box& b = e.band.box();
    wall_boxes.push_back({std::max(e.reach.x0, b.x0 - t), std::max(e.reach.y0, b.y0 - t),
                          std::min(e.reach.x1, b.x1 + t), std::min(e.reach.y1, b.y1 + t)});
    Box& w = wall_boxes.back();
    if (w.x1 < w.x0 || w.y1 < w.y0) w = {e.reach.x0, e.reach.y0, e.reach.x0, e.reach.y0};  // never reached
  }
  impl_->bins.build(poly_boxes, wall_boxes);
}

CmlRailGeometry::~CmlRailGeometry() = default;
CmlRailGeometry::CmlRailGeometry(CmlRailGeometry&&) noexcept = default;

std::string CmlRailGeometry::region_at(double x, double y_slider) const {
  const double y = y_slider + 0.5 * f_.width_m;
  const long k = impl_->top_rail(impl_->bins.cell(x, y), x, y);
  return k < 0 ? "base recess" : "rail " + std::to_string(k + 1);
}

double CmlRailGeometry::depth_cml_m(double x, double y) const {
  const Impl& m = *impl_;
  const long cell = m.bins.cell(x, y);
  const long top = m.top_rail(cell, x, y);
  double d = top < 0 ? f_.base_depth_m : m.tops[std::size_t(top)](x, y);
  const std::uint32_t w0 = cell < 0 ? 0 : m.bins.wall_start[cell], w1 = cell < 0 ? 0 : m.bins.wall_start[cell + 1];
  for (std::uint32_t q = w0; q < w1; ++q) {
    const WallEdge& e = m.wall_edges[m.bins.walls[q]];
    if (!e.reach.contains(x, y) || !e.band.contains(x, y)) continue;
    const CmlWall& w = f_.walls[e.wall];
    // Distance to the edge segment (to its end point beyond it), signed by the side
    // of the edge's line: the band polygon alone reaches far along skewed ends.
    const double ex = e.b.x - e.a.x, ey = e.b.y - e.a.y;
    const double len2 = ex * ex + ey * ey;
    const double t = len2 > 0 ? std::clamp(((x - e.a.x) * ex + (y - e.a.y) * ey) / len2, 0.0, 1.0) : 0.0;
    const double dist = std::hypot(x - (e.a.x + t * ex), y - (e.a.y + t * ey));
    const double side = e.normal.x * (x - e.a.x) + e.normal.y * (y - e.a.y);
    double s = side > 0 ? dist : -dist;
    if (dist <= m.tol) s = 0.0;
    if (s < w.s_m.front() || s > w.s_m.back()) continue;
    const double r = interpolate(w, s);
    // A wall never deepens the surface outside its rail; on and inside the edge it
    // is the rail's own edge profile.
    d = s > 0 ? std::min(d, r) : r;
  }
  const double L = f_.length_m;
  if (f_.taper_length_m > 0 && x < f_.taper_length_m)
    d = std::max(d, f_.taper_length_m * f_.taper_angle_rad * (1.0 - x / f_.taper_length_m));
  const double xh = x / L, yh = y / L, wh = f_.width_m / L;
  d -= 4.0 * f_.crown_m * xh * (1.0 - xh);
  d -= 4.0 * f_.camber_m * yh * (wh - yh) / (wh * wh);
  d -= 4.0 * f_.twist_m * (xh - 0.5) * (yh - 0.5 * wh) / wh;
  return d;
}

namespace {
geometry_detail::FeatureLines collect_features(const CmlRailFile& f, const std::vector<Polygon>& polys,
                                               const std::vector<WallEdge>& wall_edges) {
  geometry_detail::FeatureLines lines(f.length_m, f.width_m);
  const double shift = -0.5 * f.width_m;
  for (const auto& p : polys) lines.add_polygon(p, shift);
  // The outer lines of the wall bands are where the depth profile bends.
  for (const WallEdge& e : wall_edges) {
    const auto& b = e.band.vertices();
    lines.add_edge({b[2].x, b[2].y + shift}, {b[3].x, b[3].y + shift});
  }
  if (f.taper_length_m > 0) lines.add_x(f.taper_length_m);
  return lines;
}
}  // namespace

std::vector<double> CmlRailGeometry::feature_x_m() const {
  return collect_features(f_, impl_->polys, impl_->wall_edges).x();
}

std::vector<double> CmlRailGeometry::feature_y_m() const {
  return collect_features(f_, impl_->polys, impl_->wall_edges).y();
}

}  // namespace hdisim
