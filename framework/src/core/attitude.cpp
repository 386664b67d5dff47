#include "hdisim/core/attitude.hpp"

namespace hdisim {

const ParamTable<Attitude>& Attitude::table() {
  static const ParamTable<Attitude> table = [] {
    ParamTable<Attitude> t;
    t.real("fh_m", &Attitude::fh_m, "m",
           "Spacing of the ABS plane at the trailing-edge centre (CML hm); may be negative where the trailing "
           "edge is recessed, the spacing of the ABS itself stays positive or in contact.")
        .range(-1e-6, 1e-3);
    t.real("pitch_rad", &Attitude::pitch_rad,
           "rad", "Pitch angle; positive raises the leading edge.").range(-0.01, 0.01);
    t.real("roll_rad", &Attitude::roll_rad, "rad", "Roll angle; positive brings the OD side (+y) closer to the disk.")
        .range(-0.01, 0.01);
    return t;
  }();
  return table;
}

ParamList Attitude::params() { return table().list(); }

Attitude Attitude::from(const Params& p) { return table().read(p); }

}  // namespace hdisim
