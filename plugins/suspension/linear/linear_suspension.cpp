// Linear suspension: CML Air's static load description (preload at an offset load
// point, pitch and roll torques or static angles with stiffnesses) plus six linear
// springs and dampers at the load point for the dynamic solver (docs/physics/dynamics.md).
#include "hdisim/param_table.hpp"
#include "hdisim/plugin.hpp"
#include "hdisim/suspension_model.hpp"

namespace {

// The [suspension.linear] keys, each a member with its default.
struct Settings {
  double preload_N = 0.0147;
  double load_x_offset_m = 0, load_y_offset_m = 0;
  double pitch_torque_N_m = 0, roll_torque_N_m = 0;
  bool use_static_angles = false;
  double pitch_static_rad = 0, roll_static_rad = 0;
  double pitch_stiffness_N_m_rad = 1.745e-5, roll_stiffness_N_m_rad = 1.745e-5;
  double stiffness_z_N_m = 18.0, stiffness_x_N_m = 1316.0, stiffness_y_N_m = 1316.0, yaw_stiffness_N_m_rad = 0;
  double damping_z_N_s_m = 0, damping_x_N_s_m = 0, damping_y_N_s_m = 0;
  double pitch_damping_N_m_s_rad = 0, roll_damping_N_m_s_rad = 0, yaw_damping_N_m_s_rad = 0;
};

const hdisim::ParamTable<Settings>& settings_table() {
  static const hdisim::ParamTable<Settings> table = [] {
    hdisim::ParamTable<Settings> t;
    using S = Settings;
    t.real("preload_N", &S::preload_N, "N", "Gram load pressing the slider toward the disk (CML: f0 x 9.81 N/kg).").non_negative();
    t.real("load_x_offset_m", &S::load_x_offset_m, "m", "Load point offset from the slider centre, +x toward the trailing edge (CML xf0).");
    t.real("load_y_offset_m", &S::load_y_offset_m, "m", "Load point offset from the slider centre, +y toward the OD (CML yf0).");
    t.real("pitch_torque_N_m", &S::pitch_torque_N_m, "N m", "Static pitch torque; positive raises the leading edge (CML xfs).");
    t.real("roll_torque_N_m", &S::roll_torque_N_m, "N m", "Static roll torque; positive brings the OD side toward the disk (CML yfs).");
    t.boolean("use_static_angles", &S::use_static_angles,
              "Torques from static angles and stiffnesses, k (angle_static - angle), added to the torques (CML usestiff).");
    t.real("pitch_static_rad", &S::pitch_static_rad, "rad", "Pitch static angle (CML psa).");
    t.real("roll_static_rad", &S::roll_static_rad, "rad", "Roll static angle (CML rsa).");
    t.real("pitch_stiffness_N_m_rad", &S::pitch_stiffness_N_m_rad, "N m/rad", "Pitch stiffness (CML skp).").non_negative();
    t.real("roll_stiffness_N_m_rad", &S::roll_stiffness_N_m_rad, "N m/rad", "Roll stiffness (CML skr).").non_negative();
    t.real("stiffness_z_N_m", &S::stiffness_z_N_m, "N/m", "Vertical stiffness at the load point.").non_negative();
    t.real("stiffness_x_N_m", &S::stiffness_x_N_m, "N/m", "Down-track (x) stiffness; the seed's 1.316e3 N/m.").non_negative();
    t.real("stiffness_y_N_m", &S::stiffness_y_N_m, "N/m", "Off-track (y) stiffness.").non_negative();
    t.real("yaw_stiffness_N_m_rad", &S::yaw_stiffness_N_m_rad, "N m/rad", "Yaw stiffness.").non_negative();
    t.real("damping_z_N_s_m", &S::damping_z_N_s_m, "N s/m", "Vertical damping.").non_negative();
    t.real("damping_x_N_s_m", &S::damping_x_N_s_m, "N s/m", "Down-track damping.").non_negative();
    t.real("damping_y_N_s_m", &S::damping_y_N_s_m, "N s/m", "Off-track damping.").non_negative();
    t.real("pitch_damping_N_m_s_rad", &S::pitch_damping_N_m_s_rad, "N m s/rad", "Pitch damping.").non_negative();
    t.real("roll_damping_N_m_s_rad", &S::roll_damping_N_m_s_rad, "N m s/rad", "Roll damping.").non_negative();
    t.real("yaw_damping_N_m_s_rad", &S::yaw_damping_N_m_s_rad, "N m s/rad", "Yaw damping.").non_negative();
    return t;
  }();
  return table;
}

class LinearSuspension final : public hdisim::SuspensionModel {
 public:
  explicit LinearSuspension(const hdisim::Params& p) : LinearSuspension(settings_table().read(p)) {}
  explicit LinearSuspension(const Settings& s)
      : preload_(s.preload_N),
        dx_(s.load_x_offset_m),
        dy_(s.load_y_offset_m),
        pitch_torque_(s.pitch_torque_N_m),
        roll_torque_(s.roll_torque_N_m),
        static_angles_(s.use_static_angles),
        pitch_static_(s.pitch_static_rad),
        roll_static_(s.roll_static_rad),
        k_{s.stiffness_z_N_m, s.pitch_stiffness_N_m_rad, s.roll_stiffness_N_m_rad,
           s.stiffness_x_N_m, s.stiffness_y_N_m, s.yaw_stiffness_N_m_rad},
        c_{s.damping_z_N_s_m, s.pitch_damping_N_m_s_rad, s.roll_damping_N_m_s_rad,
           s.damping_x_N_s_m, s.damping_y_N_s_m, s.yaw_damping_N_m_s_rad} {}

  static hdisim::ParamList params() { return settings_table().list(); }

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
