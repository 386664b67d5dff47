// Continuum (no-slip) flow: Qbar = 1, the classical Reynolds equation. The reference
// against which the slip corrections are measured (docs/physics/slip.md, reynolds.md).
#include <algorithm>

#include "hdisim/plugin.hpp"
#include "hdisim/slip_model.hpp"
#include "slip_common/laws.hpp"

namespace {

class ContinuumSlip final : public hdisim::SlipModel {
 public:
  explicit ContinuumSlip(const hdisim::Params&) {}
  static hdisim::ParamList params() { return {}; }

  void flow_factor(std::span<const double> D, std::span<const double>, std::span<double> qbar,
                   std::span<double> dqdD) const override {
    hdisim::slip::check_spans(D, qbar, dqdD);
    std::fill(qbar.begin(), qbar.end(), 1.0);
    std::fill(dqdD.begin(), dqdD.end(), 0.0);
  }

  // No slip at the walls: the plain Couette shear mu U / h, unlike the slip laws.
  void shear_factors(std::span<const double>, std::span<double> couette,
                     std::span<double> poiseuille) const override {
    std::fill(couette.begin(), couette.end(), 1.0);
    std::fill(poiseuille.begin(), poiseuille.end(), 1.0);
  }

  // The continuum regime of gas dynamics (no slip at the walls): Kn below 0.01.
  hdisim::KnudsenRange knudsen_range() const override {
    return {0.0, 0.01, "no-slip flow holds in the continuum regime, Kn <= 0.01"};
  }
};

}  // namespace

HDISIM_PLUGIN(hdisim::SlipModel, ContinuumSlip, hdisim::kind::slip, "continuum", "1.0.0",
              "Continuum flow, no slip: Qbar = 1")
