// The core time stepper: generalized-alpha (or Newmark, its special case) for the six
// degrees of freedom, coupled at every step with the time-dependent Reynolds equation
// and the surface physics by a chord-Newton iteration on the new accelerations, with
// step cutting and regrowth on a struggling coupling or on the local error estimate
// (docs/physics/dynamics.md, "Time integration"). No I/O: the run driver writes.
#pragma once

#include <string>
#include <vector>

#include "hdisim/dynamics/slider_forces.hpp"

namespace hdisim {

// Everything a resume restores, besides the film and the contact warm start.
struct StepperState {
  double t_s = 0;
  long step = 0;          // nominal steps of dt_s taken
  Vec6 q{}, v{}, a{};     // displacement, velocity, acceleration (SixDof order)
  Vec6 a_previous{};      // acceleration one sub-step back (the predictor extrapolates)
  bool extrapolate = false;
  Vec6 force{};           // the generalized forces F at the current state (alpha_f's average, the predictor)
  int cut_level = 0;      // the nominal step runs as 2^cut_level sub-steps
  int easy_steps = 0;     // consecutive easy nominal steps at this cut level
  long steps_cut = 0;     // nominal steps that had to be cut (struggling coupling)
  long steps_refined = 0; // nominal steps redone finer for the local error estimate
  long substeps = 0;      // sub-steps taken in all
  long coupling_iterations = 0;
  long reynolds_iterations = 0;
  // The chord-Newton iteration matrix (M + gamma h C + beta h^2 K)^-1 in use, the
  // sub-step h it was built for, and whether the next iteration rebuilds it: restart
  // data, so that a resumed run iterates exactly as an uninterrupted one.
  std::array<double, 36> iteration_matrix{};  // ((1 - a_m) M + (1 - a_f)(gamma h C + beta h^2 K))^-1
  std::array<double, 36> iteration_stiffness{};  // the K in it (suspension + film + surface), the predictor's
  double iteration_h_s = -1;
  bool refresh = true;
};

class TimeStepper {
 public:
  // `forces` must have been settled at `initial.q` (the film at rest there).
  TimeStepper(SliderForces& forces, const DynamicsOptions& o, const StepperState& initial);

  // Evaluates the forces at the current state without moving (the t = 0 record, or
  // after a resume) and sets the acceleration from them.
  void initialise();

  // One nominal step of dt_s. Returns false when the step cannot be taken even at
  // the smallest allowed size (then failure() says why and the state is unchanged).
  bool advance();

  const StepperState& state() const { return s_; }
  StepperState& mutable_state() { return s_; }
  const ForceRecord& record() const { return rec_; }     // at the current state
  int last_iterations() const { return last_iterations_; }  // coupling iterations of the last sub-step
  double last_substep_s() const { return last_h_; }
  const std::string& failure() const { return failure_; }
  // The largest local error estimate of the last nominal step's sub-steps (m), as
  // step_error_tolerance_m measures it.
  double last_error_m() const { return last_error_m_; }

 private:
  bool substep(double h, std::string& why);
  double error_estimate(const Vec6& a_old, const Vec6& a_new, double h) const;
  Vec6 predict(double h) const;
  void refresh_iteration_matrix(double h);

  SliderForces& f_;
  DynamicsOptions o_;
  StepperState s_;
  ForceRecord rec_, trial_rec_;
  Vec6 mass_{}, scale_{};
  double alpha_m_ = 0, alpha_f_ = 0, beta_ = 0.25, gamma_ = 0.5;  // the integrator's parameters
  double lever_x_ = 0, lever_y_ = 0;  // largest distance of the ABS's corners from G, along x and y
  double step_error_m_ = 0, last_error_m_ = 0;
  std::array<std::array<double, 6>, 6> K_{}, C_{};  // stiffness and damping estimates
  int last_iterations_ = 0;
  double last_h_ = 0;
  std::string failure_;
  // Backup of the state at the start of a nominal step, for a cut.
  FilmState film_backup_;
  std::vector<double> contact_state_;
};

}  // namespace hdisim
