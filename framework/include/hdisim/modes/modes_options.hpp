// The [modes] section: the band and the degrees of freedom of `hdisim modes`, the
// linearised dynamics of the slider about its steady state (docs/physics/modes.md).
#pragma once

#include <array>
#include <string>

#include "hdisim/core/dofs.hpp"
#include "hdisim/param_table.hpp"
#include "hdisim/params.hpp"

namespace hdisim {

struct ModesOptions {
  double f_min_Hz = 1e3, f_max_Hz = 3e6;  // modes and film coefficients in this band
  int points = 100;                       // film coefficients: log-spaced frequencies
  std::array<bool, 6> dofs{true, true, true, true, true, true};  // SixDof order: z, pitch, roll, x, y, yaw
  std::string at = "steady";              // "steady" or "attitude" ([attitude])
  double tolerance = 1e-4;                // the film's reduced model: relative residual
  // A slider mode's residue is 0.95-1.05; on grids of 257^2 and finer the film's own
  // relaxation roots reach 0.10-0.18 (docs/physics/modes.md), so the cut sits between.
  double min_participation = 0.5;
  double max_damping_ratio = 0.3;         // more damped roots are relaxation, not oscillation
  bool snap_in_margin = true;             // from steady: the distance to snap-in below the state

  // [modes]: one declaration per key (ParamTable; defaults are the initializers above).
  static const ParamTable<ModesOptions>& table();
  static ParamList params();
  // Throws std::invalid_argument "[modes] <key>: ..." for a bad band or DOF list.
  static ModesOptions from(const Params& p);
};

}  // namespace hdisim
