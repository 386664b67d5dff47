// Wu & Bogy's new first-order slip (ASME J. Tribol. 125:558, 2003): Qbar = 1 + 4 Kn.
// Like every first-order law its flux vanishes more slowly than the Couette term as
// the spacing closes, so the contact pressure is still unbounded.
#include "hdisim/law_slip.hpp"
#include "hdisim/plugin.hpp"
#include "slip_common/laws.hpp"

HDISIM_PLUGIN(hdisim::SlipModel, hdisim::FixedLawSlip<hdisim::slip::kWuBogyFirst>, hdisim::kind::slip,
              "wu_bogy_first", "1.0.0",
              "Wu-Bogy new first order (2003): Qbar = 1 + 4 Kn")
