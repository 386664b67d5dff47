// The system shall solve the elastic contact of a rigid surface on a half-space
// (Love's coefficients, Polonsky-Keer CCG, DC-FFT) to within 2 % of the analytic
// Hertz and flat-punch solutions at about 40 cells per contact radius, report an
// iteration cap as not converged, and re-solve from its warm start in fewer
// iterations to the same answer.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "hertz_support.hpp"
#include "ic_contact/elastic_patch.hpp"
#include "ic_contact/love.hpp"

using contact_test::default_e_star;
using contact_test::hertz_at_approach;
using contact_test::sphere_gap;
using hdisim::ic::ElasticPatch;
using hdisim::ic::love_displacement;
using hdisim::ic::SolveOptions;

namespace {

const double kR = 1e-3;  // sphere radius, m
const auto kPlan = hdisim::ic::FftPlanning::estimate;  // tests plan at once

std::vector<double> shifted(std::vector<double> g, double delta) {
  for (double& v : g) v -= delta;
  return g;
}

// Contact radius from the area of the cells in contact.
double radius_of(const ElasticPatch& e) { return std::sqrt(e.contact_area_m2() / M_PI); }

// Largest nodal difference of two solutions' pressures over b's peak pressure.
double pressure_difference(const ElasticPatch& a, const ElasticPatch& b) {
  double worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::fabs(a.pressure_Pa()[k] - b.pressure_Pa()[k]));
  return worst / b.max_pressure_Pa();
}

}  // namespace

// Johnson (1985) ch. 3: at the centre of a square of side 2a under uniform pressure p,
// u = (8/pi) ln(1 + sqrt 2) p a / E* = 2.24440 p a / E* (each of the four terms of
// Love's formula is 2 a ln(1 + sqrt 2)).
TEST(Love, SquareCentreAndFarField) {
  const double a = 1.5e-6;
  EXPECT_NEAR(love_displacement(0, 0, a, a) / a, 8 * std::log(1 + std::sqrt(2.0)) / M_PI, 1e-14);
  EXPECT_NEAR(love_displacement(0, 0, a, a) / a, 2.2444, 5e-5);
  // Corner of the square: half the centre value of a square of twice the side, over 4...
  // by superposition, u(corner of 2a x 2a) = u(centre of 4a x 4a) / 4.
  EXPECT_NEAR(love_displacement(a, a, a, a), love_displacement(0, 0, 2 * a, 2 * a) / 4, 1e-15 * a);
  // Far away the patch acts as a point force 4ab p: u = 4 a b / (pi r) (Boussinesq),
  // corrected by the second moments (a^2 (2x^2 - y^2) + b^2 (2y^2 - x^2)) 2ab/(3 r^5).
  const double b = 0.7 * a;
  for (double r : {30 * a, 399 * a, 401 * a, 1e3 * a, 1e5 * a, 1e8 * a}) {
    const double x = 0.6 * r, y = 0.8 * r;
    const double far = (4 * a * b / r + 2 * a * b * (a * a * (2 * x * x - y * y) + b * b * (2 * y * y - x * x)) /
                                            (3 * std::pow(r, 5))) / M_PI;
    EXPECT_NEAR(love_displacement(x, y, a, b) / (4 * a * b / (M_PI * r)), 1.0, (a / r) * (a / r)) << r / a;
    EXPECT_NEAR(love_displacement(x, y, a, b) / far, 1.0, 3 * std::pow(a / r, 4) + 1e-11) << r / a;
  }
  // Even in x and y, and continuous across the patch edge (where its slope is
  // logarithmically infinite).
  EXPECT_DOUBLE_EQ(love_displacement(0.3 * a, -0.2 * a, a, 2 * a), love_displacement(-0.3 * a, 0.2 * a, a, 2 * a));
  EXPECT_NEAR(love_displacement(a * (1 - 1e-9), 0, a, a), love_displacement(a * (1 + 1e-9), 0, a, a), 1e-7 * a);
}

