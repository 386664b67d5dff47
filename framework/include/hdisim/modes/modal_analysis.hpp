// Modes of the linearised slider (docs/physics/modes.md): the roots s of
// det T(s) = 0 in the band, T(s) = s^2 M + sum_k Z_k(s) (linear_model.hpp), found as
// the eigenvalues of the first-order system of the slider and the film's reduced
// model, the reduced model refined at each root until it holds there. Each root
// whose residue in the slider's receptance is not negligible is a slider mode: its
// frequency, damping, shape and name, and its growth rate split exactly into the
// part of every physics, Re s = sum_k -Im(q^H Z_k(s) q) / (2 Im(s) q^H M q).
#pragma once

#include <array>
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "hdisim/modes/modes_options.hpp"
#include "hdisim/modes/linear_model.hpp"

namespace hdisim {

struct ModeShare {
  std::string physics;         // "film pressure", "air shear", "suspension", "contact", ...
  double growth_rate_1_s = 0;  // its part of Re(s): positive pumps energy into the mode
};

struct Mode {
  std::string name;                      // "first pitch", "roll", "down-track (x)", ...
  std::complex<double> s;                // the root, 1/s
  double frequency_Hz = 0, damping_ratio = 0, growth_rate_1_s = 0;
  std::array<std::complex<double>, 6> shape{};  // SixDof, largest ABS displacement real and 1
  std::array<double, 6> participation{};       // share of the ABS displacement amplitude^2 per DOF
  double node_x_m = 0;                   // where the centre line's heave-pitch motion is zero (NaN: none)
  double residue = 0;                    // normalised residue (1: an undamped spring-mass)
  double film_residual = 0;              // the film model's relative residual at s
  std::vector<ModeShare> shares;         // every physics' part of the growth rate
  std::vector<ModeShare> without;        // the growth rate with one physics removed (unstable modes)
  // The film pressure's share of the growth rate, node by node (1/s, row-major over
  // the grid; it sums to shares' "film pressure"): where the gas pumps energy into
  // the mode (> 0) or takes it out. Empty without a film.
  std::vector<double> film_pressure_work_1_s;
  // Neutral: |Re s| below 1e-9 |s|, a mode nothing damps (a suspension spring without
  // its damper): neither stable nor growing.
  bool neutral() const { return std::abs(growth_rate_1_s) <= 1e-9 * std::abs(s); }
  bool stable() const { return growth_rate_1_s < 0 && !neutral(); }
  bool unstable() const { return growth_rate_1_s > 0 && !neutral(); }
};

struct FilmCoefficients {
  double f_Hz = 0;
  Eigen::Matrix3d K, C;  // rows F_z, M_pitch, M_roll about G; columns z, pitch, roll: Z = K + i w C
};

struct ModalAnalysis {
  Attitude attitude;
  double fh_min_m = 0;
  std::vector<Mode> modes;  // by frequency
  std::vector<FilmCoefficients> film;
  bool stable = true;
  std::string verdict;      // one line
  int film_shifts = 0, film_basis = 0;
  double film_build_s = 0, wall_s = 0;
};

ModalAnalysis analyse_modes(LinearSliderModel& model, const ModesOptions& options, const SliderSpec& slider);

}  // namespace hdisim
