// The system shall evaluate the influence-coefficient model on an air-bearing grid:
// on a uniform grid the cells are its nodes; on a non-uniform grid a uniform patch
// laid over the nodes that can touch, rebuilt when the contact leaves it, with the
// force and moments passed to the nodes exactly; a warm start that state()/restore()
// save and bring back; a contact datum and a reproducible roughness in the gap.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hdisim/core/grid.hpp"
#include "hertz_support.hpp"
#include "ic_contact/model.hpp"

using contact_test::default_e_star;
using contact_test::hertz_at_approach;
using hdisim::Grid;
using hdisim::ic::InfluenceCoefficientContact;
using hdisim::ic::ModelOptions;
using hdisim::ic::RandomRoughness;

namespace {

const double kSphereR = 1e-3, kDelta = 10e-9;
// On the slider-sized grid: a crown of radius 100 mm, which that grid resolves (its
// nodes interpolate the sphere to 0.1 nm where they are 5 um apart).
const double kCrown = 0.1;

ModelOptions options() {
  ModelOptions o;
  o.e_star_Pa = default_e_star();
  o.planning = hdisim::ic::FftPlanning::estimate;
  return o;
}

// A slider-sized non-uniform grid: 1.2 mm x 1 mm, nodes clustered at both ends and
// the middle of each direction (spacing 4 to 36 um).
Grid clustered_grid(std::size_t nx, std::size_t ny) {
  Grid g;
  auto nodes = [](std::size_t n, double lo, double hi) {
    std::vector<double> v(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double s = double(k) / double(n - 1);
      v[k] = lo + (hi - lo) * (s - 0.8 * std::sin(4 * M_PI * s) / (4 * M_PI));
    }
    return v;
  };
  g.x_m = nodes(nx, 0, 1.2e-3);
  g.y_m = nodes(ny, -0.5e-3, 0.5e-3);
  g.compute_areas();
  return g;
}

// Spacing of a sphere of radius R whose lowest point is at (xc, yc), delta into the disk.
std::vector<double> sphere(const Grid& g, double xc, double yc, double delta, double R = kSphereR) {
  std::vector<double> h(g.size());
  for (std::size_t j = 0; j < g.ny(); ++j)
    for (std::size_t i = 0; i < g.nx(); ++i) {
      const double x = g.x_m[i] - xc, y = g.y_m[j] - yc;
      h[g.index(i, j)] = (x * x + y * y) / (2 * R) - delta;
    }
  return h;
}

struct Loads {
  double F = 0, Mx = 0, My = 0;
};
Loads loads(const Grid& g, const std::vector<double>& p) {
  Loads l;
  for (std::size_t j = 0; j < g.ny(); ++j)
    for (std::size_t i = 0; i < g.nx(); ++i) {
      const double f = p[g.index(i, j)] * g.area_m2[g.index(i, j)];
      l.F += f;
      l.Mx += f * g.x_m[i];
      l.My += f * g.y_m[j];
    }
  return l;
}

}  // namespace

// On a uniform grid the nodes are the cells: the Hertz solution, with the pressure
// of an edge node scaled by its half control volume.
TEST(Model, UniformGridIsUsedAsIs) {
  const double a = std::sqrt(kSphereR * kDelta);
  Grid g = Grid::uniform(3.2 * a, 3.2 * a, 97, 97);
  InfluenceCoefficientContact m(options());
  m.bind(g.view());
  ASSERT_TRUE(m.layout() && m.layout()->on_nodes);
  EXPECT_EQ(m.layout()->nx, 97u);
  std::vector<double> p(g.size()), dp(g.size(), 1.0);
  const auto rep = m.pressure(sphere(g, 1.6 * a, 0, kDelta), p, dp);
  ASSERT_TRUE(rep.converged);
  const auto ref = hertz_at_approach(kSphereR, kDelta, default_e_star());
  EXPECT_NEAR(loads(g, p).F / ref.F, 1.0, 0.02);
  EXPECT_NEAR(loads(g, p).F / m.elastic()->force_N(), 1.0, 1e-12);
  EXPECT_NEAR(std::sqrt(rep.real_area_m2 / M_PI) / ref.a, 1.0, 0.02);
  EXPECT_NEAR(rep.max_pressure_Pa / ref.p0, 1.0, 0.02);
  for (double v : dp) EXPECT_EQ(v, 0.0);  // non-local: differentiated by re-solving
  EXPECT_FALSE(m.local());
  // The deformation is the patch deflection: the whole approach at the centre.
  std::vector<double> u(g.size());
  m.deformation(u);
  EXPECT_NEAR(u[g.index(48, 48)] / kDelta, 1.0, 1e-6);
}

