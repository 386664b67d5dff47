#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "hdisim/geometry/abs_geometry.hpp"
#include "hdisim/geometry/cml_rail.hpp"
#include "hdisim/geometry/grid_builder.hpp"
#include "test_util.hpp"

namespace hdisim {
namespace {

// A test shape with given feature lines.
class Lines final : public RecessMap {
 public:
  Lines(std::vector<double> fx, std::vector<double> fy) : fx_(std::move(fx)), fy_(std::move(fy)) {}
  double length_m() const override { return 1e-3; }
  double width_m() const override { return 0.8e-3; }
  double depth_m(double, double) const override { return 0.0; }
  std::vector<double> feature_x_m() const override { return fx_; }
  std::vector<double> feature_y_m() const override { return fy_; }

 private:
  std::vector<double> fx_, fy_;
};

// The std::invalid_argument a call throws (its message), or "no error".
template <class F>
std::string invalid_argument_of(const F& call) {
  try {
    call();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

using test::expect_valid;
using test::max_neighbour_ratio;
using test::spacing_at;
using test::spacings;

TEST(GridBuilder, UniformWhenRefinementIsOff) {
  GridSpec spec;
  spec.nx = 65;
  spec.ny = 33;
  spec.refine_features = false;
  const Grid g = build_grid(Lines({0.3e-3}, {0.0}), spec);
  expect_valid(g.x_m, 65, 0.0, 1e-3);
  expect_valid(g.y_m, 33, -0.4e-3, 0.4e-3);
  for (std::size_t k = 0; k < g.nx(); ++k) EXPECT_NEAR(g.x_m[k], 1e-3 * double(k) / 64.0, 1e-18);
  for (std::size_t k = 0; k < g.ny(); ++k) EXPECT_NEAR(g.y_m[k], 0.8e-3 * (double(k) / 32.0 - 0.5), 1e-18);
  ASSERT_EQ(g.area_m2.size(), 65u * 33u);
  double total = 0;
  for (double a : g.area_m2) total += a;
  EXPECT_NEAR(total, 1e-3 * 0.8e-3, 1e-18);
}

TEST(GridBuilder, ClustersAtFeaturesWithBoundedStretching) {
  GridSpec spec;
  spec.align_features = false;  // the stretching alone (alignment: FeatureLinesLieMidwayBetweenNodes)
  spec.nx = 257;
  spec.ny = 129;
  spec.feature_ratio = 4.0;
  spec.growth_ratio = 1.2;
  const Grid g = build_grid(Lines({0.3e-3}, {0.1e-3}), spec);
  expect_valid(g.x_m, 257, 0.0, 1e-3);
  expect_valid(g.y_m, 129, -0.4e-3, 0.4e-3);
  const double hu = 1e-3 / 256.0;
  // Finest spacing uniform/4 at the feature and at the trailing edge (tolerance: the
  // far-field cap is solved to 1e-13, the node placement is exact for linear spacing).
  EXPECT_NEAR(spacing_at(g.x_m, 0.3e-3) / (hu / 4), 1.0, 0.25);
  EXPECT_NEAR(spacing_at(g.x_m, 1e-3) / (hu / 4), 1.0, 0.25);
  // Coarser than uniform far from the features, to keep the node count.
  EXPECT_GT(spacing_at(g.x_m, 0.65e-3), hu);
  EXPECT_GT(spacing_at(g.x_m, 0.65e-3), 3 * spacing_at(g.x_m, 0.3e-3));
  EXPECT_LE(max_neighbour_ratio(g.x_m), 1.2 * (1 + 1e-6));
  EXPECT_LE(max_neighbour_ratio(g.y_m), 1.2 * (1 + 1e-6));
  EXPECT_NEAR(spacing_at(g.y_m, 0.1e-3) / (0.8e-3 / 128 / 4), 1.0, 0.25);
  const auto h = spacings(g.x_m);
  EXPECT_LE(*std::max_element(h.begin(), h.end()), 3.0 * hu * (1 + 1e-9));  // max_spacing_ratio
}

TEST(GridBuilder, UserBandsAreRefinedByTheirFactor) {
  GridSpec spec;
  spec.nx = 201;
  spec.ny = 101;
  spec.refine_features = false;
  spec.refine_x_m = {0.9e-3, 1e-3};
  spec.refine_x_factor = {5.0};
  spec.refine_y_m = {-0.05e-3, 0.05e-3};
  spec.refine_y_factor = {3.0};
  const Grid g = build_grid(Lines({}, {}), spec);
  expect_valid(g.x_m, 201, 0.0, 1e-3);
  const double hu = 1e-3 / 200.0;
  for (double c : {0.91e-3, 0.95e-3, 0.99e-3}) EXPECT_NEAR(spacing_at(g.x_m, c) / (hu / 5), 1.0, 0.02) << c;
  EXPECT_NEAR(spacing_at(g.y_m, 0.0) / (0.8e-3 / 100 / 3), 1.0, 0.02);
  EXPECT_GT(spacing_at(g.x_m, 0.2e-3), hu);
  EXPECT_LE(max_neighbour_ratio(g.x_m), 1.2 * (1 + 1e-6));
  EXPECT_LE(max_neighbour_ratio(g.y_m), 1.2 * (1 + 1e-6));
}

// The system shall make the spacing at an edge line (a pad's trailing edge) the
// absolute edge_spacing_m, growing away from it by at most growth_ratio, with the node
// count kept; the line, a feature, stays midway between its two nodes.
TEST(GridBuilder, EdgeLinesGetTheirAbsoluteSpacing) {
  GridSpec spec;
  spec.nx = 257;
  spec.ny = 65;
  spec.edge_x_m = {0.83e-3};
  spec.edge_spacing_m = 5e-9;
  const Grid g = build_grid(Lines({0.72e-3, 0.83e-3}, {}), spec);
  expect_valid(g.x_m, 257, 0.0, 1e-3);
  const std::size_t i = std::size_t(std::upper_bound(g.x_m.begin(), g.x_m.end(), 0.83e-3) - g.x_m.begin()) - 1;
  EXPECT_NEAR(0.5 * (g.x_m[i] + g.x_m[i + 1]), 0.83e-3, 1e-15);
  // Alignment may stretch the edge cell by up to half its neighbours' difference.
  EXPECT_NEAR((g.x_m[i + 1] - g.x_m[i]) / 5e-9, 1.0, 0.15);
  EXPECT_LE(max_neighbour_ratio(g.x_m), 1.2 * 1.2);
  // 2 um away the cells have grown by the ratio, not jumped: about 0.2 * 2 um.
  EXPECT_LT(spacing_at(g.x_m, 0.832e-3), 0.5e-6);
  EXPECT_GT(spacing_at(g.x_m, 0.832e-3), 0.2e-6);
  spec.edge_x_m.clear();
  const Grid plain = build_grid(Lines({0.72e-3, 0.83e-3}, {}), spec);
  EXPECT_GT(spacing_at(plain.x_m, 0.8301e-3), 100 * 5e-9);  // without the line: a feature's uniform/4
}

TEST(GridSpec, EdgeLinesNeedASpacingAndTheSlider) {
  Params p = Params::defaults(GridSpec::params());
  p.set("edge_x_m", std::vector<double>{0.83e-3});
  EXPECT_EQ(invalid_argument_of([&] { GridSpec::from(p); }),
            "[grid] edge_x_m names 1 line(s) but edge_spacing_m is 0; give the spacing there in m "
            "(5e-9 resolves a pad's trailing edge at 0.5 nm)");
  p.set("edge_spacing_m", 5e-9);
  GridSpec spec = GridSpec::from(p);
  spec.edge_x_m = {1.2e-3};
  EXPECT_EQ(invalid_argument_of([&] { build_grid(Lines({}, {}), spec); }),
            "[grid] edge_x_m entry 1 is 0.0012 m; expected a line on the slider, in [0, 0.001] m");
}

TEST(GridBuilder, SpacingCapLimitsCoarseningFarFromFewFeatures) {
  GridSpec spec;
  spec.align_features = false;  // the stretching alone (alignment: FeatureLinesLieMidwayBetweenNodes)
  spec.nx = 257;
  spec.ny = 9;
  spec.max_spacing_ratio = 1.5;
  const Lines nine({0.1e-3, 0.2e-3, 0.3e-3, 0.4e-3, 0.5e-3, 0.6e-3, 0.7e-3, 0.8e-3, 0.9e-3}, {});
  const Grid g = build_grid(nine, spec);
  expect_valid(g.x_m, 257, 0.0, 1e-3);
  const auto h = spacings(g.x_m);
  const double hu = 1e-3 / 256;
  EXPECT_LE(*std::max_element(h.begin(), h.end()) / hu, 1.5 * (1 + 1e-9));
  // Without the cap the spacing between these features grows beyond 1.5 x uniform.
  spec.max_spacing_ratio = 10;
  const auto free = spacings(build_grid(nine, spec).x_m);
  EXPECT_GT(*std::max_element(free.begin(), free.end()) / hu, 1.5);
  // The features give way: finer than uniform, but not uniform/4 any more.
  EXPECT_LT(spacing_at(g.x_m, 0.5e-3), hu);
  EXPECT_GT(spacing_at(g.x_m, 0.5e-3), hu / 4 * 1.1);
  EXPECT_LE(max_neighbour_ratio(g.x_m), 1.2 * (1 + 1e-6));
}

TEST(GridBuilder, TooManyFeaturesCoarsenAllAlikeButKeepTheCount) {
  std::vector<double> fx;
  for (int k = 1; k < 100; ++k) fx.push_back(1e-5 * k);
  GridSpec spec;
  spec.align_features = false;  // the stretching alone (alignment: FeatureLinesLieMidwayBetweenNodes)
  spec.nx = 65;
  spec.ny = 9;
  const Grid g = build_grid(Lines(fx, {}), spec);
  expect_valid(g.x_m, 65, 0.0, 1e-3);
  EXPECT_LE(max_neighbour_ratio(g.x_m), 1.2 * (1 + 1e-6));
}

TEST(GridBuilder, CmlRailGridIsFinerAtItsRailEdges) {
  const CmlRailGeometry geo(read_cml_rail(test::cml_data() / "features" / "Rail.dat"));
  GridSpec spec;  // 257 x 257, features on
  spec.align_features = false;  // the stretching alone (alignment: FeatureLinesLieMidwayBetweenNodes)
  spec.nx = 129;
  spec.ny = 129;
  const Grid g = build_grid(geo, spec);
  expect_valid(g.x_m, 129, 0.0, geo.length_m());
  expect_valid(g.y_m, 129, -0.4e-3, 0.4e-3);
  EXPECT_LE(max_neighbour_ratio(g.x_m), 1.2 * (1 + 1e-6));
  EXPECT_LE(max_neighbour_ratio(g.y_m), 1.2 * (1 + 1e-6));
  // The pad's trailing edge (x = 300 um, with its wall band) versus the middle of the
  // cavity between rails (x = 400 um).
  EXPECT_LT(spacing_at(g.x_m, 300e-6), spacing_at(g.x_m, 400e-6));
  EXPECT_LT(spacing_at(g.x_m, geo.length_m()), geo.length_m() / 128);
}

TEST(GridSpec, ParamsAndFromCheckBandLengths) {
  Params p = Params::defaults(GridSpec::params());
  EXPECT_EQ(p.integer("nx"), 257);
  EXPECT_EQ(p.integer("ny"), 257);
  EXPECT_TRUE(p.boolean("refine_features"));
  EXPECT_DOUBLE_EQ(p.real("feature_ratio"), 4.0);
  EXPECT_DOUBLE_EQ(p.real("growth_ratio"), 1.2);
  EXPECT_DOUBLE_EQ(p.real("max_spacing_ratio"), 3.0);
  const GridSpec d = GridSpec::from(p);
  EXPECT_EQ(d.nx, 257u);
  EXPECT_TRUE(d.refine_x_m.empty());
  const ParamList list = GridSpec::params();
  EXPECT_EQ(list.find("nx")->check(ParamValue(std::int64_t(4))), "a value >= 5, got 4");
  EXPECT_EQ(list.find("feature_ratio")->check(ParamValue(0.5)), "a value >= 1, got 0.5");
  p.set("refine_x_m", std::vector<double>{1e-4, 2e-4, 3e-4});
  p.set("refine_x_factor", std::vector<double>{2.0});
  EXPECT_EQ(invalid_argument_of([&] { GridSpec::from(p); }),
            "[grid] refine_x_m has 3 entries but refine_x_factor has 1; give two entries (lo, hi) per "
            "band and one factor per band");
  p.set("refine_x_m", std::vector<double>{2e-4, 1e-4});
  EXPECT_EQ(invalid_argument_of([&] { GridSpec::from(p); }), "[grid] refine_x_m band 1 is [0.0002, 0.0001]; expected lo < hi");
}

}  // namespace
}  // namespace hdisim

namespace hdisim {
namespace {

// The system shall put every feature line midway between two nodes (so that no
// control volume straddles a step), moving nodes by at most half a cell and keeping
// the grid monotone, and leave a feature that shares a cell with another alone.
TEST(GridBuilder, FeatureLinesLieMidwayBetweenNodes) {
  GridSpec spec;
  spec.nx = 129;
  spec.ny = 65;
  const std::vector<double> fx = {0.1234e-3, 0.5e-3, 0.83e-3}, fy = {-0.2e-3, 0.0501e-3};
  const Grid g = build_grid(Lines(fx, fy), spec);
  spec.align_features = false;
  const Grid plain = build_grid(Lines(fx, fy), spec);
  expect_valid(g.x_m, 129, 0.0, 1e-3);
  expect_valid(g.y_m, 65, -0.4e-3, 0.4e-3);
  auto check = [](const std::vector<double>& x, const std::vector<double>& ref, const std::vector<double>& f) {
    for (double v : f) {
      const std::size_t i = std::size_t(std::upper_bound(x.begin(), x.end(), v) - x.begin()) - 1;
      EXPECT_NEAR(0.5 * (x[i] + x[i + 1]), v, 1e-15) << v;
    }
    double worst = 0;
    for (std::size_t k = 1; k < x.size(); ++k) {
      const double h = ref[k] - ref[k - 1];
      worst = std::max(worst, std::fabs(x[k] - ref[k]) / h);
      EXPECT_GT(x[k] - x[k - 1], h / 3);
    }
    EXPECT_LE(worst, 0.5 + 1e-9);  // at most half a cell
    // The stretching's growth bound 1.2, loosened by the shift spread over the cells
    // between features.
    EXPECT_LE(max_neighbour_ratio(x), 1.2 * 1.1);
  };
  check(g.x_m, plain.x_m, fx);
  check(g.y_m, plain.y_m, fy);
  // Two features in one cell: the second is left where it is.
  const std::vector<double> x = {0.0, 1.0, 2.0, 3.0, 4.0, 5.0};
  const auto a = align_to_features(x, {2.3, 2.6});
  EXPECT_DOUBLE_EQ(0.5 * (a[2] + a[3]), 2.3);
  EXPECT_DOUBLE_EQ(a[0], 0.0);
  EXPECT_DOUBLE_EQ(a[5], 5.0);
}

}  // namespace
}  // namespace hdisim
