// Second-order slip (Hsia & Domoto, ASME J. Lubr. Technol. 105:120, 1983): Qbar = 1 + 6 Kn + 6 Kn^2.
#include "hdisim/law_slip.hpp"
#include "hdisim/plugin.hpp"
#include "slip_common/laws.hpp"

HDISIM_PLUGIN(hdisim::SlipModel, hdisim::FixedLawSlip<hdisim::slip::kSecondOrder>, hdisim::kind::slip,
              "second_order", "1.0.0",
              "Second-order slip (Hsia-Domoto 1983): Qbar = 1 + 6 Kn + 6 Kn^2")