// DC-FFT against the direct sum of Love's coefficients, on a rectangular patch.
TEST(ElasticPatch, ConvolutionEqualsDirectSum) {
  const std::size_t nx = 13, ny = 8;
  const double dx = 0.5e-6, dy = 0.8e-6, E = 1e11;
  ElasticPatch e(nx, ny, dx, dy, E, kPlan);
  std::vector<double> p(nx * ny), u(nx * ny);
  for (std::size_t k = 0; k < p.size(); ++k) p[k] = 1e6 * (1 + std::sin(0.37 * double(k * k)));
  e.deflect(p, u);
  double worst = 0;
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      double s = 0;
      for (std::size_t jj = 0; jj < ny; ++jj)
        for (std::size_t ii = 0; ii < nx; ++ii)
          s += p[jj * nx + ii] *
               love_displacement((double(i) - double(ii)) * dx, (double(j) - double(jj)) * dy, dx / 2, dy / 2) / E;
      worst = std::max(worst, std::fabs(u[j * nx + i] - s) / s);
    }
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR(e.self_compliance(), love_displacement(0, 0, dx / 2, dy / 2) / E, 1e-25);
}

// Hertz, displacement control: sphere R = 1 mm at delta = 10 nm (a = 3.16 um) on a
// patch 3.2 a wide (even: 128 cells, a/dx = 40; odd: 127 cells, sphere on a cell).
TEST(ElasticPatch, HertzDisplacementControlled) {
  const double E = default_e_star(), delta = 10e-9;
  const auto ref = hertz_at_approach(kR, delta, E);
  for (std::size_t n : {128u, 127u}) {
    const double d = 3.2 * ref.a / 128;
    ElasticPatch e(n, n, d, d, E, kPlan);
    const double c = 0.5 * double(n) * d;
    const auto t0 = std::chrono::steady_clock::now();
    const auto rep = e.solve(shifted(sphere_gap(n, n, d, c, c, kR), delta), SolveOptions{});
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(rep.converged) << n;
    EXPECT_LT(rep.residual, 1e-8);
    std::printf("n %zu: %d iterations, %.1f ms; F/F_H %.5f a/a_H %.5f p0/p0_H %.5f\n", n, rep.iterations, ms,
                e.force_N() / ref.F, radius_of(e) / ref.a, e.max_pressure_Pa() / ref.p0);
    EXPECT_NEAR(e.force_N() / ref.F, 1.0, 0.02) << n;
    EXPECT_NEAR(radius_of(e) / ref.a, 1.0, 0.02) << n;
    EXPECT_NEAR(e.max_pressure_Pa() / ref.p0, 1.0, 0.02) << n;
  }
}

// Rigid flat circular punch of radius a pressed delta into the half-space (Johnson
// 1985, ch. 3): F = 2 a E* delta. The punch is the cells whose centres lie within a; its
// radius is taken from their area. The pressure is singular at the rim, so the
// discrete force converges slowly: within 2 % at a/dx = 40.
TEST(ElasticPatch, FlatPunch) {
  const double E = default_e_star(), delta = 2e-9, a = 5e-6;
  const std::size_t n = 96;
  const double d = 2.4 * a / double(n);
  std::vector<double> g(n * n);
  std::size_t inside = 0;
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      const double x = (double(i) + 0.5) * d - 1.2 * a, y = (double(j) + 0.5) * d - 1.2 * a;
      const bool in = x * x + y * y < a * a;
      inside += in;
      g[j * n + i] = in ? -delta : 1.0;  // no surface outside the punch
    }
  ElasticPatch e(n, n, d, d, E, kPlan);
  const auto rep = e.solve(g, SolveOptions{});
  ASSERT_TRUE(rep.converged);
  const double a_eff = std::sqrt(double(inside) * d * d / M_PI);
  std::printf("flat punch: F/(2 a E* delta) = %.5f at a/dx = %.1f, %d iterations\n",
              e.force_N() / (2 * a_eff * E * delta), a_eff / d, rep.iterations);
  EXPECT_NEAR(e.force_N() / (2 * a_eff * E * delta), 1.0, 0.02);
  // Every punch cell in contact, none outside; the pressure highest at the rim.
  EXPECT_NEAR(e.contact_area_m2(), double(inside) * d * d, 1e-9 * d * d);
  const std::size_t centre = (n / 2) * n + n / 2;
  EXPECT_GT(e.max_pressure_Pa(), 2 * e.pressure_Pa()[centre]);
  // The centre pressure of the punch: F / (2 pi a^2).
  EXPECT_NEAR(e.pressure_Pa()[centre] / (e.force_N() / (2 * M_PI * a_eff * a_eff)), 1.0, 0.02);
}

