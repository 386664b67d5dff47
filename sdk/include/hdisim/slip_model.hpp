// Slip model: the rarefaction correction of the generalized Reynolds equation
// (docs/physics/reynolds.md, slip.md, shear.md). Evaluated field-wise because the
// Newton solver calls it on every control-volume face at every iteration.
#pragma once

#include <limits>
#include <span>
#include <string>

namespace hdisim {

// The local Knudsen numbers Kn = (sqrt(pi)/2)/D over which a slip law was derived or
// fitted; the framework warns where a solution's spacing takes it outside.
struct KnudsenRange {
  double min = 0, max = std::numeric_limits<double>::infinity();
  std::string basis;  // why: "the 1990 fits were made for D >= 0.01"
};

class SlipModel {
 public:
  virtual ~SlipModel();

  // Poiseuille flow factor Qbar that multiplies P H^3, and dQbar/dD at fixed h, at
  // the local inverse Knudsen numbers D = (sqrt(pi)/2) p h / (p_a lambda_a) > 0 and
  // local spacings h_m (m; models that switch law by spacing, like the seed's
  // FK / Wu-Bogy hybrid, read it; others ignore it). All spans have the same
  // length; `dQdD` may be empty when not needed. The solver calls it on one grid row
  // of faces at a time (a few hundred values) and on runs of stepped-face segments,
  // with [solver] threads > 1 concurrently from several threads on disjoint parts:
  // an implementation must not modify shared state, and each output should depend on
  // its own inputs alone, so that results do not depend on how the field is split.
  virtual void flow_factor(std::span<const double> D, std::span<const double> h_m,
                           std::span<double> Qbar, std::span<double> dQdD) const = 0;

  // Shear-stress factors at D: tau = -F_p (h/2) dp/dx + F_c mu U / h.
  // Default (SDK): F_p = 1, F_c = 1 / (1 + 2 sigma_v Kn), Kn = (sqrt(pi)/2)/D with
  // full accommodation (sigma_v = 1): the first-order slip Couette shear that CML
  // uses (docs/physics/shear.md), at the D the framework passes: the local one, or
  // D0 H (the ambient mean free path, as CML) with [shear] mean_free_path = "ambient".
  virtual void shear_factors(std::span<const double> D, std::span<double> couette,
                             std::span<double> poiseuille) const;

  // Default (SDK): every Kn (an exact solution, or a law meant for the whole range).
  virtual KnudsenRange knudsen_range() const;
};

}  // namespace hdisim
