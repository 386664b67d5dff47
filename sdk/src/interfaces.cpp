// Out-of-line virtual destructors: the interfaces' vtables and type_info live in
// this one shared library, so dynamic_cast and exceptions work across plugins.
#include <cmath>

#include "hdisim/adhesion_model.hpp"
#include "hdisim/contact_model.hpp"
#include "hdisim/disk_profile.hpp"
#include "hdisim/friction_law.hpp"
#include "hdisim/slip_model.hpp"
#include "hdisim/suspension_model.hpp"

namespace hdisim {

SlipModel::~SlipModel() = default;
ContactModel::~ContactModel() = default;
AdhesionModel::~AdhesionModel() = default;
FrictionLaw::~FrictionLaw() = default;
SuspensionModel::~SuspensionModel() = default;
DiskProfile::~DiskProfile() = default;

void ContactModel::deformation(std::span<double> u_m) const {
  for (double& u : u_m) u = 0.0;
}

void SlipModel::shear_factors(std::span<const double> D, std::span<double> couette,
                              std::span<double> poiseuille) const {
  const double half_sqrt_pi = 0.5 * std::sqrt(M_PI);
  for (std::size_t k = 0; k < D.size(); ++k) {
    const double kn = half_sqrt_pi / D[k];
    couette[k] = 1.0 / (1.0 + 2.0 * kn);
    poiseuille[k] = 1.0;
  }
}

KnudsenRange SlipModel::knudsen_range() const { return {}; }

}  // namespace hdisim
