// The system shall refuse ABS regions that the point-in-polygon rule would read
// differently from what their author meant, or that make no slider: outlines that
// cross themselves, repeat a vertex or have (nearly) no area, regions entirely off
// the slider, planar tops that rise above the air-bearing surface, and depths or
// heights beyond the slider's size. Each message names the file, the region's line
// and key, what was expected and what was got.
#include <gtest/gtest.h>

#include "hdisim/geometry/abs_geometry.hpp"
#include "hdisim/geometry/geometry_error.hpp"

#include "test_util.hpp"

namespace hdisim {
namespace {

// A file with one region after a two-line header, so the region sits on line 3.
std::string region(const std::string& polygon, const std::string& depth = "0") {
  return "base_depth_m = 1e-6\n\n[[region]]\nname = \"pad\"\ndepth_m = " + depth + "\npolygon_m = " + polygon + "\n";
}

TEST(AbsChecks, ABowTieIsRefusedWithTheCrossingEdges) {
  // Vertices 1-2-3-4 of a square listed as a bow tie: edges 1 and 3 cross at the centre.
  EXPECT_EQ(test::abs_error(region("[[1e-4, -1e-4], [3e-4, 1e-4], [3e-4, -1e-4], [1e-4, 1e-4]]")),
            "t.toml:3: region[1]: \"pad\": the polygon crosses itself: edge 1 (vertices 1-2) and edge 3 (vertices "
            "3-4) meet at (0.0002, 0) m; list the vertices in order around the outline");
  // The same four vertices in order are a square.
  EXPECT_EQ(test::abs_error(region("[[1e-4, -1e-4], [3e-4, -1e-4], [3e-4, 1e-4], [1e-4, 1e-4]]")), "no error");
}

TEST(AbsChecks, EdgesThatOverlapOrFoldBackAreRefused) {
  // A spike: vertex 3 goes back along edge 2.
  EXPECT_EQ(test::abs_error(region("[[1e-4, -1e-4], [3e-4, -1e-4], [3e-4, 1e-4], [3e-4, 0], [1e-4, 1e-4]]")),
            "t.toml:3: region[1]: \"pad\": the polygon crosses itself: edge 2 (vertices 2-3) and edge 3 (vertices "
            "3-4) meet at (0.0003, 0.0001) m; list the vertices in order around the outline");
  // Two non-adjacent edges along one line, overlapping.
  EXPECT_NE(test::abs_error(region("[[0, 0], [4e-4, 0], [4e-4, 1e-4], [3e-4, 1e-4], [3e-4, 0], [1e-4, 0], [1e-4, 2e-4], "
                            "[0, 2e-4]]"))
                .find("the polygon crosses itself: edge 1 (vertices 1-2) and edge 5 (vertices 5-6)"),
            std::string::npos);
  // A concave (L-shaped) outline and one that touches itself at a vertex are fine.
  EXPECT_EQ(test::abs_error(region("[[0, 0], [4e-4, 0], [4e-4, 1e-4], [1e-4, 1e-4], [1e-4, 3e-4], [0, 3e-4]]")), "no error");
}

TEST(AbsChecks, RepeatedVerticesAreRefused) {
  EXPECT_EQ(test::abs_error(region("[[1e-4, -1e-4], [3e-4, -1e-4], [3e-4, -1e-4], [1e-4, 1e-4]]")),
            "t.toml:3: region[1]: \"pad\": vertices 2 and 3 are the same point (0.0003, -0.0001) m; remove one");
  EXPECT_EQ(test::abs_error(region("[[1e-4, -1e-4], [3e-4, -1e-4], [1e-4, 1e-4], [1e-4, -1e-4]]")),
            "t.toml:3: region[1]: \"pad\": vertices 4 and 1 are the same point (0.0001, -0.0001) m; remove one");
}

TEST(AbsChecks, NearlyZeroAreaIsRefusedNotOnlyExactlyZero) {
  // Three vertices on one line up to rounding: the area is 1e-25 m^2, not 0.
  EXPECT_EQ(test::abs_error(region("[[1e-4, 0], [2e-4, 1e-18], [3e-4, 0]]")),
            "t.toml:3: region[1]: \"pad\": the polygon has (nearly) zero area: 1e-22 m^2 within its 0.0002 x 1e-18 m "
            "bounding box; expected a region with an area (are its vertices on one line?)");
  // Below a nanometre across: nothing a grid resolves.
  EXPECT_NE(test::abs_error(region("[[1e-4, 0], [1e-4, 1e-10], [1.000000001e-4, 0]]")).find("(nearly) zero area"),
            std::string::npos);
  // A thin but real sliver (1 um by 0.3 mm, slanted) is a region.
  EXPECT_EQ(test::abs_error(region("[[1e-4, 0], [4e-4, 3e-4], [4e-4, 3.01e-4]]")), "no error");
}

TEST(AbsChecks, RegionsEntirelyOffTheSliderAreRefused) {
  // y measured from the leading edge by mistake: the slider spans y in [-0.4, 0.4] mm.
  EXPECT_EQ(test::abs_error(region("[[1e-4, 5e-4], [3e-4, 5e-4], [3e-4, 7e-4], [1e-4, 7e-4]]")),
            "t.toml:3: region[1]: \"pad\": the polygon (x 0.0001 to 0.0003 m, y 0.0005 to 0.0007 m) lies entirely "
            "outside the slider (x 0 to 0.001 m from the leading edge, y -0.0004 to 0.0004 m from the centre line)");
  // Partly off the slider is fine (the part on it counts).
  EXPECT_EQ(test::abs_error(region("[[1e-4, 3e-4], [3e-4, 3e-4], [3e-4, 7e-4], [1e-4, 7e-4]]")), "no error");
}

TEST(AbsChecks, PlanarTopsThatRiseAboveTheAbsAreRefused) {
  // Depth 0.4 um at x = 0 falling to 0.15 um at x = 0.03 mm, extrapolated over a
  // region 0.1 mm long: -0.43 um at its far end.
  EXPECT_EQ(test::abs_error(region("[[0, -3e-4], [3e-5, -3e-4], [3e-5, 3e-4], [1e-4, 3e-4], [1e-4, 4e-4], [0, 4e-4]]",
                            "[0.4e-6, 0.15e-6, 0.15e-6]")),
            "t.toml:3: region[1]: \"pad\": the planar top through the first three vertices rises above the "
            "air-bearing surface: depth -4.33333e-07 m at (0.0001, 0.0003) m on the slider; expected depths >= 0 "
            "across the region (give the depths at three vertices that span it, or split the region)");
  // Below the ABS only off the slider (beyond the trailing edge, x > L) is fine.
  EXPECT_EQ(test::abs_error(region("[[0.9e-3, -1e-4], [1e-3, -1e-4], [1e-3, 1e-4], [1.1e-3, 1e-4], [1.1e-3, -1.5e-4]]",
                            "[0.1e-6, 0, 0]")),
            "no error");
}

TEST(AbsChecks, DepthsAndHeightsBeyondTheSliderAreRefused) {
  EXPECT_EQ(test::abs_error("base_depth_m = 1e300\n"),
            "t.toml:1: base_depth_m: expected the base recess depth in m below the slider length 0.001 m, got 1e+300");
  EXPECT_EQ(test::abs_error(region("[[1e-4, -1e-4], [3e-4, -1e-4], [3e-4, 1e-4], [1e-4, 1e-4]]", "[0, 2e-3, 0]")),
            "t.toml:5: region[1].depth_m: expected a depth in m below the slider length 0.001 m, got 0.002");
  EXPECT_EQ(test::abs_error(region("[[1e-4, -1e-4], [3e300, -1e-4], [3e-4, 1e-4]]")),
            "t.toml:6: region[1].polygon_m[2]: expected a vertex [x, y] in m, each below 1 in size, got [3e+300, "
            "-0.0001]");
  EXPECT_EQ(test::abs_error("base_depth_m = 1e-6\ncrown_m = -5\n"),
            "t.toml:2: crown_m: expected a crown height in m smaller than the slider length 0.001 m, got -5");
  EXPECT_EQ(test::abs_error("base_depth_m = 1e-6\ntaper_angle_rad = 3\n"),
            "t.toml:2: taper_angle_rad: expected a taper angle in rad below 1, got 3");
}

}  // namespace
}  // namespace hdisim
