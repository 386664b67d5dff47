// A contact plugin on its own, outside any case (`hdisim inspect contact`): the
// separation of two surfaces given on a uniform grid, pressed together by an approach
// or by a load. Works for any ContactModel.
#pragma once

#include <filesystem>
#include <vector>

#include "hdisim/contact_model.hpp"
#include "hdisim/core/grid.hpp"

namespace hdisim {

// A surface file (CSV, header x_m,y_m,gap_m in any column order, rows in any order,
// '#' lines and blank lines ignored): the separation of the undeformed surfaces at
// zero approach on a uniform tensor grid. Each node is the centre of a cell of
// dx * dy, so every node's area is dx * dy.
struct ContactSurface {
  Grid grid;
  std::vector<double> gap_m;  // per node, j * nx + i
};

// Throws std::runtime_error with one line naming the file and the line (or the node)
// for: no header, a missing or repeated column, a row with the wrong number of values,
// a value that is not a number or not finite, fewer than 2 distinct x or y values,
// uneven spacing, a repeated node, a missing node.
ContactSurface read_contact_surface(const std::filesystem::path& csv);

struct ContactProbe {
  double approach_m = 0;   // the surfaces moved together by this (gap - approach)
  double force_N = 0;      // sum of pressure * area
  ContactReport report;    // the last evaluation's
  int evaluations = 0;     // calls of the model
  std::vector<double> pressure_Pa, deformation_m;
};

// The model bound to the surface's grid (bind() is called here).
ContactProbe contact_at_approach(ContactModel& model, const ContactSurface& surface, double approach_m);
// The approach that carries `load_N` (> 0), by bracketing and the Illinois variant
// of regula falsi on the force, which is non-decreasing in the approach; to a
// relative force error of 1e-6. Throws std::runtime_error when the model does not
// converge at some approach, or the load cannot be reached.
ContactProbe contact_at_load(ContactModel& model, const ContactSurface& surface, double load_N);

}  // namespace hdisim
