// Greenwood-Williamson asperity contact (Greenwood & Williamson, Proc. R. Soc. Lond.
// A 295:300-319, 1966) as CML Air's icmodel 1 (docs/physics/contact_asperity.md).
#include "asperity/asperity_contact.hpp"
#include "asperity/asperity_laws.hpp"
#include "hdisim/plugin.hpp"

namespace {

class GreenwoodWilliamson final : public hdisim::asperity::AsperityContact<hdisim::asperity::GreenwoodWilliamsonLaw> {
 public:
  explicit GreenwoodWilliamson(const hdisim::Params& p)
      : AsperityContact(hdisim::asperity::GreenwoodWilliamsonLaw(hdisim::asperity::surface_from(p)),
                        p.real("min_separation_sigma")) {}
  static hdisim::ParamList params() { return hdisim::asperity::surface_params(/*plastic=*/false); }
};

}  // namespace

HDISIM_PLUGIN(hdisim::ContactModel, GreenwoodWilliamson, hdisim::kind::contact, "greenwood_williamson", "1.0.0",
              "Greenwood-Williamson elastic asperities, Gaussian summit heights (CML icmodel 1)")
