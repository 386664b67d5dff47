// Berkeley CML Air rail files (Rail.dat) as a RecessMap, evaluated with CML's rules
// (docs/geometry.md): rails tested last to first, ramps, wall profiles on step
// rails, taper, crown, camber and twist. CML measures y from the inner-diameter edge;
// the file is kept in that frame and depth_m() takes the slider frame (y from the
// centre line, y = y_CML - W/2).
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "hdisim/geometry/abs_geometry.hpp"
#include "hdisim/geometry/recess_map.hpp"

namespace hdisim {

struct CmlRail {
  std::vector<double> x_m, y_m;  // vertices, CML frame (y from the ID edge)
  std::vector<int> wall;         // wall profile (1-based) of the edge from vertex k to k+1; 0 = none
  bool ramp = false;             // style 0: planar top through the first three vertices
  std::array<double, 3> depth_m{0.0, 0.0, 0.0};  // step: all equal
  int line = 0;                  // line of the rail's "npts style" record
};

struct CmlWall {
  std::vector<double> s_m;  // signed distance from the rail edge, negative inside, increasing
  std::vector<double> r_m;  // absolute depth at those distances
};

struct CmlRailFile {
  std::string source;
  double length_m = 0, width_m = 0, thickness_m = 0;
  std::vector<CmlRail> rails;
  std::vector<CmlWall> walls;
  double taper_length_m = 0, taper_angle_rad = 0, base_depth_m = 0;
  double crown_m = 0, camber_m = 0, twist_m = 0;
  std::vector<double> poi_x_m, poi_y_m;  // points of interest, CML frame
};

// Throws GeometryError naming the file and line, and what was expected there.
CmlRailFile read_cml_rail(const std::filesystem::path& file);
CmlRailFile parse_cml_rail(std::string_view text, const std::string& source_name);

// CML Air's rail-file text for `f`, read back by parse_cml_rail (and by CML Air) to the
// same values: numbers in their shortest exact form, at least 4 points of interest (CML
// reads 4 when a line has fewer; the trailing-edge centre fills in).
std::string write_cml_rail(const CmlRailFile& f);

// A native ABS as a CML rail file: its regions as rails in the same order (CML paints
// later rails over earlier ones too), planar tops as ramps, y shifted to the ID edge,
// no wall profiles; `poi_m` (slider frame [x, y]) become the points of interest.
// Throws GeometryError (naming the region) for what CML Air would read differently.
CmlRailFile cml_rail_from(const AbsShape& shape, double thickness_m, const std::vector<std::array<double, 2>>& poi_m,
                          const std::string& source_name);

class CmlRailGeometry final : public RecessMap {
 public:
  explicit CmlRailGeometry(CmlRailFile file);
  ~CmlRailGeometry() override;
  CmlRailGeometry(CmlRailGeometry&&) noexcept;

  double length_m() const override { return f_.length_m; }
  double width_m() const override { return f_.width_m; }
  double depth_m(double x_m, double y_m) const override { return depth_cml_m(x_m, y_m + 0.5 * f_.width_m); }
  // The same depth with y measured from the ID edge, as CML's own grids are.
  double depth_cml_m(double x_m, double y_id_m) const;
  // Rail edges that step the depth across x (or y), and the outer lines of their
  // wall bands, slider frame, sorted, merged within 0.1 um.
  std::vector<double> feature_x_m() const override;
  std::vector<double> feature_y_m() const override;
  // "rail N" (1-based, file order) for the rail on top at the point, else "base recess"
  // (wall profiles are counted with their rail's recess).
  std::string region_at(double x_m, double y_m) const override;

  const CmlRailFile& file() const { return f_; }

 private:
  CmlRailFile f_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hdisim
