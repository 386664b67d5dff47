// [solver] face_depth = "cml_face_line": CML Air's rule for the depth of a control-volume
// face (framework/src/reynolds/cml_face_line.hpp), against what it must do by its
// definition.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../../framework/src/reynolds/cml_face_line.hpp"
#include "hdisim/reynolds/bearing.hpp"
#include "test_models.hpp"

namespace hdisim {
namespace {

using reynolds::cml_face_line;
using namespace test;

// A rail edge along x at y = 0.3 um below the line's start: 3 of the 10 samples of a
// face line from y = 0 to 1 um lie on the deep side.
class HalfRail final : public RecessMap {
 public:
  double length_m() const override { return 1e-3; }
  double width_m() const override { return 1e-3; }
  double depth_m(double, double y) const override { return y < 0.3e-6 ? 1.5e-6 : 0.2e-6; }
};

TEST(CmlFaceLine, TwoFilmsCoveringTheSampledFractions) {
  const HalfRail rail;
  const auto f = cml_face_line(rail, 0.5e-3, 0.0, 0.5e-3, 1e-6, 10);
  EXPECT_EQ(f.max_m, 1.5e-6);
  EXPECT_EQ(f.min_m, 0.2e-6);
  EXPECT_NEAR(f.mean_m, 0.3 * 1.5e-6 + 0.7 * 0.2e-6, 1e-20);
  EXPECT_NEAR(f.deep_fraction(), 0.3, 1e-12);  // c max + (1 - c) min = mean
  EXPECT_FALSE(f.level());
  const auto level = cml_face_line(rail, 0.5e-3, 0.5e-6, 0.5e-3, 1e-6, 20);
  EXPECT_TRUE(level.level());
  EXPECT_EQ(level.deep_fraction(), 0.5);
  EXPECT_NEAR(level.mean_m, 0.2e-6, 1e-21);
}

// The face line cannot see a step parallel to it inside a control volume: the film
// changes depth between the volume's two faces, so a step anywhere in the volume of
// node i is solved as a step at x_i, as hdisim's own rule solves a step placed exactly
// there. The load is then off the closed form by the half-cell shift (the Rayleigh
// test in analytic_test.cpp gets 4.5e-4 with the step where it is).
TEST(CmlFaceLine, RayleighStepMovesToTheNodeOfItsControlVolume) {
  const double L = 1e-3, B = 10e-3, h2 = 1e-6, h1 = 2e-6, xs = 0.6173 * L;
  const AirProperties air = standard_air();
  const double U = 0.05, mu = air.viscosity_Pa_s;
  auto W_exact = [&](double x_step) {
    const double ps = 6 * mu * U * (h1 - h2) / (h1 * h1 * h1 / x_step + h2 * h2 * h2 / (L - x_step));
    return 0.5 * ps * L;
  };
  const std::size_t nx = 41;
  const double dx = L / double(nx - 1), x_node = std::round(xs / dx) * dx;  // the node whose volume holds xs
  const Grid g = make_grid(uniform_line(0, L, nx), uniform_line(-B / 2, B / 2, 21));
  const Continuum slip;
  const Attitude a{h2, 0, 0};
  auto load = [&](double x_step, const char* face_depth) {
    ReynoldsOptions o;
    o.face_depth = face_depth;
    const StepRecess step(L, B, x_step, h1 - h2);
    BearingSolver s(g, step, air, uniform_flow(U), slip, o);
    return row_load_per_width(g, s.solve(a).pressure_Pa, air.pressure_Pa, g.ny() / 2);
  };
  const double W_cml = load(xs, "cml_face_line"), W_node = load(x_node, "sampled");
  const double err = W_cml / W_exact(xs) - 1;
  std::printf("Rayleigh step at %.4f mm, CML's face rule: W %.6e N/m, error %.2e; step at the node %.4f mm: %.6e\n",
              xs * 1e3, W_cml, err, x_node * 1e3, W_node);
  // Equal but for the y faces across the volume, whose face lines see the step where it
  // is (a fifth of their samples deep, against half for the step at the node): the
  // side leakage toward the ends of the 10 L wide slider differs by ~1e-6.
  EXPECT_NEAR(W_cml / W_node, 1.0, 2e-6);
  EXPECT_NEAR(W_cml / W_exact(x_node), 1.0, 2e-3);
  EXPECT_GT(std::fabs(err), 5e-3);  // the shift of 0.27 cells costs ten times the sampled rule's error
}

}  // namespace
}  // namespace hdisim
