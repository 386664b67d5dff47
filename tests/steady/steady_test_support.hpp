// Shared by the steady tests: the femto form factor and a suspension of fixed load.
#pragma once

#include "hdisim/suspension_model.hpp"

namespace steady_test {

inline constexpr double kL = 0.85e-3, kB = 0.70e-3;  // femto slider length and width, m

// A static load with an optional pitch spring about `pitch_static`; no dynamics.
class FixedLoad final : public hdisim::SuspensionModel {
 public:
  explicit FixedLoad(hdisim::StaticLoad s, double k_pitch = 0, double pitch_static = 0)
      : s_(s), k_(k_pitch), static_(pitch_static) {}
  hdisim::StaticLoad static_load(double pitch, double) const override {
    hdisim::StaticLoad s = s_;
    s.pitch_torque_N_m += k_ * (static_ - pitch);
    s.dpitch_torque_dpitch_N_m = -k_;
    return s;
  }
  hdisim::SixForce dynamic_force(const hdisim::SixDof&, const hdisim::SixDof&) const override { return {}; }

 private:
  hdisim::StaticLoad s_;
  double k_, static_;
};

}  // namespace steady_test
