#include "hdisim/sections/run_schema.hpp"

#include "hdisim/core/air.hpp"
#include "hdisim/core/attitude.hpp"
#include "hdisim/core/disk_velocity.hpp"
#include "hdisim/core/slider.hpp"
#include "hdisim/dynamics/dynamics_options.hpp"
#include "hdisim/geometry/grid_builder.hpp"
#include "hdisim/io/output_spec.hpp"
#include "hdisim/modes/modes_options.hpp"
#include "hdisim/reynolds/bearing.hpp"
#include "hdisim/reynolds/shear_options.hpp"
#include "hdisim/steady/steady_solver.hpp"

namespace hdisim {

const ConfigSchema& run_schema() {
  // In the order of docs/configuration.md.
  static const ConfigSchema schema{{
      {"air", "Ambient air: the reference state of the Reynolds equation.", &AirProperties::params},
      {"slider", "Slider body dimensions and the air-bearing surface (ABS) geometry file.", &SliderSpec::params},
      {"disk", "Disk motion under the slider.", &disk_params},
      {"grid", "Air-bearing grid: node counts and where nodes are clustered.", &GridSpec::params},
      {"solver", "Newton solver of the Reynolds equation.", &ReynoldsOptions::params},
      {"shear", "Air shear on the ABS: which mean free path its slip Couette term uses.", &ShearOptions::params},
      {"attitude", "Slider attitude: the fixed attitude of a pressure solve, the initial guess of a steady one.",
       &Attitude::params},
      {"steady", "Steady flying attitude search (force and moment balance with the suspension).",
       &SteadyOptions::params},
      {"dynamics", "Six-DOF time integration of `hdisim run`: step, Newmark parameters, initial state, output.",
       &DynamicsOptions::params},
      {"modes", "Modal analysis of `hdisim modes`: band, degrees of freedom, state linearised about.",
       &ModesOptions::params},
      {"output", "Where results go.", &OutputSpec::params},
  }};
  return schema;
}

}  // namespace hdisim
