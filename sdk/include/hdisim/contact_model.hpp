// Contact model: normal contact pressure between slider and disk as a field on the
// air-bearing grid (docs/physics/contact.md). Elastic influence-coefficient models
// are non-local (a node's pressure depends on every gap) and keep a warm start;
// asperity models (Greenwood-Williamson, Chang-Etsion-Bogy) are local.
#pragma once

#include <span>
#include <vector>

#include "hdisim/model_range.hpp"
#include "hdisim/surface_grid.hpp"

namespace hdisim {

// What one contact evaluation reports besides the pressure field, on the model's own
// resolution (an influence-coefficient model's contact patch may be finer than the
// air-bearing grid).
struct ContactReport {
  double real_area_m2 = 0;     // area actually in contact (asperity models: the real area of the asperity contacts)
  double max_pressure_Pa = 0;  // largest contact pressure
  int iterations = 0;          // iterations of the model's own solver (0 for closed-form models)
  double residual = 0;         // its final relative residual (0 for closed-form models)
  bool converged = true;       // false: the solver stopped at its iteration cap or diverged
  // The quantities past the model's declared bounds (hardness, validity), each once at
  // its worst; empty (no allocation) while the contact is within them.
  std::vector<OutOfRange> out_of_range;
};

class ContactModel {
 public:
  virtual ~ContactModel();

  // Called once per grid before any evaluation (precompute influence coefficients,
  // FFT plans, patch mappings). The grid outlives the model's use of it.
  virtual void bind(const SurfaceGrid& grid) = 0;

  // gap_m: separation of the undeformed mean surfaces at each node, i.e. the air
  // bearing's local spacing h (negative where the mean planes interpenetrate). Writes
  // the contact pressure per node: the contact force on the node's control volume
  // divided by its area (Pa, >= 0, pushing the slider away from the disk), so that
  // sum(pressure * area) is the contact force. `dpressure_dgap` (may be empty):
  // d(pressure)/d(own gap) (Pa/m, <= 0) for local models; non-local models write 0
  // and return false from local(), and callers differentiate them by re-solving.
  virtual ContactReport pressure(std::span<const double> gap_m, std::span<double> pressure_Pa,
                                 std::span<double> dpressure_dgap) = 0;

  // True when a node's pressure depends on its own gap only.
  virtual bool local() const { return true; }

  // Elastic surface deformation at each node from the last evaluation (m, positive
  // opens the gap); zero for models without one.
  virtual void deformation(std::span<double> u_m) const;

  // Warm-start state: saved in checkpoints and restored on resume or after a
  // rejected time step, so a resumed run repeats an uninterrupted one. Stateless
  // models keep the defaults.
  virtual std::vector<double> state() const { return {}; }
  virtual void restore(std::span<const double> /*state*/) {}
  // state() into `into` (replacing its contents): the time stepper backs the warm
  // start up at every step, so a model with a state overrides this to reuse the
  // buffer's capacity (no allocation) and implements state() with it.
  virtual void save_state(std::vector<double>& into) const { into = state(); }
};

}  // namespace hdisim
