// The steady solver with surface physics: contact-supported equilibria, the surface
// sensitivities in the Jacobian, the in-plane moments, and the one-line diagnoses
// when there is no equilibrium. Local laws are written here so that the test
// depends on no plugin.
#include <gtest/gtest.h>

#include <cmath>

#include "hdisim/core/grid.hpp"
#include "hdisim/loads/surface_forces.hpp"
#include "hdisim/reynolds/bearing.hpp"
#include "hdisim/steady/steady_solver.hpp"
#include "steady_test_support.hpp"

namespace {

using namespace hdisim;

class SecondOrderSlip final : public SlipModel {  // Wu-Bogy: bounded as h -> 0
 public:
  void flow_factor(std::span<const double> D, std::span<const double>, std::span<double> Q,
                   std::span<double> dQ) const override {
    const double c = 0.5 * std::sqrt(M_PI);
    for (std::size_t k = 0; k < D.size(); ++k) {
      const double K = c / D[k];
      Q[k] = 1.0 + 4.0 * K + 3.0 * K * K;
      if (!dQ.empty()) dQ[k] = -(4.0 * K + 6.0 * K * K) / D[k];
    }
  }
};

// Penalty-like local contact: p = k (d0 - h)^(3/2) below d0 (a Hertzian asperity layer).
class LayerContact final : public ContactModel {
 public:
  LayerContact(double k, double d0) : k_(k), d0_(d0) {}
  void bind(const SurfaceGrid&) override {}
  ContactReport pressure(std::span<const double> h, std::span<double> p, std::span<double> dp) override {
    ContactReport r;
    for (std::size_t i = 0; i < h.size(); ++i) {
      const double e = d0_ - h[i];
      p[i] = e > 0 ? k_ * e * std::sqrt(e) : 0.0;
      if (!dp.empty()) dp[i] = e > 0 ? -1.5 * k_ * std::sqrt(e) : 0.0;
      r.max_pressure_Pa = std::max(r.max_pressure_Pa, p[i]);
    }
    return r;
  }

 private:
  double k_, d0_;
};

// The same law, declared non-local so that the solver differentiates it by re-solving.
class NonLocalLayerContact final : public ContactModel {
 public:
  NonLocalLayerContact(double k, double d0) : inner_(k, d0) {}
  void bind(const SurfaceGrid& g) override { inner_.bind(g); }
  ContactReport pressure(std::span<const double> h, std::span<double> p, std::span<double> dp) override {
    const ContactReport r = inner_.pressure(h, p, {});
    for (double& v : dp) v = 0.0;
    return r;
  }
  bool local() const override { return false; }

