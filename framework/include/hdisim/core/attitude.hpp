// Slider attitude in CML's conventions (docs/physics/conventions.md).
#pragma once

#include "hdisim/param_table.hpp"
#include "hdisim/params.hpp"

namespace hdisim {

struct Attitude {
  double fh_m = 10e-9;     // spacing of the ABS plane at the trailing-edge centre (CML "hm")
  double pitch_rad = 1e-4; // positive: leading edge up
  double roll_rad = 0.0;   // positive: the OD side (+y) closer to the disk

  // Spacing of the ABS plane (before recess) at (x, y): z + theta (L - x) - phi y.
  double plane_spacing_m(double length_m, double x_m, double y_m) const {
    return fh_m + pitch_rad * (length_m - x_m) - roll_rad * y_m;
  }

  // [attitude]: one declaration per key (ParamTable; defaults are the initializers above).
  static const ParamTable<Attitude>& table();
  static ParamList params();  // the [attitude] section
  static Attitude from(const Params& p);
};

}  // namespace hdisim
