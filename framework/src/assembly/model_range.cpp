#include "hdisim/assembly/model_range.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace hdisim {

namespace {

std::string number(double v, const std::string& unit) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return unit == "1" || unit.empty() ? std::string(buf) : std::string(buf) + " " + unit;
}

// The largest local Knudsen number lambda_a p_a / (p h) of the film (h floored as the
// solver floors it; nodes at or below a zero floor are the contact's), against the
// slip law's range.
void knudsen_note(const SliderCase& c, const BearingSolution& film, std::vector<RangeNote>& out) {
  const KnudsenRange range = c.slip.object->knudsen_range();
  if (!(range.max < INFINITY) && !(range.min > 0)) return;
  const double floor = c.solver->options().spacing_floor_m, scale = c.air.mean_free_path_m * c.air.pressure_Pa;
  double hi = -INFINITY, lo = INFINITY;
  std::size_t k_hi = 0, k_lo = 0;
  for (std::size_t k = 0; k < film.spacing_m.size(); ++k) {
    const double h = std::max(film.spacing_m[k], floor), p = film.pressure_Pa[k];
    if (!(h > 0) || !(p > 0)) continue;
    const double kn = scale / (p * h);
    if (kn > hi) hi = kn, k_hi = k;
    if (kn < lo) lo = kn, k_lo = k;
  }
  const Grid& g = c.grid();
  auto note = [&](double kn, double bound, std::size_t k) {
    out.push_back({"slip", c.slip.name,
                   {"local Knudsen number lambda_a p_a / (p h)", "1", kn, bound, "the law's range: " + range.basis,
                    g.x_m[k % g.nx()], g.y_m[k / g.nx()], false}});
  };
  if (hi > range.max) note(hi, range.max, k_hi);
  if (lo < range.min) note(lo, range.min, k_lo);
}

// The contact patch on the air-bearing grid: the nodes with contact pressure, counted
// across in x and in y.
void resolution_note(const SliderCase& c, std::vector<RangeNote>& out) {
  const std::vector<double>& p = c.surface->fields().contact_Pa;
  const Grid& g = c.grid();
  std::set<std::size_t> columns, rows;
  std::size_t peak = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (!(p[k] > 0)) continue;
    columns.insert(k % g.nx());
    rows.insert(k / g.nx());
    if (p[k] > p[peak]) peak = k;
  }
  if (columns.empty()) return;
  const bool x_fewer = columns.size() <= rows.size();
  const double across = double(std::min(columns.size(), rows.size()));
  if (across >= kMinContactNodes) return;
  out.push_back({"grid", "",
                 {std::string("nodes across the contact patch (in ") + (x_fewer ? "x" : "y") + ")", "1", across,
                  kMinContactNodes,
                  "the fewest that resolve it; refine the grid there ([grid] refine_x_m and refine_y_m bands, or nx "
                  "and ny)",
                  g.x_m[peak % g.nx()], g.y_m[peak / g.nx()], false}});
}

// Which of two notes of one quantity is further past its bound.
bool worse(const OutOfRange& a, const OutOfRange& b) {
  const bool upper = a.value > a.bound;
  return upper ? a.value > b.value : a.value < b.value;
}

}  // namespace

std::string RangeNote::line() const {
  const OutOfRange& r = range;
  char where[96];
  std::snprintf(where, sizeof where, " at x = %.4f mm, y = %.4f mm", r.x_m * 1e3, r.y_m * 1e3);
  return "[" + section + "]" + (model.empty() ? "" : " " + model) + ": " + r.quantity + " " +
         number(r.value, r.unit) + where + " is " + (r.value > r.bound ? "above " : "below ") +
         number(r.bound, r.unit) + ", " + r.bound_is;
}

std::vector<RangeNote> resolution_notes(const SliderCase& c) {
  std::vector<RangeNote> out;
  if (c.contact) resolution_note(c, out);
  return out;
}

std::vector<RangeNote> range_notes(const SliderCase& c, const BearingSolution* film, const SurfaceLoads& surface,
                                   bool resolution) {
  std::vector<RangeNote> out;
  if (c.contact) {
    for (const OutOfRange& r : surface.contact_report.out_of_range)
      if (std::isfinite(r.value) && std::isfinite(r.bound)) out.push_back({"contact", c.contact.name, r});
    if (resolution) resolution_note(c, out);
  }
  if (film && film->spacing_m.size() == c.grid().size()) knudsen_note(c, *film, out);
  return out;
}

InvalidState invalid_solved_state(const SliderCase& c, const BearingSolution& s, const std::vector<RangeNote>& notes,
                                  const std::string& command) {
  if (!c.contact && !(s.fh_min_m > 0)) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "%s: the slider is in the disk: the spacing is %.4g nm at x = %.4f mm, y = %.4f mm, and without a "
                  "contact model ([contact] model) the air bearing has no meaning at a spacing <= 0 (raise [attitude] "
                  "fh_m or pitch_rad, or choose a [contact] model)",
                  command.c_str(), s.fh_min_m * 1e9, s.fh_min_location_m[0] * 1e3, s.fh_min_location_m[1] * 1e3);
    return InvalidState{buf, s.fh_min_location_m[0], s.fh_min_location_m[1], s.fh_min_m};
  }
  if (const RangeNote* bad = first_invalid(notes))
    return InvalidState{command + ": the contact is past what its model is valid for: " + bad->line(), bad->range.x_m,
                        bad->range.y_m, s.fh_min_m};
  return {};
}

const RangeNote* first_invalid(const std::vector<RangeNote>& notes) {
  for (const RangeNote& n : notes)
    if (n.range.invalid) return &n;
  return nullptr;
}

void RangeLog::add(const std::vector<RangeNote>& notes, double t_s) {
  for (const RangeNote& n : notes) {
    auto it = std::find_if(worst_.begin(), worst_.end(), [&](const Worst& w) {
      return w.note.section == n.section && w.note.range.quantity == n.range.quantity;
    });
    if (it == worst_.end())
      worst_.push_back({n, t_s});
    else if (worse(n.range, it->note.range))
      *it = {n, t_s};
  }
}

std::vector<std::string> RangeLog::lines() const {
  std::vector<std::string> out;
  for (const Worst& w : worst_) {
    char at[64];
    std::snprintf(at, sizeof at, " (worst at t = %.6g s)", w.t_s);
    out.push_back(w.note.line() + at);
  }
  return out;
}

}  // namespace hdisim
