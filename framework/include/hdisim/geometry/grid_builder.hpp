// Non-uniform tensor-product grids that concentrate nodes at rail edges, steps and
// user-chosen bands (the trailing pad), for the [grid] section.
//
// In each direction the target spacing is the lower envelope of "cones": at every
// feature line (and the trailing edge) the spacing is uniform/feature_ratio, in each
// user band uniform/factor, and away from them it grows by at most growth_ratio per
// cell; far from everything it is capped at the spacing that makes exactly nx (ny)
// nodes, and at most max_spacing_ratio x uniform. At each edge_x_m line the spacing is
// edge_spacing_m (absolute, not relative to uniform). When the features ask for more
// nodes than that allows, all their spacings are scaled up together.
// docs/geometry.md has the details.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "hdisim/core/air.hpp"
#include "hdisim/core/attitude.hpp"
#include "hdisim/core/grid.hpp"
#include "hdisim/geometry/recess_map.hpp"
#include "hdisim/param_table.hpp"
#include "hdisim/params.hpp"

namespace hdisim {

struct GridSpec {
  std::size_t nx = 257, ny = 257;
  bool refine_features = true;     // cluster nodes at the geometry's feature lines
  double feature_ratio = 4.0;      // uniform spacing / finest spacing at a feature
  double growth_ratio = 1.2;       // largest ratio of neighbouring spacings
  double max_spacing_ratio = 3.0;  // largest spacing / uniform spacing
  std::vector<double> refine_x_m;  // user bands: [lo1, hi1, lo2, hi2, ...] in x (slider frame)
  std::vector<double> refine_x_factor;  // one density factor per x band
  std::vector<double> refine_y_m;
  std::vector<double> refine_y_factor;
  bool align_features = true;      // feature lines midway between nodes (no control volume straddles a step)
  // Lines x = const (slider frame) where the spacing is at most edge_spacing_m, growing
  // away by growth_ratio: a pad's trailing edge in contact, whose steady pressure falls
  // to ambient in a layer far thinner than any uniform cell (docs/geometry.md).
  std::vector<double> edge_x_m;
  double edge_spacing_m = 0.0;
  // Dynamic commands (run, modes): cluster nodes at the outer edges to resolve the
  // squeeze film's edge layer at this frequency (0: none). See squeeze_edge_layers.
  double squeeze_frequency_Hz = 1e6;

  // [grid]: one declaration per key (ParamTable; defaults are the initializers above).
  static const ParamTable<GridSpec>& table();
  static ParamList params();  // the [grid] section
  // The values as given, unchecked.
  static GridSpec read(const Params& p);
  // read() and problem(): throws std::invalid_argument "[grid] <message>" when a band
  // list and its factors disagree in length or a band has lo >= hi.
  static GridSpec from(const Params& p);

  // The first inconsistency of the refinement bands: a band list and its factors of
  // different lengths, a band with lo >= hi, and (when length_m > 0) a band entirely
  // outside the slider's [0, L] x [-B/2, B/2]. `key` is the [grid] key to change.
  struct Problem {
    std::string key, message;  // "refine_x_m", "refine_x_m band 1 is [2, 1]; expected lo < hi"
  };
  std::optional<Problem> problem(double length_m = 0, double width_m = 0) const;
};

// Target spacing at each outer edge of the slider (0: no layer to resolve there).
struct EdgeLayers {
  double leading_m = 0, trailing_m = 0, inner_m = 0, outer_m = 0;  // x = 0, x = L, y = -B/2, y = B/2
};

// The squeeze film's edge layers at frequency f: where the ambient pressure of an
// edge still reaches into a film too fast to flow, over delta = h sqrt(p_a / (12 mu
// 2 pi f)) (the film is trapped gas beyond it: L / sqrt(sigma) with sigma = 12 mu w
// L^2 / (p_a h^2)), h the smallest spacing along the edge at `attitude`. Each layer is
// given two cells (spacing delta / 2); zeros for f = 0.
EdgeLayers squeeze_edge_layers(const RecessMap& geometry, const AirProperties& air, const Attitude& attitude,
                               double f_Hz);

// Throws std::invalid_argument for a spec with a problem() on this geometry. `edges`:
// refinement at the outer edges on top of the spec's (dynamic commands).
Grid build_grid(const RecessMap& geometry, const GridSpec& spec, const EdgeLayers& edges = {});

// The nodes moved (smoothly, by at most half a cell) so that each feature lies midway
// between two nodes; unchanged where two features share a cell. Exposed for tests.
std::vector<double> align_to_features(std::vector<double> x, const std::vector<double>& features);

// One direction of the grid: n nodes from lo to hi (both included). `features` are
// lines refined to (hi - lo)/(n - 1)/feature_ratio; `bands` are [lo, hi] pairs with
// `factors` (density relative to uniform). Exposed for tests and tools.
std::vector<double> stretched_nodes(double lo, double hi, std::size_t n, const std::vector<double>& features,
                                    double feature_ratio, const std::vector<double>& bands,
                                    const std::vector<double>& factors, double growth_ratio,
                                    double max_spacing_ratio = 3.0);

}  // namespace hdisim