// Two spheres (R 1 mm and 0.5 mm, the second 3 nm higher) 8 contact radii apart on
// one patch: each carries the Hertz force of its own approach reduced by the other's
// far-field deflection F_other / (pi E* D) (a 5 % effect here), within 2 %.
TEST(ElasticPatch, TwoSeparateSpheres) {
  const double E = default_e_star(), delta = 10e-9, R1 = 1e-3, R2 = 0.5e-3, lift = 3e-9;
  const double a1 = std::sqrt(R1 * delta), D = 8 * a1, d = a1 / 25;
  const std::size_t nx = std::size_t(std::ceil((D + 3.2 * a1) / d)), ny = std::size_t(std::ceil(3.2 * a1 / d));
  const double x1 = 1.6 * a1, x2 = x1 + D, yc = 0.5 * double(ny) * d;
  const auto s1 = sphere_gap(nx, ny, d, x1, yc, R1), s2 = sphere_gap(nx, ny, d, x2, yc, R2);
  std::vector<double> g(nx * ny);
  for (std::size_t k = 0; k < g.size(); ++k) g[k] = std::min(s1[k], s2[k] + lift) - delta;
  ElasticPatch e(nx, ny, d, d, E, kPlan);
  const auto rep = e.solve(g, SolveOptions{});
  ASSERT_TRUE(rep.converged);
  double F1 = 0, F2 = 0;
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) ((double(i) + 0.5) * d < 0.5 * (x1 + x2) ? F1 : F2) += e.pressure_Pa()[j * nx + i] * d * d;
  // The coupled Hertz forces, by fixed-point iteration.
  double H1 = hertz_at_approach(R1, delta, E).F, H2 = hertz_at_approach(R2, delta - lift, E).F;
  for (int k = 0; k < 50; ++k) {
    H1 = hertz_at_approach(R1, delta - H2 / (M_PI * E * D), E).F;
    H2 = hertz_at_approach(R2, delta - lift - H1 / (M_PI * E * D), E).F;
  }
  std::printf("two spheres (%zu x %zu cells): F1/H1 %.5f F2/H2 %.5f (uncoupled H1 would be %.3f of it)\n", nx, ny,
              F1 / H1, F2 / H2, hertz_at_approach(R1, delta, E).F / H1);
  EXPECT_NEAR(F1 / H1, 1.0, 0.02);
  EXPECT_NEAR(F2 / H2, 1.0, 0.02);
  EXPECT_NEAR((F1 + F2) / e.force_N(), 1.0, 1e-12);
}