// On a non-uniform grid: a patch over the contact, the force and both moments exact
// on the nodes, the Hertz force within 2 % (crown R = 100 mm, 4 nm: a = 20 um, on
// cells of 0.5 um among nodes 2 to 5 um apart), the centre of pressure at the crown.
TEST(Model, PatchOnANonUniformGrid) {
  Grid g = clustered_grid(121, 101);
  ModelOptions o = options();
  o.cell_m = 0.5e-6;
  InfluenceCoefficientContact m(o);
  m.bind(g.view());
  EXPECT_FALSE(m.layout());  // laid out where contact appears
  std::vector<double> p(g.size());
  const double xc = 0.61e-3, yc = 0.013e-3, delta = 4e-9;
  const auto rep = m.pressure(sphere(g, xc, yc, delta, kCrown), p, {});
  ASSERT_TRUE(rep.converged);
  ASSERT_TRUE(m.layout() && !m.layout()->on_nodes);
  const auto& l = *m.layout();
  std::printf("patch %zu x %zu cells of %.3g um, %d iterations\n", l.nx, l.ny, l.dx_m * 1e6, rep.iterations);
  // Patch moments from its own cells.
  const auto pc = m.elastic()->pressure_Pa();
  double F = 0, Mx = 0, My = 0;
  for (std::size_t j = 0; j < l.ny; ++j)
    for (std::size_t i = 0; i < l.nx; ++i) {
      const double f = pc[j * l.nx + i] * l.dx_m * l.dy_m;
      F += f;
      Mx += f * (l.x0_m + (double(i) + 0.5) * l.dx_m);
      My += f * (l.y0_m + (double(j) + 0.5) * l.dy_m);
    }
  const Loads n = loads(g, p);
  EXPECT_NEAR(n.F / F, 1.0, 1e-12);
  EXPECT_NEAR(n.Mx / Mx, 1.0, 1e-12);
  EXPECT_NEAR(n.My / My, 1.0, 1e-12);
  const auto ref = hertz_at_approach(kCrown, delta, default_e_star());
  std::printf("crown on the patch: F/F_H %.5f a/a_H %.5f p0/p0_H %.5f\n", n.F / ref.F,
              std::sqrt(rep.real_area_m2 / M_PI) / ref.a, rep.max_pressure_Pa / ref.p0);
  EXPECT_NEAR(n.F / ref.F, 1.0, 0.02);
  EXPECT_NEAR(std::sqrt(rep.real_area_m2 / M_PI) / ref.a, 1.0, 0.02);
  EXPECT_NEAR(rep.max_pressure_Pa / ref.p0, 1.0, 0.02);
  EXPECT_NEAR(n.Mx / n.F, xc, 0.1 * l.dx_m);
  EXPECT_NEAR(n.My / n.F, yc, 0.1 * l.dy_m);
  // The pressure is zero away from the contact and never negative.
  for (std::size_t j = 0; j < g.ny(); ++j)
    for (std::size_t i = 0; i < g.nx(); ++i) {
      EXPECT_GE(p[g.index(i, j)], 0.0);
      if (std::hypot(g.x_m[i] - xc, g.y_m[j] - yc) > 2 * ref.a + 10e-6) {
        EXPECT_EQ(p[g.index(i, j)], 0.0);
      }
    }
  // Deformation: the Boussinesq far field F/(pi E* r) far away.
  std::vector<double> u(g.size());
  m.deformation(u);
  const std::size_t far = g.index(10, 10);
  const double r = std::hypot(g.x_m[10] - xc, g.y_m[10] - yc);
  EXPECT_NEAR(u[far] / (F / (M_PI * default_e_star() * r)), 1.0, 1e-3);
}

