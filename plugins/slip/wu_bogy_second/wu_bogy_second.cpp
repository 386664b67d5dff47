// Wu & Bogy's new second-order slip (ASME J. Tribol. 125:558, 2003): Qbar = 1 + 4 Kn + 3 Kn^2.
// Its Kn^2 term makes Qbar P H^3 scale like the Couette flux P H as H -> 0, which keeps
// the contact pressure bounded (docs/physics/slip.md).
#include "hdisim/law_slip.hpp"
#include "hdisim/plugin.hpp"
#include "slip_common/laws.hpp"

HDISIM_PLUGIN(hdisim::SlipModel, hdisim::FixedLawSlip<hdisim::slip::kWuBogySecond>, hdisim::kind::slip,
              "wu_bogy_second", "1.0.0",
              "Wu-Bogy new second order (2003): Qbar = 1 + 4 Kn + 3 Kn^2, bounded contact pressure")
