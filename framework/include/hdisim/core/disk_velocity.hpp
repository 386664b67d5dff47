// Velocity of the disk surface seen from the slider: rigid rotation about the disk
// centre, evaluated at each point of the ABS (CML's rule, docs/physics/conventions.md).
#pragma once

#include <span>

#include "hdisim/core/grid.hpp"
#include "hdisim/disk_profile.hpp"
#include "hdisim/param_table.hpp"
#include "hdisim/params.hpp"

namespace hdisim {

struct Velocity2 {
  double u_m_s = 0, v_m_s = 0;
};

// The [disk] section (rpm, radius_m, skew_deg), one declaration per key (ParamTable;
// DiskMotion is the SDK's, so the defaults are given here).
const ParamTable<DiskMotion>& disk_table();
ParamList disk_params();
DiskMotion disk_motion_from(const Params& p);

// Nominal speed U = 2 pi R rpm / 60.
double nominal_speed_m_s(const DiskMotion& m);

// Disk velocity at slider-frame point (x, y) of a slider of length L (the slider
// centre, x = L/2, y = 0, sits at radius R). Positive skew gives v < 0.
Velocity2 disk_velocity(const DiskMotion& m, double length_m, double x_m, double y_m);

// disk_velocity() at every node of `grid` (its length L = x_m.back()), node (i, j) at
// grid.index(i, j) of u and v, which have grid.size() entries.
void disk_velocity_field(const DiskMotion& m, const Grid& grid, std::span<double> u_m_s, std::span<double> v_m_s);

}  // namespace hdisim
