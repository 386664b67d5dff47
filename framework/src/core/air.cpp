#include "hdisim/core/air.hpp"

namespace hdisim {

const ParamTable<AirProperties>& AirProperties::table() {
  static const ParamTable<AirProperties> table = [] {
    ParamTable<AirProperties> t;
    t.real("pressure_Pa", &AirProperties::pressure_Pa, "Pa", "Ambient pressure p_a.").positive();
    t.real("viscosity_Pa_s", &AirProperties::viscosity_Pa_s, "Pa s", "Dynamic viscosity of air.").positive();
    t.real("mean_free_path_m", &AirProperties::mean_free_path_m,
           "m", "Mean free path of air at ambient pressure.").positive();
    return t;
  }();
  return table;
}

ParamList AirProperties::params() { return table().list(); }

AirProperties AirProperties::from(const Params& p) { return table().read(p); }

}  // namespace hdisim