// The default cell on a non-uniform grid is the finest node spacing near the contact;
// a patch stays while the contact stays inside it and is laid out anew, on the same
// lattice, when it leaves: the answer is then the one a fresh model gives there.
TEST(Model, AutomaticCellAndPatchRebuild) {
  Grid g = clustered_grid(121, 101);
  InfluenceCoefficientContact m(options());
  m.bind(g.view());
  std::vector<double> p(g.size()), q(g.size());
  const double delta = 10e-9;
  ASSERT_TRUE(m.pressure(sphere(g, 0.6e-3, 0.0, delta, kCrown), p, {}).converged);
  const double cell = m.layout()->dx_m;
  double finest = INFINITY;
  for (std::size_t i = 1; i < g.nx(); ++i)
    if (std::fabs(g.x_m[i] - 0.6e-3) < 60e-6) finest = std::min(finest, g.x_m[i] - g.x_m[i - 1]);
  EXPECT_NEAR(cell / finest, 1.0, 1e-9);
  double finest_y = INFINITY;
  for (std::size_t j = 1; j < g.ny(); ++j)
    if (std::fabs(g.y_m[j]) < 60e-6) finest_y = std::min(finest_y, g.y_m[j] - g.y_m[j - 1]);
  EXPECT_NEAR(m.layout()->dy_m / finest_y, 1.0, 1e-9);
  const auto ref = hertz_at_approach(kCrown, delta, default_e_star());
  EXPECT_NEAR(loads(g, p).F / ref.F, 1.0, 0.02);
  const int builds = m.patch_builds();
  ASSERT_TRUE(m.pressure(sphere(g, 0.6e-3 + 5e-6, 0.0, delta, kCrown), p, {}).converged);
  EXPECT_EQ(m.patch_builds(), builds);
  const double xc = 0.71e-3;
  ASSERT_TRUE(m.pressure(sphere(g, xc, 0.0, delta, kCrown), p, {}).converged);
  EXPECT_EQ(m.patch_builds(), builds + 1);
  EXPECT_EQ(m.layout()->dx_m, cell);
  EXPECT_NEAR(loads(g, p).Mx / loads(g, p).F, xc, 0.1 * cell);
  // With a given cell the moved patch is the one a fresh model lays out there, and the answer the same.
  ModelOptions o = options();
  o.cell_m = 2e-6;
  InfluenceCoefficientContact moved(o), fresh(o);
  moved.bind(g.view());
  fresh.bind(g.view());
  ASSERT_TRUE(moved.pressure(sphere(g, 0.6e-3, 0.0, delta, kCrown), p, {}).converged);
  ASSERT_TRUE(moved.pressure(sphere(g, xc, 0.0, delta, kCrown), p, {}).converged);
  ASSERT_TRUE(fresh.pressure(sphere(g, xc, 0.0, delta, kCrown), q, {}).converged);
  EXPECT_TRUE(*fresh.layout() == *moved.layout());
  EXPECT_NEAR(loads(g, p).F / loads(g, q).F, 1.0, 1e-7);
}

// No overlap anywhere: no pressure, no iterations, and the warm start is cleared.
TEST(Model, NoContact) {
  Grid g = clustered_grid(61, 51);
  InfluenceCoefficientContact m(options());
  m.bind(g.view());
  std::vector<double> p(g.size(), 7.0);
  auto h = sphere(g, 0.6e-3, 0.0, -1e-9, kCrown);
  const auto rep = m.pressure(h, p, {});
  EXPECT_TRUE(rep.converged);
  EXPECT_EQ(rep.iterations, 0);
  EXPECT_EQ(rep.real_area_m2, 0.0);
  for (double v : p) EXPECT_EQ(v, 0.0);
}

// state() and restore() bring back the warm start exactly, across a patch rebuild;
// an empty state is a cold start.
TEST(Model, StateRestore) {
  Grid g = clustered_grid(121, 101);
  ModelOptions o = options();
  o.cell_m = 0.5e-6;
  InfluenceCoefficientContact m(o);
  m.bind(g.view());
  std::vector<double> p1(g.size()), p2(g.size()), p3(g.size());
  const auto hA = sphere(g, 0.6e-3, 0.1e-3, kDelta, kCrown), hB = sphere(g, 0.9e-3, -0.2e-3, kDelta, kCrown);
  m.pressure(hA, p1, {});
  const auto saved = m.state();
  const auto layout = *m.layout();
  m.pressure(hB, p2, {});  // elsewhere: a new patch
  EXPECT_FALSE(*m.layout() == layout);
  m.restore(saved);
  EXPECT_TRUE(*m.layout() == layout);
  EXPECT_EQ(m.state(), saved);
  const auto rep = m.pressure(hA, p3, {});
  EXPECT_EQ(rep.iterations, 0);  // already the solution
  for (std::size_t k = 0; k < g.size(); ++k) EXPECT_DOUBLE_EQ(p3[k], p1[k]);
  // Cold: no layout, and the same answer to the tolerance.
  m.restore({});
  EXPECT_FALSE(m.layout());
  const auto cold = m.pressure(hA, p3, {});
  EXPECT_GT(cold.iterations, 0);
  EXPECT_NEAR(loads(g, p3).F / loads(g, p1).F, 1.0, 1e-7);
  EXPECT_THROW(m.restore(std::vector<double>{99, 1}), std::invalid_argument);
}

