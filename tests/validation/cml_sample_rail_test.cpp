// Validation against CML's own femto sample (cml_sample.hpp says where it comes
// from): the rail importer against CML Air's evaluation of the sample, node by node.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "../geometry/test_util.hpp"
#include "cml_sample.hpp"
#include "hdisim/geometry/cml_rail.hpp"
#include "hdisim/geometry/geometry_error.hpp"
#include "hdisim/geometry/grid_builder.hpp"
#include "hdisim/geometry/load.hpp"

namespace hdisim {
namespace {

TEST(CmlSample, ReadsTheSampleRailFile) {
  REQUIRE_CML_SAMPLE("Rail.dat");
  const CmlRailFile f = read_cml_rail(test::cml_sample() / "Rail.dat");
  EXPECT_DOUBLE_EQ(f.length_m, 8.435e-4);
  EXPECT_DOUBLE_EQ(f.width_m, 7.0e-4);
  EXPECT_DOUBLE_EQ(f.thickness_m, 2.3e-4);
  ASSERT_EQ(f.rails.size(), 23u);
  ASSERT_EQ(f.walls.size(), 28u);
  EXPECT_TRUE(f.rails[0].ramp);
  EXPECT_TRUE(f.rails[1].ramp);
  EXPECT_FALSE(f.rails[2].ramp);
  EXPECT_EQ(f.rails[2].x_m.size(), 14u);
  EXPECT_EQ(f.rails[2].line, 17);
  EXPECT_EQ(f.rails[2].wall[0], 2);
  EXPECT_DOUBLE_EQ(f.rails[0].depth_m[2], 2.54e-5);
  EXPECT_DOUBLE_EQ(f.rails[22].depth_m[0], 1.351e-6);
  EXPECT_EQ(f.walls[2].s_m.size(), 5u);
  EXPECT_DOUBLE_EQ(f.walls[1].s_m[2], 3.3198e-6);
  EXPECT_DOUBLE_EQ(f.walls[1].r_m[2], 2.0828e-7);
  EXPECT_DOUBLE_EQ(f.base_depth_m, 1.651e-6);
  EXPECT_DOUBLE_EQ(f.taper_length_m, 0.0);
  EXPECT_DOUBLE_EQ(f.crown_m, 0.0);
  ASSERT_EQ(f.poi_x_m.size(), 4u);
  ASSERT_EQ(f.poi_y_m.size(), 4u);
  EXPECT_DOUBLE_EQ(f.poi_x_m[2], 8.35e-4);
  EXPECT_DOUBLE_EQ(f.poi_y_m[3], 3.5e-4);
}

double segment_distance(double ax, double ay, double bx, double by, double x, double y) {
  const double ex = bx - ax, ey = by - ay, len2 = ex * ex + ey * ey;
  const double t = len2 > 0 ? std::clamp(((x - ax) * ex + (y - ay) * ey) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(x - (ax + t * ex), y - (ay + t * ey));
}

// True when (x, y) (CML frame) lies on an edge of some rail, to 1e-12 L.
bool on_rail_edge(const CmlRailFile& f, double x, double y) {
  for (const auto& r : f.rails)
    for (std::size_t k = 0; k < r.x_m.size(); ++k) {
      const std::size_t n = (k + 1) % r.x_m.size();
      if (segment_distance(r.x_m[k], r.y_m[k], r.x_m[n], r.y_m[n], x, y) <= 1e-12 * f.length_m) return true;
    }
  return false;
}

// CML Air's own evaluation of Rail.dat on its adapted 257 x 257 grid, node by node.
// Tolerance per node: 1e-11 m + 1e-6 |depth|. The relative part covers the two
// 25-um edge ramps, where CML's values carry single-precision noise (2.54e-5 m comes
// out as 2.53999841e-5 m; up to 1.6e-11 m, 6.6e-7 relative). Nodes that sit exactly
// on a rail edge (CML's adaptive grid puts 2686 of them there) may take the depth of
// either side, depending on the last bits of CML's arithmetic; they are counted
// separately. Off the edges the importer must agree everywhere except at 6 nodes in
// the crossed wall bands at rail 3's two concave corners (docs/geometry.md).
TEST(CmlSample, RailAgreesNodeByNodeWithCmlAir257) {
  REQUIRE_CML_SAMPLE("cml_geometry_257/geom.dat.gz");
  REQUIRE_CML_SAMPLE("Rail.dat");
  const auto dir = test::cml_sample() / "cml_geometry_257";
  const CmlRailFile file = read_cml_rail(test::cml_sample() / "Rail.dat");
  const CmlRailGeometry g(file);
  const auto xh = test::read_numbers(test::read_file(dir / "x.dat"));
  const auto yh = test::read_numbers(test::read_file(dir / "y.dat"));
  const auto ref = test::read_numbers(test::read_gzip(dir / "geom.dat.gz"));
  ASSERT_EQ(xh.size(), 257u);
  ASSERT_EQ(yh.size(), 257u);
  ASSERT_EQ(ref.size(), xh.size() * yh.size());
  const double L = g.length_m();
  std::vector<double> err;
  std::size_t on_edge = 0, on_edge_bad = 0, interior_bad = 0;
  double max_interior_ok = 0;
  for (std::size_t j = 0; j < yh.size(); ++j)
    for (std::size_t i = 0; i < xh.size(); ++i) {
      const double x = xh[i] * L, y = yh[j] * L;
      const double mine = g.depth_cml_m(x, y);
      const double theirs = -ref[j * xh.size() + i];
      const double e = std::abs(mine - theirs);
      err.push_back(e);
      const bool edge = on_rail_edge(file, x, y);
      on_edge += edge;
      const bool ok = e <= 1e-11 + 1e-6 * std::abs(theirs);
      if (!ok && edge) ++on_edge_bad;
      if (!ok && !edge) {
        ++interior_bad;
        // The known six: x = 35.661 um, next to rail 3's concave corners.
        EXPECT_NEAR(x, 35.661e-6, 1e-9) << "unexpected mismatch at node " << i << ", " << j;
      }
      if (ok && !edge) max_interior_ok = std::max(max_interior_ok, e);
      if (!ok && std::getenv("HDISIM_TEST_VERBOSE"))
        std::printf("mismatch i=%zu j=%zu x=%.9e y=%.9e mine=%.6e cml=%.6e edge=%d\n", i, j, x, y, mine, theirs,
                    int(edge));
    }
  std::vector<double> sorted = err;
  std::sort(sorted.begin(), sorted.end());
  const auto pct = [&](double p) { return sorted[std::size_t(p * double(sorted.size() - 1))]; };
  std::printf("CML 257x257 (%zu nodes): %zu off-edge and %zu of %zu on-edge nodes differ; max error %.3e m, "
              "p50 %.3e m, p99 %.3e m, p99.9 %.3e m; largest agreeing off-edge error %.3e m\n",
              err.size(), interior_bad, on_edge_bad, on_edge, sorted.back(), pct(0.5), pct(0.99), pct(0.999),
              max_interior_ok);
  EXPECT_EQ(on_edge, 2686u);
  EXPECT_LE(interior_bad, 6u);
  EXPECT_LE(on_edge_bad, 500u);
  EXPECT_LE(max_interior_ok, 1.6e-11 + 1e-12);
}


// CML's own file written back by the exporter reads to the same numbers and geometry.
TEST(CmlSample, RailWriteThenReadIsExact) {
  REQUIRE_CML_SAMPLE("Rail.dat");
  const CmlRailFile a = read_cml_rail(test::cml_sample() / "Rail.dat");
  const CmlRailFile b = parse_cml_rail(write_cml_rail(a), "rewritten.dat");
  ASSERT_EQ(b.rails.size(), a.rails.size());
  for (std::size_t r = 0; r < a.rails.size(); ++r) {
    EXPECT_EQ(b.rails[r].x_m, a.rails[r].x_m);
    EXPECT_EQ(b.rails[r].y_m, a.rails[r].y_m);
    EXPECT_EQ(b.rails[r].wall, a.rails[r].wall);
    EXPECT_EQ(b.rails[r].depth_m, a.rails[r].depth_m);
  }
  ASSERT_EQ(b.walls.size(), a.walls.size());
  for (std::size_t w = 0; w < a.walls.size(); ++w) {
    EXPECT_EQ(b.walls[w].s_m, a.walls[w].s_m);
    EXPECT_EQ(b.walls[w].r_m, a.walls[w].r_m);
  }
  EXPECT_EQ(b.poi_x_m, a.poi_x_m);
  const CmlRailGeometry ga(a), gb(b);
  std::size_t differ = 0;
  for (int i = 0; i <= 300; ++i)
    for (int j = 0; j <= 250; ++j) {
      const double x = a.length_m * i / 300, y = a.width_m * j / 250;
      differ += ga.depth_cml_m(x, y) != gb.depth_cml_m(x, y);
    }
  EXPECT_EQ(differ, 0u);
}

using test::expect_valid;
using test::max_neighbour_ratio;
using test::spacing_at;

TEST(CmlSample, GridIsFinerAtItsRailEdges) {
  REQUIRE_CML_SAMPLE("Rail.dat");
  const auto rail = test::cml_sample() / "Rail.dat";
  const CmlRailGeometry geo(read_cml_rail(rail));
  GridSpec spec;  // 257 x 257, features on
  const Grid g = build_grid(geo, spec);
  expect_valid(g.x_m, 257, 0.0, geo.length_m());
  expect_valid(g.y_m, 257, -0.35e-3, 0.35e-3);
  EXPECT_LE(max_neighbour_ratio(g.x_m), 1.2 * (1 + 1e-6));
  EXPECT_LE(max_neighbour_ratio(g.y_m), 1.2 * (1 + 1e-6));
  // The trailing pad's leading edge (x = 818.5 um) versus the middle of the cavity
  // between features (x = 280 um, y-features only there).
  EXPECT_LT(spacing_at(g.x_m, 818.5e-6), spacing_at(g.x_m, 280e-6));
  EXPECT_LT(spacing_at(g.x_m, geo.length_m()), geo.length_m() / 256);
}

}  // namespace
}  // namespace hdisim
