// The [slider] section: body dimensions and the ABS geometry file.
#pragma once

#include <string>
#include <vector>

#include "hdisim/param_table.hpp"
#include "hdisim/params.hpp"

namespace hdisim {

// Rigid-body properties of the slider for the dynamic solver, slider frame (x from
// the leading edge, y from the centre line, z up from the ABS plane).
struct SliderBody {
  double mass_kg = 0;
  double inertia_pitch_kg_m2 = 0, inertia_roll_kg_m2 = 0, inertia_yaw_kg_m2 = 0;
  double centre_x_m = 0, centre_y_m = 0, centre_z_m = 0;  // mass centre G
};

struct SliderSpec {
  double length_m = 0.85e-3;
  double width_m = 0.70e-3;
  double thickness_m = 0.23e-3;
  std::string abs;  // ABS geometry file (native .toml or CML Rail.dat); empty = flat
  double density_kg_m3 = 4250;  // used where mass or inertia are not given
  double mass_kg = 0;           // 0: density x L B T
  double inertia_pitch_kg_m2 = 0, inertia_roll_kg_m2 = 0, inertia_yaw_kg_m2 = 0;  // 0: uniform box
  std::vector<double> mass_centre_m;  // [x, y, z]; empty: the box centre (L/2, 0, T/2)
  // Points of interest (the transducer): name and [x, y] in the slider frame.
  std::vector<double> transducer_m;   // [x, y]; empty: none

  // Mass, inertia and mass centre, with the defaults above filled in.
  SliderBody body() const;

  // [slider]: one declaration per key (ParamTable; defaults are the initializers above).
  static const ParamTable<SliderSpec>& table();
  static ParamList params();
  static SliderSpec from(const Params& p);
};

}  // namespace hdisim
