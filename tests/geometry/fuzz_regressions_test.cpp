// Inputs that fuzzing (tests/fuzz, docs/fuzzing.md) found to crash a reader or to
// slip through it into a 0/0, each refused now with a located message (or, for the
// importer, turned into a config hdisim reads back).
#include <gtest/gtest.h>

#include <string>

#include "hdisim/config/loader.hpp"
#include "hdisim/geometry/cml_rail.hpp"
#include "hdisim/cml/cml_import.hpp"
#include "hdisim/geometry/cml_run.hpp"
#include "hdisim/geometry/geometry_error.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace hdisim {
namespace {

std::string built_rail_error(const std::string& text) {
  try {
    CmlRailGeometry g(parse_cml_rail(text, "Rail.dat"));
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "no error";
}

// A run file with every section the reader needs; `usestiff` and `comment` vary.
std::string run_file(const std::string& usestiff = "0", const std::string& comment = "a case") {
  return "CML run file\nheader\n"
         "***************Intial Attitude***************\nhm pitch roll\n1.2e-08 1.0e-04 0\n"
         "***************Runs***************\nirad irpm ialt sort\n1 1 1 0\nradii\n2.5e-2\nskews\n1.0\nRPMs\n"
         "7.2e3\naltitudes\n0\n"
         "***************Air Parameters***************\np0 al vis\n1.01325e5 6.35e-08 1.806e-05\n"
         "***************Load Parameters***************\nf0 xf0 yf0 psa rsa usestiff\n2.5e-3 0 0 0 0 " +
         usestiff +
         "\nxfs yfs emax skp skr\n0 0 5e-4 1e-5 1e-5\n"
         "***************Grid Control***************\nnx ny\n65 33\nnsx nsy isymm\n1 1 0\nxnt\n\nnxt\n\ndxr\n1\n"
         "ynt\n\nnyt\n\ndyr\n1\n"
         "***************Reynolds Equation***************\nischeme imodel akmax beta gamma acc mgnest\n"
         "2 2 1e-8 6 6 1 4\n"
         "***************Comments***************\n" +
         comment + "\n";
}

const char* kRail =
    "rail\nheader\n1.0e-3 0.8e-3 0.2e-3\n1 0\n4 1\n1e-4 1e-4 0\n9e-4 1e-4 0\n9e-4 7e-4 0\n1e-4 7e-4 0\n0\n"
    "0 0 2e-6\n0 0 0\n5e-4\n4e-4\n";

TEST(FuzzRegressions, RailVertexCountBeyondALongIsRefused) {
  // long(1e300) was undefined behaviour (UBSan: float-cast-overflow).
  EXPECT_EQ(built_rail_error("rail\nheader\n1.0e-3 0.8e-3 0.2e-3\n1 0\n1e300 1\n"),
            "Rail.dat:5: rail 1 (npts style): expected at most 0 vertices (what the rest of the file holds), got 1e+300");
  // A count of 2^63 rounds to a double above every long.
  EXPECT_EQ(built_rail_error("rail\nheader\n1.0e-3 0.8e-3 0.2e-3\n9223372036854775808 0\n"),
            "Rail.dat:4: rail and wall counts (nRails nWalls): expected integers >= 0, got 9.22337e+18");
}

TEST(FuzzRegressions, RailSliderOfNoWidthIsRefused) {
  // A width of 7e-204 m passed and its camber term came out 0/0 = NaN everywhere.
  EXPECT_EQ(built_rail_error("taper only\n-\n8.5e-4 7.0e-204 2.3e-4\n0 0\n2e-7 1e-2 1e-6\n0 0 0\n3.5e-4\n"),
            "Rail.dat:3: slider dimensions (L W T): expected three positive lengths in m, each between 1e-06 and 1, got "
            "0.00085, 7e-204, 0.00023");
  EXPECT_EQ(built_rail_error(kRail), "no error");
}

TEST(FuzzRegressions, RailLengthsOfMetresAreRefused) {
  // A vertex at x = 6e300 m passed and its wall distances came out inf - inf = NaN.
  const std::string head = "rail\nheader\n1.0e-3 0.8e-3 0.2e-3\n1 1\n4 1\n";
  EXPECT_EQ(built_rail_error(head + "1e-4 1e-4 1\n6e300 1e-4 0\n9e-4 7e-4 0\n1e-4 7e-4 0\n0\n2\n-1e-6 1e-6\n0 0\n0 0 2e-6\n0 0 0\n"),
            "Rail.dat:7: rail 1 vertex 2 (x y iwall): expected x and y in m below 1 in size, got 6e+300 0.0001");
  EXPECT_EQ(built_rail_error(head + "1e-4 1e-4 1\n9e-4 1e-4 0\n9e-4 7e-4 0\n1e-4 7e-4 0\n2\n"),
            "Rail.dat:10: rail 1 depth: expected a length in m below 1, got 2");
  EXPECT_EQ(built_rail_error(head + "1e-4 1e-4 1\n9e-4 1e-4 0\n9e-4 7e-4 0\n1e-4 7e-4 0\n0\n2\n-1e-6 1e300\n0 0\n0 0 2e-6\n0 0 0\n"),
            "Rail.dat:12: wall profile 1 distances: expected lengths in m below 1 in size, got 1e+300");
}

TEST(FuzzRegressions, RunFileIntegerBeyondAnIntIsRefused) {
  const auto error = [](const std::string& text) {
    try {
      parse_cml_run(text, "Run.dat");
    } catch (const GeometryError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // int(1e15) was undefined behaviour (UBSan: float-cast-overflow).
  EXPECT_EQ(error(run_file("1e15")), "Run.dat:22: usestiff: expected an integer, got 1e+15");
  EXPECT_EQ(error(run_file("1")), "no error");
}

TEST(FuzzRegressions, ImportedConfigOfALatin1CommentReadsBack) {
  // CML files are often Latin-1 ("\xb5m" for um); copied into a TOML comment as they
  // were, they made a config that hdisim refused as malformed TOML.
  const CmlRun run = parse_cml_run(run_file("0", "pad 3 \xb5m wider\x01"), "Run.dat");
  const CmlImport imported = cml_to_config(run, parse_cml_rail(kRail, "Rail.dat"), "Rail.dat");
  EXPECT_NE(imported.toml.find("#   pad 3 ?m wider?\n"), std::string::npos) << imported.toml;
  PluginRegistry registry = PluginRegistry::with_defaults();
  try {
    load_config_text(run_schema(), imported.toml, "import.toml", {}, registry);
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).find("malformed TOML"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hdisim
