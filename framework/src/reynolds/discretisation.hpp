// Control-volume discretisation of the generalized Reynolds equation on one tensor
// grid (docs/reynolds.md). Internal to hdisim_reynolds; the tests include it to reach
// the manufactured-solution source hook.
//
// Non-dimensional form (X = x/L, Y = y/L, P = p/p_a, H = h/h_ref):
//   div F + sigma d(PH)/dt = S,   F = Lambda P H - Qbar(D) P H^3 grad P,   D = D0 P H
// with Lambda = 6 mu U L / (p_a h_ref^2) per face (the local disk velocity) and
// sigma = 12 mu L^2 / (p_a h_ref^2). Unknowns are the interior nodes; the outer
// boundary holds P = 1.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "hdisim/core/attitude.hpp"
#include "hdisim/core/air.hpp"
#include "hdisim/disk_profile.hpp"
#include "hdisim/geometry/recess_map.hpp"
#include "hdisim/slip_model.hpp"
#include "stencil.hpp"

namespace hdisim::reynolds {

struct Scales {
  double length_m = 1;        // L
  double h_ref_m = 1;         // spacing scale
  double p_a = 1;             // ambient pressure, Pa
  double D0 = 1;              // D = D0 P H: (sqrt(pi)/2) h_ref / lambda_a
  double lambda_per_speed = 0;  // Lambda / U = 6 mu L / (p_a h_ref^2), s/m
  double sigma_s = 0;         // 12 mu L^2 / (p_a h_ref^2), s

  static Scales make(double length_m, const AirProperties& air);
};

struct SamplingOptions {
  double step_tolerance_m = 0.5e-9;  // departure from linear that marks a depth step
  int series_samples = 8;            // along the face normal, on faces with a step
  int parallel_samples = 4;          // along the face, on faces with a step
  int volume_samples = 4;            // per direction, for the mean depth of a stepped volume
  // Sub-samples closer in depth than max(step_tolerance_m, merge_relative * (depth +
  // merge_reference_m)) share a segment: the film's conductance (~ 1/h^3) then changes
  // by O(merge_relative^2), and wall profiles (ramps) stay a few segments.
  double merge_relative = 0.02;
  double merge_reference_m = 5e-9;
  // CML Air's face rule instead ([solver] face_depth = "cml_face_line", cml_face_line.hpp).
  bool cml_face_line = false;

  bool same_level(double d1, double d2) const {
    const double tol = std::max(step_tolerance_m, merge_relative * (std::min(d1, d2) + merge_reference_m));
    return std::fabs(d1 - d2) <= tol;
  }
};

class Team;

// The film between two neighbouring nodes, seen as conductances: strips side by
// side (parallel) along the face, each strip a chain of segments in series from
// node a to node b. A smooth face is one strip of one segment at the face midpoint;
// a face crossed by a depth step gets the sampled layout, so the flux through it is
// the exact 1-D constant-flux solution for piecewise-constant spacing. (Built for
// every face, then kept for the stepped faces only: see Faces.)
struct FaceSet {
  BigVector<std::int32_t> node_a, node_b;  // grid nodes; a is west / south of b
  BigVector<std::int32_t> unk_a, unk_b;    // unknowns, -1 on the Dirichlet boundary
  BigVector<double> len, dist, lambda;     // face length, node distance (in L), Lambda
  BigVector<std::uint32_t> strip_begin;    // faces + 1
  BigVector<double> strip_w;               // fraction of the face length
  BigVector<std::uint32_t> seg_begin;      // strips + 1
  BigVector<double> seg_w, seg_s;          // fraction of the node distance; centre in [0, 1] from a
  BigVector<double> seg_x_m, seg_y_m, seg_d_m;
  // Per attitude and per iteration.
  BigVector<double> seg_h_m, seg_H, seg_D, seg_Q, seg_dQ;
  std::size_t faces() const { return len.size(); }
  std::size_t segments() const { return seg_w.size(); }
  std::size_t step_faces = 0;
};

// One family of faces (x or y) in the layout the evaluation streams through: per
// face, in grid order (x faces (i, j)-(i+1, j): f = (j-1)(nx-1) + i for node rows
// j = 1..ny-2; y faces (i, j)-(i, j+1): f = j (nx-2) + i - 1 for face rows
// j = 0..ny-2), the one segment of a smooth face; faces with more (steps) are
// listed apart and their fluxes computed from their strips. Their per-face entries
// hold their first segment, so that the per-face pass needs no branch.
struct Faces {
  std::size_t rows = 0, per_row = 0;
  BigVector<double> len, inv_dist, lambda;  // face length, 1 / node distance (in L), Lambda
  BigVector<double> x_m, y_m, d_m, s;       // the segment's centre, depth, position from a
  BigVector<double> h_m, H;                 // per attitude
  BigVector<std::uint32_t> step_face;       // faces with more than one segment, ascending
  FaceSet steps;                            // their strips and segments (one entry per stepped face)
  BigVector<double> step_flux, step_dfa, step_dfb;  // their flux and its derivatives (per unit length)
  std::size_t faces() const { return len.size(); }
  std::size_t segments() const { return faces() - step_face.size() + steps.segments(); }
};

class Level {
 public:
  Level(std::vector<double> x_m, std::vector<double> y_m, const RecessMap& geometry,
        const DiskMotion& disk, const Scales& scales, const SamplingOptions& sampling);

