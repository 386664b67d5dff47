// The [shear] section: which mean free path the Couette part of the air shear on the
// ABS uses (docs/physics/shear.md).
//
//   tau = -F_p (h/2) dp/dx + F_c mu U / h,  F_c, F_p = the slip model's shear_factors(D)
//
// "local": D = (sqrt(pi)/2) p h / (p_a lambda_a), the slip length follows the local
// mean free path lambda_a p_a / p (physically consistent with the flow factor);
// "ambient": D = D0 H = (sqrt(pi)/2) h / lambda_a, i.e. mu U / (h + 2 lambda_a) with the
// default factors, as CML Air's force.f90 (subroutine shear) computes it.
#pragma once

#include "hdisim/param_table.hpp"
#include "hdisim/params.hpp"

namespace hdisim {

struct ShearOptions {
  enum class MeanFreePath { Local, Ambient };
  MeanFreePath mean_free_path = MeanFreePath::Local;

  // [shear]: one declaration per key (ParamTable; defaults are the initializers above).
  static const ParamTable<ShearOptions>& table();
  static ParamList params();  // the [shear] section
  static ShearOptions from(const Params& p);
};

}  // namespace hdisim
