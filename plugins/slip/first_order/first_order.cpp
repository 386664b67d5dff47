// First-order slip (Burgdorfer, ASME J. Basic Eng. 81:94, 1959): Qbar = 1 + 6 Kn.
#include "hdisim/law_slip.hpp"
#include "hdisim/plugin.hpp"
#include "slip_common/laws.hpp"

namespace {

// Maxwell's first-order slip condition is derived for the slip-flow regime.
class FirstOrderSlip final : public hdisim::LawSlip<hdisim::slip::LinearLaw> {
 public:
  explicit FirstOrderSlip(const hdisim::Params&)
      : LawSlip(hdisim::slip::kFirstOrder,
                hdisim::KnudsenRange{0.0, 0.1, "first-order slip is derived for the slip-flow regime, Kn <= 0.1"}) {}
};

}  // namespace

HDISIM_PLUGIN(hdisim::SlipModel, FirstOrderSlip, hdisim::kind::slip, "first_order", "1.0.0",
              "First-order slip (Burgdorfer 1959): Qbar = 1 + 6 Kn")