// An iteration cap is reported, never a silent stop.
TEST(ElasticPatch, IterationCapReported) {
  const double E = default_e_star(), delta = 10e-9, d = 3.2 * std::sqrt(kR * delta) / 64;
  ElasticPatch e(64, 64, d, d, E, kPlan);
  const auto g = shifted(sphere_gap(64, 64, d, 32 * d, 32 * d, kR), delta);
  const auto capped = e.solve(g, SolveOptions{1e-8, 2});
  EXPECT_FALSE(capped.converged);
  EXPECT_EQ(capped.iterations, 2);
  EXPECT_GT(capped.residual, 1e-8);
  // Continuing from where it stopped, it converges.
  const auto rest = e.solve(g, SolveOptions{});
  EXPECT_TRUE(rest.converged);
  EXPECT_LT(rest.residual, 1e-8);
  // No overlap: no contact, at once.
  const auto none = e.solve(sphere_gap(64, 64, d, 32 * d, 32 * d, kR), SolveOptions{});
  EXPECT_TRUE(none.converged);
  EXPECT_EQ(none.iterations, 0);
  EXPECT_EQ(e.force_N(), 0.0);
}

// A re-solve from the previous pressure (the warm start) after a 1 % change of
// approach gives the cold answer to the tolerance, in fewer iterations.
TEST(ElasticPatch, WarmStartSameAnswerFewerIterations) {
  const double E = default_e_star(), delta = 10e-9, d = 3.2 * std::sqrt(kR * delta) / 96;
  const auto g0 = sphere_gap(96, 96, d, 48 * d, 48 * d, kR);
  ElasticPatch warm(96, 96, d, d, E, kPlan), cold(96, 96, d, d, E, kPlan);
  warm.solve(shifted(g0, delta), SolveOptions{});
  const auto w = warm.solve(shifted(g0, 1.01 * delta), SolveOptions{});
  const auto c = cold.solve(shifted(g0, 1.01 * delta), SolveOptions{});
  ASSERT_TRUE(w.converged && c.converged);
  std::printf("warm start: %d iterations, cold %d\n", w.iterations, c.iterations);
  EXPECT_LT(w.iterations, c.iterations);
  EXPECT_NEAR(warm.force_N() / cold.force_N(), 1.0, 1e-7);
  EXPECT_LT(pressure_difference(warm, cold), 1e-5);
}

// The benchmark's case (bench/contact_bench.cpp, BM_HertzWarm/256): 256^2 cells,
// sphere R = 1 mm pressed 10 nm, re-solved warm after a 1 % change of approach. The
// warm start is scaled to the new approach before the iterations (the updates of the
// deflection are convolved in single precision, the answer confirmed in double): 12
// iterations measured (13 before the scaling; the cold solve 22); asserted at most
// 14, a margin of 2 for rounding differences between FFTW's plans. The iterations run
// on a 192^2 sub-patch (the contact is 160 cells across). The answer is the cold
// solve's to the tolerance.
TEST(ElasticPatch, WarmResolveAfterOnePercentApproachIsQuick) {
  const std::size_t n = 256;
  const double E = default_e_star(), delta = 10e-9, d = 3.2 * std::sqrt(kR * delta) / double(n);
  const auto g0 = sphere_gap(n, n, d, 0.5 * double(n) * d, 0.5 * double(n) * d, kR);
  ElasticPatch warm(n, n, d, d, E, kPlan), cold(n, n, d, d, E, kPlan);
  ASSERT_TRUE(warm.solve(shifted(g0, delta), SolveOptions{}).converged);
  const auto g1 = shifted(g0, 1.01 * delta);
  const auto w = warm.solve(g1, SolveOptions{});
  const auto c = cold.solve(g1, SolveOptions{});
  ASSERT_TRUE(w.converged && c.converged);
  std::printf("256^2 warm re-solve: %d iterations (cold %d), residual %.2e\n", w.iterations, c.iterations,
              w.residual);
  EXPECT_LE(w.iterations, 14);
  EXPECT_EQ(w.window_cells, 192u * 192u);
  EXPECT_LT(w.residual, 1e-8);
  // Both exact for rigid gaps within 1e-8 delta' of g1: forces agree to ~1.5e-8 each.
  EXPECT_NEAR(warm.force_N() / cold.force_N(), 1.0, 5e-8);
  EXPECT_LT(pressure_difference(warm, cold), 1e-5);
}

