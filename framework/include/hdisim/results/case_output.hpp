// Field files and maps of a solved case, shared by the commands that write them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/io/json.hpp"
#include "hdisim/reynolds/bearing.hpp"

namespace hdisim {

// The fields of a solved case, one value per node (j * nx + i), named with their units
// as the field files name them: p_Pa, p_gauge_Pa, h_m, depth_m, shear_x_Pa,
// shear_y_Pa, and contact_Pa, adhesion_Pa, friction_x_Pa, friction_y_Pa when that
// physics is on (c.surface->fields(): the surface physics as last evaluated).
struct CaseField {
  std::string name;
  std::vector<double> values;
};
std::vector<CaseField> case_fields(const SliderCase& c, const BearingSolution& s);

// OUTPUT/<stem>_fields.csv (x_m, y_m and case_fields), the same fields in
// <stem>_fields.h5 (x_m, y_m, each field as nx * ny values in the CSV's node order,
// and the grid's mesh) described
// by <stem>_fields.xmf (XDMF 3, for ParaView: io/xdmf.hpp) and, when plots are on,
// <stem>_pressure.png, <stem>_spacing.png and <stem>_contact.png (with contact on).
void write_case_fields(const std::filesystem::path& dir, const std::string& stem, const SliderCase& c,
                       const BearingSolution& s);

// Adds the surface physics' results to a result object: contact_load_N,
// adhesion_load_N, friction_N [x, y], contact_area_m2, max_contact_pressure_Pa,
// adhesion_area_m2 and the contact solver's report (only the physics that is on).
void add_surface_results(io::Json& j, const SliderCase& c, const SurfaceLoads& s);

// The one-paragraph summary lines of the surface physics (empty when all is off).
std::string surface_summary(const SliderCase& c, const SurfaceLoads& s);

// The solved state against its models' ranges (assembly/model_range.hpp): throws
// RunFailure "physically_invalid" (`command`: the message's prefix) for a spacing <= 0
// without a contact model or a note past a model's validity; prints the other notes
// on stderr as warnings and returns them for the result's `warnings`.
std::vector<std::string> range_warnings(const SliderCase& c, const BearingSolution& s, const SurfaceLoads& sl,
                                        const std::string& command);

}  // namespace hdisim
