// The air film's linear response to small motions of the attitude about a converged
// steady solve (docs/physics/modes.md). With the attitude a = (fh, pitch, roll)
// perturbed by a e^{st}, the pressure by P e^{st}, the time-dependent Reynolds
// equation of the solver's own discretisation linearises to
//
//   (J + s D) P = -(R_a + s G) a
//
// J: the steady Jacobian, D: the squeeze term's storage sigma A H per control
// volume, R_a: the steady residual's derivative with the attitude, G: the squeeze
// term's through the spacing, sigma A P dH/da. The loads (pressure force and moments,
// air shear) follow linearly. The response is found by a reduced model: the film
// pressure is projected onto the exact solutions, and their frequency derivatives,
// at a few shifts s_k (rational Krylov, one complex LU each), placed log-uniformly
// over the band and refined where the reduced solution's residual in the full
// equations is above the tolerance. Its state-space form couples to the slider's
// equations of motion in the modal analysis.
#pragma once

#include <complex>
#include <memory>
#include <vector>

#include <Eigen/Dense>

namespace hdisim {

struct FilmResponseOptions {
  double f_min_Hz = 1e3, f_max_Hz = 3e6;  // the band the reduced model must hold in
  double tolerance = 1e-6;   // relative residual of the reduced solutions in the full equations
  int max_shifts = 24;       // factorisations at most
};

// d(load_N, mx_N_m, my_N_m, shear_fx_N, shear_fy_N, shear_mz_N_m)/d(fh_m, pitch_rad,
// roll_rad), the rows as BearingLoads (moments about the slider-frame origin): the
// loads' complex amplitudes per unit attitude amplitude at one s.
using FilmLoads = Eigen::Matrix<std::complex<double>, 6, 3>;

class FilmResponse {
 public:
  // The reduced model: x the film's reduced state (r values),
  //   Dr x' + Jr x = -(Br a + Gr a'),   loads = Cr x + Fa a.
  struct StateSpace {
    Eigen::MatrixXd Jr, Dr, Br, Gr, Cr, Fa;  // r x r, r x r, r x 3, r x 3, 6 x r, 6 x 3
  };

  FilmResponse();
  ~FilmResponse();
  FilmResponse(FilmResponse&&) noexcept;
  FilmResponse& operator=(FilmResponse&&) noexcept;

  // The reduced model's loads at s (1/s; s = i 2 pi f on the frequency axis).
  FilmLoads loads(std::complex<double> s) const;
  // The same from one full complex solve at s (checks; costs a factorisation).
  FilmLoads exact_loads(std::complex<double> s) const;
  // Where the film's pressure load goes, node by node: for attitude amplitudes `a` at
  // s (reduced model), sum_r weights_r dL_r at every grid node (row-major, nx * ny),
  // dL_r the node's part of the pressure load row r (load, mx, my: rows 0-2 of
  // FilmLoads, its complex amplitude). Summed over the nodes it is weights . (loads(s)
  // a)[0:3]. Nodes whose pressure is fixed (the outer edges) hold 0.
  std::vector<std::complex<double>> pressure_load_by_node(std::complex<double> s, const Eigen::Vector3cd& a,
                                                          const Eigen::Vector3cd& weights) const;
  // Largest relative residual ||(J + sD) P_r + (R_a + sG)|| / ||R_a + sG|| of the
  // reduced solutions (the three attitude columns) in the full equations.
  double residual(std::complex<double> s) const;
  // Makes the model exact at s (and in its frequency derivative): one more shift.
  void add_shift(std::complex<double> s);
  // add_shift(s) when residual(s) is above the tolerance; true when it was added.
  bool refine_at(std::complex<double> s);

  const StateSpace& state_space() const;
  const std::vector<std::complex<double>>& shifts() const;
  int basis_size() const;
  double tolerance() const;
  double build_wall_s() const;  // factorisations, solves and projections so far

  struct Impl;  // built by BearingSolver::film_response
  explicit FilmResponse(std::unique_ptr<Impl> impl);

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace hdisim
