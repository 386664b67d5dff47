// Kept apart from the solver so that the config schema can declare [steady] without
// pulling the solver (and the Reynolds code) into every program that reads configs.
#include "hdisim/steady/steady_solver.hpp"

namespace hdisim {

const ParamTable<SteadyOptions>& SteadyOptions::table() {
  static const ParamTable<SteadyOptions> table = [] {
    ParamTable<SteadyOptions> t;
    t.real("tolerance", &SteadyOptions::tolerance, "1",
           "Converged when |F - F_preload|/F_preload and the moment imbalances/(F_preload L) are all below this.")
        .positive();
    t.integer("max_iterations", &SteadyOptions::max_iterations, "Attitude (outer Newton) iterations.").min(1);
    t.boolean("verbose", &SteadyOptions::verbose, "Print one line per attitude iteration on stderr.");
    t.boolean("in_plane_moments", &SteadyOptions::in_plane_moments,
              "Include the pitch and roll moments about the load point of the in-plane forces on the ABS "
              "(air shear, friction), whose lever arm is the slider thickness, as CML Air does.");
    t.integer("stuck_iterations", &SteadyOptions::stuck_iterations,
              "Declare that there is no equilibrium when the attitude has not moved for this many iterations.")
        .min(2);
    return t;
  }();
  return table;
}

ParamList SteadyOptions::params() { return table().list(); }

SteadyOptions SteadyOptions::from(const Params& p) { return table().read(p); }

}  // namespace hdisim
