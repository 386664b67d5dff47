// A local asperity law as a ContactModel: each node's pressure from its own spacing,
// its exact d/dgap, and the real contact area summed over the nodes' control volumes.
// A separation below min_separation_sigma is reported as past the model's validity:
// there nearly every summit is in contact and the independent asperities the
// statistics assume have merged (docs/physics/contact_asperity.md, "Validity").
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "asperity/asperity_laws.hpp"
#include "hdisim/contact_model.hpp"

namespace hdisim::asperity {

template <class Law>
class AsperityContact : public ContactModel {
 public:
  AsperityContact(Law law, double min_separation_sigma)
      : law_(std::move(law)), min_separation_(min_separation_sigma) {}

  void bind(const SurfaceGrid& grid) override { grid_ = grid; }

  ContactReport pressure(std::span<const double> gap_m, std::span<double> pressure_Pa,
                         std::span<double> dpressure_dgap) override {
    const std::size_t n = gap_m.size();
    if (pressure_Pa.size() != n || (!dpressure_dgap.empty() && dpressure_dgap.size() != n))
      throw std::invalid_argument("asperity contact: the gap, pressure and derivative fields differ in length");
    if (grid_.area_m2.size() != n)
      throw std::logic_error("asperity contact: bound to a grid of " + std::to_string(grid_.area_m2.size()) +
                             " nodes, evaluated on " + std::to_string(n));
    ContactReport report;
    std::size_t deepest = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const NodeContact c = law_.at(gap_m[k]);
      pressure_Pa[k] = c.p_Pa;
      if (!dpressure_dgap.empty()) dpressure_dgap[k] = c.dp_dh_Pa_m;
      report.real_area_m2 += c.area_fraction * grid_.area_m2[k];
      report.max_pressure_Pa = std::max(report.max_pressure_Pa, c.p_Pa);
      if (gap_m[k] < gap_m[deepest]) deepest = k;
    }
    const double t = law_.separation(gap_m[deepest]);
    if (t < min_separation_ && grid_.nx > 0)
      report.out_of_range.push_back({"asperity separation (h - asperity_mean_height_m) / sigma", "1", t,
                                     min_separation_, "min_separation_sigma, below which nearly every summit is in "
                                     "contact and the asperities are no longer independent",
                                     grid_.x_m[deepest % grid_.nx], grid_.y_m[deepest / grid_.nx], true});
    return report;
  }

  const Law& law() const { return law_; }

 private:
  Law law_;
  double min_separation_;
  SurfaceGrid grid_;
};

}  // namespace hdisim::asperity
