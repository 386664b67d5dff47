#include "hdisim/reynolds/shear_options.hpp"

namespace hdisim {

const ParamTable<ShearOptions>& ShearOptions::table() {
  static const ParamTable<ShearOptions> table = [] {
    ParamTable<ShearOptions> t;
    t.string_as("mean_free_path", &ShearOptions::mean_free_path,
                "Mean free path in the slip Couette shear mu U / (h + 2 lambda): 'local' (lambda_a p_a / p, the "
                "physical slip length) or 'ambient' (lambda_a, as CML Air computes it; `hdisim import cml` chooses "
                "it). docs/physics/shear.md.",
                [](const std::string& v) { return v == "ambient" ? MeanFreePath::Ambient : MeanFreePath::Local; },
                [](MeanFreePath m) { return m == MeanFreePath::Ambient ? "ambient" : "local"; })
        .choices({"local", "ambient"});
    return t;
  }();
  return table;
}

ParamList ShearOptions::params() { return table().list(); }

ShearOptions ShearOptions::from(const Params& p) { return table().read(p); }

}  // namespace hdisim