 private:
  LayerContact inner_;
};

class HalfLj final : public AdhesionModel {  // attraction only, bounded below h0
 public:
  void pressure(std::span<const double> h, std::span<double> p, std::span<double> dp) const override {
    const double A = 1e-19, h0 = 0.3e-9;
    for (std::size_t i = 0; i < h.size(); ++i) {
      const double hh = std::max(h[i], h0);
      p[i] = -A / (6 * M_PI * hh * hh * hh);
      if (!dp.empty()) dp[i] = h[i] > h0 ? 3 * A / (6 * M_PI * hh * hh * hh * hh) : 0.0;
    }
  }
};

class Coulomb final : public FrictionLaw {
 public:
  void traction(const FrictionInput& in, std::span<double> tx, std::span<double> ty) const override {
    for (std::size_t k = 0; k < tx.size(); ++k) {
      const double v = std::hypot(in.slide_vx_m_s[k], in.slide_vy_m_s[k]);
      tx[k] = v > 0 ? -0.3 * in.contact_pressure_Pa[k] * in.slide_vx_m_s[k] / v : 0.0;
      ty[k] = v > 0 ? -0.3 * in.contact_pressure_Pa[k] * in.slide_vy_m_s[k] / v : 0.0;
    }
  }
};

using steady_test::FixedLoad;
using steady_test::kB;
using steady_test::kL;

// A two-pad slider: a full-width leading pad and a small trailing pad at the ABS
// level over a 1 um recess. Unlike a plane slider, whose load at femto spacings
// depends on little but the inlet/outlet ratio, its load and moments pin the
// attitude down.
class TwoPads final : public RecessMap {
 public:
  double length_m() const override { return kL; }
  double width_m() const override { return kB; }
  double depth_m(double x, double y) const override {
    if (x < 0.3 * kL) return x < 0.05 * kL ? 0.3e-6 * (1 - x / (0.05 * kL)) : 0.0;  // taper, then the pad
    if (x > 0.85 * kL && x < 0.98 * kL && std::abs(y) < 0.1 * kB) return 0.0;
    return 1e-6;
  }
};

// On a 10 m/s disk, with a 0.1 nm spacing floor so that Reynolds solves through contact.
struct TwoPadBench {
  TwoPads flat;
  SecondOrderSlip slip;
  AirProperties air;
  DiskMotion disk{1000.0, 10.0 * 60.0 / (2 * M_PI * 1000.0), 0.0};
  ReynoldsOptions opt = [] {
    ReynoldsOptions o;
    o.spacing_floor_m = 0.1e-9;
    return o;
  }();
  BearingSolver solver{Grid::uniform(kL, kB, 129, 65), flat, air, disk, slip, opt};
};

double balance_error(const SteadyResult& r) {
  const auto res = balance_residual(r.loads.total, r.load);
  return std::max({std::abs(res[0]) / r.load.preload_N, std::abs(res[1]) / (r.load.preload_N * kL),
                   std::abs(res[2]) / (r.load.preload_N * kL)});
}

TEST(SteadyContact, AHugePreloadEndsOnAContactSupportedAttitude) {
  // Ten times what the film carries at 20 nm: the slider comes down until the
  // contact layer (5 nm thick) carries the rest, and the balance closes.
  TwoPadBench b;
  LayerContact contact(1e20, 5e-9);
  SurfaceForces surface(b.solver.grid(), b.disk, {&contact, nullptr, nullptr});
  StaticLoad load;
  load.preload_N = 0.05;
  load.load_dx_m = 0.2e-3;  // behind the centre, like a plane slider's centre of pressure
  const FixedLoad susp(load);
  const SteadyResult r = solve_steady(SteadyProblem{b.solver, susp, &surface, 0.23e-3}, Attitude{20e-9, 50e-6, 0},
                                      SteadyOptions{1e-6, 60, false, true, 30});
  ASSERT_TRUE(r.converged) << r.failure;
  EXPECT_LT(balance_error(r), 1e-6);
  EXPECT_GT(r.loads.surface.contact.fz_N, 0.1 * load.preload_N);  // contact really carries load
  EXPECT_LT(r.bearing.fh_min_m, 5e-9);                           // inside the contact layer
  for (double p : r.bearing.pressure_Pa) ASSERT_TRUE(std::isfinite(p));
}

TEST(SteadyContact, LocalAndNonLocalJacobiansGiveTheSameIterations) {
  // The analytic (local) and re-solved (non-local) surface sensitivities agree, so
  // Newton takes the same path to the same attitude.
  TwoPadBench b1, b2;
  LayerContact local(1e20, 5e-9);
  NonLocalLayerContact nonlocal(1e20, 5e-9);
  SurfaceForces s1(b1.solver.grid(), b1.disk, {&local, nullptr, nullptr});
  SurfaceForces s2(b2.solver.grid(), b2.disk, {&nonlocal, nullptr, nullptr});
  StaticLoad load;
  load.preload_N = 0.05;
  load.load_dx_m = 0.2e-3;
  const FixedLoad susp(load);
  const SteadyOptions o{1e-7, 60, false, true, 30};
  const SteadyResult r1 = solve_steady(SteadyProblem{b1.solver, susp, &s1, 0.23e-3}, Attitude{20e-9, 50e-6, 0}, o);
  const SteadyResult r2 = solve_steady(SteadyProblem{b2.solver, susp, &s2, 0.23e-3}, Attitude{20e-9, 50e-6, 0}, o);
  ASSERT_TRUE(r1.converged && r2.converged);
  EXPECT_NEAR(r1.attitude.fh_m / r2.attitude.fh_m, 1.0, 1e-6);
  EXPECT_NEAR(r1.attitude.pitch_rad / r2.attitude.pitch_rad, 1.0, 1e-6);
  EXPECT_LE(std::abs(r1.iterations - r2.iterations), 1);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(r1.surface_stiffness[0][c], r2.surface_stiffness[0][c], 1e-4 * std::abs(r1.surface_stiffness[0][c]) + 1e-12);
}

TEST(SteadyContact, SurfaceSensitivityMatchesFiniteDifferences) {
  TwoPadBench b;
  LayerContact contact(1e20, 5e-9);
  HalfLj adhesion;
  Coulomb friction;
  SurfaceForces surface(b.solver.grid(), b.disk, {&contact, &adhesion, &friction});
  const Grid& g = b.solver.grid();
  const Attitude a{2e-9, 40e-6, 1e-6};
  auto spacing = [&](const Attitude& at) {
    std::vector<double> h(g.size());
    for (std::size_t j = 0; j < g.ny(); ++j)
      for (std::size_t i = 0; i < g.nx(); ++i) h[g.index(i, j)] = at.plane_spacing_m(kL, g.x_m[i], g.y_m[j]);
    return h;
  };
  const Point3 lp{0.5 * kL, 0.0, 0.23e-3};
  auto wrench = [&](const Attitude& at) {
    SurfaceLoads l;
    surface.evaluate(spacing(at), InPlaneMotion{}, l);
    return wrench_about(l.total(), lp);
  };
  SurfaceLoads l0;
  const auto h0 = spacing(a);
  surface.evaluate(h0, InPlaneMotion{}, l0);
  const auto S = surface.attitude_sensitivity(h0, InPlaneMotion{}, lp, true);
  const double steps[3] = {1e-12, 1e-12 / kL, 1e-12 / (0.5 * kB)};
  for (int c = 0; c < 3; ++c) {
    Attitude ap = a, am = a;
    double* vp = c == 0 ? &ap.fh_m : c == 1 ? &ap.pitch_rad : &ap.roll_rad;
    double* vm = c == 0 ? &am.fh_m : c == 1 ? &am.pitch_rad : &am.roll_rad;
    *vp += steps[c];
    *vm -= steps[c];
    const Wrench wp = wrench(ap), wm = wrench(am);
    const double fd[3] = {(wp.fz_N - wm.fz_N) / (2 * steps[c]), (wp.m_pitch_N_m - wm.m_pitch_N_m) / (2 * steps[c]),
                          (wp.m_roll_N_m - wm.m_roll_N_m) / (2 * steps[c])};
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(S[r][c], fd[r], 1e-4 * std::abs(fd[r]) + 1e-9) << r << "," << c;
  }
}

TEST(SteadyContact, InPlaneMomentsEnterTheBalance) {
  // With the shear's moments about the load point (lever arm: the thickness), the
  // converged attitude differs from the pressure-only one, and re-evaluating the
  // loads there closes the balance with the moments included.
  TwoPadBench b;
  StaticLoad load;
  load.preload_N = 0.004;
  load.load_dx_m = 0.2e-3;
  const FixedLoad susp(load);
  const SteadyOptions with{1e-7, 40, false, true, 30};
  SteadyOptions without = with;
  without.in_plane_moments = false;
  const SteadyResult r1 = solve_steady(SteadyProblem{b.solver, susp, nullptr, 0.23e-3}, Attitude{60e-9, 80e-6, 0}, with);
  const SteadyResult r0 = solve_steady(SteadyProblem{b.solver, susp, nullptr, 0.23e-3}, Attitude{60e-9, 80e-6, 0}, without);
  ASSERT_TRUE(r1.converged && r0.converged);
  EXPECT_GT(std::abs(r1.attitude.pitch_rad / r0.attitude.pitch_rad - 1.0), 1e-3);
  // Shear pushes the ABS toward the trailing edge: a negative pitch moment about a
  // load point above it (docs/physics/loads.md), so the pitch comes out lower.
  EXPECT_LT(r1.attitude.pitch_rad, r0.attitude.pitch_rad);
  EXPECT_LT(balance_error(r1), 1e-7);
  EXPECT_LT(r1.iterations, 15);  // the secant correction keeps it near Newton's rate
}

TEST(SteadyContact, SaysTheLoadCapacityIsBelowThePreload) {
  // No contact model, a preload the film cannot carry: the solver drives the slider
  // down to the spacing floor and says why there is no equilibrium, in one line.
  TwoPadBench b;
  StaticLoad load;
  load.preload_N = 50.0;
  load.load_dx_m = 0.2e-3;
  const SteadyResult r = solve_steady(SteadyProblem{b.solver, FixedLoad(load), nullptr, 0.0},
                                      Attitude{20e-9, 50e-6, 0}, SteadyOptions{1e-6, 80, false, false, 30});
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.failure.find("load capacity is below the preload"), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("of the 50 N preload"), std::string::npos) << r.failure;
}

}  // namespace
