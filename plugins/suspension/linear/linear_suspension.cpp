// Linear suspension: CML Air's static load description (preload at an offset load
// point, pitch and roll torques or static angles with stiffnesses) plus six linear
// springs and dampers at the load point for the dynamic solver (docs/physics/dynamics.md).
#include "hdisim/plugin.hpp"
#include "hdisim/suspension_model.hpp"

namespace {

class LinearSuspension final : public hdisim::SuspensionModel {
 public:
  explicit LinearSuspension(const hdisim::Params& p)
      : preload_(p.real("preload_N")),
        dx_(p.real("load_x_offset_m")),
        dy_(p.real("load_y_offset_m")),
        pitch_torque_(p.real("pitch_torque_N_m")),
        roll_torque_(p.real("roll_torque_N_m")),
        static_angles_(p.boolean("use_static_angles")),
        pitch_static_(p.real("pitch_static_rad")),
        roll_static_(p.real("roll_static_rad")),
        k_{p.real("stiffness_z_N_m"), p.real("pitch_stiffness_N_m_rad"), p.real("roll_stiffness_N_m_rad"),
           p.real("stiffness_x_N_m"), p.real("stiffness_y_N_m"), p.real("yaw_stiffness_N_m_rad")},
        c_{p.real("damping_z_N_s_m"), p.real("pitch_damping_N_m_s_rad"), p.real("roll_damping_N_m_s_rad"),
           p.real("damping_x_N_s_m"), p.real("damping_y_N_s_m"), p.real("yaw_damping_N_m_s_rad")} {}

  static hdisim::ParamList params() {
    hdisim::ParamList p;
    p.real("preload_N", 0.0147, "N", "Gram load pressing the slider toward the disk (CML: f0 x 9.81 N/kg).").non_negative();
    p.real("load_x_offset_m", 0.0, "m", "Load point offset from the slider centre, +x toward the trailing edge (CML xf0).");
    p.real("load_y_offset_m", 0.0, "m", "Load point offset from the slider centre, +y toward the OD (CML yf0).");
    p.real("pitch_torque_N_m", 0.0, "N m", "Static pitch torque; positive raises the leading edge (CML xfs).");
    p.real("roll_torque_N_m", 0.0, "N m", "Static roll torque; positive brings the OD side toward the disk (CML yfs).");
    p.boolean("use_static_angles", false,
              "Torques from static angles and stiffnesses, k (angle_static - angle), added to the torques (CML usestiff).");
    p.real("pitch_static_rad", 0.0, "rad", "Pitch static angle (CML psa).");
    p.real("roll_static_rad", 0.0, "rad", "Roll static angle (CML rsa).");
    p.real("pitch_stiffness_N_m_rad", 1.745e-5, "N m/rad", "Pitch stiffness (CML skp).").non_negative();
    p.real("roll_stiffness_N_m_rad", 1.745e-5, "N m/rad", "Roll stiffness (CML skr).").non_negative();
    p.real("stiffness_z_N_m", 18.0, "N/m", "Vertical stiffness at the load point.").non_negative();
    p.real("stiffness_x_N_m", 1316.0, "N/m", "Down-track (x) stiffness; the seed's 1.316e3 N/m.").non_negative();
    p.real("stiffness_y_N_m", 1316.0, "N/m", "Off-track (y) stiffness.").non_negative();
    p.real("yaw_stiffness_N_m_rad", 0.0, "N m/rad", "Yaw stiffness.").non_negative();
    p.real("damping_z_N_s_m", 0.0, "N s/m", "Vertical damping.").non_negative();
    p.real("damping_x_N_s_m", 0.0, "N s/m", "Down-track damping.").non_negative();
    p.real("damping_y_N_s_m", 0.0, "N s/m", "Off-track damping.").non_negative();
    p.real("pitch_damping_N_m_s_rad", 0.0, "N m s/rad", "Pitch damping.").non_negative();
    p.real("roll_damping_N_m_s_rad", 0.0, "N m s/rad", "Roll damping.").non_negative();
    p.real("yaw_damping_N_m_s_rad", 0.0, "N m s/rad", "Yaw damping.").non_negative();
    return p;
  }

  hdisim::StaticLoad static_load(double pitch_rad, double roll_rad) const override {
    hdisim::StaticLoad s;
    s.preload_N = preload_;
    s.load_dx_m = dx_;
    s.load_dy_m = dy_;
    s.pitch_torque_N_m = pitch_torque_;
    s.roll_torque_N_m = roll_torque_;
    if (static_angles_) {
      s.pitch_torque_N_m += k_.pitch_rad * (pitch_static_ - pitch_rad);
      s.roll_torque_N_m += k_.roll_rad * (roll_static_ - roll_rad);
      s.dpitch_torque_dpitch_N_m = -k_.pitch_rad;
      s.droll_torque_droll_N_m = -k_.roll_rad;
    }
    return s;
  }

  hdisim::SixForce dynamic_force(const hdisim::SixDof& q, const hdisim::SixDof& v) const override {
    auto f = [](double k, double c, double x, double xd) { return -k * x - c * xd; };
    // With static angles the pitch and roll springs are already in static_load().
    const double kp = static_angles_ ? 0.0 : k_.pitch_rad, kr = static_angles_ ? 0.0 : k_.roll_rad;
    return {f(k_.z_m, c_.z_m, q.z_m, v.z_m),
            f(kp, c_.pitch_rad, q.pitch_rad, v.pitch_rad),
            f(kr, c_.roll_rad, q.roll_rad, v.roll_rad),
            f(k_.x_m, c_.x_m, q.x_m, v.x_m),
            f(k_.y_m, c_.y_m, q.y_m, v.y_m),
            f(k_.yaw_rad, c_.yaw_rad, q.yaw_rad, v.yaw_rad)};
  }

 private:
  double preload_, dx_, dy_, pitch_torque_, roll_torque_;
  bool static_angles_;
  double pitch_static_, roll_static_;
  hdisim::SixDof k_, c_;  // stiffness and damping per degree of freedom, SixDof order
};

}  // namespace

HDISIM_PLUGIN(hdisim::SuspensionModel, LinearSuspension, hdisim::kind::suspension, "linear", "1.0.0",
              "CML-style static load (preload, offsets, torques or static angles) with six linear springs and dampers")
