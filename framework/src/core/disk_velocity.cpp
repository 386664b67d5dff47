#include "hdisim/core/disk_velocity.hpp"

#include <cmath>

namespace hdisim {

const ParamTable<DiskMotion>& disk_table() {
  static const ParamTable<DiskMotion> table = [] {
    DiskMotion defaults;
    defaults.radius_m = 22.9e-3;
    defaults.rpm = 10000.0;
    ParamTable<DiskMotion> t(defaults);
    t.real("rpm", &DiskMotion::rpm, "rev/min", "Disk rotation speed.").positive();
    t.real("radius_m", &DiskMotion::radius_m, "m", "Radius of the slider centre.").positive();
    t.real_scaled("skew_deg", &DiskMotion::skew_rad, M_PI / 180.0, "deg",
                  "Skew angle (IDEMA: positive sends the air toward -y).")
        .range(-45, 45);
    return t;
  }();
  return table;
}

ParamList disk_params() { return disk_table().list(); }

DiskMotion disk_motion_from(const Params& p) { return disk_table().read(p); }

double nominal_speed_m_s(const DiskMotion& m) { return 2.0 * M_PI * m.radius_m * m.rpm / 60.0; }

Velocity2 disk_velocity(const DiskMotion& m, double length_m, double x_m, double y_m) {
  // Position relative to the slider centre in the disk's radial/tangential axes.
  const double s = m.skew_rad;
  const double ax = 0.5 * length_m - x_m;  // toward the leading edge
  const double rt = m.radius_m + y_m * std::cos(s) - ax * std::sin(s);
  const double t = ax * std::cos(s) + y_m * std::sin(s);
  const double r = std::hypot(rt, t);
  const double angle = s - std::atan2(t, rt);
  const double speed = nominal_speed_m_s(m) * r / m.radius_m;
  return {speed * std::cos(angle), -speed * std::sin(angle)};
}

void disk_velocity_field(const DiskMotion& m, const Grid& grid, std::span<double> u_m_s, std::span<double> v_m_s) {
  const double L = grid.x_m.back();
  for (std::size_t j = 0; j < grid.ny(); ++j)
    for (std::size_t i = 0; i < grid.nx(); ++i) {
      const Velocity2 v = disk_velocity(m, L, grid.x_m[i], grid.y_m[j]);
      u_m_s[grid.index(i, j)] = v.u_m_s;
      v_m_s[grid.index(i, j)] = v.v_m_s;
    }
}

}  // namespace hdisim
