// First-order slip (Burgdorfer, ASME J. Basic Eng. 81:94, 1959): Qbar = 1 + 6 Kn.
#include "hdisim/plugin.hpp"
#include "hdisim/slip_model.hpp"
#include "slip_common/laws.hpp"

namespace {

class FirstOrderSlip final : public hdisim::SlipModel {
 public:
  explicit FirstOrderSlip(const hdisim::Params&) {}
  static hdisim::ParamList params() { return {}; }

  void flow_factor(std::span<const double> D, std::span<const double>, std::span<double> qbar,
                   std::span<double> dqdD) const override {
    hdisim::slip::apply_law(hdisim::slip::kFirstOrder, D, qbar, dqdD);
  }

  // Maxwell's first-order slip condition is derived for the slip-flow regime.
  hdisim::KnudsenRange knudsen_range() const override {
    return {0.0, 0.1, "first-order slip is derived for the slip-flow regime, Kn <= 0.1"};
  }
};

}  // namespace

HDISIM_PLUGIN(hdisim::SlipModel, FirstOrderSlip, hdisim::kind::slip, "first_order", "1.0.0",
              "First-order slip (Burgdorfer 1959): Qbar = 1 + 6 Kn")
