// The seed paper's hybrid slip law: Fukui-Kaneko (exact table) where the local spacing
// is at least the cut-off, Wu & Bogy's new second order below it. The FK flux
// coefficient vanishes faster than the Couette term as the gap closes, so on its own it
// gives an unbounded contact pressure (Wu & Bogy, ASME J. Tribol. 125:558, 2003). The
// default cut-off, 0.3 nm, is the seed's: "close to the diameter of an oxygen or
// nitrogen atom", in the spirit of Huang & Bogy's (1998) no-fly zone for gaps smaller
// than the molecules.
#include <sstream>
#include <stdexcept>

#include "hdisim/plugin.hpp"
#include "hdisim/slip_model.hpp"
#include "slip_common/fk_table.hpp"
#include "slip_common/laws.hpp"

namespace {

using hdisim::slip::FkTable;
using hdisim::slip::kWuBogySecond;

class FkWuBogySlip final : public hdisim::SlipModel {
 public:
  explicit FkWuBogySlip(const hdisim::Params& p) : cutoff_(p.real("cutoff_m")), blend_(p.real("blend_m")) {
    if (!(cutoff_ > 0)) throw std::invalid_argument("cutoff_m: must be > 0");
    if (!(blend_ >= 0) || blend_ > 2 * cutoff_) {
      std::ostringstream msg;
      msg << "blend_m: must be in [0, 2 cutoff_m] = [0, " << 2 * cutoff_
          << "] so that the blend ends at a positive spacing, got " << blend_;
      throw std::invalid_argument(msg.str());
    }
    lo_ = cutoff_ - blend_ / 2;
    hi_ = cutoff_ + blend_ / 2;
  }

  static hdisim::ParamList params() {
    hdisim::ParamList p;
    p.real("cutoff_m", 0.3e-9, "m",
           "Local spacing at and above which Fukui-Kaneko applies; Wu-Bogy second order below "
           "(the seed paper: 0.3 nm, about the diameter of an O or N atom)")
        .positive();
    p.real("blend_m", 0.0, "m",
           "Width of a C1 smoothstep blend between the two laws, centred on cutoff_m, so that "
           "Qbar is continuous in the spacing; 0 is the seed paper's sharp switch. At most "
           "2 cutoff_m")
        .non_negative();
    return p;
  }

  void flow_factor(std::span<const double> D, std::span<const double> h_m, std::span<double> qbar,
                   std::span<double> dqdD) const override {
    hdisim::slip::check_spans(D, qbar, dqdD);
    if (h_m.size() != D.size())
      throw std::invalid_argument("fk_wu_bogy: flow_factor needs the spacing h_m at every D");
    const bool want_d = !dqdD.empty();
    // Fukui-Kaneko everywhere (the table's vectorised field pass), then the faces
    // below the cut-off.
    table_.eval_field(D, qbar, dqdD);
    for (std::size_t k = 0; k < D.size(); ++k) {
      double q, dq;
      const double h = h_m[k];
      if (h >= hi_) {
        continue;
      } else if (h < lo_) {
        kWuBogySecond(D[k], q, dq);
      } else {
        // Only reached with blend_m > 0. The weight depends on h alone, so dQbar/dD at
        // fixed h is the weighted sum of the two derivatives.
        const double u = (h - lo_) / blend_;
        const double w = u * u * (3 - 2 * u);
        double qf, dqf, qw, dqw;
        table_.eval(D[k], qf, dqf);
        kWuBogySecond(D[k], qw, dqw);
        q = qw + w * (qf - qw);
        dq = dqw + w * (dqf - dqw);
      }
      qbar[k] = q;
      if (want_d) dqdD[k] = dq;
    }
  }

 private:
  FkTable table_;
  double cutoff_, blend_, lo_ = 0, hi_ = 0;
};

}  // namespace

HDISIM_PLUGIN(hdisim::SlipModel, FkWuBogySlip, hdisim::kind::slip, "fk_wu_bogy", "1.0.0",
              "Seed hybrid: Fukui-Kaneko for spacing >= cutoff_m (0.3 nm), Wu-Bogy 2nd order below")
