// The system shall judge a step that failed at its smallest sub-step by the state it
// was stepping into: the slider at the step's start over the disk at its end. A disk
// profile that rises into the slider within one step fails the air bearing's solve
// before the run could see that state; the run then reports it as physically invalid,
// naming the time, the place and the cause, not as a divergence.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dynamics_test_support.hpp"
#include "hdisim/dynamics/validity.hpp"

namespace {

namespace fs = std::filesystem;

// The femto slider on 41^2 without contact over a track that is flat, then 1 um high
// from s = 3 mm (the disk moves at 24 m/s under it).
std::string config(const fs::path& track) {
  return "[slider]\nabs = \"" HDISIM_SOURCE_DIR "/configs/abs/femto_mtp_100um.toml\"\n"
         "[grid]\nnx = 41\nny = 41\n[attitude]\nfh_m = 15e-9\npitch_rad = 1.8e-4\n"
         "[dynamics]\ndt_s = 1e-7\nt_end_s = 1e-4\n"
         "[disk_profile]\nmodel = \"track_file\"\nfile = \"" +
         track.string() + "\"\nremove_mean = false\n";
}

fs::path write_track() {
  const fs::path file = fs::temp_directory_path() / ("hdisim_validity_track_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(file) << "s_m,z_m\n0,0\n0.003,0\n0.003001,1e-6\n0.01,1e-6\n";
  return file;
}

TEST(StepValidity, AFailedStepIntoABumpIsPhysicallyInvalid) {
  const fs::path track = write_track();
  hdisim::test::TestCase t(config(track));
  hdisim::ForceRecord r;
  r.attitude = t.c.attitude;
  // Long before the bump: the failure is the solver's own (a divergence).
  EXPECT_EQ(hdisim::invalid_after_failed_step(t.c, t.dynamics, r, 1e-5, true).message, "");
  // Find the step whose end first has the bump under the slider.
  double t_fail = -1;
  for (double s = 5e-5; s < 2e-4; s += 1e-7) {
    if (!hdisim::invalid_after_failed_step(t.c, t.dynamics, r, s, true).message.empty()) {
      t_fail = s;
      break;
    }
  }
  ASSERT_GT(t_fail, 0);
  const hdisim::InvalidState bad = hdisim::invalid_after_failed_step(t.c, t.dynamics, r, t_fail, true);
  EXPECT_LT(bad.spacing_m, 0.0);
  EXPECT_GT(bad.spacing_m, -1e-6);
  EXPECT_EQ(bad.x_m, 0.0);  // at the leading edge, where the bump arrives
  EXPECT_EQ(bad.message.rfind("the step from t = ", 0), 0u) << bad.message;
  EXPECT_NE(bad.message.find(" s the slider (at its attitude then) has a spacing of -"), std::string::npos)
      << bad.message;
  EXPECT_NE(bad.message.find("without a [contact] model every node must be above the disk"), std::string::npos)
      << bad.message;
  EXPECT_NE(bad.message.find("the disk profile (track_file) is 1000 nm high; cause: the disk profile's height there"),
            std::string::npos)
      << bad.message;
  // The step before it ends above the bump's edge: no such state.
  EXPECT_EQ(hdisim::invalid_after_failed_step(t.c, t.dynamics, r, t_fail - 1e-7, true).message, "");
  fs::remove(track);
}

}  // namespace
