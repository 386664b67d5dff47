// The CML rail reader and writer on files the project wrote itself (tests/data/cml):
// a hand-written file with every feature of the format, whose depths are worked out
// by hand below, and the micro-trailing-pad slider exported from its native ABS.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hdisim/geometry/abs_geometry.hpp"
#include "hdisim/geometry/cml_rail.hpp"
#include "hdisim/geometry/geometry_error.hpp"
#include "hdisim/geometry/load.hpp"
#include "test_util.hpp"

namespace hdisim {
namespace {

using test::cml_data;

std::filesystem::path features() { return cml_data() / "features" / "Rail.dat"; }

TEST(CmlRail, ReadsEveryFieldOfTheFeaturesFile) {
  const CmlRailFile f = read_cml_rail(features());
  EXPECT_DOUBLE_EQ(f.length_m, 1.0e-3);
  EXPECT_DOUBLE_EQ(f.width_m, 0.8e-3);
  EXPECT_DOUBLE_EQ(f.thickness_m, 0.3e-3);
  ASSERT_EQ(f.rails.size(), 5u);
  ASSERT_EQ(f.walls.size(), 2u);
  EXPECT_TRUE(f.rails[0].ramp);
  EXPECT_FALSE(f.rails[1].ramp);
  EXPECT_EQ(f.rails[0].line, 5);
  EXPECT_EQ(f.rails[2].line, 17);
  EXPECT_EQ(f.rails[2].x_m.size(), 6u);
  EXPECT_EQ(f.rails[1].wall, (std::vector<int>{0, 1, 0, 0}));
  EXPECT_EQ(f.rails[4].wall, (std::vector<int>{0, 0, 2, 0}));
  EXPECT_EQ(f.rails[0].depth_m, (std::array<double, 3>{5e-7, 2e-7, 2e-7}));
  EXPECT_DOUBLE_EQ(f.rails[3].depth_m[0], 3e-7);
  EXPECT_EQ(f.walls[0].s_m, (std::vector<double>{-2e-6, 0.0, 4e-6}));
  EXPECT_EQ(f.walls[0].r_m, (std::vector<double>{0.0, 1e-7, 1e-6}));
  EXPECT_EQ(f.walls[1].s_m.size(), 2u);
  EXPECT_DOUBLE_EQ(f.taper_length_m, 5e-5);
  EXPECT_DOUBLE_EQ(f.taper_angle_rad, 0.02);
  EXPECT_DOUBLE_EQ(f.base_depth_m, 2e-6);
  EXPECT_DOUBLE_EQ(f.crown_m, 1e-8);
  EXPECT_DOUBLE_EQ(f.camber_m, 5e-9);
  EXPECT_DOUBLE_EQ(f.twist_m, 2e-9);
  EXPECT_EQ(f.poi_x_m, (std::vector<double>{9.5e-4, 9.7e-4, 9.0e-4, 2.0e-4}));
  EXPECT_EQ(f.poi_y_m, (std::vector<double>{4e-4, 4e-4, 3e-4, 4e-4}));
}

// CML's crown, camber and twist (docs/geometry.md), CML frame: y from the ID edge.
double shape_m(const CmlRailFile& f, double x, double y) {
  const double xh = x / f.length_m, yh = y / f.length_m, wh = f.width_m / f.length_m;
  return 4 * f.crown_m * xh * (1 - xh) + 4 * f.camber_m * yh * (wh - yh) / (wh * wh) +
         4 * f.twist_m * (xh - 0.5) * (yh - 0.5 * wh) / wh;
}

// Each point with the etch depth worked out by hand from the file (comments: which
// rule decides it); crown, camber and twist come on top.
TEST(CmlRail, FeaturesFileDepthsAgreeWithHandValues) {
  const CmlRailFile f = read_cml_rail(features());
  const CmlRailGeometry g(f);
  struct Case {
    double x, y, etch;
    const char* why;
  };
  const Case cases[] = {
      {2.5e-5, 4e-4, 0.5e-6, "taper 1 um (1 - x/Lt) = 0.5 um beats the ramp's 0.425 um"},
      {7.5e-5, 4e-4, 0.275e-6, "ramp 0.5 um - 3e-3 x, past the taper"},
      {1e-4, 4e-4, 0.0, "on the ramp/pad edge: the later rail (the pad) owns it"},
      {2e-4, 4e-4, 0.0, "pad"},
      {3.02e-4, 4e-4, 5.5e-7, "wall 1 outside the pad, s = 2 um: 0.1 + 0.9 x 2/4 um, below the base recess"},
      {2.99e-4, 4e-4, 0.5e-7, "wall 1 inside the pad, s = -1 um: halfway from 0 to 0.1 um"},
      {3.06e-4, 4e-4, 2e-6, "beyond the wall's last distance: base recess"},
      {6e-4, 5e-4, 1e-6, "the concave rail's arm"},
      {8e-4, 5e-4, 2e-6, "its notch: base recess"},
      {6e-4, 2e-4, 3e-7, "the square painted over the concave rail"},
      {8e-4, 2e-4, 1e-6, "the concave rail's other arm"},
      {9.5e-4, 4e-4, 0.0, "clockwise trailing pad"},
      {9.825e-4, 4e-4, 2.5e-7, "wall 2 behind it, s = 2.5 um: 0.5 um x 2.5/5"},
      {9.79e-4, 4e-4, 0.0, "inside the trailing pad, s = -1 um, before wall 2's first distance (0)"},
      {4e-4, 7.5e-4, 2e-6, "no rail: base recess"},
  };
  for (const Case& c : cases)
    EXPECT_NEAR(g.depth_cml_m(c.x, c.y), c.etch - shape_m(f, c.x, c.y), 1e-18) << c.why << " at " << c.x << ", "
                                                                                 << c.y;
}

std::vector<double> line(double a, double b, int n) {
  std::vector<double> v;
  for (int k = 0; k < n; ++k) v.push_back(a + (b - a) * k / (n - 1));
  return v;
}

// Write, read back: the same numbers and, node by node, the same geometry.
void expect_round_trip(const std::filesystem::path& file) {
  SCOPED_TRACE(file.string());
  const CmlRailFile a = read_cml_rail(file);
  const std::string text = write_cml_rail(a);
  const CmlRailFile b = parse_cml_rail(text, "rewritten.dat");
  EXPECT_EQ(b.length_m, a.length_m);
  EXPECT_EQ(b.width_m, a.width_m);
  EXPECT_EQ(b.thickness_m, a.thickness_m);
  ASSERT_EQ(b.rails.size(), a.rails.size());
  for (std::size_t r = 0; r < a.rails.size(); ++r) {
    EXPECT_EQ(b.rails[r].x_m, a.rails[r].x_m);
    EXPECT_EQ(b.rails[r].y_m, a.rails[r].y_m);
    EXPECT_EQ(b.rails[r].wall, a.rails[r].wall);
    EXPECT_EQ(b.rails[r].ramp, a.rails[r].ramp);
    EXPECT_EQ(b.rails[r].depth_m, a.rails[r].depth_m);
  }
  ASSERT_EQ(b.walls.size(), a.walls.size());
  for (std::size_t w = 0; w < a.walls.size(); ++w) {
    EXPECT_EQ(b.walls[w].s_m, a.walls[w].s_m);
    EXPECT_EQ(b.walls[w].r_m, a.walls[w].r_m);
  }
  EXPECT_EQ(b.taper_length_m, a.taper_length_m);
  EXPECT_EQ(b.taper_angle_rad, a.taper_angle_rad);
  EXPECT_EQ(b.base_depth_m, a.base_depth_m);
  EXPECT_EQ(b.crown_m, a.crown_m);
  EXPECT_EQ(b.camber_m, a.camber_m);
  EXPECT_EQ(b.twist_m, a.twist_m);
  EXPECT_EQ(b.poi_x_m, a.poi_x_m);
  EXPECT_EQ(b.poi_y_m, a.poi_y_m);
  const CmlRailGeometry ga(a), gb(b);
  std::size_t differ = 0;
  for (double x : line(0, a.length_m, 201))
    for (double y : line(0, a.width_m, 161)) differ += ga.depth_cml_m(x, y) != gb.depth_cml_m(x, y);
  EXPECT_EQ(differ, 0u);
}

TEST(CmlRail, WriteThenReadIsExact) {
  expect_round_trip(features());
  expect_round_trip(cml_data() / "femto_mtp" / "Rail.dat");
}

// The writer pads the points of interest to the 4 CML Air reads.
TEST(CmlRail, WriterPadsPointsOfInterestToFour) {
  CmlRailFile f = read_cml_rail(features());
  f.poi_x_m = {9.9e-4};
  f.poi_y_m = {4e-4};
  const CmlRailFile b = parse_cml_rail(write_cml_rail(f), "w.dat");
  EXPECT_EQ(b.poi_x_m, (std::vector<double>(4, 9.9e-4)));
  f.poi_x_m.clear();
  f.poi_y_m.clear();
  const CmlRailFile c = parse_cml_rail(write_cml_rail(f), "w.dat");
  EXPECT_EQ(c.poi_x_m, (std::vector<double>(4, 1e-3)));  // the trailing-edge centre
  EXPECT_EQ(c.poi_y_m, (std::vector<double>(4, 4e-4)));
}

// The native ABS as CML rails: the same depth at every node of the grid the solver
// would use (its feature lines put many nodes exactly on region edges).
TEST(CmlRail, NativeAbsAsRailsAgreesNodeByNode) {
  const auto file = test::source_dir() / "configs" / "abs" / "femto_mtp_100um.toml";
  const AbsShape shape = read_abs_toml(file, 0.85e-3, 0.70e-3);
  const AbsGeometry native(shape);
  const CmlRailFile rail = cml_rail_from(shape, 0.23e-3, {{0.82e-3, 0.0}}, "exported");
  EXPECT_EQ(rail.rails.size(), shape.regions.size());
  EXPECT_TRUE(rail.rails[0].ramp);  // the leading taper
  EXPECT_EQ(rail.poi_x_m, (std::vector<double>{0.82e-3}));
  EXPECT_DOUBLE_EQ(rail.poi_y_m[0], 0.35e-3);
  const CmlRailGeometry cml(parse_cml_rail(write_cml_rail(rail), "Rail.dat"));
  std::vector<double> xs = native.feature_x_m(), ys = native.feature_y_m();
  const std::size_t nfx = xs.size(), nfy = ys.size();  // the first entries lie on region edges
  for (double x : line(0, 0.85e-3, 257)) xs.push_back(x);
  for (double y : line(-0.35e-3, 0.35e-3, 257)) ys.push_back(y);
  std::size_t differ = 0, on_edges = 0;
  for (std::size_t i = 0; i < xs.size(); ++i)
    for (std::size_t j = 0; j < ys.size(); ++j) {
      differ += std::abs(native.depth_m(xs[i], ys[j]) - cml.depth_m(xs[i], ys[j])) > 1e-20;
      on_edges += i < nfx || j < nfy;
    }
  EXPECT_EQ(differ, 0u) << "of " << xs.size() * ys.size() << " nodes";
  EXPECT_GT(on_edges, 1000u);  // the check includes nodes on the edges
}

// The system shall name a CML rail geometry's parts "rail N" in file order, as the
// native regions they were written from are ordered.
TEST(CmlRail, NamesTheRailOnTopAtAPoint) {
  const auto file = test::source_dir() / "configs" / "abs" / "femto_mtp_100um.toml";
  const AbsShape shape = read_abs_toml(file, 0.85e-3, 0.70e-3);
  const AbsGeometry native(shape);
  const CmlRailGeometry cml(parse_cml_rail(write_cml_rail(cml_rail_from(shape, 0.23e-3, {}, "exported")), "Rail.dat"));
  int checked = 0;
  for (double x : line(0.005e-3, 0.845e-3, 41))
    for (double y : line(-0.345e-3, 0.345e-3, 41)) {
      const std::string n = native.region_at(x, y);
      std::string expected = "base recess";
      for (std::size_t k = 0; k < shape.regions.size(); ++k)
        if (shape.regions[k].name == n) expected = "rail " + std::to_string(k + 1);
      EXPECT_EQ(cml.region_at(x, y), expected) << x << " " << y;
      checked += expected != "base recess";
    }
  EXPECT_GT(checked, 500);
  EXPECT_EQ(cml.region_at(0.78e-3, 0.0), "rail " + std::to_string(shape.regions.size()));  // the trailing pad
}

TEST(CmlRail, RampWhoseFirstVertexCmlWouldDropIsRefused) {
  AbsShape s;
  s.length_m = 1e-3;
  s.width_m = 1e-3;
  AbsRegion r;
  r.planar = true;
  r.depth_m = {1e-7, 2e-7, 3e-7};
  // Vertices 4, 1, 2 on the line y = 0: CML Air removes vertex 1.
  r.polygon_m = {{0.5e-3, -0.2e-3}, {0.6e-3, -0.2e-3}, {0.6e-3, 0.0}, {0.4e-3, -0.2e-3}};
  s.regions = {r};
  try {
    cml_rail_from(s, 1e-4, {}, "abs.toml");
    FAIL() << "no error";
  } catch (const GeometryError& e) {
    EXPECT_STREQ(e.what(), "abs.toml: region[1]: a planar region whose last, first and second vertices are collinear: "
                           "CML Air would drop its first vertex and so change its plane; start its polygon at "
                           "another vertex");
  }
  std::rotate(r.polygon_m.begin(), r.polygon_m.begin() + 1, r.polygon_m.end());
  s.regions = {r};
  EXPECT_NO_THROW(cml_rail_from(s, 1e-4, {}, "abs.toml"));
}

std::string rail_error(const std::string& text) {
  try {
    parse_cml_rail(text, "bad.dat");
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "no error";
}

// One malformed variant per error class of the reader, each naming file, line and
// record, what was expected and what was got.
TEST(CmlRail, MalformedFilesNameFileLineAndRecord) {
  const std::string good = test::read_file(features());
  using test::replace_line;
  const struct {
    int line;
    const char* with;
    const char* message;
  } cases[] = {
      {7, "1.0E-004    abc    0", "bad.dat:7: rail 1 vertex 2 (x y iwall): expected a number, got 'abc'"},
      {5, " 2    0", "bad.dat:5: rail 1 (npts style): expected at least 3 vertices, got 2"},
      {5, " 4.5    0", "bad.dat:5: rail 1 (npts style): expected at least 3 vertices, got 4.5"},
      {5, " 4    2", "bad.dat:5: rail 1 (npts style): expected style 1 (step) or 0 (ramp), got 2"},
      {13, "3.0E-004    1.0E-004    3",
       "bad.dat:13: rail 2 vertex 2 (x y iwall): expected a wall profile number in [0, 2], got 3"},
      {3, "1.0E-003    -8.0E-004    3.0E-004",
       "bad.dat:3: slider dimensions (L W T): expected three positive lengths in m, each between 1e-06 and 1, got "
       "0.001, -0.0008, 0.0003"},
      {4, " 5    -1", "bad.dat:4: rail and wall counts (nRails nWalls): expected integers >= 0, got -1"},
      // A negative recess depth: step, ramp and wall profile.
      {16, "-1.0E-007",
       "bad.dat:16: rail 2 depth: expected a recess depth >= 0 in m (0 = the air-bearing surface, positive = away "
       "from the disk), got -1e-07"},
      {10, "5.0E-007    -2.0E-007    2.0E-007",
       "bad.dat:10: rail 1 ramp depths (d1 d2 d3): expected a recess depth >= 0 in m (0 = the air-bearing surface, "
       "positive = away from the disk), got -2e-07"},
      {39, " 0.0E+000   -1.0E-007    1.0E-006",
       "bad.dat:39: wall profile 1 depths: expected a recess depth >= 0 in m (0 = the air-bearing surface, positive "
       "= away from the disk), got -1e-07"},
      // A huge vertex count fails at its own rail, before it is converted.
      {17, " 1.0E+030    1",
       "bad.dat:17: rail 3 (npts style): expected at most 28 vertices (what the rest of the file holds), got 1e+30"},
      {17, " 400    1",
       "bad.dat:17: rail 3 (npts style): expected at most 28 vertices (what the rest of the file holds), got 400"},
      {4, " 9999999999    2",
       "bad.dat:4: rail and wall counts (nRails nWalls): expected at most 41 rails (what the rest of the file "
       "holds), got 9999999999"},
      {37, " 3  900000",
       "bad.dat:37: points per wall profile (n_1 ... n_nWalls), wall profile 2: expected at most 9 points (what "
       "the rest of the file holds), got 900000"},
      {38, "-2.0E-006   0.0E+000    0.0E+000",
       "bad.dat:38: wall profile 1 distances: expected strictly increasing distances, got 0 then 0"},
      {42, "5.0E-005    -2.0E-002    2.0E-006",
       "bad.dat:42: taper and base recess (Lt alpha d_base): expected a taper length >= 0 (m), a taper angle >= 0 "
       "(rad) and a base recess >= 0 (m), got 5e-05, -0.02, 2e-06"},
  };
  for (const auto& c : cases) EXPECT_EQ(rail_error(replace_line(good, c.line, c.with)), c.message);
  EXPECT_EQ(rail_error(good.substr(0, good.find("5.0E-007    2.0E-007    2.0E-007"))),
            "bad.dat:9: rail 1 ramp depths (d1 d2 d3): unexpected end of file: expected 3 numbers, found 0");
  EXPECT_EQ(rail_error("one line only\n"), "bad.dat:1: header: expected two header lines; the file is too short");
  // Collinear ramp vertices: the plane through them is undefined.
  const std::string flat_ramp = replace_line(good, 8, "2.0E-004    1.0E-004    0");
  try {
    CmlRailGeometry g(parse_cml_rail(flat_ramp, "bad.dat"));
    FAIL() << "no error";
  } catch (const GeometryError& e) {
    EXPECT_STREQ(e.what(), "bad.dat:5: rail 1: a ramp's first three vertices must not lie on one line (its top is "
                           "the plane through them)");
  }
}

TEST(CmlRail, SliderFrameIsCmlFrameShiftedByHalfTheWidth) {
  SliderSpec s;
  s.length_m = 1.0e-3;
  s.width_m = 0.8e-3;
  const auto g = load_geometry(features(), s);
  const auto* cml = dynamic_cast<const CmlRailGeometry*>(g.get());
  ASSERT_NE(cml, nullptr);
  for (double x : {10e-6, 300e-6, 820e-6})
    for (double y : {-0.3e-3, -0.1e-3, 0.0, 0.2e-3}) EXPECT_EQ(g->depth_m(x, y), cml->depth_cml_m(x, y + 0.4e-3));
  const auto fx = g->feature_x_m();
  EXPECT_TRUE(std::is_sorted(fx.begin(), fx.end()));
  EXPECT_NE(std::find(fx.begin(), fx.end(), 3e-4), fx.end());  // the pad's trailing edge
  SliderSpec wrong;  // the default 0.85 x 0.70 mm
  try {
    load_geometry(features(), wrong);
    FAIL() << "no error";
  } catch (const GeometryError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("the rail file's slider is 0.001 x 0.0008 m but [slider] says length_m = "
                                         "0.00085, width_m = 0.0007; set them to the rail file's values"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hdisim
