// The system shall tabulate any friction plugin on its own (`inspect friction`): the
// traction for each contact pressure and sliding velocity, as CSV, with the documented
// errors, so that a friction plugin (built in or out of tree) can be checked by itself.
#include <gtest/gtest.h>

#include "cli_test_support.hpp"

using cli_test::run;

namespace {

TEST(CliInspectFriction, CoulombOpposesTheSlidingVelocity) {
  const auto r = run({"inspect", "friction", "coulomb", "--p", "0,1e6", "--vx", "-20,3,0", "--vy", "0,-4,0", "--set",
                      "friction_coefficient=0.5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // mu p along -v/|v|: (-20, 0) -> (+mu p, 0); (3, -4) -> mu p (-0.6, 0.8); no sliding or no contact -> 0.
  EXPECT_EQ(r.out,
            "p_Pa,vx_m_s,vy_m_s,tx_Pa,ty_Pa\n"
            "0,-20,0,0,0\n0,3,-4,0,0\n0,0,0,0,0\n"
            "1e+06,-20,0,5e+05,0\n1e+06,3,-4,-3e+05,4e+05\n1e+06,0,0,0,0\n");
  // The defaults: the config's coefficient 0.3, a disk at 24 m/s.
  const auto d = run({"inspect", "friction", "coulomb", "--p", "1e7", "--vx", "-24"});
  EXPECT_EQ(d.out, "p_Pa,vx_m_s,vy_m_s,tx_Pa,ty_Pa\n1e+07,-24,0,3e+06,0\n");
}

TEST(CliInspectFriction, Errors) {
  auto r = run({"inspect", "friction", "coulomb", "--p", "-1"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "hdisim inspect: error: --p: contact pressures are >= 0 (the contact model's output), got -1\n");
  r = run({"inspect", "friction", "coulomb", "--vx", "1,2", "--vy", "1,2,3"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--vy takes one value or as many as --vx (2), got 3"), std::string::npos) << r.err;
  r = run({"inspect", "friction", "coulomb", "--set", "friction_coefficient=-1"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("[friction] friction_coefficient: expected a value >= 0, got -1"), std::string::npos) << r.err;
  r = run({"inspect", "friction", "stribeck"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown friction model 'stribeck'; valid friction models: coulomb"), std::string::npos)
      << r.err;
}

}  // namespace
