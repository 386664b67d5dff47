// How far a steady state is from snapping into contact: the slider pushed toward the
// disk (heave at its steady pitch and roll, the film at rest) gains restoring air and
// contact force and loses it to the attraction, which grows faster (h^-3). Where the
// net force stops pushing it back there is a second, unstable equilibrium; a release
// that overshoots past it is pulled in (docs/design.md, "Snap-in").
#pragma once

#include "hdisim/steady/steady_solver.hpp"

namespace hdisim {

struct SnapInMargin {
  // Heave below the steady state to the unstable equilibrium; search_m when none is that close,
  // or the depth reached when the film could not be solved deeper (both lower bounds).
  double margin_m = 0;
  bool found = false;    // an unstable equilibrium within search_m
  bool film_failed = false;  // the search ended where the film could not be solved
  int solves = 0;        // Reynolds solves taken
};

// `steady`: a converged steady state of `problem` (its attitude and film). Steps down
// by 0.025 nm, doubling to steps of 0.4 nm, to `search_m` (4 nm: past the seed's 2 nm
// release) until the scaled vertical imbalance stops pushing the slider back up, then
// bisects that bracket to 1/32 of it: 9 to 20 Reynolds solves. (A dip of the net
// force narrower than a step, between two depths where it pushes back, would be missed.)
SnapInMargin snap_in_margin(const SteadyProblem& problem, const SteadyResult& steady, const SteadyOptions& options = {},
                            double search_m = 4e-9);

}  // namespace hdisim
