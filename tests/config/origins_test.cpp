// The system shall remember where each config value was written, so that a check
// made after loading (a grid too big, a file that cannot be read) names the file,
// line and column, or the --set that wrote the value; and shall refuse to read a
// config path that is not a regular file instead of reading it as empty text.
#include <fstream>

#include "config_test_support.hpp"
#include "hdisim/core/text_file.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace fs = std::filesystem;
using config_test::load;

TEST(ConfigOrigins, ValuesKnowWhereTheyWereWritten) {
  const auto c = load("[air]\nviscosity_Pa_s = 2e-5\n\n[grid]\n  nx = 129\n", {"grid.ny=65"});
  EXPECT_EQ(c.source, "run.toml");
  const auto v = c.origin("air.viscosity_Pa_s");
  EXPECT_EQ(v.text, "run.toml:2:18");
  EXPECT_EQ(v.line, 2);
  EXPECT_EQ(v.column, 18);
  EXPECT_EQ(c.origin("grid.nx").text, "run.toml:5:8");
  EXPECT_EQ(c.origin("grid.ny").text, "--set grid.ny=65");
  EXPECT_EQ(c.origin("grid.ny").line, 0);
  // A default was written nowhere: the config itself is named.
  EXPECT_EQ(c.origin("air.pressure_Pa").text, "run.toml");
  EXPECT_EQ(c.origin("slip.model").text, "run.toml");
}

TEST(ConfigOrigins, FailAtNamesThePlaceAndTheKey) {
  const auto c = load("[grid]\nnx = 99999\n", {"grid.ny=5"});
  try {
    hdisim::fail_at(c, "grid.nx", "[grid] nx: too many");
    FAIL();
  } catch (const hdisim::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "run.toml:2:6: error: [grid] nx: too many");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 6);
    EXPECT_EQ(e.key(), "grid.nx");
  }
  try {
    hdisim::fail_at(c, "grid.ny", "[grid] ny: odd");
    FAIL();
  } catch (const hdisim::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "--set grid.ny=5: error: [grid] ny: odd");
  }
}

TEST(TextFile, RefusesWhatIsNotARegularFile) {
  const fs::path dir = fs::path(HDISIM_BINARY_DIR) / "tests" / "config_files" / "text_file";
  fs::create_directories(dir);
  EXPECT_EQ(hdisim::read_text_file(dir).error, "it is a folder, expected a file");
  EXPECT_EQ(hdisim::read_text_file(dir / "absent").error, "no such file");
  EXPECT_EQ(hdisim::read_text_file("/dev/zero").error, "it is not a regular file (a device, pipe or socket)");
  std::ofstream(dir / "big") << std::string(2000, 'x');
  EXPECT_EQ(hdisim::read_text_file(dir / "big", 1024).error, "it is 2000 bytes; input files are refused above 1024 bytes");
  const auto ok = hdisim::read_text_file(dir / "big");
  EXPECT_TRUE(ok.ok());
  EXPECT_EQ(ok.text.size(), 2000u);
  std::ofstream(dir / "empty");
  EXPECT_TRUE(hdisim::read_text_file(dir / "empty").ok());
  // The loader's message.
  hdisim::PluginRegistry registry;
  try {
    hdisim::load_config(hdisim::run_schema(), dir, {}, registry);
    FAIL();
  } catch (const hdisim::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir.string() + ": error: cannot read the config file: it is a folder, expected a file");
  }
}
