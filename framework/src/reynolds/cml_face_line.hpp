// CML Air's rule for the recess depth of a control-volume face ([solver] face_depth =
// "cml_face_line"), for comparisons with CML Air only (docs/validation.md, "Agreement
// with CML Air"). CML samples the depth at n points along the face itself
// (cml-berkeley/cmlair misc.f90, ave_height: 10 along an x face, 20 along a y face)
// and treats the face as two films side by side (reynolds.f90, GetReynoldsVariables):
// one at the largest sampled depth covering the fraction c = (mean - min)/(max - min),
// one at the smallest covering 1 - c; its Couette term uses the sampled mean, which
// c reproduces (c max + (1 - c) min = mean).
//
// What the face line cannot see: a step parallel to the faces inside a control volume.
// The film then changes depth between the volume's two faces, as for a step at its
// node, an error of up to half a cell that vanishes only at first order in the cell
// size; hdisim's own rule ("sampled") samples the whole rectangle between the two nodes
// and places the step where it is. CML's grid snaps nodes onto rail edges, where the
// rule is exact for edges along x or y.
#pragma once

#include "hdisim/geometry/recess_map.hpp"

namespace hdisim::reynolds {

struct FaceLineDepths {
  double min_m = 0, max_m = 0, mean_m = 0;
  // Level: all samples within 1e-13 m (CML's threshold is 1e-5 of its height scale hm,
  // ~1e-8 m), one film at the mean.
  bool level() const { return !(max_m - min_m > 1e-13); }
  // The fraction of the face at max_m (CML's cohimx); 0.5 when the face is level.
  double deep_fraction() const { return level() ? 0.5 : (mean_m - min_m) / (max_m - min_m); }
};

// Depths at n points spaced evenly along the face from (x0, y0) to (x1, y1), each at the
// centre of its 1/n of the face (CML's sampling).
FaceLineDepths cml_face_line(const RecessMap& geometry, double x0_m, double y0_m, double x1_m, double y1_m, int n);

// CML's sample counts: along an x face (a line of constant x), along a y face.
inline constexpr int kCmlXFaceSamples = 10;
inline constexpr int kCmlYFaceSamples = 20;

}  // namespace hdisim::reynolds
