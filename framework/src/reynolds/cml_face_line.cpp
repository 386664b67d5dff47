#include "cml_face_line.hpp"

#include <algorithm>

namespace hdisim::reynolds {

FaceLineDepths cml_face_line(const RecessMap& geometry, double x0_m, double y0_m, double x1_m, double y1_m, int n) {
  FaceLineDepths f;
  f.min_m = 1e300;
  f.max_m = -1e300;
  double sum = 0;
  for (int k = 0; k < n; ++k) {
    const double t = (k + 0.5) / n;
    const double d = geometry.depth_m(x0_m + t * (x1_m - x0_m), y0_m + t * (y1_m - y0_m));
    f.min_m = std::min(f.min_m, d);
    f.max_m = std::max(f.max_m, d);
    sum += d;
  }
  f.mean_m = sum / n;
  return f;
}

}  // namespace hdisim::reynolds
