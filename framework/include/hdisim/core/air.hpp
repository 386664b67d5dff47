// Air at ambient: the reference state of the Reynolds equation (docs/physics/conventions.md).
#pragma once

#include "hdisim/param_table.hpp"
#include "hdisim/params.hpp"

namespace hdisim {

struct AirProperties {
  double pressure_Pa = 101325.0;      // ambient pressure p_a
  double viscosity_Pa_s = 1.806e-5;   // dynamic viscosity mu
  double mean_free_path_m = 63.5e-9;  // mean free path lambda_a at p_a

  // [air]: one declaration per key (ParamTable; defaults are the initializers above).
  static const ParamTable<AirProperties>& table();
  static ParamList params();          // the [air] section
  static AirProperties from(const Params& p);
};

}  // namespace hdisim
