#include <gtest/gtest.h>

#include <cmath>

#include "hdisim/geometry/abs_geometry.hpp"
#include "hdisim/geometry/geometry_error.hpp"
#include "hdisim/geometry/load.hpp"
#include "test_util.hpp"

namespace hdisim {
namespace {

AbsGeometry parse(const std::string& text) {
  return AbsGeometry(parse_abs_toml(text, "t.toml", test::kAbsL, test::kAbsB), "t.toml");
}

const char* kTwoRegions = R"(
length_m = 1e-3
base_depth_m = 2e-6
[[region]]
name = "pad"
depth_m = 0
polygon_m = [[0.1e-3, -0.2e-3], [0.5e-3, -0.2e-3], [0.5e-3, 0.2e-3], [0.1e-3, 0.2e-3]]
[[region]]
name = "step"
depth_m = 0.2e-6
polygon_m = [[0.4e-3, -0.1e-3], [0.6e-3, -0.1e-3], [0.6e-3, 0.1e-3], [0.4e-3, 0.1e-3]]
)";

TEST(NativeAbs, PaintsRegionsInOrderOverTheBaseRecess) {
  const AbsGeometry g = parse(kTwoRegions);
  EXPECT_DOUBLE_EQ(g.length_m(), test::kAbsL);
  EXPECT_DOUBLE_EQ(g.width_m(), test::kAbsB);
  EXPECT_DOUBLE_EQ(g.depth_m(0.05e-3, 0.0), 2e-6);     // no region
  EXPECT_DOUBLE_EQ(g.depth_m(0.2e-3, 0.0), 0.0);       // pad
  EXPECT_DOUBLE_EQ(g.depth_m(0.45e-3, 0.0), 0.2e-6);   // the later step paints over the pad
  EXPECT_DOUBLE_EQ(g.depth_m(0.55e-3, 0.05e-3), 0.2e-6);
  EXPECT_DOUBLE_EQ(g.depth_m(0.45e-3, 0.15e-3), 0.0);
  // Boundary points belong to the region (the later one where two meet).
  EXPECT_DOUBLE_EQ(g.depth_m(0.1e-3, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(g.depth_m(0.4e-3, 0.0), 0.2e-6);
  ASSERT_EQ(g.shape().regions.size(), 2u);
  EXPECT_EQ(g.shape().regions[1].name, "step");
}

// The system shall name the ABS region at a point (for reports split by region): the
// last painted one there, "region N" for an unnamed one, "base recess" off every region.
TEST(NativeAbs, NamesTheRegionOnTopAtAPoint) {
  const AbsGeometry g = parse(kTwoRegions);
  EXPECT_EQ(g.region_at(0.05e-3, 0.0), "base recess");
  EXPECT_EQ(g.region_at(0.2e-3, 0.0), "pad");
  EXPECT_EQ(g.region_at(0.45e-3, 0.0), "step");  // painted over the pad
  EXPECT_EQ(g.region_at(0.45e-3, 0.15e-3), "pad");
  std::string unnamed = kTwoRegions;
  unnamed.erase(unnamed.find("name = \"step\"\n"), std::string("name = \"step\"\n").size());
  EXPECT_EQ(parse(unnamed).region_at(0.45e-3, 0.0), "region 2");
}

TEST(NativeAbs, FeatureLinesAreTheStepEdges) {
  const AbsGeometry g = parse(kTwoRegions);
  EXPECT_EQ(g.feature_x_m(), (std::vector<double>{0.1e-3, 0.4e-3, 0.5e-3, 0.6e-3}));
  EXPECT_EQ(g.feature_y_m(), (std::vector<double>{-0.2e-3, -0.1e-3, 0.1e-3, 0.2e-3}));
}

TEST(NativeAbs, PlanarTopThroughTheFirstThreeVertices) {
  const AbsGeometry g = parse(R"(
base_depth_m = 1e-6
[[region]]
name = "taper"
depth_m = [0.5e-6, 0.0, 0.0]
polygon_m = [[0.0, -0.4e-3], [0.1e-3, -0.4e-3], [0.1e-3, 0.4e-3], [0.0, 0.4e-3]]
)");
  // The plane falls from 0.5 um at x = 0 to 0 at x = 0.1 mm, independent of y.
  EXPECT_NEAR(g.depth_m(0.0, 0.3e-3), 0.5e-6, 1e-21);
  EXPECT_NEAR(g.depth_m(0.05e-3, -0.1e-3), 0.25e-6, 1e-21);
  EXPECT_NEAR(g.depth_m(0.1e-3, 0.0), 0.0, 1e-21);
}

TEST(NativeAbs, CrownCamberTwistAndTaperFollowCml) {
  const AbsGeometry g = parse(R"(
base_depth_m = 0
crown_m = 20e-9
camber_m = 5e-9
twist_m = 2e-9
)");
  // Crown and camber lower the middle toward the disk; twist is antisymmetric.
  EXPECT_NEAR(g.depth_m(0.5e-3, 0.0), -20e-9 - 5e-9, 1e-24);
  EXPECT_NEAR(g.depth_m(0.0, 0.0), -5e-9, 1e-24);
  EXPECT_NEAR(g.depth_m(0.5e-3, 0.4e-3), -20e-9, 1e-24);
  EXPECT_NEAR(g.depth_m(1e-3, 0.4e-3), -2e-9, 1e-24);   // 4 twist (1/2)(1/2)
  EXPECT_NEAR(g.depth_m(0.0, 0.4e-3), 2e-9, 1e-24);
  const AbsGeometry t = parse("base_depth_m = 0\ntaper_length_m = 50e-6\ntaper_angle_rad = 0.01\n");
  EXPECT_NEAR(t.depth_m(0.0, 0.0), 0.5e-6, 1e-21);
  EXPECT_NEAR(t.depth_m(25e-6, 0.0), 0.25e-6, 1e-21);
  EXPECT_DOUBLE_EQ(t.depth_m(60e-6, 0.0), 0.0);
}

TEST(NativeAbs, ErrorsNameFileLineKeyAndExpectation) {
  EXPECT_EQ(test::abs_error("base_depth_m = -1e-6\n"),
            "t.toml:1: base_depth_m: expected the base recess depth in m (a number >= 0), got -1e-06");
  EXPECT_EQ(test::abs_error("crown_m = 0\n"),
            "t.toml:1: base_depth_m: missing: the recess depth (m) wherever no region covers");
  EXPECT_EQ(test::abs_error("base_depth_m = 1e-6\n[[region]]\ndepth_m = 0\npolygon_m = [[0, 0], [1e-4, 0]]\n"),
            "t.toml:4: region[1].polygon_m: expected at least 3 [x, y] vertices, got 2");
  EXPECT_EQ(test::abs_error("base_depth_m = 1e-6\n[[region]]\ndepth_m = 0\npolygon_m = [[0, 0], [1e-4, \"a\"], [0, 1e-4]]\n"),
            "t.toml:4: region[1].polygon_m[2]: expected y in m (a number), got a string");
  EXPECT_EQ(test::abs_error("base_depth_m = 1e-6\n[[region]]\npolygon_m = [[0, 0], [1e-4, 0], [0, 1e-4]]\n"),
            "t.toml:2: region[1].depth_m: missing: every region needs depth_m (m, 0 = ABS)");
  EXPECT_EQ(test::abs_error("base_depth_m = 1e-6\n[[region]]\ndepth_m = [0, 1e-7]\n"
                     "polygon_m = [[0, 0], [1e-4, 0], [0, 1e-4]]\n"),
            "t.toml:3: region[1].depth_m: expected one depth or 3 depths (planar top through the first three "
            "vertices), got 2");
  EXPECT_EQ(test::abs_error("base_depth_m = 1e-6\nwidth_m = 0.7e-3\n"),
            "t.toml:2: width_m: the ABS file says 0.0007 m but the config's [slider] width_m is 0.0008 m; they must "
            "agree");
  EXPECT_EQ(test::abs_error("base_depth_m = 1e-6\nbase_dept_m = 1\n"),
            "t.toml:2: base_dept_m: unknown key (expected one of: length_m, width_m, base_depth_m, crown_m, camber_m, "
            "twist_m, taper_length_m, taper_angle_rad, region)");
  EXPECT_EQ(test::abs_error("base_depth_m = 1e-6\n[[region]]\ndepth_m = [0, 0, 1e-7]\npolygon_m = [[0, 0], [1e-4, 0], [2e-4, "
                     "0], [0, 1e-4]]\n"),
            "t.toml:2: region[1]: a planar top (3 depths) needs its first three vertices not on one line");
  const std::string bad = test::abs_error("base_depth_m = = 1\n");
  EXPECT_EQ(bad.rfind("t.toml:1: not valid TOML: ", 0), 0u) << bad;
}

TEST(NativeAbs, LoadGeometryChoosesTheReaderAndChecksDimensions) {
  const auto file = test::write_temp("two.toml", kTwoRegions);
  SliderSpec s;
  s.length_m = test::kAbsL;
  s.width_m = test::kAbsB;
  s.abs = file.filename().string();
  const auto g = make_geometry(s, file.parent_path());
  EXPECT_DOUBLE_EQ(g->depth_m(0.45e-3, 0.0), 0.2e-6);
  EXPECT_EQ(detect_abs_format(file), AbsFormat::Native);
  // Same content without the .toml extension is still recognised as TOML.
  const auto noext = test::write_temp("two.abs", kTwoRegions);
  EXPECT_EQ(detect_abs_format(noext), AbsFormat::Native);
  SliderSpec flat;
  const auto f = make_geometry(flat, {});
  EXPECT_NE(dynamic_cast<const FlatRecess*>(f.get()), nullptr);
  EXPECT_DOUBLE_EQ(f->length_m(), flat.length_m);
  s.length_m = 0.9e-3;
  EXPECT_THROW(make_geometry(s, file.parent_path()), GeometryError);
}

}  // namespace
}  // namespace hdisim
