// Measured tracks: the CSV reader, its messages, and the `track_file` plugin carrying
// a track under the slider (its RMS, its ends, the path of its file).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "disk_profile_common/track.hpp"
#include "disk_test_support.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace {

using namespace disk_test;
using hdisim::disk_track::read_track_csv;
using ::testing::HasSubstr;

std::string read_error(const TempDir& dir, const std::string& text) {
  const auto file = dir.write("bad.csv", text);
  try {
    read_track_csv(file);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(TrackCsv, ReadsCommentsHeaderAndRows) {
  TempDir dir("track_read");
  const auto file = dir.write("t.csv", "# measured on disk 7\r\n\ns_m, z_m\r\n0,1e-10\r\n1e-6, -2e-10\n+2e-6,3.5e-10\n");
  const auto t = read_track_csv(file);
  ASSERT_EQ(t.s_m.size(), 3u);
  EXPECT_EQ(t.s_m[2], 2e-6);
  EXPECT_EQ(t.z_m[1], -2e-10);
  EXPECT_EQ(t.z_m[2], 3.5e-10);
}

TEST(TrackCsv, EachBadFileGetsOneMessageNamingFileAndLine) {
  TempDir dir("track_errors");
  const std::string f = (dir.path / "bad.csv").string();
  EXPECT_EQ(read_error(dir, "s_um,z_nm\n0,1\n1,2\n"),
            f + ":1: error: header 's_um,z_nm': expected exactly the columns s_m,z_m (down-track position and height "
                "in metres; other units are not converted, rewrite the file in SI)");
  EXPECT_EQ(read_error(dir, "0,1e-10\n1e-6,2e-10\n"),
            f + ":1: error: missing header: the first row must name the columns s_m,z_m (down-track position and "
                "height, metres), got '0,1e-10'");
  EXPECT_EQ(read_error(dir, "s_m,z_m\n0,1e-10\n1e-6,nan\n"), f + ":3: error: z_m: expected a finite number, got 'nan'");
  EXPECT_EQ(read_error(dir, "s_m,z_m\n0,1e-10\n1e-6,abc\n"), f + ":3: error: z_m: expected a finite number, got 'abc'");
  EXPECT_EQ(read_error(dir, "s_m,z_m\n0,0\n2e-6,0\n# gap\n2e-6,1e-10\n"),
            f + ":5: error: s_m must increase strictly down the file: 2e-06 follows 2e-06");
  EXPECT_EQ(read_error(dir, "s_m,z_m\n0,1e-10\n"), f + ":2: error: a track needs at least 2 rows, got 1");
  EXPECT_EQ(read_error(dir, "s_m,z_m\n0,1e-10,3\n"), f + ":2: error: expected 2 values (s_m,z_m), got 3: '0,1e-10,3'");
  EXPECT_EQ(read_error(dir, "# only a comment\n"),
            f + ": error: empty track file (expected a header s_m,z_m and at least 2 rows)");
  EXPECT_THAT(read_error(dir, "s_m,z_m,q_m\n"), HasSubstr(":1: error: header 's_m,z_m,q_m'"));
  try {
    read_track_csv(dir.path / "missing.csv");
    ADD_FAILURE() << "no error for a missing file";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path / "missing.csv").string() +
                                         ": error: cannot read the track file (expected a CSV with header s_m,z_m)");
  }
}

// A sine track of amplitude A over whole wavelengths plus a 5 nm offset: the plugin
// removes the mean, and the trailing-edge node sees a history of RMS A/sqrt(2).
fs::path sine_track(const TempDir& dir, double amplitude, double wavelength, std::size_t samples, double ds) {
  std::ostringstream os;
  os.precision(17);
  os << "s_m,z_m\n";
  for (std::size_t k = 0; k < samples; ++k) {
    const double s = double(k) * ds;
    os << s << "," << 5e-9 + amplitude * std::sin(2 * M_PI * s / wavelength) << "\n";
  }
  return dir.write("sine.csv", os.str());
}

TEST(TrackFilePlugin, ResampledTrackKeepsItsRms) {
  TempDir dir("track_rms");
  const double a = 0.3e-9, lambda = 50e-6, ds = 0.5e-6;
  const auto file = sine_track(dir, a, lambda, 4000, ds);  // 2 mm, 40 wavelengths
  const auto g = grid(5, 3);
  for (double scale : {1.0, 2.0}) {
    auto p = make("track_file", {{"file", file.string()}, {"scale", scale}});
    p->bind(g.view(), motion(0.0));
    const double u = 2 * M_PI * kRadius * kRpm / 60.0;
    // 0.8 mm of track pass the trailing edge in 1000 steps that do not align with samples.
    const std::size_t steps = 1000;
    const double dt = 16 * lambda / u / double(steps);
    std::vector<double> z(g.x.size() * g.y.size()), history;
    for (std::size_t n = 0; n < steps; ++n) {
      p->height(double(n) * dt, z);
      history.push_back(z[g.index(4, 1)]);
    }
    // Linear interpolation between samples 1/100 wavelength apart loses (pi/100)^2/6 of
    // the amplitude at most; the offset is gone.
    EXPECT_NEAR(hdisim::disk_track::rms_about_mean(history) / (scale * a / std::sqrt(2.0)), 1.0, 2e-3);
    EXPECT_NEAR(hdisim::disk_track::mean(history), 0.0, 1e-3 * a);
  }
}