// The warm start's prediction must be safe for any change of the gap, not only a
// uniform approach: a tilt with a retraction (the pressure scales down), a change
// that opens the gap almost everywhere, and a shift sideways each converge to the
// cold answer. A restart from the pressure alone (as restore() brings it back)
// repeats the uninterrupted re-solve bit for bit.
TEST(ElasticPatch, WarmStartPredictionSafeForAnyGapChange) {
  const std::size_t n = 96;
  const double E = default_e_star(), delta = 10e-9, d = 3.2 * std::sqrt(kR * delta) / double(n);
  const double c0 = 0.5 * double(n) * d;
  const auto base = shifted(sphere_gap(n, n, d, c0, c0, kR), delta);
  auto tilted = base, opened = base, moved = shifted(sphere_gap(n, n, d, c0 + 3 * d, c0 - 2 * d, kR), delta);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      tilted[j * n + i] += 0.2e-9 + 2e-4 * (double(i) + 0.5 - 0.5 * double(n)) * d;
      opened[j * n + i] += 0.97 * delta;
    }
  for (const auto* g1 : {&tilted, &opened, &moved}) {
    ElasticPatch warm(n, n, d, d, E, kPlan), cold(n, n, d, d, E, kPlan), again(n, n, d, d, E, kPlan);
    ASSERT_TRUE(warm.solve(base, SolveOptions{}).converged);
    const std::vector<double> start(warm.pressure_Pa().begin(), warm.pressure_Pa().end());
    const auto w = warm.solve(*g1, SolveOptions{});
    const auto c = cold.solve(*g1, SolveOptions{});
    ASSERT_TRUE(w.converged && c.converged);
    EXPECT_LT(w.residual, 1e-8);
    EXPECT_NEAR(warm.force_N() / cold.force_N(), 1.0, 1e-6);
    again.set_pressure(start);
    const auto a = again.solve(*g1, SolveOptions{});
    EXPECT_EQ(a.iterations, w.iterations);
    for (std::size_t k = 0; k < warm.size(); ++k) {
      ASSERT_EQ(again.pressure_Pa()[k], warm.pressure_Pa()[k]) << k;
      ASSERT_EQ(again.deflection_m()[k], warm.deflection_m()[k]) << k;
    }
  }
}

// What the steady solver relies on: central differences of re-solves are smooth to
// the tolerance. dF/d(delta) from steps of 1e-4 and 1e-3 of the approach agree to
// 0.1 %, and with the Hertz stiffness 2 E* a to 2 %.
TEST(ElasticPatch, ForceSmoothInTheGap) {
  const double E = default_e_star(), delta = 10e-9, d = 3.2 * std::sqrt(kR * delta) / 96;
  const auto g0 = sphere_gap(96, 96, d, 48 * d, 48 * d, kR);
  ElasticPatch e(96, 96, d, d, E, kPlan);
  auto force = [&](double dd) {
    EXPECT_TRUE(e.solve(shifted(g0, dd), SolveOptions{}).converged);
    return e.force_N();
  };
  force(delta);
  const double s4 = (force(delta * (1 + 1e-4)) - force(delta * (1 - 1e-4))) / (2e-4 * delta);
  const double s3 = (force(delta * (1 + 1e-3)) - force(delta * (1 - 1e-3))) / (2e-3 * delta);
  const double k_hertz = 2 * E * std::sqrt(kR * delta);
  std::printf("stiffness: %.6f (step 1e-4), %.6f (step 1e-3) of 2 E* a\n", s4 / k_hertz, s3 / k_hertz);
  EXPECT_NEAR(s4 / s3, 1.0, 1e-3);
  EXPECT_NEAR(s3 / k_hertz, 1.0, 0.02);
}

