// The ABS shape as the solvers see it: the recess depth d(x, y) >= 0 below the
// air-bearing surface (etch depths plus crown, camber and twist; docs/physics/conventions.md).
// Implemented by the native TOML geometry, the CML rail importer and test shapes.
#pragma once

#include <string>
#include <vector>

namespace hdisim {

class RecessMap {
 public:
  virtual ~RecessMap() = default;
  virtual double length_m() const = 0;
  virtual double width_m() const = 0;
  // Depth at slider-frame point (x from the leading edge, y from the centre line), m.
  virtual double depth_m(double x_m, double y_m) const = 0;
  // Where the depth jumps or bends (rail edges, steps): the grid builder clusters
  // nodes there. Coordinates in the slider frame, m.
  virtual std::vector<double> feature_x_m() const { return {}; }
  virtual std::vector<double> feature_y_m() const { return {}; }
  // The name of the part of the ABS at a point, for reports split by region (the
  // named region or rail on top there, or the base recess); empty when the shape has
  // no named parts.
  virtual std::string region_at(double /*x_m*/, double /*y_m*/) const { return {}; }
};

// A slider with no recess at all.
class FlatRecess final : public RecessMap {
 public:
  FlatRecess(double length_m, double width_m) : l_(length_m), b_(width_m) {}
  double length_m() const override { return l_; }
  double width_m() const override { return b_; }
  double depth_m(double, double) const override { return 0.0; }

 private:
  double l_, b_;
};

}  // namespace hdisim
