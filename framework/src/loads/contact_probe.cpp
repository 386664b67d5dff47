#include "hdisim/loads/contact_probe.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>

#include "hdisim/text.hpp"

namespace hdisim {

namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

struct Row {
  double x, y, gap;
  std::size_t line;
};

// Distinct values of one coordinate (equal within 1e-9 of the extent), sorted, with
// the line where each first appears.
std::vector<std::pair<double, std::size_t>> distinct(std::vector<std::pair<double, std::size_t>> v) {
  std::sort(v.begin(), v.end());
  const double tol = 1e-9 * std::max(v.back().first - v.front().first, 1e-300);
  std::vector<std::pair<double, std::size_t>> out;
  for (const auto& p : v)
    if (out.empty() || p.first - out.back().first > tol)
      out.push_back(p);
    else
      out.back().second = std::min(out.back().second, p.second);
  return out;
}

// Uniform spacing of the distinct values; throws naming the first uneven step.
double spacing(const std::string& file, const char* axis, const std::vector<std::pair<double, std::size_t>>& v) {
  const double step = v[1].first - v[0].first;
  for (std::size_t k = 2; k < v.size(); ++k) {
    const double s = v[k].first - v[k - 1].first;
    if (std::fabs(s - step) > 1e-6 * step)
      throw std::runtime_error(file + ": line " + std::to_string(v[k].second) + ": " + axis + " spacing is not uniform: " +
                               axis + " = " + num(v[k - 1].first) + " to " + num(v[k].first) + " m is " + num(s) +
                               " m, the first step is " + num(step) + " m (the grid must be uniform in " + axis + ")");
  }
  return step;
}

}  // namespace

ContactSurface read_contact_surface(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw std::runtime_error(file + ": cannot open the surface file");
  text::CsvRows csv(in);
  std::vector<std::string> header;
  if (csv.next()) header = csv.cells();
  const char* const names[3] = {"x_m", "y_m", "gap_m"};
  if (header.empty()) throw std::runtime_error(file + ": empty: expected a header x_m,y_m,gap_m and rows of numbers");
  const std::size_t header_line = csv.line();
  int col[3] = {-1, -1, -1};
  for (std::size_t c = 0; c < header.size(); ++c)
    for (int k = 0; k < 3; ++k)
      if (header[c] == names[k]) {
        if (col[k] >= 0)
          throw std::runtime_error(file + ": line " + std::to_string(header_line) + ": column " + names[k] + " appears twice");
        col[k] = int(c);
      }
  for (int k = 0; k < 3; ++k)
    if (col[k] < 0)
      throw std::runtime_error(file + ": line " + std::to_string(header_line) + ": missing column " + names[k] +
                               " (the header must name x_m, y_m and gap_m; got '" + csv.text() + "')");

  std::vector<Row> rows;
  while (csv.next()) {
    const std::size_t lineno = csv.line();
    const auto& cells = csv.cells();
    if (cells.size() != header.size())
      throw std::runtime_error(file + ": line " + std::to_string(lineno) + ": " + std::to_string(cells.size()) +
                               " values, the header (line " + std::to_string(header_line) + ") has " +
                               std::to_string(header.size()) + " columns");
    double v[3];
    for (int k = 0; k < 3; ++k) {
      const std::string& s = cells[std::size_t(col[k])];
      if (!text::parse_number(s, v[k]))
        throw std::runtime_error(file + ": line " + std::to_string(lineno) + ": " + names[k] + " '" + s +
                                 "' is not a number");
      if (!std::isfinite(v[k]))
        throw std::runtime_error(file + ": line " + std::to_string(lineno) + ": " + names[k] + " is " + s +
                                 " (expected a finite number)");
    }
    rows.push_back({v[0], v[1], v[2], lineno});
  }
  if (rows.empty()) throw std::runtime_error(file + ": no rows after the header (expected x_m,y_m,gap_m values)");

  std::vector<std::pair<double, std::size_t>> xs, ys;
  for (const auto& r : rows) {
    xs.emplace_back(r.x, r.line);
    ys.emplace_back(r.y, r.line);
  }
  const auto ux = distinct(xs), uy = distinct(ys);
  if (ux.size() < 2 || uy.size() < 2)
    throw std::runtime_error(file + ": the grid has " + std::to_string(ux.size()) + " x " + std::to_string(uy.size()) +
                             " nodes (" + std::to_string(rows.size()) +
                             " rows); it needs at least 2 distinct x and 2 distinct y values");
  const double dx = spacing(file, "x", ux), dy = spacing(file, "y", uy);
  const std::size_t nx = ux.size(), ny = uy.size();

  ContactSurface s;
  s.grid.x_m.resize(nx);
  s.grid.y_m.resize(ny);
  for (std::size_t i = 0; i < nx; ++i) s.grid.x_m[i] = ux[0].first + double(i) * dx;
  for (std::size_t j = 0; j < ny; ++j) s.grid.y_m[j] = uy[0].first + double(j) * dy;
  s.grid.area_m2.assign(nx * ny, dx * dy);
  s.gap_m.assign(nx * ny, 0.0);
  std::vector<std::size_t> seen(nx * ny, 0);
  for (const auto& r : rows) {
    const std::size_t i = std::size_t(std::llround((r.x - ux[0].first) / dx));
    const std::size_t j = std::size_t(std::llround((r.y - uy[0].first) / dy));
    const std::size_t k = j * nx + i;
    if (seen[k])
      throw std::runtime_error(file + ": line " + std::to_string(r.line) + ": node x = " + num(r.x) + ", y = " + num(r.y) +
                               " repeats line " + std::to_string(seen[k]));
    seen[k] = r.line;
    s.gap_m[k] = r.gap;
  }
  for (std::size_t k = 0; k < seen.size(); ++k)
    if (!seen[k])
      throw std::runtime_error(file + ": the rows do not fill a tensor grid: node x = " + num(s.grid.x_m[k % nx]) +
                               ", y = " + num(s.grid.y_m[k / nx]) + " is missing (" + std::to_string(nx) + " x " +
                               std::to_string(ny) + " = " + std::to_string(nx * ny) + " nodes, " +
                               std::to_string(rows.size()) + " rows)");
  return s;
}

