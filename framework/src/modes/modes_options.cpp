#include "hdisim/modes/modes_options.hpp"

#include <stdexcept>


namespace hdisim {

const ParamTable<ModesOptions>& ModesOptions::table() {
  static const ParamTable<ModesOptions> table = [] {
    ParamTable<ModesOptions> t;
    t.real("f_min_Hz", &ModesOptions::f_min_Hz, "Hz",
           "Lowest frequency of the band where modes are sought and film coefficients tabulated.")
        .positive();
    t.real("f_max_Hz", &ModesOptions::f_max_Hz, "Hz", "Highest frequency of that band.").positive();
    t.integer("points", &ModesOptions::points, "Log-spaced frequencies of film_coefficients.csv.").min(2).max(100000);
    t.string_as("dofs", &ModesOptions::dofs,
                "Degrees of freedom of the slider kept in the modal analysis, comma-separated from z, pitch, roll "
                "(out of plane), x, y, yaw (in plane); the others are held fixed.",
                parse_dofs, dofs_text);
    t.string("at", &ModesOptions::at,
             "State to linearise about: steady (the steady flying attitude) or attitude (the [attitude] values, "
             "which need not be an equilibrium).")
        .choices({"steady", "attitude"});
    t.real("tolerance", &ModesOptions::tolerance, "1",
           "Relative residual, in the full perturbed Reynolds equations, to which the film's reduced model "
           "holds over the band and at every mode found (1e-4 holds the film coefficients to about 1e-6 and "
           "the modes to 1e-8, docs/physics/modes.md).")
        .positive()
        .max(1e-2);
    t.real("min_participation", &ModesOptions::min_participation, "1",
           "A root of the coupled equations counts as a slider mode when its residue in the slider's "
           "receptance, normalised so that an undamped spring-mass has 1, is at least this; smaller ones are "
           "the film's own relaxation.")
        .positive()
        .max(1.0);
    t.real("max_damping_ratio", &ModesOptions::max_damping_ratio, "1",
           "Roots more damped than this are not reported as modes: the slider's motion there relaxes "
           "rather than oscillates, mostly with the film's own pressure relaxation.")
        .positive()
        .max(1.0);
    t.boolean("snap_in_margin", &ModesOptions::snap_in_margin,
              "With at = steady, also find how far below the state (heave at its pitch and roll, the film at "
              "rest) the attraction outweighs the air and contact forces: the static unstable equilibrium a "
              "disturbance must not pass, which damped modes do not show (9 to 20 more Reynolds solves, warm-started).");
    return t;
  }();
  return table;
}

ParamList ModesOptions::params() { return table().list(); }

ModesOptions ModesOptions::from(const Params& p) {
  const ModesOptions o = table().read(p);
  if (!(o.f_max_Hz > o.f_min_Hz))
    throw std::invalid_argument("[modes] f_max_Hz (" + std::to_string(o.f_max_Hz) + " Hz) must exceed f_min_Hz (" +
                                std::to_string(o.f_min_Hz) + " Hz)");
  return o;
}

}  // namespace hdisim
