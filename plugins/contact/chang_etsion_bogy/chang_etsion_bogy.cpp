// Chang-Etsion-Bogy elastic-plastic asperity contact (Chang, Etsion & Bogy, ASME J.
// Tribol. 109:257-263, 1987) as CML Air's icmodel 2 (docs/physics/contact_asperity.md).
#include "asperity/asperity_contact.hpp"
#include "asperity/asperity_laws.hpp"
#include "hdisim/plugin.hpp"

namespace {

using hdisim::asperity::ChangEtsionBogyLaw;

class ChangEtsionBogy final : public hdisim::asperity::AsperityContact<ChangEtsionBogyLaw> {
 public:
  explicit ChangEtsionBogy(const hdisim::Params& p)
      : AsperityContact(ChangEtsionBogyLaw(hdisim::asperity::surface_from(p), p.real("yield_strength_Pa"),
                                           p.real("cutoff_separation_sigma")),
                        p.real("min_separation_sigma")) {}

  static hdisim::ParamList params() {
    hdisim::ParamList p = hdisim::asperity::surface_params(/*plastic=*/true);
    p.real("yield_strength_Pa", 7e9, "Pa",
           "Yield strength Y of the softer surface (CML: yldstr); the hardness term is CML's "
           "K H = (1.282 + 1.158 nu) Y. Default: Y = H / 2.8 for a DLC overcoat of hardness H = 20 GPa.")
        .min(1e6);
    p.real("cutoff_separation_sigma", 4.0, "1",
           "Separation, in units of sigma, at and above which the contact pressure is zero (CML's icmodel 2 "
           "evaluates only t < 4). Values of 37 or more remove it: the pressure there is below 1e-300 Pa.")
        .positive();
    return p;
  }
};

}  // namespace

HDISIM_PLUGIN(hdisim::ContactModel, ChangEtsionBogy, hdisim::kind::contact, "chang_etsion_bogy", "1.0.0",
              "Chang-Etsion-Bogy elastic-plastic asperities, Gaussian summit heights (CML icmodel 2)")
