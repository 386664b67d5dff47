// The native ABS geometry file (TOML) and the RecessMap it describes. Format and
// conventions: docs/geometry.md. Coordinates are the slider frame (docs/physics/conventions.md):
// x from the leading edge, y from the centre line toward the OD, metres.
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hdisim/geometry/recess_map.hpp"

namespace hdisim {

// One painted region: a polygon whose top is flat (depth_m[0] everywhere) or, when
// `planar`, the plane through its first three vertices at depths depth_m[0..2].
struct AbsRegion {
  std::string name;
  std::vector<std::array<double, 2>> polygon_m;  // [x, y] vertices, closed implicitly
  std::array<double, 3> depth_m{0.0, 0.0, 0.0};
  bool planar = false;
};

struct AbsShape {
  double length_m = 0.0, width_m = 0.0;
  double base_depth_m = 0.0;  // depth wherever no region covers
  // Same meaning as CML Air's: depth -= 4 crown x^(1 - x^) with x^ = x/L;
  // depth -= camber (1 - (2y/B)^2); depth -= 4 twist (x/L - 1/2)(y/B).
  double crown_m = 0.0, camber_m = 0.0, twist_m = 0.0;
  // CML's leading-edge taper: for x < Lt, depth = max(depth, Lt alpha (1 - x/Lt)).
  double taper_length_m = 0.0, taper_angle_rad = 0.0;
  std::vector<AbsRegion> regions;  // painted in order: a later region overwrites
};

// Parses a native ABS file. `slider_length_m`/`slider_width_m` are the [slider]
// dimensions: the file may omit length_m/width_m, and must agree with them when it
// gives them. Throws GeometryError naming the file, line and key.
AbsShape read_abs_toml(const std::filesystem::path& file, double slider_length_m, double slider_width_m);
AbsShape parse_abs_toml(std::string_view toml, const std::string& source_name, double slider_length_m,
                        double slider_width_m);

class AbsGeometry final : public RecessMap {
 public:
  // Throws GeometryError (file "" and line 0) when the shape is inconsistent.
  explicit AbsGeometry(AbsShape shape, std::string source = {});
  ~AbsGeometry() override;
  AbsGeometry(AbsGeometry&&) noexcept;

  double length_m() const override { return shape_.length_m; }
  double width_m() const override { return shape_.width_m; }
  double depth_m(double x_m, double y_m) const override;
  // Where the depth steps: x of the vertices of edges that run mostly along y (a
  // step met when moving in x), and y of edges that run mostly along x; inside the
  // slider, sorted, merged within 0.1 um.
  std::vector<double> feature_x_m() const override;
  std::vector<double> feature_y_m() const override;
  // The last painted region containing the point: its name, "region N" (1-based, file
  // order) when it has none; "base recess" where no region covers.
  std::string region_at(double x_m, double y_m) const override;

  const AbsShape& shape() const { return shape_; }

 private:
  AbsShape shape_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hdisim
