#include "hdisim/steady/snap_in_margin.hpp"

#include <algorithm>
#include <stdexcept>

namespace hdisim {

namespace {
// Steps double from 0.025 nm up to this, then stay: a dip of the net force narrower
// than a step deep in contact would be missed, so the step stays short of a nanometre.
constexpr double kMaxStep_m = 0.4e-9;
}  // namespace

SnapInMargin snap_in_margin(const SteadyProblem& problem, const SteadyResult& steady, const SteadyOptions& options,
                            double search_m) {
  const Attitude& state = steady.attitude;
  SnapInMargin m;
  // The scaled vertical imbalance (F_z - preload) / preload with the slider `d` lower:
  // positive while the air and contact push it back up. Each solve starts from the
  // last one's film (the steady state's first): a cold start from ambient pressure may
  // not find a film this close to contact. A film that cannot be solved counts as "not
  // pushed back": while stepping it ends the search (the depth reached is the margin, a
  // lower bound); while bisecting it can only move the bracket's upper end down, inside
  // a bracket whose crossing the stepping already found.
  bool failed = false;
  std::vector<double> film = steady.bearing.pressure_Pa;
  auto restoring = [&](double d) {
    Attitude a = state;
    a.fh_m -= d;
    ++m.solves;
    try {
      return scaled_imbalance(problem, a, options, &film)[0];
    } catch (const std::exception&) {
      failed = true;
      return 0.0;
    }
  };
  double lo = 0, hi = 0;
  for (double d = 0.025e-9;; d = std::min(d + std::min(d, kMaxStep_m), search_m)) {
    if (restoring(d) <= 0) {
      hi = d;
      break;
    }
    lo = d;
    if (d >= search_m) {
      m.margin_m = search_m;
      return m;
    }
  }
  if (failed) {
    m.margin_m = lo;
    m.film_failed = true;
    return m;
  }
  for (int k = 0; k < 5; ++k) {
    const double mid = 0.5 * (lo + hi);
    (restoring(mid) <= 0 ? hi : lo) = mid;
  }
  m.found = true;
  m.margin_m = 0.5 * (lo + hi);
  return m;
}

}  // namespace hdisim
