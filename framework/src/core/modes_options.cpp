#include "hdisim/core/modes_options.hpp"

#include <sstream>
#include <stdexcept>

namespace hdisim {

const std::array<const char*, 6> kDofNames = {"z", "pitch", "roll", "x", "y", "yaw"};

ParamList ModesOptions::params() {
  ParamList p;
  p.real("f_min_Hz", 1e3, "Hz", "Lowest frequency of the band where modes are sought and film coefficients tabulated.")
      .positive();
  p.real("f_max_Hz", 3e6, "Hz", "Highest frequency of that band.").positive();
  p.integer("points", 100, "Log-spaced frequencies of film_coefficients.csv.").min(2).max(100000);
  p.string("dofs", "z,pitch,roll,x,y,yaw",
           "Degrees of freedom of the slider kept in the modal analysis, comma-separated from z, pitch, roll "
           "(out of plane), x, y, yaw (in plane); the others are held fixed.");
  p.string("at", "steady",
           "State to linearise about: steady (the steady flying attitude) or attitude (the [attitude] values, "
           "which need not be an equilibrium).")
      .choices({"steady", "attitude"});
  p.real("tolerance", 1e-4, "1",
         "Relative residual, in the full perturbed Reynolds equations, to which the film's reduced model "
         "holds over the band and at every mode found (1e-4 holds the film coefficients to about 1e-6 and "
         "the modes to 1e-8, docs/physics/modes.md).")
      .positive()
      .max(1e-2);
  p.real("min_participation", 0.1, "1",
         "A root of the coupled equations counts as a slider mode when its residue in the slider's "
         "receptance, normalised so that an undamped spring-mass has 1, is at least this; smaller ones are "
         "the film's own relaxation.")
      .positive()
      .max(1.0);
  p.real("max_damping_ratio", 0.3, "1",
         "Roots more damped than this are not reported as modes: the slider's motion there relaxes "
         "rather than oscillates, mostly with the film's own pressure relaxation.")
      .positive()
      .max(1.0);
  return p;
}

std::array<bool, 6> parse_dofs(const std::string& text) {
  std::array<bool, 6> m{};
  std::stringstream ss(text);
  std::string item;
  bool any = false;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    const std::string name = b == std::string::npos ? "" : item.substr(b, e - b + 1);
    bool found = false;
    for (int k = 0; k < 6; ++k)
      if (name == kDofNames[std::size_t(k)]) {
        m[std::size_t(k)] = found = any = true;
      }
    if (!found)
      throw std::invalid_argument("[modes] dofs: unknown degree of freedom '" + name +
                                  "'; valid: z, pitch, roll, x, y, yaw (comma-separated)");
  }
  if (!any) throw std::invalid_argument("[modes] dofs: name at least one of z, pitch, roll, x, y, yaw");
  return m;
}

ModesOptions ModesOptions::from(const Params& p) {
  ModesOptions o;
  o.f_min_Hz = p.real("f_min_Hz");
  o.f_max_Hz = p.real("f_max_Hz");
  o.points = int(p.integer("points"));
  o.dofs = parse_dofs(p.string("dofs"));
  o.at = p.string("at");
  o.tolerance = p.real("tolerance");
  o.min_participation = p.real("min_participation");
  o.max_damping_ratio = p.real("max_damping_ratio");
  if (!(o.f_max_Hz > o.f_min_Hz))
    throw std::invalid_argument("[modes] f_max_Hz (" + std::to_string(o.f_max_Hz) + " Hz) must exceed f_min_Hz (" +
                                std::to_string(o.f_min_Hz) + " Hz)");
  return o;
}

}  // namespace hdisim
