// The slider's equations of motion linearised about a state (docs/physics/modes.md):
//
//   T(s) q = 0,   T(s) = s^2 M + sum_k Z_k(s),   Z_k = K_k + s C_k  or the film's Z(s)
//
// with q the SixDof displacement from the state (z, pitch, roll, x, y, yaw about the
// mass centre G), and one term per physics: the suspension (springs, dampers and the
// static load's angle dependence), contact, adhesion, friction, the rotating arm, and
// the air film in two parts, its pressure and its shear, whose impedance depends on
// s (film_response.hpp). The non-film terms are central differences of the time
// stepper's own generalized forces (SliderForces), so the linear model is the one
// `hdisim run` integrates.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/dynamics/dynamics_options.hpp"
#include "hdisim/dynamics/rigid_body.hpp"
#include "hdisim/reynolds/film_response.hpp"

namespace hdisim {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix6cd = Eigen::Matrix<std::complex<double>, 6, 6>;

// A frequency-independent term: dF = -K dq - C dv (generalized forces about G).
struct LinearTerm {
  std::string name;  // "suspension", "contact", "adhesion", "friction", "rotating arm"
  Matrix6d K = Matrix6d::Zero(), C = Matrix6d::Zero();
};

class LinearSliderModel {
 public:
  Vec6 mass{};                       // diagonal of M
  std::vector<LinearTerm> terms;     // every physics but the film's
  FilmResponse film;                 // valid when has_film
  bool has_film = false;
  Eigen::Matrix<double, 6, 6> film_out = Eigen::Matrix<double, 6, 6>::Zero();  // generalized force per film load row
  Eigen::Matrix<double, 3, 6> film_in = Eigen::Matrix<double, 3, 6>::Zero();   // attitude per unit q
  Attitude attitude;                 // the state linearised about
  double fh_min_m = 0;

  // Z of the film's pressure and of its shear at s (6 x 6, columns z, pitch, roll).
  Matrix6cd film_pressure(std::complex<double> s) const;
  Matrix6cd film_shear(std::complex<double> s) const;
  // A term's Z at s.
  static Matrix6cd impedance(const LinearTerm& t, std::complex<double> s);
  // T(s) = s^2 M + every Z.
  Matrix6cd dynamic_matrix(std::complex<double> s) const;
};

// Linearises case `c` about `attitude` (the film solved steadily there, over a flat
// disk; in-plane displacements zero). `film` sets the reduced model's band and
// tolerance. The case's contact warm start is left as it was.
LinearSliderModel linearise(SliderCase& c, const DynamicsOptions& dynamics, const Attitude& attitude,
                            std::span<const double> pressure_guess_Pa, const FilmResponseOptions& film);

}  // namespace hdisim