  std::size_t nx() const { return x_m_.size(); }
  std::size_t ny() const { return y_m_.size(); }
  std::size_t nodes() const { return nx() * ny(); }
  std::size_t unknowns() const { return (nx() - 2) * (ny() - 2); }
  std::size_t node(std::size_t i, std::size_t j) const { return j * nx() + i; }
  const std::vector<double>& x_m() const { return x_m_; }
  const std::vector<double>& y_m() const { return y_m_; }
  const BigVector<std::int32_t>& unknown_node() const { return unknown_node_; }
  const std::vector<double>& node_depth_m() const { return node_d_m_; }
  const Scales& scales() const { return scales_; }
  // The depth samples on nodes and midpoints (the "doubled grid"), kept until
  // release_samples(): coarser grid-sequencing levels read them instead of the
  // geometry, whose evaluation may be slow.
  const std::vector<double>& doubled_x_m() const { return x2_m_; }
  const std::vector<double>& doubled_y_m() const { return y2_m_; }
  const BigVector<double>& doubled_depth_m() const { return d2_; }
  void release_samples() { BigVector<double>().swap(d2_); }
  std::size_t step_faces() const { return fx_.step_face.size() + fy_.step_face.size(); }
  std::size_t segments() const { return fx_.segments() + fy_.segments(); }
  // Threads for evaluate() and set_spacing() (null: the calling thread alone); must
  // outlive the level or be reset. Needs the slip model to be safe to call from
  // several threads on disjoint spans (slip_model.hpp).
  void set_team(Team* team);

  // Fixes the spacing for the next evaluations. z_disk: per node (m), empty = flat.
  // Spacings below `floor_m` are raised to it; with floor 0, a spacing <= 0 throws.
  void set_spacing(const Attitude& a, std::span<const double> z_disk_m, double floor_m);
  // Backward-Euler squeeze term; dt <= 0 removes it. ph_previous: p h per node (Pa m).
  void set_transient(double dt_s, std::span<const double> ph_previous_Pa_m);
  // Test hook: a source per unknown, S integrated over the control volume (non-dim).
  void set_source(std::span<const double> source) { source_ = source; }

  // Residual per unknown (net non-dimensional mass outflow of the control volume)
  // at node pressures P (boundary entries 1) and, when J != nullptr, its Jacobian.
  void evaluate(std::span<const double> P, std::span<double> R, Stencil5* J,
                const SlipModel& slip);

  // Spacing per node (m) and the control-volume mean spacing used in the squeeze term.
  const BigVector<double>& node_h_m() const { return node_h_m_; }
  const BigVector<double>& cv_h_m() const { return cv_h_m_; }
  double min_segment_h_m() const { return min_seg_h_m_; }
  // Non-dimensional control-volume area per unknown.
  const BigVector<double>& area() const { return area_; }
  // d h / d(fh, pitch, roll) is affine in (x, y); this is the lever arm for each.
  double length_m() const { return length_m_; }

 private:
  void build_faces(FaceSet& fs, bool x_faces, const RecessMap& geometry, const DiskMotion& disk,
                   const SamplingOptions& sampling);
  void compact(FaceSet& all, Faces& out, bool x_faces);
  double depth2(std::size_t I, std::size_t J) const { return d2_[J * (2 * nx() - 1) + I]; }
  void spacing_of(Faces& fs, const Attitude& a, std::span<const double> z, double floor_m);
  template <bool kJacobian>
  void step_fluxes(Faces& fs, const double* P, std::size_t begin, std::size_t end) const;
  template <bool kJacobian>
  void rows(const double* P, double* R, Stencil5* J, std::size_t j0, std::size_t j1, double* buf,
            const SlipModel& slip) const;

  Scales scales_;
  double length_m_ = 0;
  std::vector<double> x_m_, y_m_;
  std::vector<double> x2_m_, y2_m_;  // nodes and midpoints (the doubled grid)
  BigVector<double> d2_;             // depth on the doubled grid
  std::vector<double> node_d_m_;
  BigVector<std::int32_t> unknown_node_;  // node of each unknown
  BigVector<double> area_;                // per unknown
  BigVector<double> cv_d_m_, cv_xc_m_, cv_yc_m_;  // control-volume mean depth and centroid
  Faces fx_, fy_;
  Team* team_ = nullptr;
  BigVector<double> row_buf_;  // per member: face values of three rows and one row's slip
  static constexpr std::size_t kRowBufRows = 12;  // rows of nx doubles in each member's row_buf_

  BigVector<double> node_h_m_, cv_h_m_, cv_H_;
  double min_seg_h_m_ = 0;
  double mass_per_area_ = 0;  // sigma / dt, 0 when steady
  BigVector<double> ph0_;     // previous p h / (p_a h_ref) per unknown
  std::span<const double> source_;
};

}  // namespace hdisim::reynolds
