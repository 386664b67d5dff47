// Agreement with CML Air's definitions on the project's own CML files (a bare clone:
// tests/data/cml/femto_mtp, the micro-trailing-pad slider as `hdisim export cml`
// writes it). With the sample, tests/validation/cml_sample_agreement_test.cpp
// compares with CML's own answers; docs/validation.md, "Agreement with CML Air".
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/geometry/cml_rail.hpp"
#include "hdisim/cml/cml_import.hpp"
#include "hdisim/geometry/cml_run.hpp"
#include "hdisim/steady/steady_solver.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace hdisim {
namespace {

namespace fs = std::filesystem;
const fs::path kAgreementData = fs::path(HDISIM_SOURCE_DIR) / "tests" / "data" / "cml" / "femto_mtp";

// A uniform line of about n nodes with every edge coordinate a node, its neighbours at
// +-delta (a quarter of the uniform spacing) so that its control volume is centred on
// it: CML's grid snaps nodes onto the rail edges the same way (grid.f90,
// snapGridNonNested). The uniform nodes within 1.5 delta of an edge make room.
std::vector<double> snapped_line(double lo, double hi, std::size_t n, std::vector<double> edges) {
  const double delta = 0.25 * (hi - lo) / double(n - 1);
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<double> out;
  for (double e : edges)
    if (e - delta > lo && e + delta < hi) out.insert(out.end(), {e - delta, e, e + delta});
  for (std::size_t k = 0; k < n; ++k) {
    const double u = lo + (hi - lo) * double(k) / double(n - 1);
    bool near = false;
    for (double e : edges) near = near || std::fabs(u - e) < 1.5 * delta;
    if (!near || k == 0 || k + 1 == n) out.push_back(u);
  }
  std::sort(out.begin(), out.end());
  out.front() = lo;
  out.back() = hi;
  return out;
}

struct Flight {
  double fh_m, pitch_rad, roll_rad;
};

Flight fly(const std::string& face_depth) {
  PluginRegistry reg;
  reg.scan(HDISIM_PLUGIN_DIR);
  const CmlRailFile rail = read_cml_rail(kAgreementData / "Rail.dat");
  const CmlImport imp = cml_to_config(read_cml_run(kAgreementData / "Run.dat"), rail, (kAgreementData / "Rail.dat").string());
  const RunConfig cfg = load_config_text(run_schema(), imp.toml, "femto_mtp.toml", {"solver.face_depth=" + face_depth}, reg);
  SliderCase c = make_case(cfg, reg);
  std::vector<double> ex, ey;  // every rail vertex: the MTP's rails are rectangles along x and y
  for (const auto& r : rail.rails)
    for (std::size_t k = 0; k < r.x_m.size(); ++k) {
      ex.push_back(r.x_m[k]);
      ey.push_back(r.y_m[k] - 0.5 * rail.width_m);
    }
  Grid g;
  g.x_m = snapped_line(0, rail.length_m, 97, ex);
  g.y_m = snapped_line(-0.5 * rail.width_m, 0.5 * rail.width_m, 97, ey);
  g.compute_areas();
  ReynoldsOptions o = ReynoldsOptions::from(cfg.section("solver"));
  o.shear = ShearOptions::from(cfg.section("shear"));
  c.solver = std::make_unique<BearingSolver>(std::move(g), *c.geometry, c.air, c.disk, *c.slip.object, o);
  c.surface = std::make_unique<SurfaceForces>(c.solver->grid(), c.disk,
                                              SurfacePlugins{c.contact.get(), c.adhesion.get(), c.friction.get()});
  const SteadyResult r = solve_steady(steady_problem(c), c.attitude, SteadyOptions::from(cfg.section("steady")));
  EXPECT_TRUE(r.converged) << r.failure;
  std::printf("femto_mtp (CML files), %zux%zu grid on the rail edges, face_depth = %s: fh %.5f nm, pitch %.4f urad, "
              "roll %.4f urad\n",
              c.grid().nx(), c.grid().ny(), face_depth.c_str(), r.attitude.fh_m * 1e9, r.attitude.pitch_rad * 1e6,
              r.attitude.roll_rad * 1e6);
  return {r.attitude.fh_m, r.attitude.pitch_rad, r.attitude.roll_rad};
}

// With nodes on every rail edge, CML's face rule sees each step where it is, so it and
// hdisim's sampled rule solve the same film: the flights agree to what remains of the
// rules' difference, the leading taper (a ramp along x), where CML's y faces take two
// films at the ends of their line and hdisim the depth at its middle. On CML's femto
// sample the same rule on CML's snapped grid reproduces CML's own answer
// (tests/validation/cml_sample_agreement_test.cpp).
TEST(CmlAgreement, FaceRulesAgreeOnAGridSnappedToTheRailEdges) {
  const Flight own = fly("sampled"), cml = fly("cml_face_line");
  // Measured: fh -6.3e-4, pitch -2.1e-4 relative, roll -0.0024 urad. (With the edges on
  // nodes but their control volumes off-centre, the two rules' covered fractions
  // differ, by quarters against tenths of the volume: fh then differs by 14 %.)
  EXPECT_NEAR(cml.fh_m / own.fh_m, 1.0, 1.5e-3);
  EXPECT_NEAR(cml.pitch_rad / own.pitch_rad, 1.0, 1e-3);
  EXPECT_NEAR(cml.roll_rad - own.roll_rad, 0.0, 0.01e-6);
}

}  // namespace
}  // namespace hdisim
