// CML Air's standard air (cml_run.hpp has the formulas and where they come from).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "hdisim/geometry/cml_run.hpp"
#include "hdisim/geometry/geometry_error.hpp"

namespace hdisim {

CmlAir cml_air(const CmlRun& run) {
  if (run.use_standard_air == 0) return {run.p0_Pa, run.viscosity_Pa_s, run.mean_free_path_m};
  const double T = 273.15 + run.temperature_C;
  if (!(T > 0)) {
    std::ostringstream os;
    os << "use_standard_air = 1 at " << run.temperature_C << " C: expected a temperature above -273.15 C";
    throw GeometryError(run.source, run.line("temperature"), "temperature", os.str());
  }
  // CML sorts its altitudes and runs the first.
  const double a = run.altitudes_m.empty() ? 0.0 : *std::min_element(run.altitudes_m.begin(), run.altitudes_m.end());
  const double lapse = 1 - 0.0065 * a / 288.16;
  if (!(lapse > 0)) {
    std::ostringstream os;
    os << "use_standard_air = 1 at altitude " << a
       << " m: CML's barometric formula holds below 44.3 km; set use_standard_air = 0 and the air values you want";
    throw GeometryError(run.source, run.line("altitudes"), "altitudes", os.str());
  }
  constexpr double kGasConstant = 8.31432, kAvogadro = 6.02213e23, kMoleculeDiameter_m = 3.65e-10;
  const double p = 101325.0 * std::pow(lapse, 5.256);
  const double mu = 1.458e-6 * std::pow(T, 1.5) / (T + 110.4);
  const double lambda =
      kGasConstant * T / (std::sqrt(2.0) * M_PI * kMoleculeDiameter_m * kMoleculeDiameter_m * kAvogadro * p);
  return {p, mu, lambda, a};
}

}  // namespace hdisim