TEST(TrackFilePlugin, PastTheEndIsAnErrorOrARepetition) {
  TempDir dir("track_end");
  const auto file = sine_track(dir, 0.2e-9, 50e-6, 2001, 0.5e-6);  // s from 0 to 1 mm
  const auto g = grid(5, 3);
  const double u = 2 * M_PI * kRadius * kRpm / 60.0;
  std::vector<double> z(g.x.size() * g.y.size()), z2(z.size());

  auto stop = make("track_file", {{"file", file.string()}});
  stop->bind(g.view(), motion(0.0));
  // The leading edge needs 0.863 mm of track at t = 0 (the slider's extent along the
  // disk's turn): the 1 mm track lasts (1 - 0.8631) mm / u.
  const double last = (1e-3 - 8.630907216140e-04) / u;
  EXPECT_NO_THROW(stop->height(0.99 * last, z));
  try {
    stop->height(1.01 * last, z);
    ADD_FAILURE() << "no error past the end";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(file.string() + ": the track covers s_m in [0, 0.001] but at t = "));
    EXPECT_THAT(e.what(), HasSubstr("end = \"repeat\""));
  }

  auto loop = make("track_file", {{"file", file.string()}, {"end", std::string("repeat")}});
  loop->bind(g.view(), motion(3.0));
  const double period = 2001 * 0.5e-6;  // the sample after the last is the first
  for (double t : {0.0, 0.3 * last, 5.0 * last}) {
    loop->height(t, z);
    loop->height(t + period / u, z2);
    for (std::size_t k = 0; k < z.size(); ++k) ASSERT_NEAR(z[k], z2[k], 1e-6 * 0.2e-9) << "node " << k << " t " << t;
  }
}

TEST(TrackFilePlugin, OffsetMovesAlongTheTrack) {
  TempDir dir("track_offset");
  const auto file = sine_track(dir, 0.2e-9, 50e-6, 4001, 0.5e-6);
  const auto g = grid(5, 3);
  const double u = 2 * M_PI * kRadius * kRpm / 60.0;
  auto a = make("track_file", {{"file", file.string()}});
  auto b = make("track_file", {{"file", file.string()}, {"offset_s_m", 0.25e-3}});
  a->bind(g.view(), motion(6.65));
  b->bind(g.view(), motion(6.65));
  std::vector<double> za(g.x.size() * g.y.size()), zb(za.size());
  a->height(0.25e-3 / u + 1e-6, za);  // 1 us later, off the sample points
  b->height(1e-6, zb);
  for (std::size_t k = 0; k < za.size(); ++k) EXPECT_NEAR(za[k], zb[k], 1e-6 * 0.2e-9);
}

TEST(TrackFilePlugin, RelativeFileIsReadFromTheConfigFolder) {
  TempDir dir("track_config");
  fs::create_directories(dir.path / "tracks");
  sine_track(dir, 0.2e-9, 50e-6, 100, 0.5e-6);
  fs::rename(dir.path / "sine.csv", dir.path / "tracks" / "sine.csv");
  const auto config = dir.write("run.toml", "[disk_profile]\nmodel = \"track_file\"\nfile = \"tracks/sine.csv\"\n");
  hdisim::PluginRegistry registry;
  registry.scan(HDISIM_PLUGIN_DIR);
  const auto cwd = fs::current_path();
  fs::current_path(fs::temp_directory_path());  // not the config's folder
  const hdisim::RunConfig c = hdisim::load_config(hdisim::run_schema(), config, {}, registry);
  // --set resolves the same way (as --set slider.abs does).
  const auto bare = dir.write("bare.toml", "[disk_profile]\nmodel = \"track_file\"\nfile = \"elsewhere.csv\"\n");
  const hdisim::RunConfig o = hdisim::load_config(hdisim::run_schema(), bare, {"disk_profile.file=tracks/sine.csv"}, registry);
  fs::current_path(cwd);
  EXPECT_EQ(c.plugin("disk_profile")->params.string("file"), (dir.path / "tracks" / "sine.csv").string());
  EXPECT_EQ(o.plugin("disk_profile")->params.string("file"), (dir.path / "tracks" / "sine.csv").string());
  EXPECT_NO_THROW(registry.create<hdisim::DiskProfile>("disk_profile", "track_file", c.plugin("disk_profile")->params));

  // A bad file is refused when the plugin is created (as `hdisim check` does), naming file and line.
  dir.write("tracks/sine.csv", "s_m,z_m\n0,0\n0,1e-9\n");
  try {
    registry.create<hdisim::DiskProfile>("disk_profile", "track_file", c.plugin("disk_profile")->params);
    ADD_FAILURE() << "a bad track was accepted";
  } catch (const hdisim::PluginError& e) {
    EXPECT_THAT(e.what(), HasSubstr("refused its parameters: " + (dir.path / "tracks" / "sine.csv").string() +
                                    ":3: error: s_m must increase"));
  }
}

TEST(FlatPlugin, DiskIsFlat) {
  auto p = make("flat", {});
  const auto g = grid(4, 3);
  p->bind(g.view(), motion(6.65));
  std::vector<double> z(12, 1.0);
  p->height(1e-3, z);
  for (double v : z) EXPECT_EQ(v, 0.0);
}

}  // namespace