namespace {

class Prober {
 public:
  Prober(ContactModel& m, const ContactSurface& s) : m_(m), s_(s), gap_(s.gap_m.size()) {
    out_.pressure_Pa.assign(s.gap_m.size(), 0.0);
    out_.deformation_m.assign(s.gap_m.size(), 0.0);
    m_.bind(s.grid.view());
  }

  double force(double approach) {
    for (std::size_t k = 0; k < gap_.size(); ++k) gap_[k] = s_.gap_m[k] - approach;
    out_.report = m_.pressure(gap_, out_.pressure_Pa, {});
    ++out_.evaluations;
    out_.approach_m = approach;
    if (!out_.report.converged)
      throw std::runtime_error("the contact model did not converge at approach " + num(approach) + " m (" +
                               std::to_string(out_.report.iterations) + " iterations, residual " +
                               num(out_.report.residual) +
                               "); raise its iteration cap or loosen its tolerance with --set");
    double f = 0;
    for (std::size_t k = 0; k < gap_.size(); ++k) {
      if (!std::isfinite(out_.pressure_Pa[k]))
        throw std::runtime_error("the contact model returned a non-finite pressure at x = " +
                                 num(s_.grid.x_m[k % s_.grid.nx()]) + " m, y = " + num(s_.grid.y_m[k / s_.grid.nx()]) +
                                 " m");
      f += out_.pressure_Pa[k] * s_.grid.area_m2[k];
    }
    out_.force_N = f;
    return f;
  }

  ContactProbe finish() {
    m_.deformation(out_.deformation_m);
    return std::move(out_);
  }

 private:
  ContactModel& m_;
  const ContactSurface& s_;
  std::vector<double> gap_;
  ContactProbe out_;
};

}  // namespace

ContactProbe contact_at_approach(ContactModel& model, const ContactSurface& surface, double approach_m) {
  Prober p(model, surface);
  p.force(approach_m);
  return p.finish();
}

ContactProbe contact_at_load(ContactModel& model, const ContactSurface& surface, double load_N) {
  if (!(load_N > 0) || !std::isfinite(load_N)) throw std::invalid_argument("the load must be a finite number > 0");
  Prober p(model, surface);
  const auto [lo_it, hi_it] = std::minmax_element(surface.gap_m.begin(), surface.gap_m.end());
  const double first_touch = *lo_it;  // where the closest points meet
  double step = std::max(1e-12, 1e-3 * (*hi_it - *lo_it));
  // Bracket F(lo) < load <= F(hi), stepping away from first touch by doubling steps
  // (down when the model already carries the load there, as asperity models may).
  double lo, hi, flo, fhi;
  const double f0 = p.force(first_touch);
  auto unreachable = [&](double f) {
    return std::runtime_error("no approach up to " + num(step) + " m from first touch carries " + num(load_N) +
                              " N (the force reached " + num(f) + " N)");
  };
  if (f0 < load_N) {
    lo = first_touch;
    flo = f0;
    for (int k = 0;; ++k, step *= 2) {
      hi = lo + step;
      fhi = p.force(hi);
      if (fhi >= load_N) break;
      if (k == 100) throw unreachable(fhi);
      lo = hi;
      flo = fhi;
    }
  } else {
    hi = first_touch;
    fhi = f0;
    for (int k = 0;; ++k, step *= 2) {
      lo = hi - step;
      flo = p.force(lo);
      if (flo < load_N) break;
      if (k == 100) throw unreachable(flo);
      hi = lo;
      fhi = flo;
    }
  }
  const double rtol = 1e-6;
  if (fhi - load_N <= rtol * load_N) {
    p.force(hi);
    return p.finish();
  }
  // Illinois: regula falsi that halves the weight of an end kept twice.
  int side = 0;
  double wlo = flo - load_N, whi = fhi - load_N;
  for (int k = 0; k < 200; ++k) {
    double d = (lo * whi - hi * wlo) / (whi - wlo);
    if (!(d > lo && d < hi)) d = 0.5 * (lo + hi);
    const double r = p.force(d) - load_N;
    if (std::fabs(r) <= rtol * load_N) return p.finish();
    if (hi - lo <= 4e-16 * std::max(std::fabs(lo), std::fabs(hi)))
      throw std::runtime_error("the force jumps from " + num(load_N + wlo) + " to " + num(load_N + whi) +
                               " N at approach " + num(d) + " m: no approach carries " + num(load_N) + " N");
    if (r < 0) {
      lo = d;
      wlo = r;
      if (side == -1) whi *= 0.5;
      side = -1;
    } else {
      hi = d;
      whi = r;
      if (side == 1) wlo *= 0.5;
      side = 1;
    }
  }
  throw std::runtime_error("the search for the approach carrying " + num(load_N) + " N did not converge in 200 steps");
}

}  // namespace hdisim