TEST(Model, IterationCapReported) {
  Grid g = clustered_grid(61, 51);
  ModelOptions o = options();
  o.solve.max_iterations = 1;
  InfluenceCoefficientContact m(o);
  m.bind(g.view());
  std::vector<double> p(g.size());
  const auto rep = m.pressure(sphere(g, 0.6e-3, 0.0, kDelta, kCrown), p, {});
  EXPECT_FALSE(rep.converged);
  EXPECT_EQ(rep.iterations, 1);
  EXPECT_GT(rep.residual, o.solve.tolerance);
}

// The contact datum: offset d on spacing h is the smooth model on h - d.
TEST(Model, OffsetShiftsTheDatum) {
  const double a = std::sqrt(kSphereR * kDelta);
  Grid g = Grid::uniform(3.2 * a, 3.2 * a, 64, 64);
  ModelOptions o = options();
  o.offset_m = 3e-9;
  InfluenceCoefficientContact shifted(o), plain(options());
  shifted.bind(g.view());
  plain.bind(g.view());
  std::vector<double> p1(g.size()), p2(g.size());
  auto h = sphere(g, 1.6 * a, 0, kDelta);
  shifted.pressure(h, p1, {});
  for (double& v : h) v -= 3e-9;
  plain.pressure(h, p2, {});
  EXPECT_NEAR(loads(g, p1).F / loads(g, p2).F, 1.0, 1e-7);
  EXPECT_GT(loads(g, p1).F, 1.2 * hertz_at_approach(kSphereR, kDelta, default_e_star()).F);
}

// The roughness: the same seed gives the same heights anywhere (whichever grid asks),
// other seeds other heights; mean 0, RMS sigma and autocorrelation exp(-r^2/l^2)
// over an area of 200 x 200 correlation lengths.
TEST(Roughness, ReproducibleWithTheStatedStatistics) {
  const double sigma = 0.4e-9, l = 0.5e-6;
  const RandomRoughness z(sigma, l, 7, 256), same(sigma, l, 7, 256), other(sigma, l, 8, 256);
  EXPECT_EQ(z.height_m(1.234e-4, -5.6e-5), same.height_m(1.234e-4, -5.6e-5));
  EXPECT_NE(z.height_m(1.234e-4, -5.6e-5), other.height_m(1.234e-4, -5.6e-5));
  const std::size_t n = 800;
  std::vector<double> xs(n), ys(n), f(n * n);
  for (std::size_t k = 0; k < n; ++k) xs[k] = ys[k] = 3e-3 + double(k) * 200 * l / double(n);
  z.fill(xs, ys, f);
  EXPECT_NEAR(f[123 * n + 456], z.height_m(xs[456], ys[123]), 1e-12 * sigma);
  double mean = 0, ms = 0, lag = 0;
  const std::size_t shift = 4;  // 4 samples = l
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      mean += f[j * n + i];
      ms += f[j * n + i] * f[j * n + i];
      if (i + shift < n) lag += f[j * n + i] * f[j * n + i + shift];
    }
  mean /= double(n * n);
  ms /= double(n * n);
  lag /= double(n * (n - shift));
  EXPECT_NEAR(mean / sigma, 0.0, 0.03);
  EXPECT_NEAR(std::sqrt(ms) / sigma, 1.0, 0.02);
  // One realisation of 256 waves: the sample correlation scatters by about 1/sqrt(2 M) = 0.044.
  EXPECT_NEAR(lag / ms, std::exp(-1.0), 0.15);
  EXPECT_TRUE(RandomRoughness().smooth());
  EXPECT_EQ(RandomRoughness().height_m(1, 2), 0.0);
}

// With roughness the surfaces touch at the roughness peaks: every cell in contact
// has its height above the flat gap h (there h - z + u = 0 with u >= 0), the highest
// peak is in contact, and the force grows as the gap closes.
TEST(Model, RoughnessEntersTheGap) {
  Grid g = Grid::uniform(20e-6, 20e-6, 80, 80);
  ModelOptions o = options();
  o.roughness_rms_m = 1e-9;
  o.roughness_correlation_m = 2e-6;
  InfluenceCoefficientContact m(o);
  m.bind(g.view());
  std::vector<double> h(g.size(), 1.5e-9), p(g.size()), z(g.size());
  m.roughness().fill(g.x_m, g.y_m, z);
  ASSERT_TRUE(m.pressure(h, p, {}).converged);
  std::size_t top = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (p[k] > 0) {
      EXPECT_GE(z[k], h[k] - 1e-17);
    }
    if (z[k] > z[top]) top = k;
  }
  ASSERT_GT(z[top], 1.5e-9) << "this seed's field must reach the gap for the test to mean anything";
  EXPECT_GT(p[top], 0.0);
  const double F1 = loads(g, p).F;
  for (double& v : h) v = 1.0e-9;
  m.pressure(h, p, {});
  EXPECT_GT(loads(g, p).F, F1);
}
