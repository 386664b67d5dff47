// The influence-coefficient model's per-call path allocates nothing once its patch is
// laid out and the sub-patches for its contact sizes are made: pressure() runs at
// every evaluation of the steady solver and every time step of the dynamic one. Counts global operator new (which the plugin library
// resolves to this executable's replacement) around the calls.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <vector>

#include "hdisim/contact_model.hpp"
#include "hdisim/core/grid.hpp"
#include "hdisim/plugin/registry.hpp"
#include "../support/counting_new.hpp"


namespace {

TEST(ContactHotPath, WarmEvaluationsAllocateNothing) {
  {  // the counter is live
    const long before = hdisim::test::allocations.load();
    std::vector<double>* volatile v = new std::vector<double>(3);
    delete v;
    ASSERT_GE(hdisim::test::allocations.load() - before, 2);
  }
  hdisim::PluginRegistry r;
  r.add_library(std::filesystem::path(HDISIM_PLUGIN_DIR) / "libhdisim_contact_influence_coefficient.so");
  hdisim::Params p = hdisim::Params::defaults(r.find("contact", "influence_coefficient")->params);
  p.set("fft_planning", std::string("estimate"));
  p.set("roughness_rms_m", 0.2e-9);
  // A non-uniform grid (patch mode) and a uniform one (the nodes are the cells).
  hdisim::Grid stretched;
  for (int i = 0; i < 81; ++i) stretched.x_m.push_back(1e-3 * std::pow(i / 80.0, 1.5));
  for (int j = 0; j < 61; ++j) stretched.y_m.push_back(0.4e-3 * (j / 60.0 - 0.5));
  stretched.compute_areas();
  const hdisim::Grid uniform = hdisim::Grid::uniform(20e-6, 20e-6, 64, 64);
  for (const hdisim::Grid* g : {static_cast<const hdisim::Grid*>(&stretched), &uniform}) {
    auto m = r.create<hdisim::ContactModel>("contact", "influence_coefficient", p);
    m->bind(g->view());
    const double xc = g->x_m[g->nx() * 3 / 4], R = g == &uniform ? 1e-3 : 0.1;
    std::vector<double> h(g->size()), out(g->size()), dp(g->size()), u(g->size());
    auto at = [&](double delta) {
      for (std::size_t j = 0; j < g->ny(); ++j)
        for (std::size_t i = 0; i < g->nx(); ++i) {
          const double x = g->x_m[i] - xc, y = g->y_m[j];
          h[g->index(i, j)] = (x * x + y * y) / (2 * R) - delta;
        }
    };
    at(5e-9);
    ASSERT_TRUE(m->pressure(h, out, dp).converged);  // lays the patch out
    // Once through the same changes: the solver makes the sub-patches (windows) for the
    // contact sizes it meets once, and keeps them.
    for (double delta : {5.05e-9, 4.95e-9}) {
      at(delta);
      ASSERT_TRUE(m->pressure(h, out, dp).converged);
    }
    at(5.05e-9);
    const long before = hdisim::test::allocations.load();
    const auto rep = m->pressure(h, out, dp);
    at(4.95e-9);
    m->pressure(h, out, {});
    m->deformation(u);
    EXPECT_EQ(hdisim::test::allocations.load() - before, 0) << (g == &uniform ? "uniform" : "stretched");
    EXPECT_TRUE(rep.converged);
    EXPECT_GT(rep.iterations, 0);
  }
}

}  // namespace
