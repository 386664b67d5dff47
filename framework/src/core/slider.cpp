#include "hdisim/core/slider.hpp"

#include <stdexcept>
#include <string>

namespace hdisim {

const ParamTable<SliderSpec>& SliderSpec::table() {
  static const ParamTable<SliderSpec> table = [] {
    ParamTable<SliderSpec> t;
    // Bounded: a slider of 1e-200 m (or 1e200) is a typo that would reach the solver
    // as a 0/0 (fuzzing found it in rail files).
    t.real("length_m", &SliderSpec::length_m, "m", "Slider length L (x, leading to trailing edge).").range(1e-5, 0.1);
    t.real("width_m", &SliderSpec::width_m, "m", "Slider width B (y).").range(1e-5, 0.1);
    t.real("thickness_m", &SliderSpec::thickness_m,
           "m", "Slider thickness (load point height above the ABS).").range(1e-5, 0.1);
    t.string("abs", &SliderSpec::abs,
             "ABS geometry file: native TOML (.toml) or CML Air rail file; empty = flat slider. "
                        "Relative paths are read from the config file's folder.");
    t.real("density_kg_m3", &SliderSpec::density_kg_m3, "kg/m^3",
           "Slider density (Al2O3-TiC), for the mass and inertia when they are not given.")
        .positive();
    t.real("mass_kg", &SliderSpec::mass_kg,
           "kg", "Slider mass; 0: density x length x width x thickness.").non_negative();
    t.real("inertia_pitch_kg_m2", &SliderSpec::inertia_pitch_kg_m2, "kg m^2",
           "Moment of inertia about the pitch axis (y) through the mass centre; 0: uniform box.")
        .non_negative();
    t.real("inertia_roll_kg_m2", &SliderSpec::inertia_roll_kg_m2, "kg m^2",
           "Moment of inertia about the roll axis (x) through the mass centre; 0: uniform box.")
        .non_negative();
    t.real("inertia_yaw_kg_m2", &SliderSpec::inertia_yaw_kg_m2, "kg m^2",
           "Moment of inertia about the yaw axis (z) through the mass centre; 0: uniform box.")
        .non_negative();
    t.reals("mass_centre_m", &SliderSpec::mass_centre_m, "m",
            "Mass centre [x, y, z] in the slider frame (x from the leading edge, y from the centre "
            "line, z above the ABS); empty: the box centre [L/2, 0, T/2].");
    t.reals("transducer_m", &SliderSpec::transducer_m, "m",
            "Transducer (read/write element) position [x, y] in the slider frame, whose spacing "
            "is reported as fh_transducer_m; empty: none.");
    return t;
  }();
  return table;
}

ParamList SliderSpec::params() { return table().list(); }

SliderSpec SliderSpec::from(const Params& p) {
  const SliderSpec s = table().read(p);
  if (!s.mass_centre_m.empty() && s.mass_centre_m.size() != 3)
    throw std::invalid_argument("[slider] mass_centre_m: expected 3 values [x, y, z] in metres, got " +
                                std::to_string(s.mass_centre_m.size()));
  if (!s.transducer_m.empty() && s.transducer_m.size() != 2)
    throw std::invalid_argument("[slider] transducer_m: expected 2 values [x, y] in metres, got " +
                                std::to_string(s.transducer_m.size()));
  return s;
}

SliderBody SliderSpec::body() const {
  const double L = length_m, B = width_m, T = thickness_m;
  SliderBody b;
  b.mass_kg = mass_kg > 0 ? mass_kg : density_kg_m3 * L * B * T;
  const double m = b.mass_kg;
  // Uniform box about its centre: I = m (a^2 + b^2) / 12 for the two edges normal to the axis.
  b.inertia_pitch_kg_m2 = inertia_pitch_kg_m2 > 0 ? inertia_pitch_kg_m2 : m * (L * L + T * T) / 12.0;
  b.inertia_roll_kg_m2 = inertia_roll_kg_m2 > 0 ? inertia_roll_kg_m2 : m * (B * B + T * T) / 12.0;
  b.inertia_yaw_kg_m2 = inertia_yaw_kg_m2 > 0 ? inertia_yaw_kg_m2 : m * (L * L + B * B) / 12.0;
  if (mass_centre_m.size() == 3) {
    b.centre_x_m = mass_centre_m[0];
    b.centre_y_m = mass_centre_m[1];
    b.centre_z_m = mass_centre_m[2];
  } else {
    b.centre_x_m = 0.5 * L;
    b.centre_y_m = 0.0;
    b.centre_z_m = 0.5 * T;
  }
  return b;
}

}  // namespace hdisim
