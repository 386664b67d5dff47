#include "hdisim/dynamics/validity.hpp"

#include <cmath>

#include "hdisim/core/number_text.hpp"

namespace hdisim {

namespace {

// What put the slider where it is at the least spacing's node: the spacing is the ABS
// plane's height there plus the recess depth, minus the disk profile's height. The
// figures, then "; cause: ...", then what to do.
std::string cause_at(const SliderCase& c, const DynamicsOptions& o, const ForceRecord& r, bool from_steady) {
  const Grid& g = c.grid();
  const std::size_t k = r.fh_min_node;
  const double x = g.x_m[k % g.nx()], y = g.y_m[k / g.nx()];
  const Attitude& a = r.attitude;
  const double abs_height = a.plane_spacing_m(g.x_m.back(), x, y) + c.solver->depth_m()[k];
  const double z = r.z_disk_at_min_m;
  std::string text = format_numbers("the ABS there (fh %.4g nm, pitch %.4g urad, roll %.4g urad, with its recess) is %.4g nm ",
                         a.fh_m * 1e9, a.pitch_rad * 1e6, a.roll_rad * 1e6, std::fabs(abs_height) * 1e9) +
                     (abs_height >= 0 ? "above" : "below") + " the mean disk plane";
  if (c.disk_profile) text += " and the disk profile (" + c.disk_profile.name + ") is " + format_numbers("%.4g nm", z * 1e9) + " high";
  const double offset = o.start_fh_offset_m;
  if (c.disk_profile && z > 0 && abs_height > 0)
    return text + "; cause: the disk profile's height there (a [contact] model gives the impact's forces)";
  if (offset < 0)
    return text + "; cause: the start " + format_numbers("%.4g nm", -offset * 1e9) + " below the " +
           (from_steady ? "steady flying attitude" : "[attitude]") +
           format_numbers(" ([dynamics] start_fh_offset_m = %.4g m); start higher", offset) +
           (c.contact ? "" : ", or choose a [contact] model");
  return text + "; cause: the slider's attitude, which brings the ABS " +
         (abs_height > 0 ? "that close to" : "below") + " the disk" +
         (c.contact ? "" : " (the slider touches the disk: choose a [contact] model)");
}

}  // namespace

InvalidState invalid_state(const SliderCase& c, const DynamicsOptions& o, const ForceRecord& r, double t_s,
                           const std::vector<RangeNote>& notes, bool from_steady) {
  InvalidState s;
  const Grid& g = c.grid();
  s.x_m = g.x_m[r.fh_min_node % g.nx()];
  s.y_m = g.y_m[r.fh_min_node / g.nx()];
  s.spacing_m = r.fh_min_m;
  if (!c.contact) {
    if (r.fh_min_m > 0) return s;
    s.message = format_numbers("the slider is in the disk at t = %.6g s: the spacing is %.4g nm at x = %.4f mm, y = %.4f mm, ",
                    t_s, r.fh_min_m * 1e9, s.x_m * 1e3, s.y_m * 1e3) +
                "and without a contact model ([contact] model) the air bearing has no meaning at a spacing <= 0; " +
                cause_at(c, o, r, from_steady);
    return s;
  }
  const RangeNote* bad = first_invalid(notes);
  if (!bad) return s;
  s.x_m = bad->range.x_m;
  s.y_m = bad->range.y_m;
  s.message = format_numbers("the contact is past what its model is valid for at t = %.6g s: ", t_s) + bad->line() +
              format_numbers("; the least spacing is %.4g nm at x = %.4f mm, y = %.4f mm: ", r.fh_min_m * 1e9,
                  g.x_m[r.fh_min_node % g.nx()] * 1e3, g.y_m[r.fh_min_node / g.nx()] * 1e3) +
              cause_at(c, o, r, from_steady);
  return s;
}

InvalidState invalid_after_failed_step(SliderCase& c, const DynamicsOptions& o, const ForceRecord& r, double t_s,
                                       bool from_steady) {
  InvalidState s;
  const double t_next = t_s + o.dt_s;
  const RigidProbe p = probe_rigid(c, r.attitude, t_next);
  if (p.problem.empty()) return s;
  s.x_m = p.x_m;
  s.y_m = p.y_m;
  s.spacing_m = p.spacing_m;
  ForceRecord at = r;  // the cause is told at the probe's least spacing
  at.fh_min_node = p.node;
  at.fh_min_m = p.spacing_m;
  at.z_disk_at_min_m = p.z_disk_m;
  s.message = format_numbers("the step from t = %.6g s failed, and at t = %.6g s the slider (at its attitude then) has a spacing "
                  "of %.4g nm ",
                  t_s, t_next, p.spacing_m * 1e9) +
              format_numbers("at x = %.4f mm, y = %.4f mm: ", c.grid().x_m[p.node % c.grid().nx()] * 1e3,
                  c.grid().y_m[p.node / c.grid().nx()] * 1e3) +
              p.problem + "; " + cause_at(c, o, at, from_steady);
  return s;
}

}  // namespace hdisim