// The windowed solve (SolveOptions::window): on a 128^2 patch, a sphere off-centre
// (its contact 40 cells across, 12 cells from an edge) is solved on a sub-patch, cold
// and warm after +1 % approach, to the whole patch's answer; a restart from the
// saved pressure repeats it bit for bit.
TEST(ElasticPatch, WindowedSolveGivesTheWholePatchAnswer) {
  const std::size_t n = 128;
  const double E = default_e_star(), delta = 10e-9, d = std::sqrt(kR * delta) / 20;
  const auto g0 = sphere_gap(n, n, d, 32 * d, 80 * d, kR);
  SolveOptions whole;
  whole.window = false;
  ElasticPatch win(n, n, d, d, E, kPlan), ref(n, n, d, d, E, kPlan), again(n, n, d, d, E, kPlan);
  for (double approach : {delta, 1.01 * delta}) {
    const auto g = shifted(g0, approach);
    const std::vector<double> start(win.pressure_Pa().begin(), win.pressure_Pa().end());
    const auto w = win.solve(g, SolveOptions{});
    const auto r = ref.solve(g, whole);
    ASSERT_TRUE(w.converged && r.converged);
    std::printf("approach %.2f nm: windowed %d iterations on %zu cells, whole patch %d\n", approach * 1e9,
                w.iterations, w.window_cells, r.iterations);
    EXPECT_GT(w.window_cells, 0u);
    EXPECT_LE(w.window_cells, n * n / 4);
    EXPECT_EQ(r.window_cells, 0u);
    EXPECT_LT(w.residual, 1e-8);
    EXPECT_LE(w.iterations, r.iterations + 2);
    EXPECT_NEAR(win.force_N() / ref.force_N(), 1.0, 5e-8);
    EXPECT_LT(pressure_difference(win, ref), 1e-5);
    again.set_pressure(start);
    const auto a = again.solve(g, SolveOptions{});
    EXPECT_EQ(a.iterations, w.iterations);
    for (std::size_t k = 0; k < win.size(); ++k) {
      ASSERT_EQ(again.pressure_Pa()[k], win.pressure_Pa()[k]) << k;
      ASSERT_EQ(again.deflection_m()[k], win.deflection_m()[k]) << k;
    }
  }
}

// A warm start that points to the wrong place: one loaded cell under so much pressure
// that its deflection opens the gap everywhere else. The first sub-patch is around
// that cell only; its answer overlaps outside, the window is enlarged, and the solve
// ends at the cold answer. At an iteration cap inside a sub-patch, the solve reports
// it and continues from there.
TEST(ElasticPatch, WindowEnlargedWhenTheContactLiesOutside) {
  const std::size_t n = 128;
  const double E = default_e_star(), delta = 10e-9, d = std::sqrt(kR * delta) / 20;
  const auto g = shifted(sphere_gap(n, n, d, 64 * d, 64 * d, kR), delta);
  ElasticPatch cold(n, n, d, d, E, kPlan), e(n, n, d, d, E, kPlan);
  ASSERT_TRUE(cold.solve(g, SolveOptions{}).converged);
  std::vector<double> spot(n * n, 0.0);
  spot[64 * n + 64] = 1e3 * cold.max_pressure_Pa();
  e.set_pressure(spot);
  const auto capped = e.solve(g, SolveOptions{1e-8, 2});
  EXPECT_FALSE(capped.converged);
  EXPECT_EQ(capped.iterations, 2);
  e.set_pressure(spot);
  const auto rep = e.solve(g, SolveOptions{});
  ASSERT_TRUE(rep.converged);
  std::printf("misleading warm start: %d iterations, last on %zu cells\n", rep.iterations, rep.window_cells);
  EXPECT_GT(rep.window_cells, 40u * 40u);  // the contact is 40 cells across
  EXPECT_LT(rep.residual, 1e-8);
  EXPECT_NEAR(e.force_N() / cold.force_N(), 1.0, 5e-8);
  EXPECT_LT(pressure_difference(e, cold), 1e-5);
}
