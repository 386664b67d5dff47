// Where a solved state leaves its models' ranges (docs/reliability.md, "Models out of
// their range"): the contact model's own report (its hardness and validity bounds),
// the slip law's Knudsen range over the film, and the grid against the contact patch.
// Each note is one line naming the quantity and the bound. A note past a model's
// validity (`invalid`) stops a run and fails a pressure or steady solve; the others
// are warnings, printed and listed in the result's `warnings`.
#pragma once

#include <string>
#include <vector>

#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/model_range.hpp"

namespace hdisim {

// Fewer nodes of the air-bearing grid than this across the contact patch (in x or y)
// do not resolve it. The seed configuration's trailing-pad contact, a strip about
// 3 um across x, spans 2, 3, 4, 6 and 9 nodes at 65^2, 97^2, 129^2, 193^2 and 257^2;
// its steady state had no equilibrium below 129^2 before the grid's feature lines
// were aligned, and 129^2 is within 4 % (spacing) and 6 % (contact) of 257^2
// (docs/seed-configuration.md, "Grid").
inline constexpr double kMinContactNodes = 4;

struct RangeNote {
  std::string section;  // the config section that sets the bound: "contact", "slip", "grid"
  std::string model;    // the plugin's name (empty for the grid)
  OutOfRange range;
  // "[contact] influence_coefficient: elastic contact pressure 1.29e+10 Pa at x = 0.8492 mm,
  // y = 0.0121 mm is above 1e+10 Pa, the hardness (hardness_Pa): ..."
  std::string line() const;
};

// The notes of one state: `film` may be null (no air bearing), `surface` the surface
// loads evaluated there, whose fields are c.surface->fields(). `resolution`: with the
// grid against the contact patch (a run checks that at its largest contact force
// instead: every contact starts one node wide).
std::vector<RangeNote> range_notes(const SliderCase& c, const BearingSolution* film, const SurfaceLoads& surface,
                                   bool resolution = true);
// The grid against the contact patch of c.surface->fields(): a note when it has
// fewer than kMinContactNodes nodes across (and any contact), else nothing.
std::vector<RangeNote> resolution_notes(const SliderCase& c);

// The slider at an attitude over the disk at a time, without solving the air bearing:
// its undeformed spacing against the models' validity. Without a contact model a
// spacing <= 0 anywhere is invalid; with one, a contact past the model's validity
// bound (the contact is evaluated and its warm state put back as it was).
struct RigidProbe {
  std::size_t node = 0;          // the least spacing's node
  double spacing_m = 0;          // the least spacing there
  double z_disk_m = 0;           // the disk profile's height there (0 without one)
  double x_m = 0, y_m = 0;       // where the problem is (the least spacing's node without contact)
  std::string problem;           // empty: valid there
};
RigidProbe probe_rigid(SliderCase& c, const Attitude& a, double t_s);

// The first note past a model's validity, or null.
const RangeNote* first_invalid(const std::vector<RangeNote>& notes);

// Why a state is no result: the slider in the disk without a contact model, or a
// contact past its model's validity (a run's, dynamics/validity.hpp, adds the time).
struct InvalidState {
  std::string message;       // empty: the state is valid
  double x_m = 0, y_m = 0;   // where
  double spacing_m = 0;      // the least spacing of the mean surfaces
};
// A solved steady or fixed-attitude state (`notes` from range_notes of it); the
// message starts with `command` ("steady: the slider is in the disk: ...").
InvalidState invalid_solved_state(const SliderCase& c, const BearingSolution& s, const std::vector<RangeNote>& notes,
                                  const std::string& command);

// Warnings over many states (a run's steps): each (section, quantity) once, at its
// worst, with the time it was seen.
class RangeLog {
 public:
  void add(const std::vector<RangeNote>& notes, double t_s);
  // One line each, "... (worst at t = 1.2e-05 s)".
  std::vector<std::string> lines() const;

 private:
  struct Worst {
    RangeNote note;
    double t_s = 0;
  };
  std::vector<Worst> worst_;
};

}  // namespace hdisim
